#include "acceleration/Preconditioner.hpp"

#include <cmath>
#include <utility>

namespace tether::acceleration {

using config::PreconditionerType;

Preconditioner::Preconditioner(PreconditionerType type, int freezeAfter,
                               std::vector<DataBlock> blocks, const InnerProducts& products)
    : type_(type), products_(&products), freezeAfter_(freezeAfter), blocks_(std::move(blocks)),
      weights_(blocks_.size(), 1.0), residualSum_(blocks_.size(), 0.0),
      lastSetSum_(blocks_.size(), 0.0) {
  if (type_ == PreconditionerType::Constant) {
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      if (!(blocks_[b].scaling > 0.0) || !std::isfinite(blocks_[b].scaling)) {
        throw Error("Acceleration data \"" + blocks_[b].name + "\" has scaling " +
                    std::to_string(blocks_[b].scaling) +
                    ", but the constant preconditioner needs a positive finite scaling");
      }
      weights_[b] = 1.0 / blocks_[b].scaling;
    }
  }
}

bool Preconditioner::setWeight(std::size_t block, double weight) {
  if (!(weight > 0.0) || !std::isfinite(weight) || weight == weights_[block]) {
    return false;
  }
  weights_[block] = weight;
  return true;
}

bool Preconditioner::update(const Eigen::Ref<const Eigen::VectorXd>& values,
                            const Eigen::Ref<const Eigen::VectorXd>& residual, int iteration) {
  if (frozen_ || type_ == PreconditionerType::Constant) {
    return false;
  }
  bool changed = false;
  switch (type_) {
  case PreconditionerType::Value:
    if (completedWindows_ == 0 || iteration == 1) {
      for (std::size_t b = 0; b < blocks_.size(); ++b) {
        const double norm =
            products_->norm(values.segment(blocks_[b].offset, blocks_[b].size), blocks_[b].offset);
        changed |= setWeight(b, 1.0 / norm);
      }
    }
    break;
  case PreconditionerType::Residual:
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const double norm =
          products_->norm(residual.segment(blocks_[b].offset, blocks_[b].size), blocks_[b].offset);
      changed |= setWeight(b, 1.0 / norm);
    }
    break;
  case PreconditionerType::ResidualSum: {
    if (iteration == 1) {
      residualSum_.assign(blocks_.size(), 0.0);
    }
    const double total = products_->norm(residual);
    if (total > 0.0) {
      for (std::size_t b = 0; b < blocks_.size(); ++b)
        residualSum_[b] += products_->norm(residual.segment(blocks_[b].offset, blocks_[b].size),
                                           blocks_[b].offset) /
                           total;
    }
    // update-on-threshold (preCICE): after the first window the weights change only when some
    // block's sum moved by more than a factor of 10 since they were last set.
    bool reset = completedWindows_ == 0 || !updateOnThreshold_;
    for (std::size_t b = 0; b < blocks_.size() && !reset; ++b) {
      const double factor = residualSum_[b] > 0.0 ? lastSetSum_[b] / residualSum_[b] : 1.0;
      reset = factor > 10.0 || factor < 0.1;
    }
    if (reset)
      for (std::size_t b = 0; b < blocks_.size(); ++b) {
        if (residualSum_[b] > 0.0)
          changed |= setWeight(b, 1.0 / residualSum_[b]);
        lastSetSum_[b] = residualSum_[b];
      }
    break;
  }
  case PreconditionerType::Constant:
    break;
  }
  return changed;
}

void Preconditioner::windowCompleted() {
  ++completedWindows_;
  if (freezeAfter_ > 0 && completedWindows_ >= freezeAfter_) {
    frozen_ = true;
  }
}

} // namespace tether::acceleration
