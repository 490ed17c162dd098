#pragma once
// Dynamic Aitken under-relaxation (Irons & Tuck 1969; Küttler & Wall 2008, eq. 44; Uekermann
// 2016, PhD thesis, eq. 2.12), vector form over the listed (primary) data:
//   omega_k = -omega_{k-1} * r_{k-1}^T (r_k - r_{k-1}) / ||r_k - r_{k-1}||^2,
//   x_{k+1} = x_k + omega_k r_k   for every accelerated data, listed or not (as preCICE).
// The first iteration of a window has no residual difference yet; as in preCICE it keeps the
// sign of the last window's factor and at most its magnitude:
// omega = sign(omega_prev) min(initial relaxation, |omega_prev|) (initial relaxation in window 1).
// With several listed data the residuals are scaled by the configured preconditioner (default
// residual-sum) before the dot products, as in preCICE; with one they are not.
// If r_k = r_{k-1} (a repeated iterate or zero-size data) omega_{k-1} is kept.
#include "acceleration/Acceleration.hpp"
#include "acceleration/InnerProducts.hpp"
#include "acceleration/Preconditioner.hpp"

#include <optional>

#include <Eigen/Core>

namespace tether::acceleration {

class AitkenAcceleration final : public Acceleration {
public:
  /// The factor comes from the first `primary` values (the listed data); all `size` are relaxed.
  AitkenAcceleration(double initialRelaxation, int size, int primary,
                     const InnerProducts& products = serialInnerProducts());

  void performAcceleration(std::span<double> values, std::span<const double> previous,
                           int iteration) override;

  /// Scales the residuals blockwise (preCICE does so when several data are listed).
  void usePreconditioner(const config::AccelerationConfig& config,
                         std::vector<DataBlock> primaryBlocks);
  void iterationsConverged(std::span<const double>, std::span<const double>) override;

  /// The relaxation factor used in the last iteration.
  double omega() const { return omega_; }

private:
  const InnerProducts* products_;
  double initialRelaxation_;
  double omega_;
  int size_, primary_;
  bool hasOldResidual_ = false;
  Eigen::VectorXd residual_, oldResidual_, delta_;
  std::optional<Preconditioner> preconditioner_;
};

} // namespace tether::acceleration
