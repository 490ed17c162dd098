// preCICE's log files of an implicit scheme, on a scalar fixed point with a known solution:
// A (first) computes x = w + y/2 in window w, B (second) y = x/4 + 1, so each window converges to
// x = (w + 1/2) / (7/8); both send initial data. Checked: the tables' names, headers and layout;
// the first convergence row measures the received X against zero, not its initial value
// (preCICE), and B's own Y against its initial value; and B's watch point at a window's end shows
// the converged X, although A's next iterate has already arrived in a serial scheme.
#include "CoupledRun.hpp"

#include <tether/tether.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace {

std::vector<std::string> lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

std::vector<double> numbers(const std::string& line) {
  std::istringstream in(line);
  std::vector<double> out;
  for (double v; in >> v;)
    out.push_back(v);
  return out;
}

} // namespace

TEST(IterationLogs, TablesAndFirstRowsAsPreciceWritesThem) {
  const auto dir = std::filesystem::temp_directory_path() / "tether-iteration-logs-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = tether::testing::writeConfig("iteration-logs", R"(<?xml version="1.0"?>
<precice-configuration>
  <log enabled="false"/>
  <data:scalar name="X"/>
  <data:scalar name="Y"/>
  <mesh name="A-Mesh" dimensions="2"><use-data name="X"/><use-data name="Y"/></mesh>
  <mesh name="B-Mesh" dimensions="2"><use-data name="X"/><use-data name="Y"/></mesh>
  <participant name="A">
    <provide-mesh name="A-Mesh"/>
    <write-data name="X" mesh="A-Mesh"/>
    <read-data name="Y" mesh="A-Mesh"/>
  </participant>
  <participant name="B">
    <receive-mesh name="A-Mesh" from="A"/>
    <provide-mesh name="B-Mesh"/>
    <read-data name="X" mesh="B-Mesh"/>
    <write-data name="Y" mesh="B-Mesh"/>
    <mapping:nearest-neighbor direction="read" from="A-Mesh" to="B-Mesh" constraint="consistent"/>
    <mapping:nearest-neighbor direction="write" from="B-Mesh" to="A-Mesh" constraint="consistent"/>
    <watch-point name="x" mesh="B-Mesh" coordinate="0;0"/>
  </participant>
  <m2n:sockets acceptor="A" connector="B"/>
  <coupling-scheme:serial-implicit>
    <participants first="A" second="B"/>
    <max-time-windows value="2"/>
    <time-window-size value="1"/>
    <max-iterations value="30"/>
    <exchange data="X" mesh="A-Mesh" from="A" to="B" initialize="true"/>
    <exchange data="Y" mesh="A-Mesh" from="B" to="A" initialize="true"/>
    <relative-convergence-measure data="X" mesh="A-Mesh" limit="1e-12"/>
    <relative-convergence-measure data="Y" mesh="A-Mesh" limit="1e-12"/>
    <acceleration:IQN-ILS>
      <data name="Y" mesh="A-Mesh"/>
      <initial-relaxation value="0.5"/>
    </acceleration:IQN-ILS>
  </coupling-scheme:serial-implicit>
</precice-configuration>
)");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir); // the logs go to the working directory
  tether::testing::runCoupled(
      [&] {
        tether::Participant p("A", path, 0, 1);
        const double origin[] = {0.0, 0.0};
        const tether::VertexID id = p.setMeshVertex("A-Mesh", origin);
        const double x0 = 4.0; // initial data, which the first measurement ignores
        p.writeData("A-Mesh", "X", {&id, 1}, {&x0, 1});
        p.initialize();
        for (int w = 1; p.isCouplingOngoing();) {
          double y = 0.0;
          p.readData("A-Mesh", "Y", {&id, 1}, p.getMaxTimeStepSize(), {&y, 1});
          const double x = w + 0.5 * y;
          p.writeData("A-Mesh", "X", {&id, 1}, {&x, 1});
          p.advance(p.getMaxTimeStepSize());
          if (p.isTimeWindowComplete())
            ++w;
        }
        p.finalize();
      },
      [&] {
        tether::Participant p("B", path, 0, 1);
        const double origin[] = {0.0, 0.0}, y0 = 3.0; // y0: the initial data
        const tether::VertexID id = p.setMeshVertex("B-Mesh", origin);
        EXPECT_TRUE(p.requiresInitialData());
        p.writeData("B-Mesh", "Y", {&id, 1}, {&y0, 1});
        p.initialize();
        while (p.isCouplingOngoing()) {
          double x = 0.0;
          p.readData("B-Mesh", "X", {&id, 1}, p.getMaxTimeStepSize(), {&x, 1});
          const double y = 0.25 * x + 1.0;
          p.writeData("B-Mesh", "Y", {&id, 1}, {&y, 1});
          p.advance(p.getMaxTimeStepSize());
        }
        p.finalize();
      });
  std::filesystem::current_path(cwd);

  const auto a = lines(dir / "precice-A-iterations.log");
  const auto b = lines(dir / "precice-B-iterations.log");
  const auto convergence = lines(dir / "precice-B-convergence.log");
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(a[0], "  TimeWindow  TotalIterations  Iterations  Convergence");
  EXPECT_EQ(b[0], "  TimeWindow  TotalIterations  Iterations  Convergence  QNColumns  "
                  "DeletedQNColumns  DroppedQNColumns");
  EXPECT_EQ(convergence[0], "  TimeWindow  Iteration  ResRel(A-Mesh:X)  ResRel(A-Mesh:Y)");
  EXPECT_FALSE(std::filesystem::exists(dir / "precice-A-convergence.log")); // B measures
  const auto w1 = numbers(a[1]), w2 = numbers(a[2]);
  EXPECT_EQ(w1[0], 1);
  EXPECT_EQ(w2[0], 2);
  EXPECT_EQ(w2[1], w1[2] + w2[2]); // TotalIterations
  EXPECT_EQ(w1[3], 1);             // converged before max-iterations
  EXPECT_EQ(a[1], b[1].substr(0, a[1].size()));
  // Window 1, iteration 1: A read y0 = 3, so x1 = 1 + 1.5 = 2.5 and B's y1 = 1.625. X is received:
  // measured against zero (1.0; against x0 = 4 it would be 0.6);
  // Y is B's own, measured against its initial value.
  char expected[160];
  std::snprintf(expected, sizeof expected, "%6d  %6d  %15.8e  %15.8e", 1, 1, 1.0,
                std::abs(1.625 - 3.0) / 1.625);
  EXPECT_EQ(convergence[1], expected);
  // The watch point at t = 1 holds window 1's converged x, not A's first iterate of window 2.
  const auto watch = lines(dir / "precice-B-watchpoint-x.log");
  ASSERT_EQ(watch.size(), 4u); // header, t = 0, 1, 2
  const auto t1 = numbers(watch[2]);
  EXPECT_EQ(t1[0], 1.0);
  // To the file's 9 significant digits; A's next iterate would be x = 2 + y/2 = 2.71.
  EXPECT_NEAR(t1[3], 1.5 / 0.875, 5e-9 * 1.5 / 0.875);
  EXPECT_NEAR(numbers(watch[3])[3], 2.5 / 0.875, 5e-9 * 2.5 / 0.875);
  std::filesystem::remove_all(dir);
}
