// A participant in several coupling schemes — a chain (Left -explicit- Middle -implicit- Right)
// and a star (Solid1 -implicit- Fluid -explicit- Solid2) — and three participants in one
// coupling-scheme:multi (Fluid controlling Solid1 and Solid2), on a linear coupled problem, run
// over the in-process, sockets and MPI transports and checked against the reference solution of
// each window from the schemes' semantics (LinearNetwork.hpp; for multi the monolithic solution);
// and a third participant that dies, which must end the other two with messages naming whom they
// lost.
#include "CoupledRun.hpp"
#include "LinearNetwork.hpp"
#include "MpiRun.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

namespace {

namespace net = tether::testing::network;
using tether::testing::ExchangeCase;

const std::string program = LINEAR_NETWORK_PARTICIPANT;

// Relative to the largest value: the implicit scheme stops at 1e-13 relative change, so the
// iterates agree with the exact fixed point to round-off (measured: 3.5e-16).
void expectMatchesReference(const net::Network& n, const net::Histories& got) {
  const net::Histories want = net::reference(n);
  ASSERT_EQ(got.size(), want.size());
  double worst = 0.0;
  for (const auto& [edge, values] : want) {
    ASSERT_TRUE(got.count(edge)) << edge;
    const std::vector<double>& g = got.at(edge);
    ASSERT_EQ(g.size(), values.size()) << edge;
    double scale = 0.0, error = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      scale = std::max(scale, std::abs(values[i]));
      error = std::max(error, std::abs(g[i] - values[i]));
    }
    EXPECT_LT(error, 1e-13 * scale) << edge << ": largest difference " << error;
    worst = std::max(worst, error / scale);
  }
  ::testing::Test::RecordProperty("largest_relative_difference",
                                  (std::ostringstream() << worst).str());
}

net::Histories runInProcess(const net::Network& n, const std::string& name) {
  const std::string path =
      tether::testing::writeConfig("multi-scheme-" + name, net::config(n, "m2n:sockets", "."));
  std::vector<net::Histories> histories(n.participants.size());
  std::vector<std::function<void()>> bodies;
  for (std::size_t i = 0; i < n.participants.size(); ++i)
    bodies.push_back([&, i] { histories[i] = net::participate(n, n.participants[i], path); });
  tether::testing::runCoupledAll(bodies);
  net::Histories all;
  for (auto& h : histories)
    all.merge(h);
  return all;
}

net::Histories parse(const std::string& output) {
  net::Histories h;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag, edge;
    words >> tag >> edge;
    if (tag != "HISTORY")
      continue;
    for (double v; words >> v;)
      h[edge].push_back(v);
  }
  return h;
}

/// Separate processes (sockets, or m2n:mpi jobs with an ompi-server), or one MPMD job.
enum class Launch { Sockets, MpiJobs, Mpmd };

net::Histories runProcesses(const std::string& topology, Launch launch) {
  const net::Network n = net::named(topology);
  ExchangeCase c("multi-scheme-" + topology);
  const std::string m2n = launch == Launch::Sockets ? "m2n:sockets" : "m2n:mpi";
  std::ofstream(c.config) << net::config(n, m2n, c.exchange.string());
  using namespace tether::testing;
  std::string output;
  if (launch == Launch::Mpmd) {
    std::vector<std::string> args = {mpirun, "--bind-to", "none", "--oversubscribe"};
    for (const std::string& p : n.participants) {
      if (p != n.participants.front())
        args.push_back(":");
      args.insert(args.end(), {"-np", "1", program, topology, p, c.config.string()});
    }
    const Finished r = wait(start(args, c.log("mpmd"), mpiEnvironment), 120);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return parse(r.output);
  }
  std::optional<OmpiServer> server;
  if (launch == Launch::MpiJobs)
    server.emplace(c);
  std::vector<Process> processes;
  for (const std::string& p : n.participants) {
    std::vector<std::string> args = {program, topology, p, c.config.string()};
    if (launch == Launch::MpiJobs)
      args = mpirunWith(server->uri, 1, args);
    processes.push_back(start(
        args, c.log(p), launch == Launch::Sockets ? std::vector<std::string>{} : mpiEnvironment));
  }
  for (const Process& p : processes) {
    const Finished r = wait(p, 120);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    output += r.output;
  }
  return parse(output);
}

TEST(MultiScheme, ChainInProcessMatchesTheReference) {
  expectMatchesReference(net::chain(), runInProcess(net::chain(), "chain"));
}

TEST(MultiScheme, StarInProcessMatchesTheReference) {
  expectMatchesReference(net::star(), runInProcess(net::star(), "star"));
}

TEST(MultiScheme, ChainOverSocketsMatchesTheReference) {
  expectMatchesReference(net::chain(), runProcesses("chain", Launch::Sockets));
}

TEST(MultiScheme, StarOverSocketsMatchesTheReference) {
  expectMatchesReference(net::star(), runProcesses("star", Launch::Sockets));
}

TEST(MultiScheme, ChainOverMpiPortsMatchesTheReference) {
  expectMatchesReference(net::chain(), runProcesses("chain", Launch::MpiJobs));
}

TEST(MultiScheme, StarInOneMpmdJobMatchesTheReference) {
  expectMatchesReference(net::star(), runProcesses("star", Launch::Mpmd));
}

TEST(MultiScheme, MultiInProcessMatchesTheMonolithicSolution) {
  expectMatchesReference(net::multiStar(), runInProcess(net::multiStar(), "multi"));
}

TEST(MultiScheme, MultiOverSocketsMatchesTheMonolithicSolution) {
  expectMatchesReference(net::multiStar(), runProcesses("multi", Launch::Sockets));
}

TEST(MultiScheme, MultiOverMpiPortsMatchesTheMonolithicSolution) {
  expectMatchesReference(net::multiStar(), runProcesses("multi", Launch::MpiJobs));
}

TEST(MultiScheme, MultiInOneMpmdJobMatchesTheMonolithicSolution) {
  expectMatchesReference(net::multiStar(), runProcesses("multi", Launch::Mpmd));
}

// The reference is not the trivial one: explicit lags and implicit fixed points differ.
TEST(MultiScheme, ReferenceDependsOnTheSchemes) {
  net::Network lagged = net::chain();
  lagged.schemes[0].type = "parallel-explicit";
  EXPECT_NE(net::reference(lagged).at("Middle-Left"),
            net::reference(net::chain()).at("Middle-Left"));
  EXPECT_NE(net::reference(net::star()).at("Solid2-Fluid"),
            net::reference(net::multiStar()).at("Solid2-Fluid"));
}

// One field sent in two schemes (preCICE's flow-around-controlled-moving-cylinder sends the
// cylinder displacement to the fluid and to the controller): A writes 10 w in window w; B, the
// second of a serial-explicit scheme, reads this window's value, C, in a parallel-explicit one,
// the previous window's (0 in window 1) — from the one waveform, moved on after both sent it.
// Window 1 of B starts from its first sample (no initial data).
TEST(MultiScheme, AFieldSentToTwoPartnersReachesBoth) {
  const std::string xml = R"(<?xml version="1.0"?>
<precice-configuration>
  <log enabled="false"/>
  <data:scalar name="FromA"/>
  <mesh name="A-Mesh" dimensions="2"><use-data name="FromA"/></mesh>
  <participant name="A"><provide-mesh name="A-Mesh"/><write-data name="FromA" mesh="A-Mesh"/></participant>
  <participant name="B"><receive-mesh name="A-Mesh" from="A" api-access="true"/><read-data name="FromA" mesh="A-Mesh"/></participant>
  <participant name="C"><receive-mesh name="A-Mesh" from="A" api-access="true"/><read-data name="FromA" mesh="A-Mesh"/></participant>
  <m2n:sockets acceptor="A" connector="B"/>
  <m2n:sockets acceptor="A" connector="C"/>
  <coupling-scheme:parallel-explicit>
    <participants first="A" second="C"/><max-time-windows value="3"/><time-window-size value="1"/>
    <exchange data="FromA" mesh="A-Mesh" from="A" to="C"/>
  </coupling-scheme:parallel-explicit>
  <coupling-scheme:serial-explicit>
    <participants first="A" second="B"/><max-time-windows value="3"/><time-window-size value="1"/>
    <exchange data="FromA" mesh="A-Mesh" from="A" to="B"/>
  </coupling-scheme:serial-explicit>
</precice-configuration>
)";
  const std::string path = tether::testing::writeConfig("multi-scheme-one-field-two-partners", xml);
  auto reader = [&](const std::string& name, std::vector<double>& reads) {
    tether::Participant p(name, path, 0, 1);
    const double box[] = {-1.0, 1.0, -1.0, 1.0};
    p.setMeshAccessRegion("A-Mesh", box);
    p.initialize();
    tether::VertexID id;
    double x[2];
    p.getMeshVertexIDsAndCoordinates("A-Mesh", {&id, 1}, x);
    while (p.isCouplingOngoing()) {
      double v;
      p.readData("A-Mesh", "FromA", {&id, 1}, 0.0, {&v, 1}); // the window start
      reads.push_back(v);
      p.readData("A-Mesh", "FromA", {&id, 1}, p.getMaxTimeStepSize(), {&v, 1});
      reads.push_back(v);
      p.advance(p.getMaxTimeStepSize());
    }
    p.finalize();
  };
  std::vector<double> b, c;
  tether::testing::runCoupledAll({[&] {
                                    tether::Participant p("A", path, 0, 1);
                                    const double x[] = {0.0, 0.0};
                                    const tether::VertexID id = p.setMeshVertex("A-Mesh", x);
                                    p.initialize();
                                    for (int w = 1; p.isCouplingOngoing(); ++w) {
                                      const double v = 10.0 * w;
                                      p.writeData("A-Mesh", "FromA", {&id, 1}, {&v, 1});
                                      p.advance(p.getMaxTimeStepSize());
                                    }
                                    p.finalize();
                                  },
                                  [&] { reader("B", b); }, [&] { reader("C", c); }});
  // (start, end) per window: B's window runs from A's previous value to this one, which needs
  // both samples even though A's other scheme (listed first) completed its window before; the
  // first window starts from zero (no initial data, as in preCICE).
  EXPECT_EQ(b, (std::vector<double>{0, 10, 10, 20, 20, 30}));
  EXPECT_EQ(c, (std::vector<double>{0, 0, 10, 10, 20, 20}));
}

// Every participant's error when `victim` fails on purpose in `window` (in-process).
std::vector<std::string> errorsWhenOneFails(const net::Network& n, const std::string& name,
                                            const std::string& victim, int window) {
  const std::string path = tether::testing::writeConfig(name, net::config(n, "m2n:sockets", "."));
  std::vector<std::string> errors(n.participants.size());
  std::vector<std::function<void()>> bodies;
  for (std::size_t i = 0; i < n.participants.size(); ++i)
    bodies.push_back([&, i] {
      try {
        net::participate(n, n.participants[i], path, n.participants[i] == victim ? window : 0);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    });
  tether::testing::runCoupledAll(bodies, 60.0);
  return errors;
}

TEST(MultiScheme, ADeadSolidEndsTheMultiScheme) {
  const auto errors = errorsWhenOneFails(net::multiStar(), "multi-scheme-multi-dead", "Solid2", 2);
  EXPECT_NE(errors[2].find("fails on purpose"), std::string::npos) << errors[2];
  EXPECT_NE(errors[0].find("'Solid2'"), std::string::npos) << errors[0];
  EXPECT_NE(errors[1].find("'Fluid'"), std::string::npos) << errors[1];
}

TEST(MultiScheme, ADeadEndOfTheChainEndsTheOtherTwo) {
  const auto begin = std::chrono::steady_clock::now();
  const auto errors = errorsWhenOneFails(net::chain(), "multi-scheme-dead", "Right", 3);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  EXPECT_LT(seconds, 10.0) << "the survivors waited for a timeout instead of seeing the failure";
  EXPECT_NE(errors[2].find("fails on purpose"), std::string::npos) << errors[2];
  EXPECT_NE(errors[1].find("'Right'"), std::string::npos) << errors[1];
  EXPECT_NE(errors[0].find("'Middle'"), std::string::npos) << errors[0];
}

TEST(MultiScheme, ACrashedProcessEndsTheOtherTwoOverSockets) {
  const net::Network n = net::chain();
  ExchangeCase c("multi-scheme-crash");
  std::ofstream(c.config) << net::config(n, "m2n:sockets", c.exchange.string());
  using namespace tether::testing;
  std::vector<Process> processes;
  for (const std::string& p : n.participants) {
    std::vector<std::string> args = {program, "chain", p, c.config.string()};
    if (p == "Right")
      args.push_back("3");
    processes.push_back(start(args, c.log(p)));
  }
  const Finished left = wait(processes[0], 60), middle = wait(processes[1], 60),
                 right = wait(processes[2], 60);
  EXPECT_EQ(right.exitCode, 3) << right.output;
  EXPECT_EQ(middle.exitCode, 1) << middle.output;
  EXPECT_EQ(left.exitCode, 1) << left.output;
  EXPECT_FALSE(left.timedOut || middle.timedOut);
  EXPECT_NE(middle.output.find("'Right'"), std::string::npos) << middle.output;
  EXPECT_NE(left.output.find("'Middle'"), std::string::npos) << left.output;
}

} // namespace
