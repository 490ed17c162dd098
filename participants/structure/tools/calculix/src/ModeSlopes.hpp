#pragma once
// Rotations of a mode shape from its displacements. CalculiX gives a shell's mode as
// displacements only (its shells are solids inside); the node-to-element mapping needs the
// rotations too. On each element the displacement field is interpolated with the element's own
// shape functions (S8R: 8-node serendipity, S4: bilinear), differentiated at the corners in the
// element's plane, and the rotation theta = (dw/dy, -dw/dx, (dv/dx - du/dy) / 2) in the local
// frame (so that u = theta x r for a small offset r) is averaged over the elements at a node.
#include <Eigen/Core>

#include "CalculixDeck.hpp"

namespace tether::calculix {

// `displacement`: 3 * mesh.nodes.size() values (corners and mid-side nodes). Returns 3 *
// mesh.cornerCount rotations in global axes.
Eigen::VectorXd rotationsFromDisplacements(const CalculixMesh& mesh,
                                           const Eigen::VectorXd& displacement);

} // namespace tether::calculix
