#pragma once
// A fresh temporary directory holding a copy of a coupling configuration whose exchange
// directory lies inside it (optionally with its m2n element replaced), for the tests that run
// participants as separate processes. Removed again when the test ends.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace tether::testing {

inline std::string readTextFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string solverdummiesConfig =
    std::string(TETHER_SOURCE_DIR) + "/tutorials/solverdummies/precice-config.xml";

struct ExchangeCase {
  std::filesystem::path dir, config, exchange;
  /// `m2n`: e.g. "m2n:mpi" in place of the source's m2n:sockets; empty keeps it.
  ExchangeCase(const std::string& name, const std::string& source = solverdummiesConfig,
               const std::string& m2n = "") {
    dir = std::filesystem::temp_directory_path() /
          ("tether-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    exchange = dir / "exchange";
    std::string xml = readTextFile(source);
    if (!m2n.empty())
      xml = std::regex_replace(xml, std::regex("<m2n:sockets|<M2N"), "<" + m2n);
    xml = std::regex_replace(xml, std::regex("exchange-directory=\"[^\"]*\""),
                             "exchange-directory=\"" + exchange.string() + "\"");
    config = dir / "precice-config.xml";
    std::ofstream(config) << xml;
  }
  ~ExchangeCase() { std::filesystem::remove_all(dir); }
  ExchangeCase(const ExchangeCase&) = delete;
  ExchangeCase& operator=(const ExchangeCase&) = delete;
  std::string log(const std::string& name) const { return (dir / (name + ".log")).string(); }
};

} // namespace tether::testing
