#include "CalculixResults.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tether::calculix {

std::vector<double> readFrequencies(const std::string& datPath) {
  std::ifstream in(datPath);
  if (!in)
    throw std::runtime_error(datPath + ": cannot open CalculiX's .dat file (did ccx run?)");
  std::string line;
  std::vector<double> frequencies;
  bool inTable = false;
  while (std::getline(in, line)) {
    if (line.find("E I G E N V A L U E   O U T P U T") != std::string::npos) {
      inTable = true;
      frequencies.clear(); // a later step's table replaces an earlier one
      continue;
    }
    if (!inTable)
      continue;
    std::istringstream fields(line);
    int mode = 0;
    double eigenvalue = 0, radians = 0, cycles = 0;
    if (fields >> mode >> eigenvalue >> radians >> cycles) {
      frequencies.push_back(cycles);
    } else if (!frequencies.empty()) {
      inTable = false; // the blank line after the rows
    }
  }
  if (frequencies.empty())
    throw std::runtime_error(datPath + ": no eigenvalue table (was the step a *FREQUENCY step?)");
  return frequencies;
}

std::vector<Eigen::VectorXd> readModeShapes(const std::string& frdPath, int nodeCount) {
  std::ifstream in(frdPath);
  if (!in)
    throw std::runtime_error(frdPath + ": cannot open CalculiX's .frd file (did ccx run?)");
  std::vector<Eigen::VectorXd> modes;
  std::string line;
  int lineNumber = 0;
  bool inDisplacements = false;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (line.rfind(" -4  DISP", 0) == 0) {
      modes.emplace_back(Eigen::VectorXd::Zero(3 * nodeCount));
      inDisplacements = true;
    } else if (line.rfind(" -3", 0) == 0) {
      inDisplacements = false;
    } else if (inDisplacements && line.rfind(" -1", 0) == 0) {
      // Fixed format: " -1", the node id in 10 columns, then 12 columns per value.
      if (line.size() < 13 + 3 * 12)
        throw std::runtime_error(frdPath + ":" + std::to_string(lineNumber) +
                                 ": a displacement line shorter than node id + 3 values");
      const int node = std::stoi(line.substr(3, 10));
      if (node < 1 || node > nodeCount)
        continue; // a node of CalculiX's expanded solid
      for (int c = 0; c < 3; ++c)
        modes.back()(3 * (node - 1) + c) = std::stod(line.substr(13 + 12 * c, 12));
    }
  }
  if (modes.empty())
    throw std::runtime_error(frdPath + ": no DISP block (was *NODE FILE U requested?)");
  return modes;
}

} // namespace tether::calculix
