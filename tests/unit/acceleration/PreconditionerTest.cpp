// Preconditioner weights, and IQN-ILS on a coupled problem with badly scaled blocks.
#include "acceleration/Preconditioner.hpp"
#include "LinearProblems.hpp"
#include "acceleration/QuasiNewtonAcceleration.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <iostream>

using namespace tether::acceleration;
using namespace tether::acceleration::testing;
using tether::config::PreconditionerType;

namespace {
const std::vector<DataBlock> twoScalars = {DataBlock{"Force@M", 0, 1, 2.0},
                                           DataBlock{"Displacement@M", 1, 1, 0.5}};
Eigen::Vector2d vec(double a, double b) {
  return {a, b};
}
} // namespace

TEST(Preconditioner, ConstantUsesInverseScaling) {
  Preconditioner p(PreconditionerType::Constant, -1, twoScalars);
  EXPECT_FALSE(p.update(vec(1, 1), vec(3, 4), 1));
  EXPECT_EQ(p.weights(), (std::vector<double>{0.5, 2.0}));
  Eigen::Vector2d y(4.0, 4.0);
  p.apply(y);
  EXPECT_EQ(y, vec(2.0, 8.0));
  auto bad = twoScalars;
  bad[0].scaling = 0.0;
  EXPECT_THROW(Preconditioner(PreconditionerType::Constant, -1, bad), tether::Error);
}

TEST(Preconditioner, ValueAndResidual) {
  const std::vector<DataBlock> blocks = {DataBlock{"A", 0, 2, 1.0}, DataBlock{"B", 2, 0, 1.0}};
  Preconditioner value(PreconditionerType::Value, -1, blocks);
  EXPECT_TRUE(value.update(Eigen::Vector2d(3, 4), Eigen::Vector2d(1, 0), 1));
  EXPECT_EQ(value.weights(), (std::vector<double>{0.2, 1.0})); // empty block keeps weight 1
  value.windowCompleted();
  EXPECT_FALSE(
      value.update(Eigen::Vector2d(6, 8), Eigen::Vector2d(1, 0), 2)); // only at window start
  EXPECT_TRUE(value.update(Eigen::Vector2d(6, 8), Eigen::Vector2d(1, 0), 1));
  EXPECT_DOUBLE_EQ(value.weights()[0], 0.1);

  Preconditioner residual(PreconditionerType::Residual, -1, blocks);
  EXPECT_TRUE(residual.update(Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 2), 1));
  EXPECT_EQ(residual.weights()[0], 0.5);
  EXPECT_FALSE(residual.update(Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0), 2)); // zero: keep
  EXPECT_EQ(residual.weights()[0], 0.5);
}

TEST(Preconditioner, ResidualSumAccumulatesAndResetsPerWindow) {
  Preconditioner p(PreconditionerType::ResidualSum, -1, twoScalars);
  p.setUpdateOnThreshold(false);                  // every iteration
  EXPECT_TRUE(p.update(vec(1, 1), vec(3, 4), 1)); // sums 0.6, 0.8
  EXPECT_DOUBLE_EQ(p.weights()[0], 1.0 / 0.6);
  EXPECT_DOUBLE_EQ(p.weights()[1], 1.0 / 0.8);
  EXPECT_TRUE(p.update(vec(1, 1), vec(0, 2), 2)); // sums 0.6, 1.8
  EXPECT_DOUBLE_EQ(p.weights()[0], 1.0 / 0.6);
  EXPECT_DOUBLE_EQ(p.weights()[1], 1.0 / 1.8);
  p.windowCompleted();
  EXPECT_TRUE(p.update(vec(1, 1), vec(4, 3), 1)); // new window: sums 0.8, 0.6
  EXPECT_DOUBLE_EQ(p.weights()[0], 1.0 / 0.8);
  EXPECT_DOUBLE_EQ(p.weights()[1], 1.0 / 0.6);
}

// preCICE's default: after the first window the weights follow the sums only once some sum has
// moved by more than a factor of 10 since the weights were last set.
TEST(Preconditioner, ResidualSumUpdatesOnThresholdAfterTheFirstWindow) {
  Preconditioner p(PreconditionerType::ResidualSum, -1, twoScalars);
  EXPECT_TRUE(p.update(vec(1, 1), vec(3, 4), 1)); // first window: always, sums 0.6, 0.8
  p.windowCompleted();
  EXPECT_FALSE(p.update(vec(1, 1), vec(4, 3), 1)); // sums 0.8, 0.6: within 10x, kept
  EXPECT_DOUBLE_EQ(p.weights()[0], 1.0 / 0.6);
  p.windowCompleted();
  EXPECT_TRUE(p.update(vec(1, 1), vec(1, 100), 1)); // sums 0.01, 1.0: block 0 moved 60x
  EXPECT_DOUBLE_EQ(p.weights()[0], 1.0 / (1.0 / std::sqrt(10001.0)));
  EXPECT_DOUBLE_EQ(p.weights()[1], 1.0 / (100.0 / std::sqrt(10001.0)));
}

TEST(Preconditioner, FreezeAfter) {
  Preconditioner p(PreconditionerType::Residual, 1, twoScalars);
  EXPECT_TRUE(p.update(vec(1, 1), vec(2, 4), 1));
  p.windowCompleted();
  EXPECT_TRUE(p.frozen());
  EXPECT_FALSE(p.update(vec(1, 1), vec(8, 8), 1));
  EXPECT_EQ(p.weights(), (std::vector<double>{0.5, 0.25}));
}

// Two coupled blocks (e.g. Force ~1e6 and Displacement ~1): H(x) = D A0 D^-1 x + D b0.
TEST(Preconditioner, ResidualSumIQNConvergesOnBadlyScaledBlocks) {
  const int half = 10, n = 2 * half;
  const std::vector<DataBlock> blocks = {DataBlock{"Force@Fluid", 0, half, 1.0},
                                         DataBlock{"Displacement@Solid", half, half, 1.0}};
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  d.head(half).setConstant(1e6);
  const Eigen::MatrixXd a =
      d.asDiagonal() * randomMatrix(n, 0.9, 21) * d.cwiseInverse().asDiagonal();
  const Eigen::VectorXd b = d.asDiagonal() * randomVector(n, 22);
  const Eigen::VectorXd exact = (Eigen::MatrixXd::Identity(n, n) - a).partialPivLu().solve(b);

  tether::config::AccelerationConfig config;
  config.type = tether::config::AccelerationType::IQNILS;
  config.preconditioner = PreconditionerType::ResidualSum;
  config.filter = tether::config::FilterType::QR2;
  config.filterLimit = 1e-2;
  config.timeWindowsReused = 0;
  auto acc = createAcceleration(config, blocks);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const int iterations = solveWindow(
      *acc, [&](const Eigen::VectorXd& y) { return Eigen::VectorXd(a * y + b); }, x, blocks, 1e-12,
      100);
  std::cout << "residual-sum IQN-ILS, blocks scaled 1e6 : 1, iterations: " << iterations << "\n";
  EXPECT_LE(iterations, n + 2);
  for (const auto& block : blocks) {
    const auto err = (x - exact).segment(block.offset, block.size).norm();
    EXPECT_LE(err, 1e-8 * exact.segment(block.offset, block.size).norm()) << block.name;
  }
}
