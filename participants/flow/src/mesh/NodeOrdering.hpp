#pragma once
// Node graph of a volume mesh and a bandwidth-reducing renumbering of its nodes.
//
// Why renumber: mesh generators number volume nodes in the order they were inserted, so a node's
// neighbours can be anywhere in memory. The edge loops of the residual and the Jacobian, the
// sparse matrix products and ILU(0) then miss the cache on nearly every access, and the cost per
// node grows with the mesh (on the 96k-node AGARD mesh a residual cost 13 times the 17k-node one).
// Reverse Cuthill-McKee (Cuthill & McKee 1969; reversed: George 1971) puts neighbours close.
#include <vector>

#include "mesh/VolumeMesh.hpp"

namespace flow {

/// Node adjacency (CSR, sorted, no self loops) from the cells' edges.
void nodeGraph(const VolumeMesh& mesh, std::vector<int>& offsets, std::vector<int>& adjacency);

/// Reverse Cuthill-McKee numbering: newIndex[old node]. Each connected component starts from a
/// pseudo-peripheral node (George & Liu 1979: repeated breadth-first search from the farthest
/// node of least degree); neighbours are visited in order of increasing degree.
std::vector<int> reverseCuthillMcKee(const VolumeMesh& mesh);

/// The mesh with its nodes renumbered (newIndex[old]), and its cells and boundary faces sorted by
/// their lowest new node index, so that loops over cells and the edges built from them also walk
/// through memory in order. Geometry, cell types, node order within a cell and markers unchanged.
VolumeMesh renumberNodes(const VolumeMesh& mesh, const std::vector<int>& newIndex);

/// Largest |i - j| over the mesh's edges (the bandwidth of the node graph).
int nodeBandwidth(const VolumeMesh& mesh);

} // namespace flow
