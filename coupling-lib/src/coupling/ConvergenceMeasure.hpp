#pragma once
// Convergence measures of implicit coupling (preCICE v3 names). Each compares the window-end
// values of one field with those of the previous iteration: residual r = x~_k - x_k.
#include "acceleration/InnerProducts.hpp"
#include "config/Configuration.hpp"

#include <span>
#include <string>

namespace tether::coupling {

class ConvergenceMeasure {
public:
  explicit ConvergenceMeasure(const config::ConvergenceMeasureConfig& config) : config_(config) {}

  /// Starts a new time window (residual-relative keeps the first residual of each window).
  void newWindow() { firstResidualNorm_ = -1.0; }
  /// Measures one iteration; returns whether this measure is satisfied.
  bool measure(std::span<const double> previous, std::span<const double> current,
               const acceleration::InnerProducts& products = acceleration::serialInnerProducts());

  bool converged() const { return converged_; }
  const config::ConvergenceMeasureConfig& config() const { return config_; }
  /// "relative residual 3.2e-05 (limit 1e-04)" — for the iteration log.
  std::string describe() const;
  /// preCICE's convergence-log column: "ResRel(Mesh:Data)" (Abs, Rel, Drop, AbsOrRel).
  std::string logHeader() const;
  /// preCICE's value in that column: the relative residual for Rel, the ratio to the first
  /// residual for Drop (infinite when a norm is zero), the absolute residual for Abs and AbsOrRel.
  double loggedResidual() const;

private:
  config::ConvergenceMeasureConfig config_;
  double firstResidualNorm_ = -1.0;
  double residualNorm_ = 0.0;
  double valueNorm_ = 0.0;
  bool converged_ = false;
};

} // namespace tether::coupling
