// The language bindings (adapters/): the C and Fortran solverdummies coupled with the C++ one
// (and with each other) over m2n:sockets, in both roles, must give exactly the C++ pair's results;
// and a binding's error reaches the user as a message naming the function and the cause, with a
// failing exit status.
#include "ExchangeCase.hpp"
#include "ProcessRunner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using ::testing::HasSubstr;
using namespace tether::testing;

namespace {

const std::string cxxDummy = SOLVERDUMMY;
const std::string cDummy = SOLVERDUMMY_C;
#ifdef SOLVERDUMMY_FORTRAN
const std::string fortranDummy = SOLVERDUMMY_FORTRAN;
#endif

void expectTheSolverdummyResults(const std::string& one, const std::string& two,
                                 const std::string& label) {
  const ExchangeCase c("bindings-" + label);
  const Process first = start({one, c.config.string(), "SolverOne"}, c.log("one"));
  const Process second = start({two, c.config.string(), "SolverTwo"}, c.log("two"));
  const Finished a = wait(first, 60), b = wait(second, 60);
  EXPECT_EQ(a.exitCode, 0) << label << "\n" << a.output;
  EXPECT_EQ(b.exitCode, 0) << label << "\n" << b.output;
  EXPECT_THAT(a.output, HasSubstr("SolverOne: 2 time windows, 4 solver calls, 2 repeated "
                                  "iterations; last values read: 6 6 6 6 6 6 6 6 6\n"))
      << label;
  EXPECT_THAT(b.output, HasSubstr("SolverTwo: 2 time windows, 4 solver calls, 2 repeated "
                                  "iterations; last values read: 7 7 7 7 7 7 7 7 7\n"))
      << label;
}

TEST(LanguageBindings, CSolverdummyCouplesWithTheCxxOneInBothRoles) {
  expectTheSolverdummyResults(cDummy, cxxDummy, "c-cxx");
  expectTheSolverdummyResults(cxxDummy, cDummy, "cxx-c");
}

TEST(LanguageBindings, TwoCSolverdummiesCouple) {
  expectTheSolverdummyResults(cDummy, cDummy, "c-c");
}

#ifdef SOLVERDUMMY_FORTRAN
TEST(LanguageBindings, FortranSolverdummyCouplesWithTheCxxAndCOnes) {
  expectTheSolverdummyResults(fortranDummy, cxxDummy, "fortran-cxx");
  expectTheSolverdummyResults(cxxDummy, fortranDummy, "cxx-fortran");
  expectTheSolverdummyResults(cDummy, fortranDummy, "c-fortran");
}

TEST(LanguageBindings, AFortranErrorNamesTheFileAndFails) {
  const ExchangeCase c("bindings-fortran-error");
  const Finished missing = wait(
      start({fortranDummy, (c.dir / "missing.xml").string(), "SolverOne"}, c.log("missing")), 30);
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_THAT(missing.output, HasSubstr("missing.xml: cannot open the configuration file"));
}
#endif

TEST(LanguageBindings, ACErrorNamesTheFunctionAndTheFileAndFails) {
  const ExchangeCase c("bindings-c-error");
  const Finished missing =
      wait(start({cDummy, (c.dir / "missing.xml").string(), "SolverOne"}, c.log("missing")), 30);
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_THAT(missing.output, HasSubstr("tetherc: tetherc_createParticipant: "));
  EXPECT_THAT(missing.output, HasSubstr("missing.xml: cannot open the configuration file"));
  const Finished unknown =
      wait(start({cDummy, c.config.string(), "SolverThree"}, c.log("unknown")), 30);
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_THAT(unknown.output, HasSubstr("tetherc: tetherc_createParticipant: "));
  EXPECT_THAT(unknown.output, HasSubstr("SolverThree"));
}

} // namespace
