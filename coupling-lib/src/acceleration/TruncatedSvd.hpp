#pragma once
// A truncated singular value decomposition J = Psi diag(sigma) Phi^T kept up to date under
// low-rank additions J <- J + A B^T (Brand 2006, "Fast low-rank modifications of the thin
// singular value decomposition", Sec. 2; Scheufele 2018, PhD thesis, the RS-SVD restart of
// IQN-IMVJ). The parts of A and B outside the current bases get orthonormal bases of their own
// (thin QR of their numerical rank); the small core matrix [diag(sigma) 0; 0 0] + [Psi^T A; R_A]
// [Phi^T B; R_B]^T is decomposed exactly and rotates the enlarged bases. Singular values below
// truncation * sigma_max are dropped after each addition.
#include <Eigen/Core>

namespace tether::acceleration {

class TruncatedSvd {
public:
  explicit TruncatedSvd(double truncation = 0.0) : truncation_(truncation) {}

  bool empty() const { return !initialized_; }
  int rank() const { return static_cast<int>(sigma_.size()); }
  /// J <- J + A B^T (A: rows x m, B: cols x m).
  void add(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

  const Eigen::MatrixXd& psi() const { return psi_; }
  const Eigen::VectorXd& sigma() const { return sigma_; }
  const Eigen::MatrixXd& phi() const { return phi_; }
  /// Singular values dropped by the truncation so far.
  int truncated() const { return truncated_; }

private:
  double truncation_;
  bool initialized_ = false;
  Eigen::MatrixXd psi_, phi_;
  Eigen::VectorXd sigma_;
  int truncated_ = 0;
};

} // namespace tether::acceleration
