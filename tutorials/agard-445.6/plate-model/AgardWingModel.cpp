#include "AgardWingModel.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tether::structure {
namespace {

double interpolate(const std::vector<std::pair<double, double>>& table, double x) {
  if (x <= table.front().first)
    return table.front().second;
  if (x >= table.back().first)
    return table.back().second;
  const auto upper =
      std::lower_bound(table.begin(), table.end(), x,
                       [](const auto& entry, double value) { return entry.first < value; });
  const auto lower = upper - 1;
  const double f = (x - lower->first) / (upper->first - lower->first);
  return lower->second + f * (upper->second - lower->second);
}

} // namespace

std::vector<std::pair<double, double>> readHalfThicknessTable(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot open the airfoil table");
  std::vector<std::pair<double, double>> table;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos)
      line.erase(hash);
    std::istringstream fields(line);
    double x = 0, z = 0;
    if (!(fields >> x))
      continue;
    if (!(fields >> z))
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": expected two numbers 'x/c z/c'");
    if (!table.empty() && x <= table.back().first)
      throw std::runtime_error(path + ":" + std::to_string(number) + ": x/c must increase");
    table.emplace_back(x, z);
  }
  if (table.size() < 2)
    throw std::runtime_error(path + ": fewer than two points in the airfoil table");
  return table;
}

ShellModel agardWingModel(const AgardWingParameters& p) {
  if (p.chordwiseNodes < 2 || p.spanwiseNodes < 2)
    throw std::invalid_argument("AGARD wing model: at least 2 x 2 nodes");
  if (p.halfThickness.size() < 2)
    throw std::invalid_argument("AGARD wing model: no airfoil thickness table");
  const int nc = p.chordwiseNodes, ns = p.spanwiseNodes;
  ShellModel model;
  ShellSection section;
  section.membrane = section.bending = p.material;
  model.sections.push_back(section);
  std::vector<double> thickness;
  for (int j = 0; j < ns; ++j) {
    const double eta = double(j) / (ns - 1);
    const double chord = p.rootChord + eta * (p.tipChord - p.rootChord);
    const double leadingEdge = eta * p.tipLeadingEdgeX;
    for (int i = 0; i < nc; ++i) {
      const double xi = double(i) / (nc - 1);
      model.nodes.emplace_back(leadingEdge + xi * chord, eta * p.semiSpan, 0.0);
      model.nodeIds.push_back(static_cast<int>(model.nodes.size()));
      thickness.push_back(2.0 * chord * interpolate(p.halfThickness, xi));
    }
  }
  // Fibre axis along the mid-chord line, from the root's mid-chord to the tip's.
  const Eigen::Vector3d fibre =
      Eigen::Vector3d(p.tipLeadingEdgeX + 0.5 * p.tipChord - 0.5 * p.rootChord, p.semiSpan, 0)
          .normalized();
  auto node = [&](int i, int j) { return j * nc + i; };
  auto addElement = [&](std::vector<int> nodes) {
    ShellElementSpec element;
    element.id = static_cast<int>(model.elements.size()) + 1;
    for (int n : nodes)
      element.thickness.push_back(thickness[n]);
    element.nodes = std::move(nodes);
    element.materialDirection = fibre;
    model.elements.push_back(std::move(element));
  };
  for (int j = 0; j + 1 < ns; ++j)
    for (int i = 0; i + 1 < nc; ++i) {
      const int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      if (p.quadrilaterals) {
        addElement({a, b, c, d});
      } else {
        addElement({a, b, c});
        addElement({a, c, d});
      }
    }
  model.constrained.assign(model.nodes.size(), {false, false, false, false, false, false});
  for (int i = 0; i < nc; ++i) {
    const double xi = double(i) / (nc - 1);
    if (xi >= p.clampedFrom - 1e-12 && xi <= p.clampedTo + 1e-12)
      model.constrained[node(i, 0)] = {true, true, true, true, true, true};
  }
  return model;
}

} // namespace tether::structure
