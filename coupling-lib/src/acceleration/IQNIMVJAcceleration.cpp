#include "acceleration/IQNIMVJAcceleration.hpp"

#include <tether/Error.hpp>

namespace tether::acceleration {

IQNIMVJAcceleration::IQNIMVJAcceleration(const config::AccelerationConfig& config,
                                         std::vector<DataBlock> blocks,
                                         const InnerProducts& products)
    : QuasiNewtonAcceleration(config, std::move(blocks), products, "IQN-IMVJ"),
      restartMode_(config.imvjRestart), chunkSize_(config.imvjChunkSize),
      svd_(config.imvjTruncation) {
  if (products.distributed())
    throw Error("IQN-IMVJ needs the accelerated data on one rank of the participant; its "
                "Jacobian is not distributed (use IQN-ILS, or one rank)");
  if (chunkSize_ < 1)
    throw Error("IQN-IMVJ needs chunk-size >= 1, got " + std::to_string(chunkSize_));
  if (restartMode_ == config::ImvjRestart::None)
    jacobian_ = Eigen::MatrixXd::Zero(size(), primarySize());
}

Eigen::VectorXd IQNIMVJAcceleration::rowWeights() const {
  Eigen::VectorXd w = Eigen::VectorXd::Ones(size());
  Eigen::VectorXd primary = Eigen::VectorXd::Ones(primarySize());
  preconditioner().apply(primary);
  w.head(primarySize()) = primary;
  return w;
}

Eigen::MatrixXd IQNIMVJAcceleration::previousJacobianTimes(const Eigen::MatrixXd& y) const {
  if (restartMode_ == config::ImvjRestart::None)
    return jacobian_ * y;
  Eigen::MatrixXd product = Eigen::MatrixXd::Zero(size(), y.cols());
  for (const Pair& p : chunk_)
    product.noalias() += p.wTilde * (p.z * y);
  return product;
}

Eigen::MatrixXd IQNIMVJAcceleration::pseudoInverse() const {
  // (P V)^+ = R^-1 Q^T, times P on the right: the rows of Q scaled by the weights.
  Eigen::MatrixXd q = qr().Q();
  preconditioner().apply(q);
  return qr().R().triangularView<Eigen::Upper>().solve(q.transpose());
}

void IQNIMVJAcceleration::columnAdded() {
  if (resetWtilde_)
    return;
  Eigen::MatrixXd grown(size(), wTilde_.cols() + 1);
  grown.col(0) = W().col(0) - previousJacobianTimes(V().col(0));
  grown.rightCols(wTilde_.cols()) = wTilde_;
  wTilde_.swap(grown);
}

void IQNIMVJAcceleration::columnRemoved(int j) {
  if (resetWtilde_ || j >= wTilde_.cols())
    return;
  const Eigen::Index after = wTilde_.cols() - j - 1;
  wTilde_.middleCols(j, after) = wTilde_.rightCols(after).eval();
  wTilde_.conservativeResize(Eigen::NoChange, wTilde_.cols() - 1);
}

void IQNIMVJAcceleration::quasiNewtonUpdate(Eigen::Ref<Eigen::VectorXd> out) {
  if (resetWtilde_) {
    wTilde_ = W() - previousJacobianTimes(V());
    resetWtilde_ = false;
  }
  const Eigen::VectorXd negative = -residual().head(primarySize());
  out.noalias() += previousJacobianTimes(negative);
  if (wTilde_.cols() > 0)
    out.noalias() += wTilde_ * alpha(); // alpha = Z (-r)
}

void IQNIMVJAcceleration::windowConverged() {
  // The window's last column is in: filter as preCICE does before the Jacobian is updated.
  filterColumns();
  if (resetWtilde_) {
    wTilde_ = W() - previousJacobianTimes(V());
    resetWtilde_ = false;
  }
  const Eigen::MatrixXd z =
      V().cols() > 0 ? pseudoInverse() : Eigen::MatrixXd::Zero(0, primarySize());
  if (restartMode_ == config::ImvjRestart::None) {
    if (z.rows() > 0)
      jacobian_ += wTilde_ * z;
  } else {
    chunk_.push_back({wTilde_, z});
    if (static_cast<int>(chunk_.size()) >= chunkSize_ + 1)
      restart();
  }
  // With reused windows the columns outlive this Jacobian: W~ is rebuilt against the new one.
  // Without, preCICE keeps W~ for the next window's first iteration.
  if (windowsReused() > 0 || enforcesInitialRelaxation())
    resetWtilde_ = true;
}

void IQNIMVJAcceleration::restart() {
  ++restarts_;
  if (restartMode_ == config::ImvjRestart::Zero) {
    chunk_.clear();
    return;
  }
  // RS-SVD: add the pairs into the SVD of the scaled Jacobian D J P^-1 (D: the weights on the
  // listed rows); the first pair of a chunk after a restart is the SVD itself.
  const Eigen::VectorXd rows = rowWeights();
  Eigen::VectorXd columns = Eigen::VectorXd::Ones(primarySize());
  preconditioner().apply(columns);
  for (std::size_t q = svd_.empty() ? 0 : 1; q < chunk_.size(); ++q) {
    const Eigen::MatrixXd a = rows.asDiagonal() * chunk_[q].wTilde;
    const Eigen::MatrixXd b = columns.cwiseInverse().asDiagonal() * chunk_[q].z.transpose();
    svd_.add(a, b);
  }
  chunk_.clear();
  Pair svd;
  svd.wTilde = rows.cwiseInverse().asDiagonal() * svd_.psi();
  svd.z = svd_.sigma().asDiagonal() * svd_.phi().transpose() * columns.asDiagonal();
  chunk_.push_back(std::move(svd));
}

} // namespace tether::acceleration
