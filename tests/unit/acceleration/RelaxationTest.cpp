// Constant relaxation and Aitken.
#include "LinearProblems.hpp"
#include "acceleration/AitkenAcceleration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace tether::acceleration;
using namespace tether::acceleration::testing;
using tether::config::AccelerationConfig;
using tether::config::AccelerationType;

namespace {
AccelerationConfig makeConfig(AccelerationType type, double relaxation) {
  AccelerationConfig config;
  config.type = type;
  config.relaxation = relaxation;
  return config;
}
} // namespace

TEST(ConstantRelaxation, ReproducesFormulaExactly) {
  const double omega = 0.37;
  auto acc = createAcceleration(makeConfig(AccelerationType::Constant, omega), oneBlock(4));
  const std::vector<double> x = {1.0, -2.5, 3.25, 1e6};
  std::vector<double> values = {0.5, 7.0, -1.0, 1e6 + 3.0};
  const std::vector<double> xTilde = values;
  for (int iteration = 1; iteration <= 2; ++iteration) {
    values = xTilde;
    acc->performAcceleration(values, x, iteration);
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_EQ(values[i], x[i] + omega * (xTilde[i] - x[i])) << i;
    }
  }
  EXPECT_EQ(acc->usedColumns(), 0);
}

TEST(ConstantRelaxation, RejectsWrongSizesAndFactors) {
  auto acc = createAcceleration(makeConfig(AccelerationType::Constant, 0.5), oneBlock(2));
  std::vector<double> values(3), previous(3);
  EXPECT_THROW(acc->performAcceleration(values, previous, 1), tether::Error);
  EXPECT_THROW(createAcceleration(makeConfig(AccelerationType::Constant, 0.0), oneBlock(2)),
               tether::Error);
  EXPECT_THROW(createAcceleration(makeConfig(AccelerationType::Constant, 0.5),
                                  {DataBlock{"A", 0, 2, 1.0}, DataBlock{"B", 3, 2, 1.0}}),
               tether::Error);
}

// Scalar x = a x + b: Aitken is the secant method, exact after its second step.
TEST(Aitken, HandExampleScalar) {
  const double a = -0.9, b = 1.0, omega0 = 0.5;
  AitkenAcceleration acc(omega0, 1, 1);
  double x = 0.0;
  double values = a * x + b; // x~_0 = 1, r_0 = 1
  acc.performAcceleration({&values, 1}, {&x, 1}, 1);
  EXPECT_EQ(acc.omega(), omega0);
  EXPECT_DOUBLE_EQ(values, 0.5);
  x = values;
  values = a * x + b; // x~_1 = 0.55, r_1 = 0.05
  acc.performAcceleration({&values, 1}, {&x, 1}, 2);
  // omega_1 = -omega_0 r_0 (r_1 - r_0) / (r_1 - r_0)^2 = -0.5 * 1 * (-0.95) / 0.9025
  EXPECT_NEAR(acc.omega(), 0.475 / 0.9025, 1e-15);
  EXPECT_NEAR(values, b / (1.0 - a), 1e-15);
}

TEST(Aitken, HandExampleVectorAndWindowReset) {
  AitkenAcceleration acc(0.5, 2, 2);
  std::vector<double> x = {0.0, 0.0};
  std::vector<double> values = {1.0, 2.0}; // r_0 = (1, 2)
  acc.performAcceleration(values, x, 1);
  x = {10.0, 10.0};
  values = {10.5, 9.0}; // r_1 = (0.5, -1), dr = (-0.5, -3)
  acc.performAcceleration(values, x, 2);
  const double expected = -0.5 * (1.0 * -0.5 + 2.0 * -3.0) / (0.25 + 9.0);
  EXPECT_NEAR(acc.omega(), expected, 1e-15);
  EXPECT_NEAR(values[0], 10.0 + expected * 0.5, 1e-14);
  EXPECT_NEAR(values[1], 10.0 - expected, 1e-14);
  acc.iterationsConverged(values, x);
  values = {1.0, 1.0};
  x = {0.0, 0.0};
  acc.performAcceleration(values, x, 1);
  // preCICE: the last window's factor, its sign kept and its size at most the initial one.
  EXPECT_EQ(acc.omega(), std::copysign(std::min(0.5, std::abs(expected)), expected));
  acc.iterationsConverged(values, x);
  acc.performAcceleration(values, x, 1);
  EXPECT_EQ(acc.omega(), std::copysign(std::min(0.5, std::abs(expected)), expected));
}

TEST(Aitken, RepeatedIterateKeepsOmegaFinite) {
  AitkenAcceleration acc(0.3, 2, 2);
  for (int k = 1; k <= 3; ++k) {
    std::vector<double> x = {1.0, 1.0}, values = {2.0, 3.0};
    acc.performAcceleration(values, x, k);
    EXPECT_TRUE(std::isfinite(values[0]) && std::isfinite(values[1]));
  }
  EXPECT_EQ(acc.omega(), 0.3);
}

TEST(Aitken, ScalarLinearFixedPointConvergesQuickly) {
  const double a = -0.9, b = 1.0;
  auto acc = createAcceleration(makeConfig(AccelerationType::Aitken, 0.5), oneBlock(1));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  const int iterations = solveWindow(
      *acc, [&](const Eigen::VectorXd& y) { return Eigen::VectorXd((a * y.array() + b).matrix()); },
      x, oneBlock(1), 1e-12, 50);
  EXPECT_LE(iterations, 5);
  EXPECT_NEAR(x(0), b / (1.0 - a), 1e-10);
}
