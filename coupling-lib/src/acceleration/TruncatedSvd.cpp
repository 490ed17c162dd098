#include "acceleration/TruncatedSvd.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

namespace tether::acceleration {

namespace {
// An orthonormal basis Q of the columns of M and R with M = Q R, of M's numerical rank only:
// directions already in the current basis leave round-off, and a basis vector made of round-off
// would not be orthogonal to it (column-pivoted QR, rank threshold 1e-12 relative).
void thinQr(const Eigen::MatrixXd& M, Eigen::MatrixXd& Q, Eigen::MatrixXd& R) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M);
  qr.setThreshold(1e-12);
  const Eigen::Index rank = qr.rank();
  Q = qr.householderQ() * Eigen::MatrixXd::Identity(M.rows(), rank);
  const Eigen::MatrixXd upper = qr.matrixQR().topRows(rank).triangularView<Eigen::Upper>();
  R = upper * qr.colsPermutation().transpose();
}
} // namespace

void TruncatedSvd::add(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  if (!initialized_) {
    psi_.resize(A.rows(), 0);
    phi_.resize(B.rows(), 0);
    sigma_.resize(0);
    initialized_ = true;
  }
  const Eigen::Index k = sigma_.size();
  // The parts of A and B outside the current bases, and orthonormal bases P, Q for them.
  const Eigen::MatrixXd inA = psi_.transpose() * A, inB = phi_.transpose() * B;
  Eigen::MatrixXd P, RA, Q, RB;
  thinQr(A - psi_ * inA, P, RA);
  thinQr(B - phi_ * inB, Q, RB);
  // The core: [diag(sigma) 0; 0 0] + [inA; RA] [inB; RB]^T.
  Eigen::MatrixXd left(k + RA.rows(), A.cols()), right(k + RB.rows(), B.cols());
  left << inA, RA;
  right << inB, RB;
  Eigen::MatrixXd core = left * right.transpose();
  core.topLeftCorner(k, k).diagonal() += sigma_;
  // Divide and conquer: two-sided Jacobi is slow on cores with many tiny singular values.
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(core, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::MatrixXd basisLeft(psi_.rows(), k + P.cols()), basisRight(phi_.rows(), k + Q.cols());
  basisLeft << psi_, P;
  basisRight << phi_, Q;
  psi_ = basisLeft * svd.matrixU();
  phi_ = basisRight * svd.matrixV();
  sigma_ = svd.singularValues();
  // Truncation: keep the leading values down to truncation * sigma_max.
  Eigen::Index keep = sigma_.size();
  for (Eigen::Index i = 0; i < sigma_.size(); ++i)
    if (sigma_(i) < sigma_(0) * truncation_) {
      keep = i;
      break;
    }
  truncated_ += static_cast<int>(sigma_.size() - keep);
  psi_.conservativeResize(Eigen::NoChange, keep);
  phi_.conservativeResize(Eigen::NoChange, keep);
  sigma_.conservativeResize(keep);
}

} // namespace tether::acceleration
