// The coupling.* keys the three structure programs share (src/coupling-keys/CouplingSettings).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "InputFile.hpp"
#include "coupling-keys/CouplingSettings.hpp"

namespace tether::structure {
namespace {

std::map<std::string, std::string> keysWith(CouplingKeyOptions options) {
  std::map<std::string, std::string> keys{{"other.key", "1"}};
  addCouplingKeys(keys, options);
  return keys;
}

std::string write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tether-coupling-settings-test-" +
                    std::to_string(::getpid())); // one per test process (ctest -j)
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

CouplingSettings read(const std::string& text, CouplingKeyOptions options) {
  const participant::InputFile in(write("case.in", text), keysWith(options));
  return readCouplingKeys(in, options);
}

std::string errorOf(const std::string& text, CouplingKeyOptions options) {
  try {
    read(text, options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CouplingSettings, DefaultsAreStandaloneWithTheUsualNames) {
  const CouplingSettings s = read("other.key = 2\n", {});
  EXPECT_FALSE(s.enabled());
  EXPECT_EQ(s.participant, "Structure");
  EXPECT_EQ(s.mesh, "Structure-Mesh");
  EXPECT_EQ(s.rotation, "Rotation");
  EXPECT_EQ(s.moment, "Moment");
  EXPECT_FALSE(read("coupling.config = none\n", {}).enabled());
}

TEST(CouplingSettings, ConfigIsRelativeToTheInputFile) {
  const CouplingSettings s = read("coupling.config = precice-config.xml\n", {});
  ASSERT_TRUE(s.enabled());
  EXPECT_EQ(std::filesystem::path(s.configuration).filename(), "precice-config.xml");
  EXPECT_EQ(std::filesystem::path(s.configuration)
                .parent_path()
                .filename()
                .string()
                .rfind("tether-coupling-settings-test", 0),
            0u);
}

TEST(CouplingSettings, RotationsOffOnlyWhereTheProgramAllowsIt) {
  const CouplingSettings s =
      read("coupling.rotation = none\ncoupling.moment = none\n", {.rotationMayBeNone = true});
  EXPECT_TRUE(s.rotation.empty());
  EXPECT_TRUE(s.moment.empty());
  const std::string e = errorOf("other.key = 3\ncoupling.moment = none\n", {});
  EXPECT_NE(e.find("case.in:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("coupling.moment"), std::string::npos) << e;
}

TEST(CouplingSettings, SpanOnlyWhereDeclaredAndPositive) {
  EXPECT_DOUBLE_EQ(read("coupling.span = 0.25\n", {.span = true}).span, 0.25);
  EXPECT_NE(errorOf("coupling.span = 0\n", {.span = true}).find("must be positive"),
            std::string::npos);
  EXPECT_NE(errorOf("coupling.span = 2\n", {}).find("coupling.span"), std::string::npos)
      << "an unknown key for a program without a span";
}

} // namespace
} // namespace tether::structure
