// Point-to-point exchange (m2n:mpi and single-job MPMD, the default for participants on several
// ranks): every rank keeps its part of the meshes and sends its samples straight to the partner
// ranks that hold its vertices. Checked against the 1 + 1 run of the same problem — bit for bit
// without acceleration (only mappings and the exchange touch the values; the received mesh's
// overlap is folded in rank order), to round-off with IQN-ILS (its inner products are summed
// over the ranks in another order) — and a partner rank that dies while this participant's other
// ranks wait for its samples.
#include "MpiRun.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using ::testing::HasSubstr;
using namespace tether::testing;

namespace {

const std::string plainConfig =
    std::string(TETHER_SOURCE_DIR) + "/tests/integration/distributed-plain-config.xml";

// All numbers of valuesByParticipant() in order.
std::vector<double> numbers(const std::string& values) {
  std::vector<double> all;
  std::istringstream in(values);
  for (std::string word; in >> word;)
    if (word.back() != ':')
      all.push_back(std::stod(word));
  return all;
}

double largestRelativeDifference(const std::string& a, const std::string& b) {
  const auto x = numbers(a), y = numbers(b);
  EXPECT_EQ(x.size(), y.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    worst = std::max(worst, std::abs(x[i] - y[i]) / std::max(1.0, std::abs(x[i])));
  return worst;
}

} // namespace

TEST(PointToPoint, WithoutAccelerationAnyRankCountsEqualOnePlusOneBitForBit) {
  const ExchangeCase c("p2p-plain", plainConfig, "m2n:mpi");
  const std::string serial = valuesByParticipant(runDistributed(c, "", 1, 1, true));
  ASSERT_THAT(serial, HasSubstr("Fluid:"));
  for (const auto& [fluid, solid] : {std::pair{2, 2}, std::pair{3, 2}, std::pair{1, 3}}) {
    const std::string parallel = runDistributed(c, "", fluid, solid, true);
    EXPECT_THAT(parallel, HasSubstr("VALUES Solid " + std::to_string(solid - 1) + ":"));
    EXPECT_EQ(serial, valuesByParticipant(parallel)) << fluid << " + " << solid << " ranks";
  }
}

// Between two separate mpirun jobs: m2n:mpi (one inter-communicator for all ranks) and
// m2n:mpi-multiple-ports (one port and connection per pair of ranks that share vertices).
TEST(PointToPoint, BetweenTwoMpiJobsBothPortKindsEqualOnePlusOneBitForBit) {
  for (const std::string m2n : {"m2n:mpi", "m2n:mpi-multiple-ports"}) {
    const ExchangeCase c("p2p-jobs" + std::to_string(m2n.size()), plainConfig, m2n);
    const OmpiServer server(c);
    const std::string serial = valuesByParticipant(runDistributed(c, server.uri, 1, 1, false));
    ASSERT_THAT(serial, HasSubstr("Fluid:")) << m2n;
    EXPECT_EQ(serial, valuesByParticipant(runDistributed(c, server.uri, 2, 2, false))) << m2n;
    EXPECT_EQ(serial, valuesByParticipant(runDistributed(c, server.uri, 3, 2, false))) << m2n;
  }
}

TEST(PointToPoint, WithIqnIlsTwoPlusTwoRanksAgreeWithOnePlusOneToRoundOff) {
  const ExchangeCase c("p2p-iqn", distributedConfig, "m2n:mpi");
  const std::string serialRun = runDistributed(c, "", 1, 1, true);
  const std::string serial = valuesByParticipant(serialRun);
  ASSERT_THAT(serial, HasSubstr("Fluid:"));
  for (const auto& [fluid, solid] : {std::pair{2, 2}, std::pair{3, 2}}) {
    const std::string parallelRun = runDistributed(c, "", fluid, solid, true);
    const std::string parallel = valuesByParticipant(parallelRun);
    EXPECT_LE(largestRelativeDifference(serial, parallel), 1e-12)
        << fluid << " + " << solid << " ranks\n"
        << serial << parallel;
    // The same number of iterations on every rank as on one.
    const auto calls = serialRun.find("CALLS Fluid 0:");
    EXPECT_THAT(parallelRun,
                HasSubstr(serialRun.substr(calls, serialRun.find('\n', calls) - calls)));
  }
}

TEST(PointToPoint, APartnerRankThatDiesEndsEveryRankOfTheSurvivorWithAClearError) {
  const ExchangeCase c("p2p-dies", plainConfig, "m2n:mpi");
  const OmpiServer server(c);
  // Solid's rank 1 dies when window 2 starts; Fluid's rank 1 then waits for its samples, and
  // only Fluid's primary watches the connection: it must tell rank 1.
  const auto started = std::chrono::steady_clock::now();
  const Process fluid =
      start(mpirunWith(server.uri, 2, {distributed, c.config.string(), "Fluid", "40"}),
            c.log("fluid"), mpiEnvironment);
  const Process solid =
      start(mpirunWith(server.uri, 2, {distributed, c.config.string(), "Solid", "40", "2"}),
            c.log("solid"), mpiEnvironment);
  const Finished a = wait(fluid, 60), b = wait(solid, 60);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_FALSE(a.timedOut) << a.output;
  EXPECT_NE(a.exitCode, 0) << a.output;
  EXPECT_NE(b.exitCode, 0) << b.output;
  EXPECT_THAT(a.output, HasSubstr("'Solid' ended (failed or was killed)"));
  // Both of Fluid's ranks report it (the primary shares what it found with rank 1).
  std::size_t reports = 0;
  for (auto at = a.output.find("'Solid' ended"); at != std::string::npos;
       at = a.output.find("'Solid' ended", at + 1))
    ++reports;
  EXPECT_EQ(reports, 2u) << a.output;
  EXPECT_LT(seconds, 30.0);
}

namespace {
// The plain problem's 1 + 1 values against its 2 + 2 run once `text` is inserted right after the
// first `anchor` of the configuration.
void expectTwoPlusTwoAsOnePlusOneWith(const std::string& name, const std::string& anchor,
                                      const std::string& text) {
  const ExchangeCase c(name, plainConfig, "m2n:mpi");
  const std::string serial = valuesByParticipant(runDistributed(c, "", 1, 1, true));
  std::string xml = readTextFile(c.config);
  ASSERT_NE(xml.find(anchor), std::string::npos) << anchor;
  xml.insert(xml.find(anchor) + anchor.size(), text);
  std::ofstream(c.config) << xml;
  const std::string parallel = runDistributed(c, "", 2, 2, true);
  EXPECT_THAT(parallel, HasSubstr("VALUES Solid 1:"));
  EXPECT_EQ(serial, valuesByParticipant(parallel));
}
} // namespace

// geometric-filter="no-filter": every rank keeps the whole received mesh; the values are those of
// the filtered run, bit for bit (ownership counts each vertex once either way).
TEST(PointToPoint, NoFilterGivesTheValuesOfTheFilteredRun) {
  expectTwoPlusTwoAsOnePlusOneWith("p2p-no-filter", "<receive-mesh ",
                                   "geometric-filter=\"no-filter\" ");
}

// <profiling synchronize="true"> on 2 + 2 ranks: the rank barriers and the handshakes through
// the primaries change no value.
TEST(PointToPoint, SynchronizedProfilingGivesTheSameValues) {
  expectTwoPlusTwoAsOnePlusOneWith("p2p-sync-profiling", "<precice-configuration>",
                                   "\n  <profiling mode=\"off\" synchronize=\"on\"/>");
}
