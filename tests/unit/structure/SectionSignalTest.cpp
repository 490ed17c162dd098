// The typical section's prescribed signal (forced.* keys): the whole run follows a pulse or
// separable noise in h and alpha, the loads are only recorded, and forced-motion.csv carries the
// section's matrices and the generalized loads (-L, M_ea) for tether-flutter rom.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "section/SectionInput.hpp"
#include "section/SectionOutput.hpp"
#include "section/SectionRun.hpp"

namespace tether::structure {
namespace {

constexpr double pi = std::numbers::pi;

const char* kCaseA = "section.semichord = 0.5\n"
                     "section.a = -2\n"
                     "section.x_alpha = 1.8\n"
                     "section.r_alpha2 = 3.48\n"
                     "section.frequency_ratio = 1\n"
                     "section.mass_ratio = 60\n"
                     "section.density = 1.225\n"
                     "section.omega_h = 100\n"
                     "output.csv = out/section.csv\n"; // 9 lines

std::string writeInput(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tether-section-signal-test-" +
                    std::to_string(::getpid())); // one per test process (ctest -j)
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string errorOf(const std::string& text) {
  try {
    readSectionInput(writeInput("bad.in", text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

SectionSetup noiseSetup() {
  return readSectionInput(writeInput("noise.in", std::string(kCaseA) +
                                                     "forced.signal = noise\n"
                                                     "forced.h_amplitude = 0.004\n"
                                                     "forced.alpha_amplitude = 0.5\n"
                                                     "forced.width = 0.002\n"
                                                     "forced.start = 0.001\n"));
}

TEST(SectionSignal, NoiseMovesBothDofsWithTheirOwnAmplitudesAndIsNeverReleased) {
  const SectionSetup setup = noiseSetup();
  ASSERT_TRUE(setup.prescribed.enabled());
  EXPECT_EQ(setup.prescribed.shape.modes, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(setup.prescribed.amplitudes[1], 0.5 * pi / 180.0);
  SectionRun run(TypicalSection(setup.properties), setup.integrator, setup.forcing, Vector::Zero(2),
                 Vector::Zero(2), setup.prescribed);
  run.initialize(0, 0);
  double largest[2] = {0, 0};
  double unequal = 0; // the two DOFs' signals are separable: not proportional
  for (int n = 1; n <= 2000; ++n) {
    run.advance(1e3, -1e2); // loads are recorded, never applied
    ASSERT_TRUE(run.forced());
    const Vector expected = setup.prescribed.displacement(run.time());
    ASSERT_EQ(run.displacement(), expected);
    EXPECT_EQ(run.lift(), 1e3);
    if (run.time() <= 0.001) {
      ASSERT_EQ(run.displacement().norm(), 0.0) << "at rest before forced.start";
    }
    for (int d = 0; d < 2; ++d)
      largest[d] =
          std::max(largest[d], std::abs(run.displacement()[d] / setup.prescribed.amplitudes[d]));
    unequal = std::max(unequal, std::abs(run.displacement()[0] / setup.prescribed.amplitudes[0] -
                                         run.displacement()[1] / setup.prescribed.amplitudes[1]));
  }
  EXPECT_LE(largest[0], 1.0 + 1e-12);
  EXPECT_GT(largest[0], 0.5);
  EXPECT_LE(largest[1], 1.0 + 1e-12);
  EXPECT_GT(unequal, 0.5);
}

TEST(SectionSignal, PulseOfPitchAloneReturnsToRest) {
  const SectionSetup s =
      readSectionInput(writeInput("pulse.in", std::string(kCaseA) + "forced.signal = pulse\n"
                                                                    "forced.alpha_amplitude = 1\n"
                                                                    "forced.width = 0.01\n"));
  const double peak = s.prescribed.displacement(0.005)[1];
  EXPECT_NEAR(peak, pi / 180.0, 1e-15);
  EXPECT_EQ(s.prescribed.displacement(0.005)[0], 0.0);
  EXPECT_EQ(s.prescribed.displacement(0.0101).norm(), 0.0);
}

TEST(SectionSignal, RecordHoldsTheMatricesAndTheGeneralizedLoads) {
  const SectionSetup setup = noiseSetup();
  const TypicalSection section(setup.properties);
  const std::string path = forcedRecordPath(setup.csv);
  EXPECT_EQ(std::filesystem::path(path).filename(), "forced-motion.csv");
  {
    SectionForcedRecord record(path, section);
    record.write(0.0, 0.0, 0.0, 10.0, -2.0);
    record.write(0.001, 0.003, 0.01, 12.0, -3.0);
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::istringstream mass(line.substr(line.find(':') + 1));
  double m, s1, s2, inertia;
  mass >> m >> s1 >> s2 >> inertia;
  const SectionProperties& p = setup.properties;
  EXPECT_EQ(line.rfind("# mass_matrix:", 0), 0u) << line;
  EXPECT_DOUBLE_EQ(m, p.mass);
  EXPECT_DOUBLE_EQ(s1, p.staticMoment);
  EXPECT_DOUBLE_EQ(s2, p.staticMoment);
  EXPECT_DOUBLE_EQ(inertia, p.inertia);
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# stiffness_matrix:", 0), 0u) << line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# damping_matrix:", 0), 0u) << line;
  std::getline(in, line); // the coordinates' description
  std::getline(in, line);
  EXPECT_EQ(line, "time,qh,qalpha,Qh,Qalpha");
  std::getline(in, line);
  std::getline(in, line);
  // Q = (-L, M_ea): the load conjugate to h positive down is minus the lift
  EXPECT_NE(line.find(",-1.200000000000e+01,-3.000000000000e+00"), std::string::npos) << line;
}

TEST(SectionSignal, InputErrorsNameTheKeyAndTheFix) {
  const std::string base = std::string(kCaseA) + "forced.signal = pulse\n"; // line 10
  {
    const std::string e = errorOf(std::string(kCaseA) + "forced.signal = chirp\n");
    EXPECT_NE(e.find("bad.in:10:"), std::string::npos) << e;
    EXPECT_NE(e.find("pulse"), std::string::npos) << e;
  }
  {
    const std::string e = errorOf(base + "forced.width = 0.01\n");
    EXPECT_NE(e.find("nothing moves"), std::string::npos) << e;
  }
  {
    const std::string e = errorOf(base + "forced.h_amplitude = 0.01\nforced.alpha_amplitude = 1\n"
                                         "forced.width = 0.01\n");
    EXPECT_NE(e.find("bad.in:12:"), std::string::npos) << e;
    EXPECT_NE(e.find("one DOF"), std::string::npos) << e;
  }
  {
    const std::string e = errorOf(base + "forced.alpha_amplitude = 1\n");
    EXPECT_NE(e.find("forced.width"), std::string::npos) << e;
  }
  {
    const std::string e = errorOf(base + "forced.alpha_amplitude = 1\nforced.width = 0.01\n"
                                         "forcing.mode = pitch\n");
    EXPECT_NE(e.find("forcing.mode = none"), std::string::npos) << e;
  }
  {
    const std::string e = errorOf(base + "forced.alpha_amplitude = 1\nforced.width = 0.01\n"
                                         "initial.alpha = 2\n");
    EXPECT_NE(e.find("bad.in:13:"), std::string::npos) << e;
  }
  {
    const std::string e = errorOf(std::string(kCaseA) + "forced.alpha_amplitude = 1\n");
    EXPECT_NE(e.find("forced.signal"), std::string::npos) << e;
  }
}

} // namespace
} // namespace tether::structure
