// IQN-ILS: convergence on linear problems, comparison with relaxation, reuse, filters, zero size.
#include "LinearProblems.hpp"
#include "acceleration/QuasiNewtonAcceleration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <tuple>

using namespace tether::acceleration;
using namespace tether::acceleration::testing;
using tether::config::AccelerationConfig;
using tether::config::AccelerationType;
using tether::config::FilterType;
using tether::config::PreconditionerType;

namespace {
AccelerationConfig iqnConfig(int reused = 0, FilterType filter = FilterType::QR2,
                             PreconditionerType preconditioner = PreconditionerType::ResidualSum) {
  AccelerationConfig config;
  config.type = AccelerationType::IQNILS;
  config.relaxation = 0.5;
  config.maxUsedIterations = 100;
  config.timeWindowsReused = reused;
  config.filter = filter;
  config.filterLimit = 1e-2;
  config.preconditioner = preconditioner;
  return config;
}

bool allFinite(const std::vector<double>& v) {
  for (double d : v) {
    if (!std::isfinite(d)) {
      return false;
    }
  }
  return true;
}
} // namespace

// Scalar linear map: the first difference gives the exact secant, so iteration 2 is exact.
TEST(IQNILS, ScalarSecantStepIsExact) {
  IQNILSAcceleration acc(iqnConfig(), oneBlock(1));
  double x = 0.0, values = -0.9 * x + 1.0;
  acc.performAcceleration({&values, 1}, {&x, 1}, 1);
  EXPECT_DOUBLE_EQ(values, 0.5); // first iteration: initial relaxation
  EXPECT_EQ(acc.usedColumns(), 0);
  x = values;
  values = -0.9 * x + 1.0;
  acc.performAcceleration({&values, 1}, {&x, 1}, 2);
  EXPECT_EQ(acc.usedColumns(), 1);
  EXPECT_NEAR(values, 1.0 / 1.9, 1e-15);
}

TEST(IQNILS, LinearProblemConvergesFasterThanAitkenAndConstant) {
  const int n = 20;
  const Linear h{randomMatrix(n, 0.9, 42), randomVector(n, 7)};
  const Eigen::VectorXd exact = h.solution();
  const auto blocks = oneBlock(n);
  const double tol = 1e-12;

  auto run = [&](const AccelerationConfig& config, Eigen::VectorXd& x) {
    auto acc = createAcceleration(config, blocks);
    x = Eigen::VectorXd::Zero(n);
    return solveWindow(*acc, h, x, blocks, tol, 5000);
  };
  Eigen::VectorXd xIqn, xAitken, xConstant;
  const int iqn = run(iqnConfig(), xIqn);
  AccelerationConfig aitken;
  aitken.type = AccelerationType::Aitken;
  aitken.relaxation = 0.5;
  const int aitkenIterations = run(aitken, xAitken);
  AccelerationConfig constant;
  constant.type = AccelerationType::Constant;
  constant.relaxation = 0.5;
  const int constantIterations = run(constant, xConstant);

  std::cout << "iterations to 1e-12 (n = " << n << "): IQN-ILS " << iqn << ", Aitken "
            << aitkenIterations << ", constant(0.5) " << constantIterations << "\n";
  ::testing::Test::RecordProperty("iqnIterations", iqn);
  ::testing::Test::RecordProperty("aitkenIterations", aitkenIterations);
  ::testing::Test::RecordProperty("constantIterations", constantIterations);

  EXPECT_LE(iqn, n + 2);
  EXPECT_LE((xIqn - exact).norm(), 1e-8 * exact.norm());
  EXPECT_LT(iqn, aitkenIterations);
  EXPECT_LT(aitkenIterations, constantIterations);
  EXPECT_LE(constantIterations, 5000); // it does converge, slowly
}

TEST(IQNILS, ReusingTimeWindowsSavesIterations) {
  const int n = 20, windows = 10;
  Linear h{randomMatrix(n, 0.9, 3), randomVector(n, 4)};
  const Eigen::VectorXd b0 = h.b, drift = randomVector(n, 5);
  const auto blocks = oneBlock(n);

  auto total = [&](int reused, std::vector<int>& perWindow) {
    auto acc = createAcceleration(iqnConfig(reused), blocks);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    int sum = 0;
    for (int t = 0; t < windows; ++t) {
      h.b = b0 + 0.05 * t * drift; // slowly varying load
      const int k = solveWindow(*acc, h, x, blocks, 1e-10, 200);
      EXPECT_LE((x - h.solution()).norm(), 1e-7 * h.solution().norm()) << "window " << t;
      perWindow.push_back(k);
      sum += k;
    }
    return sum;
  };
  std::vector<int> noReuse, reuse;
  const int without = total(0, noReuse);
  const int with = total(4, reuse);
  std::cout << "total iterations over " << windows << " windows: reuse 0: " << without
            << ", reuse 4: " << with << "\n  per window (reuse 0):";
  for (int k : noReuse) {
    std::cout << " " << k;
  }
  std::cout << "\n  per window (reuse 4):";
  for (int k : reuse) {
    std::cout << " " << k;
  }
  std::cout << "\n";
  ::testing::Test::RecordProperty("totalNoReuse", without);
  ::testing::Test::RecordProperty("totalReuse4", with);
  EXPECT_LT(with, without);
  // Without reuse the last window's columns still serve the first iteration (preCICE), so late
  // windows of a slowly drifting load need the minimum of 2 evaluations either way.
  EXPECT_LE(reuse.back(), noReuse.back());
  EXPECT_LT(reuse[1], noReuse[1]);
}

TEST(IQNILS, ReuseKeepsOnlyTheLastWindows) {
  auto config = iqnConfig(2, FilterType::None, PreconditionerType::Constant);
  IQNILSAcceleration acc(config, oneBlock(10));
  const Linear h{randomMatrix(10, 0.5, 11), randomVector(10, 12)};
  std::vector<double> x(10, 0.0), values(10);
  for (int window = 0; window < 4; ++window) {
    for (int k = 1; k <= 3; ++k) { // 3 iterations -> 2 columns per window
      Eigen::Map<Eigen::VectorXd>(values.data(), 10) =
          h(Eigen::Map<Eigen::VectorXd>(x.data(), 10)) + randomVector(10, 100 * window + k);
      acc.performAcceleration(values, x, k);
      x = values;
    }
    EXPECT_EQ(acc.usedColumns(), 3 * std::min(window, 2) + 2) << window;
    // The converged iterate adds the window's third column (as in preCICE); two windows stay.
    Eigen::Map<Eigen::VectorXd>(values.data(), 10) =
        h(Eigen::Map<Eigen::VectorXd>(x.data(), 10)) + randomVector(10, 1000 + window);
    acc.iterationsConverged(values, x);
    EXPECT_EQ(acc.usedColumns(), 3 * std::min(window + 1, 2)) << window;
  }
  config.timeWindowsReused = 0;
  IQNILSAcceleration noReuse(config, oneBlock(10));
  noReuse.performAcceleration(values, x, 1);
  values[0] += 1.0;
  noReuse.performAcceleration(values, x, 2);
  EXPECT_EQ(noReuse.usedColumns(), 1);
  values[1] += 1.0;
  noReuse.iterationsConverged(values, x);
  // Kept for the next window's first iteration only (preCICE), then cleared.
  EXPECT_EQ(noReuse.usedColumns(), 2);
  noReuse.performAcceleration(values, x, 1);
  EXPECT_EQ(noReuse.usedColumns(), 0);
}

TEST(IQNILS, MaxUsedIterationsDropsOldestColumns) {
  auto config = iqnConfig(0, FilterType::None, PreconditionerType::Constant);
  config.maxUsedIterations = 3;
  IQNILSAcceleration acc(config, oneBlock(10));
  std::vector<double> x(10, 0.0), values(10);
  for (int k = 1; k <= 8; ++k) {
    Eigen::Map<Eigen::VectorXd>(values.data(), 10) = randomVector(10, k);
    acc.performAcceleration(values, x, k);
    EXPECT_EQ(acc.usedColumns(), std::min(k - 1, 3));
  }
}

// Residuals r_0 = e, r_1 = e + d, r_2 = e + 2d + eps*f: dr_2 = d + eps*f.
class Filters : public ::testing::TestWithParam<std::tuple<FilterType, PreconditionerType>> {};

TEST_P(Filters, RemoveLinearlyDependentColumns) {
  const auto [filter, preconditioner] = GetParam();
  const int n = 5;
  const Eigen::VectorXd e = randomVector(n, 1), d = randomVector(n, 2), f = randomVector(n, 3);
  auto run = [&](double eps) {
    IQNILSAcceleration acc(iqnConfig(0, filter, preconditioner), oneBlock(n));
    std::vector<double> x(n), values(n);
    int columns = -1;
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd xk = randomVector(n, 10 + k);
      const Eigen::VectorXd rk = e + k * d + (k == 2 ? eps : 0.0) * f;
      Eigen::Map<Eigen::VectorXd>(x.data(), n) = xk;
      Eigen::Map<Eigen::VectorXd>(values.data(), n) = xk + rk;
      acc.performAcceleration(values, x, k + 1);
      EXPECT_TRUE(allFinite(values));
      columns = acc.usedColumns();
      if (k == 1) {
        EXPECT_EQ(columns, 1);
      }
    }
    return columns;
  };
  EXPECT_EQ(run(0.0), 1) << "identical residual differences";
  const int nearlyDependent = run(1e-4);
  if (filter == FilterType::None) {
    EXPECT_EQ(nearlyDependent, 2); // only exact dependence is removed without a filter
  } else {
    EXPECT_EQ(nearlyDependent, 1);
  }
  EXPECT_EQ(run(0.5), 2); // clearly independent: kept by every filter
}

static std::string
filterName(const ::testing::TestParamInfo<std::tuple<FilterType, PreconditionerType>>& info) {
  const char* filters[] = {"None", "QR1", "QR1Absolute", "QR2", "QR3"};
  const bool sum = std::get<1>(info.param) == PreconditionerType::ResidualSum;
  return std::string(filters[static_cast<int>(std::get<0>(info.param))]) +
         (sum ? "_ResidualSum" : "_Constant");
}

INSTANTIATE_TEST_SUITE_P(IQNILS, Filters,
                         ::testing::Combine(::testing::Values(FilterType::None, FilterType::QR1,
                                                              FilterType::QR2, FilterType::QR3),
                                            ::testing::Values(PreconditionerType::Constant,
                                                              PreconditionerType::ResidualSum)),
                         filterName);

TEST(IQNILS, RepeatedIteratesStayFinite) {
  for (auto filter : {FilterType::None, FilterType::QR1, FilterType::QR2}) {
    IQNILSAcceleration acc(iqnConfig(0, filter), oneBlock(3));
    for (int k = 1; k <= 4; ++k) {
      std::vector<double> x = {1.0, 2.0, 3.0}, values = {1.5, 2.0, 2.0};
      acc.performAcceleration(values, x, k);
      EXPECT_TRUE(allFinite(values));
      EXPECT_EQ(acc.usedColumns(), 0);
    }
  }
}

TEST(IQNILS, EnforceInitialRelaxationInEveryWindow) {
  auto config = iqnConfig(4);
  config.enforceInitialRelaxation = true;
  IQNILSAcceleration acc(config, oneBlock(2));
  std::vector<double> x = {0.0, 0.0}, values = {1.0, 2.0};
  acc.performAcceleration(values, x, 1);
  values = {3.0, 1.0};
  acc.performAcceleration(values, x, 2);
  values = {2.0, 5.0};
  acc.iterationsConverged(values, x);
  ASSERT_EQ(acc.usedColumns(), 2);
  values = {4.0, -2.0};
  acc.performAcceleration(values, x, 1);
  EXPECT_DOUBLE_EQ(values[0], 2.0);
  EXPECT_DOUBLE_EQ(values[1], -1.0);
}

TEST(IQNILS, ZeroSizeDataDoesNotCrash) {
  for (auto type :
       {AccelerationType::Constant, AccelerationType::Aitken, AccelerationType::IQNILS}) {
    for (auto pre : {PreconditionerType::Constant, PreconditionerType::Value,
                     PreconditionerType::Residual, PreconditionerType::ResidualSum}) {
      auto config = iqnConfig(2, FilterType::QR1, pre);
      config.type = type;
      auto acc = createAcceleration(config, {DataBlock{"Empty@Mesh", 0, 0, 1.0}});
      std::vector<double> values, previous;
      for (int window = 0; window < 2; ++window) {
        for (int k = 1; k <= 3; ++k) {
          acc->performAcceleration(values, previous, k);
        }
        acc->iterationsConverged(values, previous);
      }
      EXPECT_EQ(acc->usedColumns(), 0);
    }
  }
  // An empty block next to a non-empty one.
  const std::vector<DataBlock> blocks = {DataBlock{"Empty@A", 0, 0, 1.0},
                                         DataBlock{"Data@B", 0, 4, 1.0}};
  auto acc = createAcceleration(iqnConfig(2), blocks);
  const Linear h{randomMatrix(4, 0.8, 9), randomVector(4, 10)};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  EXPECT_LE(solveWindow(*acc, h, x, blocks, 1e-12, 20), 6);
  EXPECT_LE((x - h.solution()).norm(), 1e-9 * h.solution().norm());
}

// Two nearly parallel residual differences, dr = (1, 0, 0) and (1, 1e-6, 0), times `scale`: every
// filter deletes the older one, except QR1-absolute once the scale lifts |R_11| above its limit.
TEST(IQNILS, FiltersDeleteTheOlderOfTwoNearlyParallelColumns) {
  for (double scale : {1.0, 1e6}) {
    for (auto filter :
         {FilterType::QR1, FilterType::QR1Absolute, FilterType::QR2, FilterType::QR3}) {
      auto config = iqnConfig(0, filter, PreconditionerType::Constant);
      config.filterLimit = 1e-3;
      IQNILSAcceleration acc(config, oneBlock(3));
      const std::vector<double> zero(3, 0.0);
      int k = 0;
      for (const std::vector<double>& r :
           {std::vector<double>{1.0, 1.0, 1.0}, {2.0, 1.0, 1.0}, {3.0, 1.0 + 1e-6, 1.0}}) {
        std::vector<double> values = r;
        for (double& v : values)
          v *= scale;
        acc.performAcceleration(values, zero, ++k);
      }
      const bool keeps = filter == FilterType::QR1Absolute && scale > 1.0;
      EXPECT_EQ(acc.usedColumns(), keeps ? 2 : 1) << static_cast<int>(filter) << " " << scale;
      EXPECT_EQ(acc.columns()->deleted, keeps ? 0 : 1);
    }
  }
}
