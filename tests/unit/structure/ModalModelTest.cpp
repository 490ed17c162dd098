// The modal structural model: Yates' AGARD 445.6 mode table (units, known values), the diagonal
// modal system's free vibration against each mode's frequency (period from zero crossings, within
// the integrators' period error, which must fall with dt²), the virtual work of the load
// projection, the CSV mode table round trip, the modal input file's error messages and the
// prescribed motion (forced.*) that identifies the aerodynamic forces.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "dynamics/TimeIntegrator.hpp"
#include "modal/ModalExcitation.hpp"
#include "modal/ModalInput.hpp"
#include "modal/ModeSet.hpp"
#include "modal/ModeTableCsv.hpp"
#include "modal/YatesModeTable.hpp"

namespace tether::structure {
namespace {

const std::string yatesFile =
    std::string(TETHER_SOURCE_DIR) + "/tutorials/agard-445.6/data/yates-modes.dat";

std::filesystem::path scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("tether-modal-test-" + std::to_string(::getpid())); // one per test process (ctest -j)
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

// ---------------------------------------------------------------------------- Yates table

TEST(YatesModeTable, ReadsPointsAndShapesInMetres) {
  const ModeSet set = readYatesModeTable(yatesFile);
  ASSERT_EQ(set.pointCount(), 121);
  ASSERT_EQ(set.modeCount(), 4);
  EXPECT_FALSE(set.hasRotations());
  EXPECT_EQ(set.triangles.size(), 200u); // 10 x 10 cells of the 11 x 11 grid, two each
  // Root leading edge, root trailing edge (21.96 in), tip trailing edge (46.362 in, 30 in).
  EXPECT_EQ(set.points[0], Eigen::Vector3d::Zero());
  EXPECT_NEAR(set.points[10].x(), 21.96 * 0.0254, 1e-12);
  EXPECT_NEAR(set.points[120].x(), 46.362 * 0.0254, 1e-12);
  EXPECT_NEAR(set.points[120].y(), 0.762, 1e-12);
  // dz at the tip trailing edge: 28.8, -52.6, -21.3, 104 in in modes 1-4.
  const double tipTE[] = {28.8, -52.6, -21.3, 104.0};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(set.modes[i].displacement(3 * 120 + 2), tipTE[i] * 0.0254, 1e-12);
  // Mode 1 root trailing edge dz = -0.107 in (the root is not clamped over its whole chord).
  EXPECT_NEAR(set.modes[0].displacement(3 * 10 + 2), -0.107 * 0.0254, 1e-15);
  EXPECT_NEAR(set.modes[0].frequency, 9.5992, 0);
  EXPECT_NEAR(set.modes[3].frequency, 91.5448, 0);
  // 1 lbf s²/in = 4.4482216 N / (0.0254 m/s²) = 175.127 kg, times 0.0254² for metres.
  const double lbfSecondSquaredPerInch = 4.4482216152605 / 0.0254;
  EXPECT_NEAR(lbfSecondSquaredPerInch, 175.127, 1e-3);
  EXPECT_NEAR(set.modes[0].generalizedMass, lbfSecondSquaredPerInch * 0.0254 * 0.0254, 1e-6);

  // The grid triangles are counter-clockwise seen from +z and cover the planform:
  // 0.5 (0.5578 + 0.3682) 0.762 m² for the grid's root and tip chords (21.96 and 14.4954 in).
  double area = 0;
  for (const auto& t : set.triangles) {
    const Eigen::Vector3d n =
        (set.points[t[1]] - set.points[t[0]]).cross(set.points[t[2]] - set.points[t[0]]);
    EXPECT_GT(n.z(), 0);
    area += 0.5 * n.z();
  }
  EXPECT_NEAR(area, 0.5 * (21.96 + 46.362 - 31.8666) * 0.0254 * 0.762, 1e-3);
}

TEST(YatesModeTable, SelectsModesAndNeedsAFrequencyForMode6) {
  YatesOptions options;
  options.modes = {5, 1};
  const ModeSet set = readYatesModeTable(yatesFile, options);
  ASSERT_EQ(set.modeCount(), 2);
  EXPECT_EQ(set.modes[0].frequency, 118.11);
  EXPECT_NEAR(set.modes[0].displacement(3 * 120 + 2), -70.9 * 0.0254, 1e-12);
  EXPECT_NEAR(set.modes[1].displacement(3 * 120 + 2), 28.8 * 0.0254, 1e-12);

  options.modes = {6};
  const std::string message = errorOf([&] { readYatesModeTable(yatesFile, options); });
  EXPECT_NE(message.find("yates-modes.dat:619:"), std::string::npos) << message; // its block header
  EXPECT_NE(message.find("no frequency"), std::string::npos) << message;

  options.frequencies.push_back(150.0); // a made-up value, only to read the in-plane shape
  const ModeSet inPlane = readYatesModeTable(yatesFile, options);
  EXPECT_NEAR(inPlane.modes[0].displacement(3 * 120 + 0), 16.2 * 0.0254, 1e-12);
  EXPECT_NEAR(inPlane.modes[0].displacement(3 * 120 + 1), -20.1 * 0.0254, 1e-12);
}

TEST(YatesModeTable, ErrorsNameFileAndLine) {
  const auto path = scratch("broken-yates.dat");
  {
    std::ifstream in(yatesFile);
    std::ofstream out(path);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      out << (n == 140 ? "   0.1 0.2 0.3 x 0.5 0.6" : line) << '\n';
  }
  const std::string message = errorOf([&] { readYatesModeTable(path.string()); });
  EXPECT_NE(message.find("broken-yates.dat:140:"), std::string::npos) << message;
  EXPECT_NE(errorOf([] { readYatesModeTable("no-such-file.dat"); }).find("no-such-file.dat"),
            std::string::npos);
}

// Not an assertion: what the Yates normalization says about the wing's mass. The generalized
// masses of 4 modes cannot give the total mass (a rigid plunge is not in their span, and the file
// has no mass matrix), so this only compares 0.112985 kg with phi' M phi for guessed lumped mass
// distributions of the weakened model 2 mass, 1.994 kg: equal per point; by tributary area
// (uniform areal density); by area x local thickness, taking a NACA 4-digit thickness shape for the
// 65A004 sections (thickness = chord x shape(x/c), so mass moves towards the root and mid-chord).
TEST(YatesModeTable, PrintsTheModalMassCheck) {
  const ModeSet set = readYatesModeTable(yatesFile);
  const double wingMass = 1.994;
  const int n = set.pointCount(), perRow = 11; // 11 rows of 11 points, root to tip
  std::vector<double> area(n, 0.0), thick(n, 0.0);
  for (const auto& t : set.triangles) {
    const double a =
        0.5 *
        (set.points[t[1]] - set.points[t[0]]).cross(set.points[t[2]] - set.points[t[0]]).norm();
    for (int v : t)
      area[v] += a / 3;
  }
  for (int p = 0; p < n; ++p) {
    const Eigen::Vector3d& le = set.points[p / perRow * perRow];
    const Eigen::Vector3d& te = set.points[p / perRow * perRow + perRow - 1];
    const double chord = te.x() - le.x(), xi = (set.points[p].x() - le.x()) / chord;
    const double shape = 0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi +
                         0.2843 * xi * xi * xi - 0.1015 * xi * xi * xi * xi;
    thick[p] = area[p] * chord * std::max(shape, 0.0);
  }
  const auto share = [&](const std::vector<double>& w, int p) {
    double sum = 0;
    for (double x : w)
      sum += x;
    return wingMass * w[p] / sum;
  };
  std::printf("  Yates generalized mass per mode: %.6f kg (shapes in metres). phi'M phi for 1.994 "
              "kg lumped:\n",
              set.modes[0].generalizedMass);
  for (int i = 0; i < set.modeCount(); ++i) {
    double equal = 0, byArea = 0, byThickness = 0;
    for (int p = 0; p < n; ++p) {
      const double phi2 = set.modes[i].displacement.segment<3>(3 * p).squaredNorm();
      equal += wingMass / n * phi2;
      byArea += share(area, p) * phi2;
      byThickness += share(thick, p) * phi2;
    }
    std::printf(
        "  mode %d: equal per point %.4f kg, by area %.4f kg, by area x thickness %.4f kg\n", i + 1,
        equal, byArea, byThickness);
  }
}

// ---------------------------------------------------------------------------- modal system

TEST(ModeSet, BuildsTheDiagonalSystem) {
  YatesOptions options;
  options.dampingRatio = 0.02;
  const ModeSet set = readYatesModeTable(yatesFile, options);
  const SecondOrderSystem system = modalSystem(set);
  ASSERT_EQ(system.size(), 4);
  for (int i = 0; i < 4; ++i) {
    const double omega = 2 * std::numbers::pi * set.modes[i].frequency, m = 0.112985;
    EXPECT_DOUBLE_EQ(system.mass.coeff(i, i), m);
    EXPECT_DOUBLE_EQ(system.stiffness.coeff(i, i), m * omega * omega);
    EXPECT_DOUBLE_EQ(system.damping.coeff(i, i), 2 * 0.02 * m * omega);
  }
  EXPECT_EQ(system.mass.nonZeros(), 4);
  EXPECT_EQ(system.stiffness.nonZeros(), 4);
  const SparseMatrix gu = displacementOperator(set);
  EXPECT_EQ(gu.rows(), 363);
  EXPECT_EQ(gu.cols(), 4);
  EXPECT_EQ(rotationOperator(set).size(), 0);
}

// Linearly interpolated upward and downward zero crossings of samples q(n dt); the mean period
// from the first to the last crossing.
double periodFromZeroCrossings(const std::vector<double>& q, double dt) {
  std::vector<double> crossings;
  for (std::size_t n = 1; n < q.size(); ++n)
    if ((q[n - 1] < 0) != (q[n] < 0))
      crossings.push_back(dt * (n - 1 + q[n - 1] / (q[n - 1] - q[n])));
  if (crossings.size() < 3)
    return NAN;
  return 2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

// Free vibration from q = 1 in every mode for `duration`; the measured period of each mode.
std::vector<double> measuredPeriods(const ModeSet& set, const std::string& scheme, double dt,
                                    double duration) {
  const SecondOrderSystem system = modalSystem(set);
  auto integrator = makeTimeIntegrator(scheme, system, dt, 0.8);
  const Eigen::Index n = system.size();
  integrator->initialize(Vector::Ones(n), Vector::Zero(n), Vector::Zero(n));
  std::vector<std::vector<double>> history(n);
  const int steps = static_cast<int>(std::ceil(duration / dt));
  for (int step = 0; step <= steps; ++step) {
    if (step > 0)
      integrator->advance(Vector::Zero(n));
    for (Eigen::Index i = 0; i < n; ++i)
      history[i].push_back(integrator->displacement()(i));
  }
  std::vector<double> periods;
  for (const auto& q : history)
    periods.push_back(periodFromZeroCrossings(q, dt));
  return periods;
}

// The three-level scheme M(q+ - 2q + q-)/dt² + K(q+ + q + q-)/3 = 0 oscillates with
// cos(theta) = 1 - Omega²/(2 (1 + Omega²/3)), Omega = omega dt: T/T_exact = Omega/theta = 1 +
// Omega²/8 + ...
double newmark3Period(double frequency, double dt) {
  const double omega = 2 * std::numbers::pi * frequency, x = omega * dt;
  return 2 * std::numbers::pi * dt / std::acos(1 - x * x / (2 * (1 + x * x / 3)));
}

class FreeVibration : public ::testing::TestWithParam<std::string> {};

TEST_P(FreeVibration, ReproducesEachFrequency) {
  YatesOptions options;
  options.modes = {1, 2, 3, 4, 5};
  const ModeSet set = readYatesModeTable(yatesFile, options);
  const double highest = 118.11;
  // 40 and 80 steps per period of the highest mode; at least 20 periods of the lowest.
  const double coarse = 1 / (40 * highest), fine = coarse / 2, duration = 20.5 / 9.5992;
  const auto pCoarse = measuredPeriods(set, GetParam(), coarse, duration);
  const auto pFine = measuredPeriods(set, GetParam(), fine, duration);
  for (int i = 0; i < set.modeCount(); ++i) {
    const double f = set.modes[i].frequency, exact = 1 / f;
    const double omegaDt = 2 * std::numbers::pi * f * coarse;
    const double eCoarse = pCoarse[i] / exact - 1, eFine = pFine[i] / exact - 1;
    std::printf(
        "  %s mode %d (%.4f Hz): omega dt = %.4f, period error %.3e (dt) %.3e (dt/2), ratio %.3f, "
        "error/(omega dt)² = %.4f\n",
        GetParam().c_str(), i + 1, f, omegaDt, eCoarse, eFine, eCoarse / eFine,
        eCoarse / (omegaDt * omegaDt));
    // Both schemes lengthen the period by O((omega dt)²); newmark3 by 1/8 of it, the trapezoidal
    // family (generalized-alpha) by about 1/12 plus a dissipation-dependent part.
    EXPECT_GT(eCoarse, 0);
    EXPECT_LT(eCoarse, 0.25 * omegaDt * omegaDt);
    if (GetParam() == "newmark3") {
      EXPECT_NEAR(pCoarse[i], newmark3Period(f, coarse), 1e-6 * exact);
      EXPECT_NEAR(pFine[i], newmark3Period(f, fine), 1e-6 * exact);
    }
    // Second order: halving dt divides the period error by 4.
    EXPECT_NEAR(eCoarse / eFine, 4.0, 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(Schemes, FreeVibration,
                         ::testing::Values("newmark3", "generalized-alpha"));

// ---------------------------------------------------------------------------- virtual work

// A synthetic set with rotations: N points, M modes of random shapes.
ModeSet randomModeSet(int points, int modes, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  ModeSet set;
  for (int p = 0; p < points; ++p)
    set.points.emplace_back(u(generator), u(generator), u(generator));
  for (int p = 0; p + 2 < points; p += 3)
    set.triangles.push_back({p, p + 1, p + 2});
  for (int i = 0; i < modes; ++i) {
    Mode m;
    m.frequency = 5.0 + 10.0 * i + u(generator);
    m.generalizedMass = 0.5 + std::abs(u(generator));
    m.dampingRatio = 0.01 * i;
    m.displacement = Vector::NullaryExpr(3 * points, [&] { return u(generator); });
    m.rotation = Vector::NullaryExpr(3 * points, [&] { return u(generator); });
    set.modes.push_back(m);
  }
  return set;
}

TEST(ModeSet, LoadProjectionConservesVirtualWork) {
  const ModeSet set = randomModeSet(40, 6, 7);
  const SparseMatrix gu = displacementOperator(set), gr = rotationOperator(set);
  ASSERT_EQ(gr.rows(), 120);
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vector force = Vector::NullaryExpr(gu.rows(), [&] { return u(generator); });
  const Vector moment = Vector::NullaryExpr(gr.rows(), [&] { return u(generator); });
  const Vector dq = Vector::NullaryExpr(gu.cols(), [&] { return u(generator); });
  const double interfaceWork = force.dot(gu * dq) + moment.dot(gr * dq);
  const Vector load = gu.transpose() * force + gr.transpose() * moment;
  EXPECT_NEAR(load.dot(dq), interfaceWork,
              1e-13 * (force.norm() + moment.norm()) * (gu.norm() + gr.norm()) * dq.norm());

  // The same on the Yates modes with the standalone dead force at the nearest point.
  ModalSetup setup;
  setup.modes = readYatesModeTable(yatesFile);
  setup.dt = 1e-3;
  setup.load.kind = ModalLoadKind::impulse;
  setup.load.point = nearestPoint(setup.modes, {0.9935, 0.762, 0});
  setup.load.force = {0.3, -0.2, 10};
  setup.load.duration = 0.002;
  EXPECT_EQ(setup.load.point, 115); // the 6th point of the tip row
  const Vector pointForce = [&] {
    Vector f = Vector::Zero(3 * setup.modes.pointCount());
    f.segment<3>(3 * setup.load.point) = setup.load.force;
    return f;
  }();
  const Vector p0 = standaloneModalLoad(setup, 0.0);
  const Vector dqYates = Vector::LinSpaced(4, 0.1, 0.4);
  EXPECT_NEAR(p0.dot(dqYates), pointForce.dot(displacementOperator(setup.modes) * dqYates),
              1e-14 * p0.norm());
  EXPECT_EQ(standaloneModalLoad(setup, 0.001), p0);              // still acting at t = 1 ms
  EXPECT_EQ(standaloneModalLoad(setup, 0.002), Vector::Zero(4)); // over at t = duration
}

// ---------------------------------------------------------------------------- CSV

TEST(ModeTableCsv, RoundTripIsExact) {
  for (const ModeSet& set : {randomModeSet(25, 3, 3), readYatesModeTable(yatesFile)}) {
    const auto path = scratch("round-trip.csv").string();
    writeModeTableCsv(set, path);
    const ModeSet back = readModeTableCsv(path);
    ASSERT_EQ(back.pointCount(), set.pointCount());
    ASSERT_EQ(back.modeCount(), set.modeCount());
    EXPECT_EQ(back.triangles, set.triangles);
    for (int p = 0; p < set.pointCount(); ++p)
      EXPECT_EQ(back.points[p], set.points[p]);
    for (int i = 0; i < set.modeCount(); ++i) {
      EXPECT_EQ(back.modes[i].frequency, set.modes[i].frequency);
      EXPECT_EQ(back.modes[i].generalizedMass, set.modes[i].generalizedMass);
      EXPECT_EQ(back.modes[i].dampingRatio, set.modes[i].dampingRatio);
      EXPECT_EQ(back.modes[i].displacement, set.modes[i].displacement);
      EXPECT_EQ(back.modes[i].rotation, set.modes[i].rotation);
    }
  }
}

TEST(ModeTableCsv, ErrorsNameTheLine) {
  const auto path = scratch("bad.csv").string();
  writeModeTableCsv(randomModeSet(4, 2, 5), path);
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);)
      lines.push_back(line);
  }
  auto rewrite = [&](int lineNumber, const std::string& text) {
    std::ofstream out(path);
    for (std::size_t n = 0; n < lines.size(); ++n)
      out << (static_cast<int>(n) + 1 == lineNumber ? text : lines[n]) << '\n';
  };
  rewrite(11,
          "1,2,3"); // line 11: the second point row (after 1 comment, 7 header and the column rows)
  std::string message = errorOf([&] { readModeTableCsv(path); });
  EXPECT_NE(message.find("bad.csv:11:"), std::string::npos) << message;
  rewrite(6, "frequency_hz,1,abc");
  message = errorOf([&] { readModeTableCsv(path); });
  EXPECT_NE(message.find("bad.csv:6:"), std::string::npos) << message;
  EXPECT_NE(message.find("abc"), std::string::npos) << message;
}

// ---------------------------------------------------------------------------- input file

std::string writeInput(const std::string& name, const std::string& text) {
  const auto path = scratch(name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(ModalInput, ReadsTheCaseFile) {
  const ModalSetup s = readModalInput(std::string(TETHER_SOURCE_DIR) +
                                      "/participants/structure/modal/cases/agard-yates-free.in");
  EXPECT_EQ(s.modes.modeCount(), 4);
  EXPECT_EQ(s.load.kind, ModalLoadKind::impulse);
  EXPECT_EQ(s.load.point, 115);
  EXPECT_EQ(s.monitorPoint, 115);
  EXPECT_FALSE(s.coupling.enabled());
}

TEST(ModalInput, ReadsACsvModeTable) {
  const auto table = scratch("yates.csv").string();
  writeModeTableCsv(readYatesModeTable(yatesFile), table);
  const ModalSetup s =
      readModalInput(writeInput("csv.in", "modes.file = " + table +
                                              "\nmodes.format = csv\nmodes.select = 2, 4\n"
                                              "modes.damping = 0.01 0.02\ntime.step = 1e-3\n"
                                              "initial.displacement = 0.5 0\n"));
  ASSERT_EQ(s.modes.modeCount(), 2);
  EXPECT_EQ(s.modeNumbers, (std::vector<int>{2, 4}));
  EXPECT_EQ(s.modes.modes[1].frequency, 91.5448);
  EXPECT_EQ(s.modes.modes[1].dampingRatio, 0.02);
  EXPECT_EQ(s.initialDisplacement(0), 0.5);
  EXPECT_EQ(s.monitorPoint, 120); // the point that moves most in mode 2: the tip trailing edge
  EXPECT_EQ(s.modes.triangles.size(), 200u);
}

TEST(ModalInput, ErrorsNameTheLine) {
  const std::string head = "modes.file = " + yatesFile + "\ntime.step = 0.001\n";
  struct Case {
    std::string text, key;
    int line;
  };
  const std::vector<Case> cases = {
      {head + "integrator = leapfrog\n", "'integrator'", 3},
      {head + "modes.select = 1 2\nmodes.frequencies = 9.6\n", "'modes.frequencies'", 4},
      {head + "modes.select = 1-x\n", "'modes.select'", 3},
      {head + "\n# a comment\nload.type = impulse\nload.position = 0 0.762 0\nload.force = 0 0 1\n",
       "'load.duration'", 0},
      {head + "time.steps = -5\n", "'time.steps'", 3},
      {head + "modes.dampin = 0.01\n", "modes.damping",
       3}, // unknown key: InputFile suggests the nearest
      {head + "modes.select = 6\n", "no frequency",
       1}, // reported on modes.file, naming the table's line
  };
  for (const Case& c : cases) {
    const std::string path = writeInput("bad.in", c.text);
    const std::string message = errorOf([&] { readModalInput(path); });
    EXPECT_NE(message.find(c.key), std::string::npos) << message;
    if (c.line > 0)
      EXPECT_NE(message.find("bad.in:" + std::to_string(c.line) + ":"), std::string::npos)
          << message;
    else
      EXPECT_NE(message.find("bad.in: '"), std::string::npos)
          << message; // a missing key has no line
  }
}

// ---------------------------------------------------------------------------- prescribed motion

TEST(ModalExcitation, PulseRisesToItsPeakAndReturnsToRest) {
  ModalExcitation e;
  e.signal = ExcitationSignal::pulse;
  e.modes = {1};
  e.amplitude = 0.02;
  e.width = 0.04;
  e.start = 0.01;
  EXPECT_EQ(e.at(0.005, 3), Vector::Zero(3));
  EXPECT_NEAR(e.at(0.03, 3)(1), 0.02, 1e-15);     // the middle of the pulse
  EXPECT_EQ(e.at(0.03, 3)(0), 0.0);               // the other modes stay put
  EXPECT_NEAR(e.at(0.0499999, 3)(1), 0.0, 1e-11); // quadratic approach to rest
  EXPECT_EQ(e.at(0.06, 3)(1), 0.0);
}

TEST(ModalExcitation, NoiseIsSmoothDeterministicAndDiffersBetweenModes) {
  ModalExcitation e;
  e.signal = ExcitationSignal::noise;
  e.modes = {0, 1};
  e.modeNumbers = {1, 2};
  e.amplitude = 1.0;
  e.width = 0.01;
  // from rest: zero at the start, and a knot value (within the amplitude) at each knot
  EXPECT_EQ(e.at(0.0, 2), Vector::Zero(2));
  double largest = 0, jump = 0, correlation = 0;
  Vector previous = e.at(0.0, 2);
  for (int k = 1; k <= 2000; ++k) {
    const Vector q = e.at(k * 1e-4, 2);
    largest = std::max(largest, q.cwiseAbs().maxCoeff());
    jump = std::max(jump, (q - previous).cwiseAbs().maxCoeff());
    correlation += q(0) * q(1);
    previous = q;
  }
  EXPECT_LE(largest, 1.0);
  EXPECT_GT(largest, 0.5);
  // cosine interpolation: a step of 1e-4 s moves at most (pi/2) * 2 * 1e-4 / 0.01 = 0.031
  EXPECT_LT(jump, 0.032);
  EXPECT_EQ(e.at(0.0123, 2), e.at(0.0123, 2));
  EXPECT_LT(std::abs(correlation) / 2000, 0.2); // separable: the two sequences differ
}

TEST(PrescribedModalMotion, KeepsTheStepsStartAndTheLoadThatAnswersIt) {
  ModalExcitation e;
  e.signal = ExcitationSignal::pulse;
  e.modes = {0};
  e.amplitude = 1.0;
  e.width = 0.004;
  PrescribedModalMotion motion(e, 2, 0.001);
  motion.initialize(Vector::Zero(2), Vector::Zero(2), Vector::Zero(2));
  const Vector load = Vector::Constant(2, 7.0);
  motion.advance(load);
  motion.advance(2 * load);
  EXPECT_DOUBLE_EQ(motion.time(), 0.002);
  EXPECT_NEAR(motion.displacement()(0), 1.0, 1e-12); // the pulse's middle
  EXPECT_NEAR(motion.state().previousDisplacement(0), 0.5, 1e-12);
  EXPECT_EQ(motion.state().previousLoad, 2 * load);
}

TEST(ModalInput, ReadsPrescribedMotionAndRejectsItsMisuse) {
  const std::string head = "modes.file = " + yatesFile + "\ntime.step = 0.001\n";
  const std::string coupled = head + "coupling.config = cfg.xml\n";
  const ModalSetup s = readModalInput(
      writeInput("forced.in", coupled + "forced.signal = noise\nforced.modes = 2 4\n"
                                        "forced.amplitude = 0.01\nforced.width = 0.02\n"));
  EXPECT_EQ(s.excitation.signal, ExcitationSignal::noise);
  EXPECT_EQ(s.excitation.modes, (std::vector<int>{1, 3}));
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {head + "forced.signal = noise\nforced.amplitude = 1\nforced.width = 1\n", "coupling.config"},
      {coupled + "forced.signal = pulse\nforced.amplitude = 1\nforced.width = 1\n",
       "a pulse moves one mode"},
      {coupled + "forced.signal = noise\nforced.modes = 5\nforced.amplitude = 1\n"
                 "forced.width = 1\n",
       "not among modes.select"},
      {coupled + "forced.signal = chirp\n", "valid: none, pulse, noise"},
      {coupled + "forced.signal = noise\nforced.width = 1\n", "'forced.amplitude'"},
      {head + "forced.amplitude = 1\n", "does not apply"},
  };
  for (const Case& c : cases) {
    const std::string message = errorOf([&] { readModalInput(writeInput("bad.in", c.text)); });
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
}

} // namespace
} // namespace tether::structure
