#pragma once
// A shell model (participants/structure, read from NASTRAN bulk data) as a CalculiX input deck
// for a modal analysis (*FREQUENCY). Quadrilaterals become S8R (mid-side nodes added, the
// quadratic element that neither locks nor needs many elements) or S4; CalculiX expands shells
// to solids internally, and its S3 triangle becomes a wedge that locks in bending, so triangles
// are refused (write the plate with quadrilaterals: make-agard-plate --quads).
#include <array>
#include <string>
#include <vector>

#include "plate/ShellModel.hpp"

namespace tether::calculix {

enum class ShellElement { S8R, S4 };

struct CalculixMesh {
  ShellElement element = ShellElement::S8R;
  // CalculiX node ids are 1-based: node n of the model is id n + 1; mid-side nodes follow.
  std::vector<Eigen::Vector3d> nodes;     // all nodes, corners first
  std::vector<std::vector<int>> elements; // 0-based indices into nodes, CalculiX order
  int cornerCount = 0;                    // = model nodes
};

// Builds the mesh (adds mid-side nodes for S8R, shared between neighbouring elements).
// Throws std::invalid_argument naming the element and the fix for what CalculiX cannot take here
// (triangles, point masses, non-structural mass, a scaled bending stiffness, mixed materials).
CalculixMesh calculixMesh(const structure::ShellModel& model, ShellElement element);

// Writes the deck: nodes, elements, nodal thicknesses, the orthotropic material with its
// orientation, the constraints, *FREQUENCY for `modes` modes and the displacements on the shell
// nodes (OUTPUT=2D: on the mid-surface, not on the expanded solid's nodes).
void writeCalculixDeck(const structure::ShellModel& model, const CalculixMesh& mesh, int modes,
                       const std::string& path);

} // namespace tether::calculix
