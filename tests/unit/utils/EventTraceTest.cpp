// preCICE's profiling file format, as its tools parse it: a JSON header line, names declared
// before use, begin/end records with increasing times, "_GLOBAL" around everything.
#include "utils/EventTrace.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace {

TEST(EventTrace, WritesPreciceProfilingFileVersion2) {
  const auto dir = std::filesystem::temp_directory_path() / "tether-event-trace-test";
  std::filesystem::remove_all(dir);
  {
    tether::utils::EventTrace trace(dir.string(), "Fluid", 1, 2, "fundamental", 2);
    trace.begin("advance");
    trace.begin("m2n.send");
    trace.end("m2n.send");
    trace.end("advance");
    trace.begin("advance");
    trace.end("advance");
  }
  std::ifstream in(dir / "precice-profiling" / "Fluid-1-2.txt");
  ASSERT_TRUE(in.good());
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 12u);
  EXPECT_TRUE(std::regex_match(
      lines[0], std::regex(R"(\{"name":"Fluid","rank":1,"size":2,"unix_us":"\d+","tinit":"\d{4}-)"
                           R"(\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}","mode":"fundamental",)"
                           R"("compression":false,"file_version":2\})")))
      << lines[0];
  const std::vector<std::string> kinds = {
      "N0:_GLOBAL", "B0", "N1:advance", "B1", "N2:m2n.send", "B2", "E2", "E1", "B1", "E1", "E0"};
  long last = -1;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const std::string& line = lines[i + 1];
    if (kinds[i][0] == 'N') {
      EXPECT_EQ(line, kinds[i]);
      continue;
    }
    ASSERT_EQ(line.substr(0, kinds[i].size() + 1), kinds[i] + ":") << line;
    const long t = std::stol(line.substr(kinds[i].size() + 1));
    EXPECT_GE(t, last);
    last = t;
  }
  std::filesystem::remove_all(dir);
}

} // namespace
