// The language bindings (adapters/): the C and Fortran solverdummies coupled with the C++ one
// (and with each other) over m2n:sockets, in both roles, must give exactly the C++ pair's results;
// and a binding's error reaches the user as a message naming the function and the cause, with a
// failing exit status.
#include "ExchangeCase.hpp"
#include "ProcessRunner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <tuple>

using ::testing::HasSubstr;
using namespace tether::testing;

namespace {

const std::string cxxDummy = SOLVERDUMMY;
const std::string cDummy = SOLVERDUMMY_C;
#ifdef SOLVERDUMMY_FORTRAN
const std::string fortranDummy = SOLVERDUMMY_FORTRAN;
#endif
#ifdef TETHER_PYTHON_DIR
// The Python solverdummy through a wrapper script that sets PYTHONPATH to the build tree's module.
std::string pythonDummy(const ExchangeCase& c) {
  const std::string wrapper = (c.dir / "solverdummy-python").string();
  std::ofstream(wrapper) << "#!/bin/sh\nPYTHONPATH=" << TETHER_PYTHON_DIR
                         << " exec /usr/bin/python3 " << TETHER_SOURCE_DIR
                         << "/tutorials/solverdummies/python/solverdummy.py \"$@\"\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  return wrapper;
}
#endif

void expectTheSolverdummyResults(const ExchangeCase& c, const std::string& one,
                                 const std::string& two, const std::string& label) {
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

void expectTheSolverdummyResults(const std::string& one, const std::string& two,
                                 const std::string& label) {
  const ExchangeCase c("bindings-" + label);
  expectTheSolverdummyResults(c, one, two, label);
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

#ifdef TETHER_PYTHON_DIR
TEST(LanguageBindings, PythonSolverdummyCouplesWithTheCxxAndCOnes) {
  for (const auto& [one, two, label] : {std::tuple{std::string("python"), cxxDummy, "python-cxx"},
                                        std::tuple{cxxDummy, std::string("python"), "cxx-python"},
                                        std::tuple{cDummy, std::string("python"), "c-python"}}) {
    const ExchangeCase c(std::string("bindings-") + label);
    const std::string python = pythonDummy(c);
    expectTheSolverdummyResults(c, one == "python" ? python : one, two == "python" ? python : two,
                                label);
  }
}

TEST(LanguageBindings, APythonErrorIsAnExceptionWithTheMessage) {
  const ExchangeCase c("bindings-python-error");
  const Finished missing = wait(
      start({pythonDummy(c), (c.dir / "missing.xml").string(), "SolverOne"}, c.log("missing")), 30);
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_THAT(missing.output, HasSubstr("solverdummy.py: " + (c.dir / "missing.xml").string() +
                                        ": cannot open the configuration file"));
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

TEST(LanguageBindings, CallsOutOfOrderNameTheFunctionAndTheFix) {
  const ExchangeCase c("bindings-c-misuse");
  const Finished early = wait(start({C_API_MISUSE, "before-create"}, c.log("early")), 30);
  EXPECT_EQ(early.exitCode, 1);
  EXPECT_THAT(early.output, HasSubstr("tetherc: tetherc_initialize: no participant: call "
                                      "tetherc_createParticipant before tetherc_initialize"));
  const Finished twice =
      wait(start({C_API_MISUSE, "finalize-twice", c.config.string()}, c.log("twice")), 30);
  EXPECT_EQ(twice.exitCode, 1);
  EXPECT_THAT(twice.output, HasSubstr("tetherc: tetherc_finalize: no participant: call "
                                      "tetherc_createParticipant before tetherc_finalize (or "
                                      "tetherc_finalize was called twice)"));
}

} // namespace
