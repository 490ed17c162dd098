#include "acceleration/AitkenAcceleration.hpp"

#include "acceleration/Checks.hpp"

#include <algorithm>
#include <cmath>

namespace tether::acceleration {

AitkenAcceleration::AitkenAcceleration(double initialRelaxation, int size, int primary,
                                       const InnerProducts& products)
    : products_(&products), initialRelaxation_(initialRelaxation), omega_(initialRelaxation),
      size_(size), primary_(primary), residual_(primary), oldResidual_(primary) {
  checkRelaxation(initialRelaxation, "Aitken initial relaxation");
}

void AitkenAcceleration::performAcceleration(std::span<double> values,
                                             std::span<const double> previous, int iteration) {
  checkSizes(values, previous, size_);
  const Eigen::Map<const Eigen::VectorXd> x(previous.data(), size_);
  Eigen::Map<Eigen::VectorXd> out(values.data(), size_);
  residual_ = (out - x).head(primary_);
  if (preconditioner_)
    preconditioner_->update(out.head(primary_), residual_, iteration);
  if (iteration <= 1 || !hasOldResidual_) {
    omega_ = std::copysign(std::min(initialRelaxation_, std::abs(omega_)), omega_);
  } else {
    // Küttler & Wall 2008, eq. 44, on the scaled residuals when there is a preconditioner.
    delta_ = residual_ - oldResidual_;
    if (preconditioner_) {
      preconditioner_->apply(delta_);
      preconditioner_->apply(oldResidual_);
    }
    const double denominator = products_->squaredNorm(delta_);
    if (denominator > 0.0)
      omega_ = -omega_ * products_->dot(oldResidual_, delta_) / denominator; // r_{k-1}^T dr
  }
  out = x + omega_ * (out - x);
  oldResidual_ = residual_;
  hasOldResidual_ = true;
}

void AitkenAcceleration::usePreconditioner(const config::AccelerationConfig& config,
                                           std::vector<DataBlock> primaryBlocks) {
  preconditioner_.emplace(config.preconditioner, config.preconditionerFreezeAfter,
                          std::move(primaryBlocks), *products_);
  preconditioner_->setUpdateOnThreshold(config.preconditionerUpdateOnThreshold);
}

void AitkenAcceleration::iterationsConverged(std::span<const double>, std::span<const double>) {
  hasOldResidual_ = false;
  if (preconditioner_)
    preconditioner_->windowCompleted();
}

} // namespace tether::acceleration
