// The typical section (thesis §2.2.1): matrices, natural frequencies (Isogai case A wind-off
// 0.71339 and 5.33770 omega_alpha), the free vibration the integrators produce, signs of the
// loads, damping, the forced-pitch start and release (thesis §4.3), and input-file errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "ExactLinearResponse.hpp"
#include "section/SectionInput.hpp"
#include "section/SectionRun.hpp"
#include "section/TypicalSection.hpp"

namespace tether::structure {
namespace {

using analytic::ExactLinearResponse;

constexpr double pi = std::numbers::pi;
constexpr double kIsogaiSlow = 0.71339, kIsogaiFast = 5.33770; // / omega_alpha (README)

// Isogai case A with the thesis' dimensions: b = 0.5 m, omega_h = omega_alpha = 100 rad/s.
NondimensionalSection isogaiCaseA() {
  NondimensionalSection s;
  s.semichord = 0.5;
  s.elasticAxis = -2.0;
  s.staticUnbalance = 1.8;
  s.gyrationRadius2 = 3.48;
  s.frequencyRatio = 1.0;
  s.massRatio = 60.0;
  s.density = 1.225;
  s.pitchFrequency = 100.0;
  return s;
}

TEST(TypicalSection, DimensionalPropertiesFromTheNonDimensionalOnes) {
  const SectionProperties p = dimensional(isogaiCaseA());
  const double m = 60.0 * pi * 1.225 * 0.25;
  EXPECT_NEAR(p.mass, m, 1e-12 * m);
  EXPECT_NEAR(p.staticMoment, m * 1.8 * 0.5, 1e-12 * m);
  EXPECT_NEAR(p.inertia, m * 3.48 * 0.25, 1e-12 * m);
  EXPECT_NEAR(p.pitchStiffness, m * 3.48 * 0.25 * 1e4, 1e-8 * m);
  EXPECT_NEAR(p.plungeStiffness, m * 1e4, 1e-8 * m);
  const TypicalSection section(p);
  EXPECT_NEAR(section.plungeFrequency(), 100.0, 1e-12);
  EXPECT_NEAR(section.pitchFrequency(), 100.0, 1e-12);
  EXPECT_DOUBLE_EQ(section.elasticAxisX(), -0.5); // half a chord ahead of the leading edge
  // Speed index: V* = U / (b omega_alpha sqrt(mu)).
  EXPECT_NEAR(pitchFrequencyFromSpeedIndex(0.682, 0.682 * 0.5 * 100.0 * std::sqrt(60.0), 0.5, 60.0),
              100.0, 1e-12);
}

TEST(TypicalSection, IsogaiCaseAWindOffFrequencies) {
  const TypicalSection section(dimensional(isogaiCaseA()));
  const auto omega = section.naturalFrequencies();
  std::printf("[ Isogai case A ] coupled frequencies %.7f and %.7f omega_alpha (README: %.5f, "
              "%.5f)\n",
              omega[0] / 100.0, omega[1] / 100.0, kIsogaiSlow, kIsogaiFast);
  EXPECT_NEAR(omega[0] / 100.0, kIsogaiSlow, 5e-6);
  EXPECT_NEAR(omega[1] / 100.0, kIsogaiFast, 5e-6);
}

TEST(TypicalSection, AnalyticFrequenciesAreTheGeneralizedEigenvalues) {
  for (const double x : {1.8, 0.25, 0.0, -0.4}) {
    NondimensionalSection s = isogaiCaseA();
    s.staticUnbalance = x;
    s.gyrationRadius2 = 0.5 + x * x;
    s.frequencyRatio = 0.6;
    const TypicalSection section(dimensional(s));
    const SecondOrderSystem sys = section.system();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eigen(Eigen::MatrixXd(sys.stiffness),
                                                                    Eigen::MatrixXd(sys.mass));
    const auto omega = section.naturalFrequencies();
    EXPECT_NEAR(omega[0], std::sqrt(eigen.eigenvalues()[0]), 1e-10 * omega[1]) << x;
    EXPECT_NEAR(omega[1], std::sqrt(eigen.eigenvalues()[1]), 1e-10 * omega[1]) << x;
  }
}

TEST(TypicalSection, MatricesAndDamping) {
  SectionProperties p = dimensional(isogaiCaseA());
  p.plungeDampingRatio = 0.02;
  p.pitchDampingRatio = 0.03;
  const TypicalSection section(p);
  const SecondOrderSystem s = section.system();
  EXPECT_DOUBLE_EQ(s.mass.coeff(0, 0), p.mass);
  EXPECT_DOUBLE_EQ(s.mass.coeff(0, 1), p.staticMoment);
  EXPECT_DOUBLE_EQ(s.mass.coeff(1, 0), p.staticMoment);
  EXPECT_DOUBLE_EQ(s.mass.coeff(1, 1), p.inertia);
  EXPECT_DOUBLE_EQ(s.stiffness.coeff(0, 1), 0.0);
  EXPECT_NEAR(s.damping.coeff(0, 0), 2 * 0.02 * p.mass * 100.0, 1e-12 * p.mass);
  EXPECT_NEAR(s.damping.coeff(1, 1), 2 * 0.03 * p.inertia * 100.0, 1e-12 * p.mass);
  EXPECT_DOUBLE_EQ(s.damping.coeff(0, 1), 0.0);
  const Vector load = section.load(3.0, 4.0);
  EXPECT_EQ(load[0], -3.0); // lift up pushes h (positive down) negative
  EXPECT_EQ(load[1], 4.0);
  SectionProperties bad = p;
  bad.staticMoment = std::sqrt(p.mass * p.inertia) * 1.01;
  EXPECT_THROW(TypicalSection{bad}, std::invalid_argument);
}

// The period of each mode in the time-integrated free vibration against 2 pi / omega: start in
// one mode shape, time the up-crossings of its modal coordinate.
double measuredFrequency(const TypicalSection& section, int mode, double dt, int periods,
                         const std::string& scheme) {
  const SecondOrderSystem s = section.system();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eigen(Eigen::MatrixXd(s.stiffness),
                                                                  Eigen::MatrixXd(s.mass));
  const Vector shape = eigen.eigenvectors().col(mode);
  const Vector Mshape = Eigen::MatrixXd(s.mass) * shape;
  const double omega = std::sqrt(eigen.eigenvalues()[mode]);
  auto integrator = makeTimeIntegrator(scheme, s, dt, 1.0);
  // q = shape sin(omega t): starts at an up-crossing.
  integrator->initialize(Vector::Zero(2), omega * shape, Vector::Zero(2));
  const Vector zero = Vector::Zero(2);
  std::vector<double> crossings;
  double previous = 0;
  const int steps = static_cast<int>(std::ceil(periods * 2 * pi / omega / dt)) + 2;
  for (int n = 1; n <= steps; ++n) {
    integrator->advance(zero);
    const double modal = Mshape.dot(integrator->displacement());
    if (n > 1 && previous < 0 && modal >= 0)
      crossings.push_back(integrator->time() - dt * modal / (modal - previous));
    previous = modal;
  }
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  return 2 * pi / period;
}

TEST(TypicalSection, FreeVibrationFrequenciesMatchTheAnalyticEigenvalues) {
  const TypicalSection section(dimensional(isogaiCaseA()));
  const auto omega = section.naturalFrequencies();
  for (const char* scheme : {"newmark3", "generalized-alpha"}) {
    std::vector<double> errors;
    for (int perPeriod : {200, 400}) {
      const double dt = 2 * pi / (omega[1] * perPeriod);
      for (int mode = 0; mode < 2; ++mode) {
        const double measured = measuredFrequency(section, mode, dt, 20, scheme);
        const double error = measured / omega[mode] - 1.0;
        errors.push_back(error);
        std::printf("[ free vibration, %-17s ] %d steps per fast period: mode %d omega %.6f "
                    "(analytic %.6f) rad/s, relative error %+.3e\n",
                    scheme, perPeriod, mode + 1, measured, omega[mode], error);
        // Period error of both schemes ~ (omega dt)²/12 ... (omega dt)²/6: < 1.7e-4 here.
        EXPECT_LT(std::abs(error), 2e-4) << scheme << " mode " << mode + 1;
      }
    }
    // Halving dt quarters the frequency error of the fast mode (second order).
    EXPECT_NEAR(errors[1] / errors[3], 4.0, 0.2) << scheme;
  }
  // And in units of omega_alpha, the Isogai values.
  const double dt = 2 * pi / (omega[1] * 400);
  EXPECT_NEAR(measuredFrequency(section, 0, dt, 20, "newmark3") / 100.0, kIsogaiSlow, 5e-5);
  EXPECT_NEAR(measuredFrequency(section, 1, dt, 20, "newmark3") / 100.0, kIsogaiFast, 5e-4);
}

TEST(TypicalSection, DampingRatioGivesTheLogarithmicDecrement) {
  // Uncoupled (x_alpha = 0): each DOF is its own oscillator with the damping ratio it was given.
  NondimensionalSection s = isogaiCaseA();
  s.staticUnbalance = 0;
  s.frequencyRatio = 0.5;
  s.plungeDampingRatio = 0.03;
  s.pitchDampingRatio = 0.01;
  const TypicalSection section(dimensional(s));
  const double dt = 2 * pi / (100.0 * 2000);
  auto integrator = makeTimeIntegrator("newmark3", section.system(), dt);
  Vector q0(2);
  q0 << 0.01, 0.01;
  integrator->initialize(q0, Vector::Zero(2), Vector::Zero(2));
  const double T = 1.0;
  const int steps = static_cast<int>(std::lround(T / dt));
  for (int n = 0; n < steps; ++n)
    integrator->advance(Vector::Zero(2));
  const ExactLinearResponse exact(section.system(), q0, Vector::Zero(2));
  const Vector expected = exact.displacement(steps * dt);
  // Phase error ~ (omega dt)²/12 omega T = 8e-5 rad for the pitch oscillator.
  EXPECT_NEAR(integrator->displacement()[0], expected[0], 2e-4 * 0.01);
  EXPECT_NEAR(integrator->displacement()[1], expected[1], 2e-4 * 0.01);
  // Envelope check independent of the exact solution: exp(-zeta omega t) at the plunge peaks.
  const double omegaH = 50.0, zeta = 0.03;
  const double td = 2 * pi / (omegaH * std::sqrt(1 - zeta * zeta));
  const Vector atPeriods = exact.displacement(10 * td);
  EXPECT_NEAR(atPeriods[0] / 0.01, std::exp(-zeta * omegaH * 10 * td), 1e-9);
}

TEST(TypicalSection, ConstantLiftAndMomentGiveTheStaticSigns) {
  // A damped section settles at K q = P = (-L, M_ea): lift up -> h < 0 (up), nose-up moment ->
  // alpha > 0.
  SectionProperties p = dimensional(isogaiCaseA());
  p.plungeDampingRatio = 0.5;
  p.pitchDampingRatio = 0.5;
  const TypicalSection section(p);
  IntegratorSettings settings{"generalized-alpha", 0.0, 1e-3};
  SectionRun run(section, settings, ForcedMotion{}, Vector::Zero(2), Vector::Zero(2));
  const double lift = 1000.0, moment = 200.0;
  run.initialize(lift, moment);
  for (int n = 0; n < 3000; ++n)
    run.advance(lift, moment);
  EXPECT_NEAR(run.displacement()[0], -lift / p.plungeStiffness, 1e-8);
  EXPECT_NEAR(run.displacement()[1], moment / p.pitchStiffness, 1e-8);
  EXPECT_LT(run.displacement()[0], 0.0);
  EXPECT_GT(run.displacement()[1], 0.0);
}

// Thesis §4.3: three cycles of +-1 deg pitch at omega_h, then release.
SectionRun forcedRun(double dt, const std::string& scheme = "newmark3") {
  const TypicalSection section(dimensional(isogaiCaseA()));
  ForcedMotion forcing{ForcingMode::Pitch, 1.0 * pi / 180.0, 100.0, 3};
  return SectionRun(section, IntegratorSettings{scheme, 0.8, dt}, forcing, Vector::Zero(2),
                    Vector::Zero(2));
}

TEST(SectionRun, ForcedPitchThenReleaseIsContinuous) {
  // 1000 steps per plunge period, so that the fast mode (omega dt = 0.034) stays accurate over
  // the compared free response; the thesis' 100 steps are used in the checkpoint test below.
  const int perPeriod = 1000, release = 3 * perPeriod;
  const double dt = 2 * pi / (100.0 * perPeriod);
  SectionRun run = forcedRun(dt);
  EXPECT_EQ(run.releaseStep(), release);
  const double A = pi / 180.0;
  run.initialize(0, 0);
  EXPECT_TRUE(run.forced());
  EXPECT_DOUBLE_EQ(run.velocity()[1], A * 100.0);
  for (int n = 1; n < release; ++n) {
    run.advance(5.0, -3.0); // loads while forced are recorded, not applied
    ASSERT_TRUE(run.forced());
    EXPECT_EQ(run.displacement()[0], 0.0); // plunge held at zero while the pitch is forced
    EXPECT_NEAR(run.displacement()[1], A * std::sin(100.0 * n * dt), 1e-15);
    EXPECT_EQ(run.lift(), 5.0);
  }
  const Vector before = run.displacement(), beforeVelocity = run.velocity();
  run.advance(0, 0); // the release step
  EXPECT_FALSE(run.forced());
  const Vector atRelease = run.displacement(), releaseVelocity = run.velocity();
  EXPECT_NEAR(atRelease[1], 0.0, 1e-15); // three whole cycles
  EXPECT_NEAR(releaseVelocity[1], A * 100.0, 1e-12);
  EXPECT_EQ(releaseVelocity[0], 0.0);
  // The step into the release is one ordinary step of the prescribed motion ...
  EXPECT_NEAR(atRelease[1] - before[1], dt * 0.5 * (beforeVelocity[1] + releaseVelocity[1]),
              1e-3 * A);
  // ... and the free response continues from (q, q') at the release: against the exact free
  // vibration from that state, for several periods.
  const ExactLinearResponse exact(run.section().system(), atRelease, releaseVelocity);
  double worst = 0;
  Vector previous = atRelease;
  double largestJump = 0;
  for (int n = 1; n <= 4 * perPeriod; ++n) {
    run.advance(0, 0);
    worst = std::max(worst,
                     (run.displacement() - exact.displacement(n * dt)).lpNorm<Eigen::Infinity>());
    largestJump = std::max(largestJump, (run.displacement() - previous).lpNorm<Eigen::Infinity>());
    previous = run.displacement();
  }
  std::printf("[ forced pitch release ] max |q - q_exact| over 4 plunge periods of free response: "
              "%.3e (alpha amplitude %.3e rad)\n",
              worst, A);
  EXPECT_LT(worst, 0.03 * A);
  // No kick at the release: the first free step moves no more than any later one.
  const Vector firstFree = [&] {
    SectionRun again = forcedRun(dt);
    again.initialize(0, 0);
    for (int n = 1; n <= release + 1; ++n)
      again.advance(0, 0);
    return again.displacement();
  }();
  EXPECT_LE((firstFree - atRelease).lpNorm<Eigen::Infinity>(), 1.01 * largestJump);
  EXPECT_NEAR(firstFree[1] - atRelease[1], dt * releaseVelocity[1], 0.02 * dt * releaseVelocity[1]);
}

TEST(SectionRun, ReleaseErrorIsSecondOrder) {
  // The free response after the release against the exact one: the error shrinks by 4 with dt/2.
  std::vector<double> errors;
  for (int perPeriod : {400, 800, 1600}) {
    const double dt = 2 * pi / (100.0 * perPeriod);
    SectionRun run = forcedRun(dt);
    run.initialize(0, 0);
    while (run.forced())
      run.advance(0, 0);
    run.advance(0, 0); // reached the release? (forced() false at the release step itself)
    const int release = run.releaseStep();
    ASSERT_EQ(run.step(), release + 1);
    const double A = pi / 180.0;
    Vector q0(2), v0(2);
    q0 << 0.0, A * std::sin(100.0 * release * dt);
    v0 << 0.0, A * 100.0 * std::cos(100.0 * release * dt);
    const ExactLinearResponse exact(run.section().system(), q0, v0);
    const int free = perPeriod; // one plunge period of free response
    while (run.step() < release + free)
      run.advance(0, 0);
    errors.push_back(
        (run.displacement() - exact.displacement(free * dt)).lpNorm<Eigen::Infinity>());
  }
  const double p1 = std::log2(errors[0] / errors[1]), p2 = std::log2(errors[1] / errors[2]);
  std::printf("[ forced pitch release ] free-response orders %.4f %.4f\n", p1, p2);
  EXPECT_GT(p2, 1.9);
  EXPECT_LT(p2, 2.1);
}

TEST(SectionRun, CheckpointAcrossTheReleaseRepeatsBitIdentically) {
  const double dt = 2 * pi / (100.0 * 100);
  for (const char* scheme : {"newmark3", "generalized-alpha"}) {
    SectionRun run = forcedRun(dt, scheme);
    run.initialize(0.1, 0.2);
    while (run.step() < 298)
      run.advance(0.1, 0.2);
    const SectionRun::Checkpoint saved = run.checkpoint();
    std::vector<double> first;
    for (int n = 0; n < 6; ++n) { // across the release at 300
      run.advance(0.1 * n, 0.2);
      first.push_back(run.displacement()[0]);
      first.push_back(run.displacement()[1]);
    }
    run.restore(saved);
    run.advance(99, 99); // a different coupling iterate
    run.restore(saved);
    EXPECT_EQ(run.step(), 298);
    EXPECT_TRUE(run.forced());
    for (int n = 0; n < 6; ++n) {
      run.advance(0.1 * n, 0.2);
      EXPECT_EQ(run.displacement()[0], first[2 * n]) << scheme << " step " << n;
      EXPECT_EQ(run.displacement()[1], first[2 * n + 1]) << scheme << " step " << n;
    }
  }
}

// --- input file ---

std::string writeInput(const std::string& name, const std::string& text) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("tether-section-test-" + std::to_string(::getpid())); // one per test process (ctest -j)
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

const char* kIsogaiInput = "# Isogai case A\n"
                           "section.semichord = 0.5\n"
                           "section.a = -2\n"
                           "section.x_alpha = 1.8\n"
                           "section.r_alpha2 = 3.48\n"
                           "section.frequency_ratio = 1\n"
                           "section.mass_ratio = 60\n"
                           "section.density = 1.225\n"
                           "section.omega_h = 100\n"
                           "forcing.mode = pitch\n"
                           "output.csv = out/isogai.csv\n";

std::string errorOf(const std::string& path) {
  try {
    readSectionInput(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SectionInput, ReadsTheIsogaiCase) {
  const std::string path = writeInput("isogai.in", kIsogaiInput);
  const SectionSetup s = readSectionInput(path);
  const TypicalSection section(s.properties);
  EXPECT_NEAR(section.plungeFrequency(), 100.0, 1e-12);
  EXPECT_NEAR(section.pitchFrequency(), 100.0, 1e-12);
  EXPECT_NEAR(s.integrator.dt, 2 * pi / (100.0 * 100), 1e-15);
  EXPECT_EQ(s.integrator.name, "newmark3");
  EXPECT_EQ(s.forcing.mode, ForcingMode::Pitch);
  EXPECT_NEAR(s.forcing.amplitude, pi / 180.0, 1e-15);
  EXPECT_NEAR(s.forcing.frequency, 100.0, 1e-12);
  EXPECT_EQ(s.forcing.cycles, 3);
  EXPECT_FALSE(s.coupling.enabled());
  EXPECT_EQ(std::filesystem::path(s.csv).filename(), "isogai.csv");
  EXPECT_EQ(std::filesystem::path(s.csv).parent_path().parent_path(),
            std::filesystem::path(path).parent_path());
}

TEST(SectionInput, SpeedIndexSetsOmegaAlpha) {
  std::string text = kIsogaiInput;
  text.replace(text.find("section.omega_h = 100"), 21,
               "section.speed_index = 0.5\nsection.speed = 193.6491673");
  const SectionSetup s = readSectionInput(writeInput("speed.in", text));
  // U = V* b omega_alpha sqrt(mu) = 0.5 * 0.5 * 100 * sqrt(60) = 193.649...
  EXPECT_NEAR(TypicalSection(s.properties).pitchFrequency(), 100.0, 1e-6);
}

TEST(SectionInput, TimeStepGivenDirectlyOrPerPeriod) {
  std::string text = kIsogaiInput;
  text += "time.dt = 1e-3\n";
  EXPECT_DOUBLE_EQ(readSectionInput(writeInput("dt.in", text)).integrator.dt, 1e-3);
  text += "time.steps_per_period = 50\n"; // line 13: both ways at once
  const std::string e = errorOf(writeInput("both.in", text));
  EXPECT_NE(e.find("both.in:13:"), std::string::npos) << e;
  std::string perPeriod = kIsogaiInput;
  perPeriod += "time.steps_per_period = 50\n";
  EXPECT_NEAR(readSectionInput(writeInput("per.in", perPeriod)).integrator.dt,
              2 * pi / (100.0 * 50), 1e-15);
}

TEST(SectionInput, ErrorsNameTheLine) {
  {
    std::string text = kIsogaiInput;
    text.replace(text.find("section.a ="), 9, "section.aa"); // line 3
    const std::string e = errorOf(writeInput("unknown.in", text));
    EXPECT_NE(e.find("unknown.in:3:"), std::string::npos) << e;
    EXPECT_NE(e.find("section.aa"), std::string::npos) << e;
  }
  {
    std::string text = kIsogaiInput;
    text.replace(text.find("= 60"), 4, "= sixty"); // line 7
    const std::string e = errorOf(writeInput("nan.in", text));
    EXPECT_NE(e.find("nan.in:7:"), std::string::npos) << e;
    EXPECT_NE(e.find("section.mass_ratio"), std::string::npos) << e;
  }
  {
    std::string text = kIsogaiInput;
    text.replace(text.find("= 60"), 4, "= -60"); // line 7, a value the section rejects
    const std::string e = errorOf(writeInput("negative.in", text));
    EXPECT_NE(e.find("negative.in:7:"), std::string::npos) << e;
  }
  {
    std::string text = kIsogaiInput;
    text += "section.omega_alpha = 100\n"; // line 12, conflicts with omega_h (line 9)
    const std::string e = errorOf(writeInput("twice.in", text));
    EXPECT_NE(e.find("twice.in:12:"), std::string::npos) << e;
  }
  {
    std::string text = kIsogaiInput;
    text += "section.mass = 3\n"; // line 12: dimensional key in a non-dimensional section
    const std::string e = errorOf(writeInput("mixed.in", text));
    EXPECT_NE(e.find("mixed.in:12:"), std::string::npos) << e;
    EXPECT_NE(e.find("section.mass"), std::string::npos) << e;
  }
  {
    std::string text = kIsogaiInput;
    text += "time.integrator = newmark\n"; // line 12
    const std::string e = errorOf(writeInput("scheme.in", text));
    EXPECT_NE(e.find("scheme.in:12:"), std::string::npos) << e;
    EXPECT_NE(e.find("generalized-alpha"), std::string::npos) << e;
  }
  {
    std::string text = kIsogaiInput;
    text += "initial.alpha = 1\n"; // line 12: contradicts the forced start
    const std::string e = errorOf(writeInput("initial.in", text));
    EXPECT_NE(e.find("initial.in:12:"), std::string::npos) << e;
  }
  {
    std::string text = kIsogaiInput;
    text.erase(text.find("section.semichord = 0.5\n"), 24);
    const std::string e = errorOf(writeInput("missing.in", text));
    EXPECT_NE(e.find("section.semichord"), std::string::npos) << e;
  }
}

} // namespace
} // namespace tether::structure
