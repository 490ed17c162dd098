// "Nothing silently ignored", checked against the schema itself: every attribute the XSD
// declares is read by the configuration reader (its name appears as a string literal in
// coupling-lib/src/config/), so it is either honoured or refused there with a file:line error.
// A new XSD attribute that no code reads fails this test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SchemaWalk, EveryDeclaredAttributeIsReadByTheConfigurationReader) {
  const fs::path root(TETHER_SOURCE_DIR);
  std::string reader;
  for (const auto& entry : fs::directory_iterator(root / "coupling-lib" / "src" / "config"))
    if (entry.path().extension() == ".cpp")
      reader += slurp(entry.path());
  std::set<std::string> attributes;
  static const std::regex declaration(R"re(<xs:attribute name="([^"]+)")re");
  for (const auto& entry : fs::directory_iterator(root / "precice-config-schema")) {
    if (entry.path().extension() != ".xsd")
      continue;
    const std::string xsd = slurp(entry.path());
    for (auto it = std::sregex_iterator(xsd.begin(), xsd.end(), declaration);
         it != std::sregex_iterator(); ++it)
      attributes.insert((*it)[1]);
  }
  EXPECT_GT(attributes.size(), 60u);
  for (const std::string& a : attributes)
    EXPECT_NE(reader.find("\"" + a + "\""), std::string::npos)
        << "attribute '" << a << "' is declared in the schema but no configuration code reads it";
}

} // namespace
