// The pieces of the flow solver's coupling that need no partner: wall-vertex loads against the
// integrated coefficients, the checkpoint round trip, dimensional scaling.
#include "app/CoupledFlow.hpp"
#include "mesh/WallSurface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace flow;

namespace {

PetscSession& petsc() {
  static PetscSession session;
  return session;
}

// A coarse NACA 64A010 C-mesh at M 0.7, alpha 1 deg, converged 8 orders.
std::unique_ptr<FlowSetup> coarseAirfoil(const std::string& extra = "") {
  petsc();
  // One folder per test: ctest runs these tests in parallel processes, and a shared case file
  // written by one while another reads it fails the reader ("flow.mach is missing").
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tether-coupled-flow-test-" +
                    std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "case.in";
  std::ofstream(path)
      << "mesh.airfoil = " TETHER_SOURCE_DIR "/participants/flow/data/airfoils/naca64a010.dat\n"
      << "mesh.preset = coarse\nboundary.airfoil = wall\nboundary.farfield = farfield\n"
      << "flow.mach = 0.7\nflow.alpha = 1\nsteady.residual_drop = 1e-8\nsteady.print_every = 0\n"
      << "output.directory = output\n"
      << extra;
  std::ostringstream quiet;
  return prepareFlowCase(path.string(), quiet);
}

TEST(CoupledFlow, WallVertexForcesAddUpToTheForceCoefficients) {
  const auto setup = coarseAirfoil();
  const WallSurface wall = extractWallSurface(setup->mesh, {"airfoil"});
  EXPECT_FALSE(wall.edges.empty());
  const std::vector<Vec3> f = wallNodeForces(*setup->disc, setup->U, wall.nodes);
  Vec3 total{0, 0, 0};
  for (const auto& v : f)
    for (int d = 0; d < 3; ++d)
      total[d] += v[d];
  const double qS = setup->conditions.dynamicPressure() * setup->conditions.referenceArea;
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(total[d] / qS, setup->steady.forces.force[d], 1e-13) << "component " << d;
  std::printf("wall vertices %zu, sum of vertex forces / (q S) = (%.6f, %.6f), CL %.5f\n",
              wall.nodes.size(), total[0] / qS, total[1] / qS, setup->steady.forces.lift);
}

TEST(CoupledFlow, DimensionalForcesScaleWithDensitySoundSpeedAndLength) {
  const auto setup = coarseAirfoil();
  WallSurface wall = extractWallSurface(setup->mesh, {"airfoil"});
  const std::vector<Vec3> nondimensional = wallNodeForces(*setup->disc, setup->U, wall.nodes);
  FlowScales scales;
  scales.length = 0.5;     // chord 0.5 m
  scales.density = 0.4277; // the thesis' AGARD conditions
  scales.pressure = 36485.1;
  const auto keep = [](const std::vector<Vec3>&) { return std::vector<Vec3>{}; };
  CoupledFlow coupled(*setup, wall, keep, scales, {});
  const auto f = coupled.wallForces();
  const double c = std::sqrt(1.4 * 36485.1 / 0.4277);
  for (std::size_t k = 0; k < f.size(); ++k)
    EXPECT_NEAR(f[k][1], nondimensional[k][1] * 0.4277 * c * c * 0.5,
                1e-9 * (1 + std::abs(f[k][1])));
  EXPECT_NEAR(scales.time(), 0.5 / c, 1e-15);
  EXPECT_NEAR(coupled.wallPositions()[0][0], setup->mesh.nodes[wall.nodes[0]][0] * 0.5, 1e-15);
}

// Rigid pitch of all nodes about the quarter chord (nose-up angle a).
std::vector<Vec3> pitched(const std::vector<Vec3>& nodes, double a) {
  std::vector<Vec3> out = nodes;
  for (auto& x : out) {
    const double dx = x[0] - 0.25, dy = x[1];
    x[0] = 0.25 + std::cos(a) * dx + std::sin(a) * dy;
    x[1] = -std::sin(a) * dx + std::cos(a) * dy;
  }
  return out;
}

TEST(CoupledFlow, CheckpointRestoreRepeatsAStepBitForBit) {
  const auto setup = coarseAirfoil();
  const std::vector<Vec3> reference = setup->dual->nodes();
  UnsteadySolver solver(*setup->disc, *setup->dual, setup->conditions, setup->U, {});
  const double dt = 0.05;
  solver.step(dt, pitched(reference, 0.002));
  solver.step(dt, pitched(reference, 0.004));
  const UnsteadyCheckpoint saved = solver.checkpoint();
  solver.step(dt, pitched(reference, 0.005)); // a first, different try of the window
  const std::vector<State> firstTry = solver.state();
  solver.restore(saved);
  solver.step(dt, pitched(reference, 0.006)); // the repeat with another input: a new answer
  EXPECT_NE(solver.state()[0], firstTry[0]);
  solver.restore(saved);
  solver.step(dt, pitched(reference, 0.005)); // the same input again: the same bits
  const std::vector<State> again = solver.state();
  ASSERT_EQ(again.size(), firstTry.size());
  for (std::size_t i = 0; i < again.size(); ++i)
    ASSERT_EQ(again[i], firstTry[i]) << "node " << i;
  // And the next step continues identically to a run that never rewound.
  setup->dual->update(reference);
  UnsteadySolver straight(*setup->disc, *setup->dual, setup->conditions, setup->U, {});
  straight.step(dt, pitched(reference, 0.002));
  straight.step(dt, pitched(reference, 0.004));
  straight.step(dt, pitched(reference, 0.005));
  for (std::size_t i = 0; i < again.size(); ++i)
    ASSERT_EQ(straight.state()[i], again[i]) << "node " << i;
}

// Largest difference of the density over all nodes.
double densityDistance(const std::vector<State>& a, const std::vector<State>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::abs(a[i][0] - b[i][0]));
  return d;
}

// A sub-iteration's repeat started from the previous iterate, and a step started from the
// extrapolation in time, meet the same Newton tolerance (against the same reference residual)
// as a cold start, in fewer Newton iterations.
TEST(CoupledFlow, WarmStartsReachTheColdAnswerInFewerNewtonIterations) {
  const auto setup = coarseAirfoil();
  const std::vector<Vec3> reference = setup->dual->nodes();
  // A smooth pitch from rest, 20 steps per period: a(t) = A (1 - cos(omega t)).
  const double dt = 0.05, omega = 2 * std::numbers::pi / (20 * dt), amplitude = 0.01;
  auto pitch = [&](int k) { return amplitude * (1 - std::cos(omega * k * dt)); };
  UnsteadySettings cold, tight;
  cold.extrapolate = false;
  tight.extrapolate = false;
  tight.residualDrop = 1e-10;
  tight.maxNewtonIterations = 30;
  const int before = 5; // steps before the one compared
  auto advance = [&](UnsteadySolver& s) {
    for (int k = 1; k <= before; ++k)
      s.step(dt, pitched(reference, pitch(k)));
  };
  const std::vector<Vec3> target = pitched(reference, pitch(before + 1));
  UnsteadySolver exact(*setup->disc, *setup->dual, setup->conditions, setup->U, tight);
  advance(exact);
  const std::vector<State> start = exact.state();
  exact.step(dt, target);
  const std::vector<State> solution = exact.state();
  const double stepChange = densityDistance(solution, start);

  setup->dual->update(reference);
  UnsteadySolver solver(*setup->disc, *setup->dual, setup->conditions, setup->U, cold);
  advance(solver);
  const UnsteadyCheckpoint saved = solver.checkpoint();
  solver.step(dt, pitched(reference, 1.01 * pitch(before + 1))); // the first sub-iteration
  const std::vector<State> firstTry = solver.state();
  solver.restore(saved);
  const StepReport coldStep = solver.step(dt, target);
  const double coldError = densityDistance(solver.state(), solution);
  solver.restore(saved);
  solver.startNextStepFrom(firstTry);
  const StepReport warmStep = solver.step(dt, target);
  const double warmError = densityDistance(solver.state(), solution);
  // Once more from the first try, preconditioned with the matrix the last try assembled.
  solver.restore(saved);
  solver.startNextStepFrom(firstTry, true);
  const StepReport keptStep = solver.step(dt, target);
  const double keptError = densityDistance(solver.state(), solution);

  setup->dual->update(reference);
  UnsteadySettings extrapolated = cold;
  extrapolated.extrapolate = true;
  UnsteadySolver ahead(*setup->disc, *setup->dual, setup->conditions, setup->U, extrapolated);
  advance(ahead);
  const StepReport aheadStep = ahead.step(dt, target);
  const double aheadError = densityDistance(ahead.state(), solution);
  std::printf("step change %.2e; cold %d Newton (error %.2e), repeat from the last iterate %d "
              "(%.2e), from the extrapolation %d (%.2e)\n",
              stepChange, coldStep.newtonIterations, coldError, warmStep.newtonIterations,
              warmError, aheadStep.newtonIterations, aheadError);
  EXPECT_TRUE(coldStep.converged && warmStep.converged && aheadStep.converged);
  EXPECT_LT(warmStep.newtonIterations, coldStep.newtonIterations);
  EXPECT_LT(aheadStep.newtonIterations, coldStep.newtonIterations);
  // The Newton tolerance (a 1e-3 drop of the residual of U^n) bounds the error to a few per cent
  // of the step's change; measured: cold 0.7 %, repeat 0.7 %, extrapolated 2.1 %. A start that
  // is not converged from, or the wrong reference residual, is far outside.
  EXPECT_LT(coldError, 0.05 * stepChange);
  EXPECT_LT(warmError, 0.05 * stepChange);
  EXPECT_LT(aheadError, 0.05 * stepChange);
  std::printf("kept preconditioner: %d Newton (error %.2e), %d assemblies (repeat: %d)\n",
              keptStep.newtonIterations, keptError, keptStep.assemblies, warmStep.assemblies);
  EXPECT_TRUE(keptStep.converged);
  EXPECT_EQ(warmStep.assemblies, 1);
  EXPECT_EQ(keptStep.assemblies, 0);
  EXPECT_LT(keptError, 0.05 * stepChange);
}

// A guess Newton cannot use — non-physical, or worse than U^n — is dropped and the step starts
// again from U^n: the same bits as a cold step.
TEST(CoupledFlow, AGuessNewtonCannotUseFallsBackToTheColdStep) {
  const auto setup = coarseAirfoil();
  const std::vector<Vec3> reference = setup->dual->nodes();
  UnsteadySettings cold;
  cold.extrapolate = false;
  const double dt = 0.05;
  UnsteadySolver solver(*setup->disc, *setup->dual, setup->conditions, setup->U, cold);
  solver.step(dt, pitched(reference, 0.002));
  const UnsteadyCheckpoint saved = solver.checkpoint();
  const StepReport coldStep = solver.step(dt, pitched(reference, 0.004));
  const std::vector<State> coldAnswer = solver.state();
  EXPECT_FALSE(coldStep.fellBack);

  std::vector<State> negative = saved.U, worse = saved.U;
  negative[7][0] = -1.0; // a negative density: the residual throws
  for (auto& state : worse)
    for (double& value : state)
      value *= 1.5;
  for (const auto& guess : {negative, worse}) {
    solver.restore(saved);
    solver.startNextStepFrom(guess);
    const StepReport r = solver.step(dt, pitched(reference, 0.004));
    EXPECT_TRUE(r.fellBack);
    EXPECT_TRUE(r.converged);
    for (std::size_t i = 0; i < coldAnswer.size(); ++i)
      ASSERT_EQ(solver.state()[i], coldAnswer[i]) << "node " << i;
  }
}

} // namespace
