#include "coupling/ConvergenceMeasure.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace tether::coupling {
namespace {
std::string format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3e", value);
  return buffer;
}
} // namespace

bool ConvergenceMeasure::measure(std::span<const double> previous, std::span<const double> current,
                                 const acceleration::InnerProducts& products) {
  double sums[2] = {0.0, 0.0}; // squared norms of residual and value
  for (std::size_t i = 0; i < current.size(); ++i) {
    const double r = current[i] - previous[i], w = products.weight(i);
    sums[0] += w * r * r;
    sums[1] += w * current[i] * current[i];
  }
  products.sumOverRanks(sums);
  const double residual2 = sums[0], value2 = sums[1];
  residualNorm_ = std::sqrt(residual2);
  valueNorm_ = std::sqrt(value2);
  if (firstResidualNorm_ < 0.0)
    firstResidualNorm_ = residualNorm_;

  using config::MeasureType;
  switch (config_.type) {
  case MeasureType::Absolute:
    converged_ = residualNorm_ <= config_.limit;
    break;
  case MeasureType::Relative:
    // A field that is exactly zero and unchanged has converged.
    converged_ = residualNorm_ <= config_.limit * valueNorm_ || residualNorm_ == 0.0;
    break;
  case MeasureType::ResidualRelative: // strict, as preCICE's
    converged_ = residualNorm_ < config_.limit * firstResidualNorm_ || residualNorm_ == 0.0;
    break;
  case MeasureType::AbsoluteOrRelative:
    converged_ =
        residualNorm_ <= config_.absLimit || residualNorm_ <= config_.relLimit * valueNorm_;
    break;
  }
  return converged_;
}

std::string ConvergenceMeasure::logHeader() const {
  using config::MeasureType;
  const char* abbreviation = config_.type == MeasureType::Absolute           ? "Abs"
                             : config_.type == MeasureType::Relative         ? "Rel"
                             : config_.type == MeasureType::ResidualRelative ? "Drop"
                                                                             : "AbsOrRel";
  return std::string("Res") + abbreviation + "(" + config_.mesh + ":" + config_.data + ")";
}

double ConvergenceMeasure::loggedResidual() const {
  using config::MeasureType;
  const double infinite = std::numeric_limits<double>::infinity();
  switch (config_.type) {
  case MeasureType::Relative:
    return valueNorm_ == 0.0 ? infinite : residualNorm_ / valueNorm_;
  case MeasureType::ResidualRelative:
    return firstResidualNorm_ == 0.0 ? infinite : residualNorm_ / firstResidualNorm_;
  case MeasureType::Absolute:
  case MeasureType::AbsoluteOrRelative:
    break;
  }
  return residualNorm_;
}

std::string ConvergenceMeasure::describe() const {
  using config::MeasureType;
  const std::string field = config_.data + "@" + config_.mesh + ": ";
  const std::string mark = converged_ ? " ok" : "";
  switch (config_.type) {
  case MeasureType::Absolute:
    return field + "absolute residual " + format(residualNorm_) + " (limit " +
           format(config_.limit) + ")" + mark;
  case MeasureType::Relative:
    return field + "relative residual " +
           format(valueNorm_ > 0 ? residualNorm_ / valueNorm_ : residualNorm_) + " (limit " +
           format(config_.limit) + ")" + mark;
  case MeasureType::ResidualRelative:
    return field + "residual ratio " +
           format(firstResidualNorm_ > 0 ? residualNorm_ / firstResidualNorm_ : 0.0) + " (limit " +
           format(config_.limit) + ")" + mark;
  case MeasureType::AbsoluteOrRelative:
    return field + "absolute residual " + format(residualNorm_) + " (limit " +
           format(config_.absLimit) + ") or relative " +
           format(valueNorm_ > 0 ? residualNorm_ / valueNorm_ : residualNorm_) + " (limit " +
           format(config_.relLimit) + ")" + mark;
  }
  return field;
}

} // namespace tether::coupling
