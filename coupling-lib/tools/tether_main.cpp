// `tether` command line: validate configurations and print the configuration reference.
#include "RunCase.hpp"
#include "config/Configuration.hpp"

#include <tether/Error.hpp>
#include <tether/Version.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace {

int usage(std::ostream& out, int code) {
  out << "usage: tether <command> [arguments]\n\n"
         "commands:\n"
         "  validate FILE [PARTICIPANT]  check a preCICE v3 configuration against Tether's schema\n"
         "                               and semantic rules; exit 0 if valid, 1 if not\n"
         "  run CASE                     start the participants listed in CASE, prefix their "
         "output,\n"
         "                               stop all of them if one fails (see README, 'tether run')\n"
         "  doc                          print the configuration reference (Markdown), generated\n"
         "                               from the same XSD that validate uses\n"
         "  version                      print Tether's version\n";
  return code;
}

int validate(const std::vector<std::string>& args) {
  if (args.empty() || args.size() > 2) {
    std::cerr << "tether validate: expected FILE [PARTICIPANT]\n";
    return usage(std::cerr, 2);
  }
  const std::string participant = args.size() == 2 ? args[1] : std::string();
  const std::vector<tether::ConfigError> errors =
      tether::config::validateConfiguration(args[0], participant);
  if (errors.empty()) {
    for (const std::string& w : tether::config::parseConfiguration(args[0]).warnings)
      std::cerr << "warning: " << w << '\n';
    std::cout << args[0] << ": valid"
              << (participant.empty() ? "" : " for participant '" + participant + "'") << '\n';
    return 0;
  }
  for (const auto& e : errors)
    std::cerr << "error: " << e.what() << '\n';
  std::cerr << args[0] << ": " << errors.size() << (errors.size() == 1 ? " problem" : " problems")
            << '\n';
  return 1;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty())
    return usage(std::cerr, 2);
  const std::string command = args.front();
  args.erase(args.begin());
  try {
    if (command == "validate")
      return validate(args);
    if (command == "run") {
      if (args.size() != 1) {
        std::cerr << "tether run: expected CASE\n";
        return usage(std::cerr, 2);
      }
      return tether::tools::runCase(args[0]);
    }
    if (command == "doc") {
      std::cout << tether::config::configurationReference();
      return 0;
    }
    if (command == "version" || command == "--version") {
      std::cout << "tether " << TETHER_VERSION << '\n';
      return 0;
    }
    if (command == "help" || command == "--help" || command == "-h")
      return usage(std::cout, 0);
  } catch (const std::exception& e) {
    std::cerr << "tether " << command << ": " << e.what() << '\n';
    return 1;
  }
  std::cerr << "tether: unknown command '" << command << "'\n";
  return usage(std::cerr, 2);
}
