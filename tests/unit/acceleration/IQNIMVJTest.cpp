// IQN-IMVJ on linear fixed-point problems H(x) = A x + b, against exact properties: once a window
// has seen n independent differences its Jacobian is exact, so with the columns rebuilt against
// it (time-windows-reused > 0) the next window's first quasi-Newton step is the exact solution;
// RS-SVD without truncation stores the same Jacobian as no-restart (so the same iterates); and
// the truncated SVD equals the sum it was built from.
#include "LinearProblems.hpp"
#include "acceleration/IQNIMVJAcceleration.hpp"
#include "acceleration/TruncatedSvd.hpp"

#include <gtest/gtest.h>

using namespace tether::acceleration;
using namespace tether::acceleration::testing;
using tether::config::AccelerationConfig;
using tether::config::AccelerationType;
using tether::config::FilterType;
using tether::config::ImvjRestart;
using tether::config::PreconditionerType;

namespace {
AccelerationConfig imvjConfig(ImvjRestart restart, int reused = 0) {
  AccelerationConfig config;
  config.type = AccelerationType::IQNIMVJ;
  config.relaxation = 0.5;
  config.maxUsedIterations = 50;
  config.timeWindowsReused = reused;
  config.filter = FilterType::QR2;
  config.filterLimit = 1e-10;
  config.preconditioner = PreconditionerType::Constant;
  config.imvjRestart = restart;
  config.imvjChunkSize = 2;
  config.imvjTruncation = 0.0;
  return config;
}
} // namespace

TEST(IQNIMVJ, AnExactJacobianSolvesTheNextWindowInOneStep) {
  const int n = 6;
  Linear h{randomMatrix(n, 0.8, 21), randomVector(n, 22)};
  IQNIMVJAcceleration acc(imvjConfig(ImvjRestart::None, 1), oneBlock(n));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const int first = solveWindow(acc, h, x, oneBlock(n), 1e-12, 50);
  EXPECT_GE(first, n + 1);   // it takes n differences to know the Jacobian
  h.b = randomVector(n, 23); // a new load: the same Jacobian, another solution
  const int second = solveWindow(acc, h, x, oneBlock(n), 1e-10, 50);
  EXPECT_EQ(second, 2); // one evaluation, one exact step, one evaluation to confirm
  EXPECT_LT((x - h.solution()).norm(), 1e-10 * h.solution().norm());
}

TEST(IQNIMVJ, SvdRestartKeepsTheJacobianOfNoRestart) {
  const int n = 12, windows = 7;
  const Linear base{randomMatrix(n, 0.9, 31), randomVector(n, 32)};
  const Eigen::VectorXd drift = randomVector(n, 33);
  std::vector<int> counts[2];
  std::vector<Eigen::VectorXd> ends[2];
  const ImvjRestart modes[2] = {ImvjRestart::None, ImvjRestart::SVD};
  for (int m = 0; m < 2; ++m) {
    IQNIMVJAcceleration acc(imvjConfig(modes[m]), oneBlock(n));
    Linear h = base;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (int t = 0; t < windows; ++t) {
      h.b = base.b + 0.1 * t * drift;
      counts[m].push_back(solveWindow(acc, h, x, oneBlock(n), 1e-9, 60));
      ends[m].push_back(x);
    }
    if (modes[m] == ImvjRestart::SVD)
      EXPECT_EQ(acc.restarts(), 3); // after windows 3, 5 and 7 (chunk size 2)
  }
  EXPECT_EQ(counts[0], counts[1]);
  for (int t = 0; t < windows; ++t)
    EXPECT_LT((ends[0][t] - ends[1][t]).norm(), 1e-8 * ends[0][t].norm()) << "window " << t;
}

// preCICE's defaults (no reused windows: the Jacobian carries the past) in every restart mode:
// each window reaches the exact fixed point, and once the Jacobian is known the windows of a
// slowly drifting load need a few evaluations where the first needed ~n.
TEST(IQNIMVJ, ConvergesInEveryWindowInEveryRestartMode) {
  const int n = 20, windows = 8;
  const Linear base{randomMatrix(n, 0.9, 41), randomVector(n, 42)};
  const Eigen::VectorXd drift = randomVector(n, 43);
  for (ImvjRestart mode : {ImvjRestart::None, ImvjRestart::Zero, ImvjRestart::SVD}) {
    IQNIMVJAcceleration acc(imvjConfig(mode), oneBlock(n));
    Linear h = base;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<int> counts;
    for (int t = 0; t < windows; ++t) {
      h.b = base.b + 0.05 * t * drift;
      counts.push_back(solveWindow(acc, h, x, oneBlock(n), 1e-10, 200));
      EXPECT_LT((x - h.solution()).norm(), 1e-8 * h.solution().norm())
          << "mode " << static_cast<int>(mode) << " window " << t;
    }
    EXPECT_GE(counts.front(), n / 2);
    EXPECT_LE(counts.back(), 4) << "mode " << static_cast<int>(mode);
  }
}

TEST(TruncatedSvd, EqualsTheSumOfItsAdditionsAndDropsSmallValues) {
  const Eigen::MatrixXd a1 = Eigen::MatrixXd::Random(9, 3), b1 = Eigen::MatrixXd::Random(7, 3);
  const Eigen::MatrixXd a2 = Eigen::MatrixXd::Random(9, 2), b2 = Eigen::MatrixXd::Random(7, 2);
  TruncatedSvd svd;
  svd.add(a1, b1);
  svd.add(a2, b2);
  const Eigen::MatrixXd sum = a1 * b1.transpose() + a2 * b2.transpose();
  const Eigen::MatrixXd rebuilt = svd.psi() * svd.sigma().asDiagonal() * svd.phi().transpose();
  EXPECT_LT((rebuilt - sum).norm(), 1e-13 * sum.norm());
  EXPECT_EQ(svd.rank(), 5);
  EXPECT_LT((svd.psi().transpose() * svd.psi() - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-13);
  // A tiny addition in a new direction falls below the threshold and is dropped.
  TruncatedSvd truncated(1e-6);
  truncated.add(a1, b1);
  const Eigen::VectorXd tiny = 1e-9 * Eigen::VectorXd::Random(9);
  truncated.add(tiny, Eigen::VectorXd::Random(7));
  EXPECT_EQ(truncated.rank(), 3);
  EXPECT_EQ(truncated.truncated(), 1);
}
