#pragma once
// Helpers for the acceleration tests: deterministic linear fixed-point problems H(x) = A x + b
// and a driver that runs the coupling iterations of one time window.
#include "acceleration/Acceleration.hpp"

#include <Eigen/Dense>

#include <functional>
#include <random>
#include <span>

namespace tether::acceleration::testing {

using Map = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Random n x n matrix (uniform entries from a fixed seed) scaled to spectral radius `radius`.
inline Eigen::MatrixXd randomMatrix(int n, double radius, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      a(i, j) = dist(gen);
    }
  }
  const double rho =
      Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues().cwiseAbs().maxCoeff();
  return a * (radius / rho);
}

inline Eigen::VectorXd randomVector(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    v(i) = dist(gen);
  }
  return v;
}

/// H(x) = A x + b and its fixed point.
struct Linear {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const { return A * x + b; }
  Eigen::VectorXd solution() const {
    const int n = static_cast<int>(b.size());
    return (Eigen::MatrixXd::Identity(n, n) - A).partialPivLu().solve(b);
  }
};

/// Convergence as a coupling scheme would measure it: every block's residual is small
/// relative to that block of H(x) (relative convergence measure per data).
inline bool converged(const Eigen::VectorXd& xTilde, const Eigen::VectorXd& x,
                      const std::vector<DataBlock>& blocks, double tol) {
  for (const auto& b : blocks) {
    const auto r = (xTilde - x).segment(b.offset, b.size);
    if (r.norm() > tol * xTilde.segment(b.offset, b.size).norm()) {
      return false;
    }
  }
  return true;
}

/// Runs one time window starting from x. Returns the number of evaluations of H needed until the
/// convergence check passes (maxIterations + 1 if it never does); x holds the converged H(x).
inline int solveWindow(Acceleration& acceleration, const Map& h, Eigen::VectorXd& x,
                       const std::vector<DataBlock>& blocks, double tol, int maxIterations) {
  for (int k = 1; k <= maxIterations + 1; ++k) {
    Eigen::VectorXd values = h(x);
    const std::span<double> out(values.data(), values.size());
    const std::span<const double> in(x.data(), x.size());
    if (converged(values, x, blocks, tol) || k > maxIterations) {
      acceleration.iterationsConverged(out, in);
      x = values;
      return k;
    }
    acceleration.performAcceleration(out, in, k);
    x = values;
  }
  return maxIterations + 1;
}

inline std::vector<DataBlock> oneBlock(int n) {
  return {DataBlock{"Data@Mesh", 0, n, 1.0}};
}

} // namespace tether::acceleration::testing
