#pragma once
// Block-wise scaling of the IQN least-squares problem (Mehl et al. 2016, "Parallel coupling
// numerics for partitioned fluid-structure interaction simulations", Sec. 4.1; preCICE docs
// "Acceleration configuration: preconditioner"). One positive weight w_b per DataBlock; the
// scaled quantity is P y with (P y)_b = w_b y_b. Rules (w_b only ever changes where stated):
//   constant:     w_b = 1 / scaling_b                       (set once, from <data scaling>)
//   value:        w_b = 1 / ||x~_b||, recomputed at every iteration of the first window and at the
//                 first iteration of each later window (preCICE updates it at window completion)
//   residual:     w_b = 1 / ||r_b||, recomputed at every iteration
//   residual-sum: s_b += ||r_b|| / ||r|| at every iteration, s_b = 0 at each window start,
//                 w_b = 1 / s_b; with update-on-threshold (preCICE's default) only in the first
//                 window, and later when some s_b differs from its value at the last update by
//                 more than a factor of 10
// A norm (or sum) that is zero (e.g. a block with no vertices, or a zero residual) keeps the
// previous weight (initially 1) instead of producing inf/NaN.
// freeze-after N > 0: once N windows have completed the weights are never updated again.
// The class is not polymorphic: the type is an enum, and applying the weights scales contiguous
// segments (no per-entry virtual calls).
#include "acceleration/Acceleration.hpp"
#include "acceleration/InnerProducts.hpp"

#include <Eigen/Core>

#include <vector>

namespace tether::acceleration {

class Preconditioner {
public:
  Preconditioner(config::PreconditionerType type, int freezeAfter, std::vector<DataBlock> blocks,
                 const InnerProducts& products = serialInnerProducts());

  /// Updates the weights for iteration `iteration` (1-based within the window) from the solver
  /// output `values` (x~_k) and the residual r_k. Returns true if any weight changed.
  bool update(const Eigen::Ref<const Eigen::VectorXd>& values,
              const Eigen::Ref<const Eigen::VectorXd>& residual, int iteration);

  /// The current window is finished (counts towards freeze-after).
  void windowCompleted();

  /// y <- P y, for a vector or every column of a matrix.
  template <typename Derived> void apply(Eigen::MatrixBase<Derived>& y) const {
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      y.middleRows(blocks_[b].offset, blocks_[b].size) *= weights_[b];
    }
  }

  /// residual-sum: after the first window update only past a factor-10 change (default true).
  void setUpdateOnThreshold(bool on) { updateOnThreshold_ = on; }
  const std::vector<double>& weights() const { return weights_; }
  bool frozen() const { return frozen_; }

private:
  bool setWeight(std::size_t block, double weight);

  config::PreconditionerType type_;
  const InnerProducts* products_;
  int freezeAfter_;
  std::vector<DataBlock> blocks_;
  std::vector<double> weights_;
  std::vector<double> residualSum_;
  std::vector<double> lastSetSum_; // residual sums when the weights were last set
  bool updateOnThreshold_ = true;
  int completedWindows_ = 0;
  bool frozen_ = false;
};

} // namespace tether::acceleration
