#pragma once
// IQN-IMVJ, interface quasi-Newton with an inverse multi-vector Jacobian (Lindner et al. 2015,
// "A comparison of various quasi-Newton schemes for partitioned fluid-structure interaction";
// Scheufele & Mehl 2017, "Robust multisecant quasi-Newton variants for coupled problems";
// preCICE docs "acceleration:IQN-IMVJ"). The columns, filters, preconditioner and window
// handling are the quasi-Newton base's; the update keeps an approximate inverse Jacobian J of
// the previous windows and corrects it with the current window's secant information:
//   Z = (P V)^+ P                      the scaled pseudo-inverse of V (R^-1 Q^T P)
//   W~ = W - J_prev V                  kept in step with the columns (rebuilt when they change
//                                      wholesale), as preCICE does
//   x_{k+1} = x~_k + J_prev (-r) + W~ Z (-r)
// and at a window's end J = J_prev + W~ Z. J maps the listed data's residual to every
// accelerated data. How J_prev is stored is the restart mode:
//   no-restart  J explicitly (size x primary size);
//   RS-0        the pairs (W~, Z) of the last windows, J_prev = sum W~_q Z_q; after chunk-size
//               windows they are dropped (restart from zero);
//   RS-SVD      the same pairs; after chunk-size windows they are added into a truncated SVD of
//               the scaled Jacobian (TruncatedSvd, truncation-threshold), which becomes the first
//               pair (Psi, diag(sigma) Phi^T) of the next chunk.
// Without an <imvj-restart-mode> element preCICE runs RS-SVD with chunk size 8 and no truncation.
// The data must live on one rank: the explicit matrices are not distributed.
#include "acceleration/QuasiNewtonAcceleration.hpp"
#include "acceleration/TruncatedSvd.hpp"

#include <vector>

namespace tether::acceleration {

class IQNIMVJAcceleration final : public QuasiNewtonAcceleration {
public:
  IQNIMVJAcceleration(const config::AccelerationConfig& config, std::vector<DataBlock> blocks,
                      const InnerProducts& products = serialInnerProducts());

  /// Restarts so far (restart modes).
  int restarts() const { return restarts_; }

private:
  void quasiNewtonUpdate(Eigen::Ref<Eigen::VectorXd> out) override;
  void columnAdded() override;
  void columnRemoved(int j) override;
  void columnsCleared() override { resetWtilde_ = true; }
  void windowConverged() override;

  /// J_prev y for a vector or the columns of a matrix.
  Eigen::MatrixXd previousJacobianTimes(const Eigen::MatrixXd& y) const;
  /// Z = (P V)^+ P, from the factorisation of P V.
  Eigen::MatrixXd pseudoInverse() const;
  void restart();
  /// Row scaling of a Jacobian factor: the preconditioner weights on the listed data, 1 elsewhere.
  Eigen::VectorXd rowWeights() const;

  config::ImvjRestart restartMode_;
  int chunkSize_;
  Eigen::MatrixXd jacobian_; // no-restart: J of the previous windows
  struct Pair {
    Eigen::MatrixXd wTilde, z; // restart modes: J_prev = sum wTilde z
  };
  std::vector<Pair> chunk_;
  TruncatedSvd svd_;
  int restarts_ = 0;
  Eigen::MatrixXd wTilde_; // size x columns, newest first
  bool resetWtilde_ = true;
};

} // namespace tether::acceleration
