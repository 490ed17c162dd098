#include "CalculixDeck.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

namespace tether::calculix {

namespace {

constexpr double minimumThicknessFraction = 0.01;

std::string elementName(const structure::ShellElementSpec& e) {
  return "element " + std::to_string(e.id);
}

// The unit normal of the first element: the plate's plane (checkSupported holds every node to it).
Eigen::Vector3d plateNormal(const structure::ShellModel& model) {
  const std::vector<int>& n = model.elements.front().nodes;
  const Eigen::Vector3d& a = model.nodes[n[0]];
  return (model.nodes[n[1]] - a).cross(model.nodes[n[2]] - a).normalized();
}

void checkSupported(const structure::ShellModel& model) {
  if (model.elements.empty())
    throw std::invalid_argument("the model has no shell elements");
  // One *ORIENTATION in the plate's plane is written for all elements: a curved shell would get
  // wrong material axes, so refuse it.
  const Eigen::Vector3d normal = plateNormal(model);
  const Eigen::Vector3d& origin = model.nodes[model.elements.front().nodes[0]];
  double size = 0;
  for (const auto& p : model.nodes)
    size = std::max(size, (p - origin).norm());
  for (std::size_t n = 0; n < model.nodes.size(); ++n)
    if (std::abs((model.nodes[n] - origin).dot(normal)) > 1e-9 * size)
      throw std::invalid_argument(
          "grid " + std::to_string(model.nodeIds[n]) + " is out of the plane of element " +
          std::to_string(model.elements.front().id) + ": only flat plates are written to CalculiX");
  if (!model.pointMasses.empty())
    throw std::invalid_argument("point masses (CONM2) are not written to CalculiX yet; remove them "
                                "or use the native plate solver");
  const structure::ShellElementSpec& first = model.elements.front();
  for (const auto& e : model.elements) {
    if (e.nodes.size() != 4)
      throw std::invalid_argument(
          elementName(e) +
          " is a triangle: CalculiX expands S3 shells to wedges that lock in bending; write the "
          "plate with quadrilaterals (make-agard-plate --quads)");
    if (e.section != first.section)
      throw std::invalid_argument(elementName(e) + " has another PSHELL than element " +
                                  std::to_string(first.id) + ": one section is supported");
    if (!e.materialDirection)
      throw std::invalid_argument(elementName(e) +
                                  " gives its material axis as an angle (THETA); give a "
                                  "coordinate system (MCID) instead");
    if ((*e.materialDirection - *first.materialDirection).norm() > 1e-12)
      throw std::invalid_argument(elementName(e) + " has another material axis than element " +
                                  std::to_string(first.id) + ": one orientation is supported");
  }
  const structure::ShellSection& s = model.sections.at(first.section);
  if (!s.hasMembrane || !s.hasBending || std::abs(s.bendingInertiaFactor - 1.0) > 1e-12 ||
      s.nonStructuralMass != 0.0)
    throw std::invalid_argument("the PSHELL is not a plain homogeneous shell (MID1 = MID2, 12I/T^3 "
                                "= 1, no NSM), which is all this adapter writes");
  const auto& m = s.membrane;
  const auto& b = s.bending;
  if (m.e1 != b.e1 || m.e2 != b.e2 || m.nu12 != b.nu12 || m.g12 != b.g12)
    throw std::invalid_argument("the PSHELL's membrane and bending materials differ");
}

} // namespace

CalculixMesh calculixMesh(const structure::ShellModel& model, ShellElement element) {
  checkSupported(model);
  CalculixMesh mesh;
  mesh.element = element;
  mesh.nodes = model.nodes;
  mesh.cornerCount = static_cast<int>(model.nodes.size());
  std::map<std::pair<int, int>, int> midside;
  for (const auto& e : model.elements) {
    std::vector<int> nodes = e.nodes;
    if (element == ShellElement::S8R)
      for (int k = 0; k < 4; ++k) {
        const int a = e.nodes[k], b = e.nodes[(k + 1) % 4];
        const auto key = std::minmax(a, b);
        auto [it, added] = midside.try_emplace(key, static_cast<int>(mesh.nodes.size()));
        if (added)
          mesh.nodes.push_back(0.5 * (model.nodes[a] + model.nodes[b]));
        nodes.push_back(it->second);
      }
    mesh.elements.push_back(std::move(nodes));
  }
  return mesh;
}

void writeCalculixDeck(const structure::ShellModel& model, const CalculixMesh& mesh, int modes,
                       const std::string& path) {
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error(path + ": cannot write the CalculiX deck");
  char line[256];
  out << "** Written by Tether's calculix-modes (participants/structure/tools/calculix): modal "
         "analysis of a shell\n"
         "** model read from NASTRAN bulk data. SI units.\n*NODE, NSET=NALL\n";
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    std::snprintf(line, sizeof line, "%zu, %.15g, %.15g, %.15g\n", n + 1, mesh.nodes[n].x(),
                  mesh.nodes[n].y(), mesh.nodes[n].z());
    out << line;
  }
  out << "*ELEMENT, TYPE=" << (mesh.element == ShellElement::S8R ? "S8R" : "S4")
      << ", ELSET=EALL\n";
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    out << model.elements[e].id;
    for (int n : mesh.elements[e])
      out << ", " << n + 1;
    out << '\n';
  }

  // Thickness per node: the corner thicknesses of the elements around it, averaged (the AGARD
  // plate's are a function of position, so they agree); a mid-side node takes its edge's mean.
  std::vector<double> thickness(mesh.nodes.size(), 0.0), count(mesh.nodes.size(), 0.0);
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    for (int k = 0; k < 4; ++k) {
      const double t = model.elements[e].thickness[k];
      thickness[mesh.elements[e][k]] += t;
      count[mesh.elements[e][k]] += 1;
      if (mesh.element == ShellElement::S8R) {
        const double next = model.elements[e].thickness[(k + 1) % 4];
        thickness[mesh.elements[e][4 + k]] += 0.5 * (t + next);
        count[mesh.elements[e][4 + k]] += 1;
      }
    }
  // CalculiX refuses a zero nodal thickness, which the plate has at its sharp leading and
  // trailing edges: those nodes get 1 % of the largest thickness. On the 12 x 20 AGARD plate that
  // thickens the two rows of edge elements by ~0.5 % of the largest thickness, about 0.1 % of the
  // plate's mass (an estimate); the comparison with the native solver includes it.
  double largest = 0;
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    largest = std::max(largest, thickness[n] / count[n]);
  out << "*NODAL THICKNESS\n";
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    std::snprintf(line, sizeof line, "%zu, %.15g\n", n + 1,
                  std::max(thickness[n] / count[n], minimumThicknessFraction * largest));
    out << line;
  }

  // Orthotropic material. The plate (Kirchhoff) has no transverse properties; CalculiX's
  // expanded solid needs them: E3 = E2, nu13 = nu12, nu23 = nu12, G13 = G23 = G12 — stiff enough
  // in transverse shear that a thin plate's modes do not feel them (README, CalculiX adapter).
  const structure::ShellMaterial& m = model.sections.at(model.elements.front().section).membrane;
  out << "*MATERIAL, NAME=SHELLMATERIAL\n*ELASTIC, TYPE=ENGINEERING CONSTANTS\n";
  std::snprintf(line, sizeof line,
                "%.15g, %.15g, %.15g, %.15g, %.15g, %.15g, %.15g, %.15g\n%.15g\n", m.e1, m.e2, m.e2,
                m.nu12, m.nu12, m.nu12, m.g12, m.g12, m.g12);
  out << line << "*DENSITY\n";
  std::snprintf(line, sizeof line, "%.15g\n", m.density);
  out << line;
  // Material 1 axis: the bulk data's direction projected onto the plate's plane (as NASTRAN's
  // MCID); the 2 axis completes it in that plane.
  const Eigen::Vector3d normal = plateNormal(model);
  const Eigen::Vector3d d = *model.elements.front().materialDirection;
  const Eigen::Vector3d axis1 = (d - d.dot(normal) * normal).normalized();
  const Eigen::Vector3d axis2 = normal.cross(axis1);
  std::snprintf(line, sizeof line,
                "*ORIENTATION, NAME=MATERIALAXES\n%.15g, %.15g, %.15g, %.15g, "
                "%.15g, %.15g\n",
                axis1.x(), axis1.y(), axis1.z(), axis2.x(), axis2.y(), axis2.z());
  out << line;
  out << "*SHELL SECTION, ELSET=EALL, MATERIAL=SHELLMATERIAL, ORIENTATION=MATERIALAXES, "
         "NODAL THICKNESS\n1.\n";

  out << "*BOUNDARY\n";
  for (std::size_t n = 0; n < model.constrained.size(); ++n)
    for (int dof = 0; dof < 6; ++dof)
      if (model.constrained[n][dof])
        out << n + 1 << ", " << dof + 1 << ", " << dof + 1 << '\n';
  // Mid-side nodes on a fully clamped edge are clamped too (they lie on the root line).
  if (mesh.element == ShellElement::S8R)
    for (std::size_t e = 0; e < mesh.elements.size(); ++e)
      for (int k = 0; k < 4; ++k) {
        const int a0 = mesh.elements[e][k], b0 = mesh.elements[e][(k + 1) % 4];
        for (int dof = 0; dof < 6; ++dof)
          if (model.constrained[a0][dof] && model.constrained[b0][dof])
            out << mesh.elements[e][4 + k] + 1 << ", " << dof + 1 << ", " << dof + 1 << '\n';
      }
  out << "*STEP\n*FREQUENCY\n" << modes << "\n*NODE FILE, OUTPUT=2D\nU\n*END STEP\n";
  if (!out)
    throw std::runtime_error(path + ": writing the CalculiX deck failed");
}

} // namespace tether::calculix
