// m2n:sockets between two real processes: the solverdummies, a stale address file, a partner that
// crashes, a partner that never comes.
#include "CoupledRun.hpp"
#include "ExchangeCase.hpp"
#include "ProcessRunner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

using ::testing::HasSubstr;
using namespace tether::testing;

namespace {

const std::string dummy = SOLVERDUMMY;
const std::string crashing = CRASHING_PARTICIPANT;

} // namespace

TEST(Sockets, SolverdummiesInTwoProcesses) {
  const ExchangeCase c("dummies");
  const Process one = start({dummy, c.config.string(), "SolverOne"}, c.log("one"));
  const Process two = start({dummy, c.config.string(), "SolverTwo"}, c.log("two"));
  const Finished a = wait(one, 60), b = wait(two, 60);
  EXPECT_EQ(a.exitCode, 0) << a.output;
  EXPECT_EQ(b.exitCode, 0) << b.output;
  EXPECT_THAT(a.output,
              HasSubstr("SolverOne: 2 time windows, 4 solver calls, 2 repeated iterations; "
                        "last values read: 6 6 6"));
  EXPECT_THAT(b.output,
              HasSubstr("SolverTwo: 2 time windows, 4 solver calls, 2 repeated iterations; "
                        "last values read: 7 7 7"));
  EXPECT_FALSE(std::filesystem::exists(c.exchange / "tether-SolverOne-SolverTwo.address"));
}

TEST(Sockets, AStaleAddressFileNeitherHangsNorMisconnects) {
  const ExchangeCase c("stale");
  std::filesystem::create_directories(c.exchange);
  // A crashed earlier run left its address: a port nobody listens on, an old nonce.
  std::ofstream(c.exchange / "tether-SolverOne-SolverTwo.address") << "127.0.0.1 1 42\n";
  const Process two = start({dummy, c.config.string(), "SolverTwo"}, c.log("two"));
  std::this_thread::sleep_for(std::chrono::milliseconds(300)); // the connector reads the stale file
  const Process one = start({dummy, c.config.string(), "SolverOne"}, c.log("one"));
  const Finished a = wait(one, 60), b = wait(two, 60);
  EXPECT_EQ(a.exitCode, 0) << a.output;
  EXPECT_EQ(b.exitCode, 0) << b.output;
  EXPECT_THAT(b.output, HasSubstr("last values read: 7 7 7"));
}

TEST(Sockets, ACrashedPartnerEndsTheSurvivorWithAClearError) {
  const ExchangeCase c("crash");
  const Process one = start({dummy, c.config.string(), "SolverOne"}, c.log("one"));
  const Process two = start({crashing, c.config.string(), "after-initialize"}, c.log("two"));
  const Finished b = wait(two, 60);
  const Finished a = wait(one, 30);
  EXPECT_FALSE(a.timedOut) << "the survivor hung";
  EXPECT_EQ(a.exitCode, 1) << a.output;
  EXPECT_THAT(a.output, HasSubstr("'SolverTwo' ended the coupling"));
  EXPECT_LT(a.seconds, 10.0);
  EXPECT_THAT(b.output, HasSubstr("initialized, now crashing"));
}

TEST(Sockets, APartnerThatNeverComesTimesOutNamingItAndTheExchangeDirectory) {
  const ExchangeCase c("missing");
  const Process two =
      start({dummy, c.config.string(), "SolverTwo"}, c.log("two"), {"TETHER_CONNECT_TIMEOUT=2"});
  const Finished b = wait(two, 30);
  EXPECT_EQ(b.exitCode, 1) << b.output;
  EXPECT_THAT(b.output, HasSubstr("could not connect to 'SolverOne' over m2n:sockets"));
  EXPECT_THAT(b.output, HasSubstr(c.exchange.string()));
  EXPECT_LT(b.seconds, 10.0);
}

namespace {
std::string writeCase(const ExchangeCase& c, const std::string& secondCommand) {
  const auto path = c.dir / "dummies.case";
  std::ofstream(path) << "# test case\ntimeout = 60\n"
                      << "participant = SolverOne\ncommand = " << dummy
                      << " precice-config.xml SolverOne\n"
                      << "participant = SolverTwo\ncommand = " << secondCommand << "\n";
  return path.string();
}
} // namespace

TEST(TetherRun, CouplesTheSolverdummiesOverSocketsFromOneCommand) {
  const ExchangeCase c("run");
  const std::string file = writeCase(c, dummy + " precice-config.xml SolverTwo");
  const Finished r = wait(start({TETHER_CLI, "run", file}, c.log("run")), 60);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("[SolverOne] SolverOne: 2 time windows, 4 solver calls"));
  EXPECT_THAT(r.output, HasSubstr("[SolverTwo] SolverTwo: 2 time windows, 4 solver calls"));
  EXPECT_THAT(r.output, HasSubstr("all 2 participants finished"));
  EXPECT_TRUE(std::filesystem::exists(c.dir / "tether-run-logs" / "SolverTwo.log"));
}

TEST(TetherRun, StopsEverythingAndNamesTheParticipantThatFailed) {
  const ExchangeCase c("run-crash");
  const std::string file = writeCase(c, crashing + " precice-config.xml after-initialize");
  const Finished r = wait(start({TETHER_CLI, "run", file}, c.log("run")), 60);
  EXPECT_FALSE(r.timedOut);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("participant 'SolverTwo' failed"));
  EXPECT_THAT(r.output, HasSubstr("initialized, now crashing"));
  EXPECT_LT(r.seconds, 20.0);
}

TEST(TetherRun, BadCaseFilesAreErrorsWithTheLine) {
  const ExchangeCase c("run-bad");
  const auto path = c.dir / "bad.case";
  std::ofstream(path) << "participant = A\ncomand = true\n";
  const Finished r = wait(start({TETHER_CLI, "run", path.string()}, c.log("run")), 30);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.output, HasSubstr("bad.case:2: unknown key 'comand'"));
}
