// What each participant reads in which time window, for the four coupling schemes: staggering
// of serial schemes, lagging of explicit ones, initial data, repeated implicit iterations.
#include "CoupledRun.hpp"

#include <tether/tether.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace {

std::string config(const std::string& scheme, bool initializeB, int iterations = 2,
                   bool initializeA = false) {
  const bool implicit = scheme.find("implicit") != std::string::npos;
  return R"(<?xml version="1.0"?>
<precice-configuration>
  <log enabled="false"/>
  <data:scalar name="FromA"/>
  <data:scalar name="FromB"/>
  <mesh name="A-Mesh" dimensions="2"><use-data name="FromA"/><use-data name="FromB"/></mesh>
  <mesh name="B-Mesh" dimensions="2"><use-data name="FromA"/><use-data name="FromB"/></mesh>
  <participant name="A">
    <provide-mesh name="A-Mesh"/>
    <write-data name="FromA" mesh="A-Mesh"/>
    <read-data name="FromB" mesh="A-Mesh"/>
  </participant>
  <participant name="B">
    <provide-mesh name="B-Mesh"/>
    <receive-mesh name="A-Mesh" from="A"/>
    <mapping:nearest-neighbor direction="read" from="A-Mesh" to="B-Mesh" constraint="consistent"/>
    <mapping:nearest-neighbor direction="write" from="B-Mesh" to="A-Mesh" constraint="conservative"/>
    <read-data name="FromA" mesh="B-Mesh"/>
    <write-data name="FromB" mesh="B-Mesh"/>
  </participant>
  <m2n:sockets acceptor="A" connector="B"/>
  <coupling-scheme:)" +
         scheme + R"(>
    <participants first="A" second="B"/>
    <max-time-windows value="3"/>
    <time-window-size value="1"/>
    )" +
         (implicit ? "<max-iterations value=\"" + std::to_string(iterations) +
                         "\"/><min-iterations value=\"" + std::to_string(iterations) + "\"/>"
                   : "") +
         R"(
    <exchange data="FromA" mesh="A-Mesh" from="A" to="B" initialize=")" +
         (initializeA ? "true" : "false") + R"("/>
    <exchange data="FromB" mesh="A-Mesh" from="B" to="A" initialize=")" +
         (initializeB ? "true" : "false") + R"("/>
  </coupling-scheme:)" +
         scheme + R"(>
</precice-configuration>
)";
}

struct Read {
  int window, iteration;
  double value;
  bool operator==(const Read&) const = default;
};
std::ostream& operator<<(std::ostream& o, const Read& r) {
  return o << "{w" << r.window << " i" << r.iteration << ": " << r.value << "}";
}

// Writes base + 10*window + iteration, reads the partner's value at the window end.
std::vector<Read> participate(const std::string& path, const std::string& name, double base) {
  tether::Participant p(name, path, 0, 1);
  const bool isA = name == "A";
  const std::string mesh = isA ? "A-Mesh" : "B-Mesh";
  const double x[] = {0.0, 0.0};
  const tether::VertexID id = p.setMeshVertex(mesh, x);
  if (p.requiresInitialData()) {
    const double init[] = {base - 1.0};
    p.writeData(mesh, isA ? "FromA" : "FromB", {&id, 1}, init);
  }
  p.initialize();
  std::vector<Read> reads;
  int window = 1, iteration = 1;
  while (p.isCouplingOngoing()) {
    double value[1];
    p.readData(mesh, isA ? "FromB" : "FromA", {&id, 1}, p.getMaxTimeStepSize(), value);
    reads.push_back({window, iteration, value[0]});
    const double out[] = {base + 10.0 * window + iteration};
    p.writeData(mesh, isA ? "FromA" : "FromB", {&id, 1}, out);
    p.advance(p.getMaxTimeStepSize());
    if (p.requiresReadingCheckpoint()) {
      ++iteration;
    } else {
      EXPECT_TRUE(p.isTimeWindowComplete());
      ++window;
      iteration = 1;
    }
  }
  p.finalize();
  return reads;
}

struct Reads {
  std::vector<Read> a, b;
};
Reads run(const std::string& scheme, bool initializeB = false) {
  const std::string path = tether::testing::writeConfig(
      "semantics-" + scheme + (initializeB ? "-init" : ""), config(scheme, initializeB));
  Reads r;
  tether::testing::runCoupled([&] { r.a = participate(path, "A", 0.0); },
                              [&] { r.b = participate(path, "B", 100.0); });
  return r;
}

} // namespace

TEST(SchemeSemantics, SerialExplicitStaggers) {
  const Reads r = run("serial-explicit");
  // B (second) sees A's value of the same window; A sees B's value of the previous window.
  EXPECT_EQ(r.b, (std::vector<Read>{{1, 1, 11}, {2, 1, 21}, {3, 1, 31}}));
  EXPECT_EQ(r.a, (std::vector<Read>{{1, 1, 0}, {2, 1, 111}, {3, 1, 121}}));
}

TEST(SchemeSemantics, SerialExplicitWithInitialDataFromTheSecond) {
  const Reads r = run("serial-explicit", true);
  EXPECT_EQ(r.a, (std::vector<Read>{{1, 1, 99}, {2, 1, 111}, {3, 1, 121}}));
}

// preCICE's semantics: the first participant's initial data is the start of the second's first
// window; the second reads it at the window start and A's window 1 at the window end.
TEST(SchemeSemantics, SerialExplicitWithInitialDataFromTheFirst) {
  const std::string path = tether::testing::writeConfig(
      "semantics-serial-first-init", config("serial-explicit", false, 2, /*initializeA=*/true));
  std::vector<double> startReads, endReads;
  std::vector<Read> a;
  tether::testing::runCoupled(
      [&] { a = participate(path, "A", 0.0); },
      [&] {
        tether::Participant p("B", path, 0, 1);
        const double x[] = {0.0, 0.0};
        const tether::VertexID id = p.setMeshVertex("B-Mesh", x);
        EXPECT_FALSE(p.requiresInitialData());
        p.initialize();
        for (int w = 1; p.isCouplingOngoing(); ++w) {
          double v[1];
          p.readData("B-Mesh", "FromA", {&id, 1}, 0.0, v);
          startReads.push_back(v[0]);
          p.readData("B-Mesh", "FromA", {&id, 1}, p.getMaxTimeStepSize(), v);
          endReads.push_back(v[0]);
          const double out[] = {100.0 + 10.0 * w + 1};
          p.writeData("B-Mesh", "FromB", {&id, 1}, out);
          p.advance(p.getMaxTimeStepSize());
        }
        p.finalize();
      });
  EXPECT_EQ(startReads, (std::vector<double>{-1, 11, 21})); // A's initial value, then A's ends
  EXPECT_EQ(endReads, (std::vector<double>{11, 21, 31}));
  EXPECT_EQ(a, (std::vector<Read>{{1, 1, 0}, {2, 1, 111}, {3, 1, 121}}));
}

TEST(SchemeSemantics, ParallelExplicitLagsBoth) {
  const Reads r = run("parallel-explicit", true);
  EXPECT_EQ(r.a, (std::vector<Read>{{1, 1, 99}, {2, 1, 111}, {3, 1, 121}}));
  EXPECT_EQ(r.b, (std::vector<Read>{{1, 1, 0}, {2, 1, 11}, {3, 1, 21}}));
}

TEST(SchemeSemantics, SerialImplicitRepeatsWindowsWithTheLatestIterate) {
  const Reads r = run("serial-implicit");
  // Iteration 1 of a window starts from the previous window's converged values.
  EXPECT_EQ(r.a, (std::vector<Read>{
                     {1, 1, 0}, {1, 2, 111}, {2, 1, 112}, {2, 2, 121}, {3, 1, 122}, {3, 2, 131}}));
  EXPECT_EQ(r.b, (std::vector<Read>{
                     {1, 1, 11}, {1, 2, 12}, {2, 1, 21}, {2, 2, 22}, {3, 1, 31}, {3, 2, 32}}));
}

TEST(SchemeSemantics, ParallelImplicitExchangesAfterEachIteration) {
  const Reads r = run("parallel-implicit", true);
  EXPECT_EQ(r.a, (std::vector<Read>{
                     {1, 1, 99}, {1, 2, 111}, {2, 1, 112}, {2, 2, 121}, {3, 1, 122}, {3, 2, 131}}));
  EXPECT_EQ(r.b, (std::vector<Read>{
                     {1, 1, 0}, {1, 2, 11}, {2, 1, 12}, {2, 2, 21}, {3, 1, 22}, {3, 2, 31}}));
}

// <profiling synchronize="true">: the handshakes before every exchange change no value, and
// their time is recorded on its own.
TEST(SchemeSemantics, SynchronizedProfilingChangesNoValue) {
  const auto dir = std::filesystem::temp_directory_path() / "tether-tests" / "sync-profiling";
  std::filesystem::remove_all(dir);
  std::string xml = config("serial-implicit", false);
  const std::string log = "<log enabled=\"false\"/>";
  xml.replace(xml.find(log), log.size(),
              log + "\n  <profiling mode=\"all\" synchronize=\"yes\" directory=\"" + dir.string() +
                  "\"/>");
  const std::string path = tether::testing::writeConfig("semantics-sync-profiling", xml);
  Reads synced;
  tether::testing::runCoupled([&] { synced.a = participate(path, "A", 0.0); },
                              [&] { synced.b = participate(path, "B", 100.0); });
  const Reads plain = run("serial-implicit");
  EXPECT_EQ(synced.a, plain.a);
  EXPECT_EQ(synced.b, plain.b);
  std::stringstream profile;
  profile << std::ifstream(dir / "tether-profiling" / "A-0-1.json").rdbuf();
  EXPECT_NE(profile.str().find("m2n.send.interSync"), std::string::npos) << profile.str();
}
