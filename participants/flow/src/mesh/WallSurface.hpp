#pragma once
// The wall of a volume mesh as a surface of its own — the flow solver's coupling mesh: the
// nodes of the boundary faces on the given markers (numbered locally, in ascending mesh-node
// order) and their connectivity, edges in 2D, triangles in 3D (quads split along 0-2).
#include "comm/Halo.hpp"
#include "mesh/VolumeMesh.hpp"

#include <array>
#include <string>
#include <vector>

namespace flow {

struct WallSurface {
  std::vector<int> nodes;                    // mesh node of each surface vertex
  std::vector<std::array<int, 2>> edges;     // 2D, surface vertex indices
  std::vector<std::array<int, 3>> triangles; // 3D, surface vertex indices
};

/// Throws std::runtime_error naming the marker if one of `markers` is not in the mesh.
WallSurface extractWallSurface(const VolumeMesh& mesh, const std::vector<std::string>& markers);

/// The part of a wall this rank owns: its owned nodes and the edges/triangles all of whose
/// vertices it owns (elements across a partition boundary belong to no rank's part). On one
/// rank, the wall itself.
WallSurface ownedPart(const WallSurface& wall, const Halo& halo);

} // namespace flow
