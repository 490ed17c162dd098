#pragma once
// The AGARD 445.6 weakened wing as a flat plate of varying thickness (thesis §5.2.2): a
// structured grid of nodes equally spaced chordwise and spanwise over the planform, thickness
// = local chord x 2 x the NACA 65A004 half-thickness, fibre axis along the mid-chord sweep line,
// root clamped. Frame and data: tutorials/agard-445.6/data/README.md (Yates frame:
// x streamwise aft from the root leading edge, y spanwise, z up; SI units).
#include <utility>
#include <vector>

#include "plate/ShellModel.hpp"

namespace tether::structure {

struct AgardWingParameters {
  int chordwiseNodes = 12; // the thesis' model: 12 x 20 = 240 nodes
  int spanwiseNodes = 20;
  bool quadrilaterals = false; // false: each cell split into two triangles (the thesis' CTRIA3)
  double rootChord = 0.5587;   // m, NASA TM-100492 Fig. 1
  double tipChord = 0.3682;
  double semiSpan = 0.762;
  double tipLeadingEdgeX = 0.8094;
  // Orthotropic mahogany; the default is the Code_Aster/MBDyn set (Romanelli), the one complete
  // published set (the thesis' Spain et al. density is a misprint).
  ShellMaterial material{3.151e9, 0.4162e9, 0.31, 0.4392e9, 381.98};
  std::vector<std::pair<double, double>> halfThickness; // (x/c, z/c) of NACA 65A004, required
  // Root nodes clamped where from <= x/c <= to. The Yates modes move at the root's first and last
  // ~10 % of chord (the model was not clamped there), so a partial clamp is offered; default: all.
  double clampedFrom = 0.0;
  double clampedTo = 1.0;
};

ShellModel agardWingModel(const AgardWingParameters& parameters);

// Reads a two-column airfoil table "x/c z/c" ('#' comments), as in participants/flow/data/airfoils.
std::vector<std::pair<double, double>> readHalfThicknessTable(const std::string& path);

} // namespace tether::structure
