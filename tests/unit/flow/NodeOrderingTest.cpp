// Reverse Cuthill-McKee renumbering of the flow mesh (mesh/NodeOrdering.hpp): a permutation that
// brings a scrambled mesh's bandwidth back to that of a structured numbering, and a renumbered
// mesh that is the same mesh (same dual volumes node by node, same boundary faces and markers).
#include "mesh/NodeOrdering.hpp"

#include "BoxMeshes.hpp"
#include "mesh/DualMesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace {

using flow::testing::BoxCells;

std::vector<int> randomPermutation(int n, unsigned seed) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  std::shuffle(p.begin(), p.end(), std::mt19937(seed));
  return p;
}

bool isPermutation(std::vector<int> p) {
  std::sort(p.begin(), p.end());
  for (int i = 0; i < static_cast<int>(p.size()); ++i)
    if (p[i] != i)
      return false;
  return true;
}

TEST(NodeOrdering, ReverseCuthillMcKeeUndoesAScrambledNumbering) {
  for (BoxCells cells : {BoxCells::Hexahedra, BoxCells::Tetrahedra}) {
    const flow::VolumeMesh structured = flow::testing::box(8, cells);
    const int n = structured.nodeCountTotal();
    const flow::VolumeMesh scrambled = flow::renumberNodes(structured, randomPermutation(n, 11));
    const std::vector<int> rcm = flow::reverseCuthillMcKee(scrambled);
    ASSERT_TRUE(isPermutation(rcm));
    const flow::VolumeMesh ordered = flow::renumberNodes(scrambled, rcm);
    const int before = flow::nodeBandwidth(scrambled), after = flow::nodeBandwidth(ordered),
              reference = flow::nodeBandwidth(structured);
    std::printf("cells %d: bandwidth structured %d, scrambled %d, RCM %d\n",
                static_cast<int>(cells), reference, before, after);
    EXPECT_GT(before, n / 2);    // the scramble did scramble
    EXPECT_LE(after, reference); // measured: 65 against 81 (hexahedra), 82 against 91
  }
}

TEST(NodeOrdering, RenumberedMeshIsTheSameMesh) {
  flow::VolumeMesh mesh = flow::testing::box(4, BoxCells::Prisms);
  flow::testing::jiggle(mesh, 0.03, {1.0, 1.0, 1.0});
  const std::vector<int> newIndex = randomPermutation(mesh.nodeCountTotal(), 5);
  const flow::VolumeMesh renumbered = flow::renumberNodes(mesh, newIndex);
  ASSERT_EQ(renumbered.nodeCountTotal(), mesh.nodeCountTotal());
  ASSERT_EQ(renumbered.cellCount(), mesh.cellCount());
  ASSERT_EQ(renumbered.faceCount(), mesh.faceCount());
  EXPECT_EQ(renumbered.markerNames, mesh.markerNames);
  const flow::DualMesh a(mesh), b(renumbered);
  EXPECT_EQ(a.edges().size(), b.edges().size());
  for (int i = 0; i < mesh.nodeCountTotal(); ++i) {
    EXPECT_EQ(renumbered.nodes[newIndex[i]], mesh.nodes[i]);
    EXPECT_NEAR(b.volumes()[newIndex[i]], a.volumes()[i], 1e-14) << "node " << i;
  }
  // Each marker keeps its number of faces, and the cells are sorted by their lowest node.
  for (int m = 0; m < static_cast<int>(mesh.markerNames.size()); ++m)
    EXPECT_EQ(std::count(renumbered.faceMarkers.begin(), renumbered.faceMarkers.end(), m),
              std::count(mesh.faceMarkers.begin(), mesh.faceMarkers.end(), m));
  int previous = -1;
  for (int c = 0; c < renumbered.cellCount(); ++c) {
    const auto first = renumbered.cellNodes.begin() + renumbered.cellOffsets[c],
               last = renumbered.cellNodes.begin() + renumbered.cellOffsets[c + 1];
    const int lowest = *std::min_element(first, last);
    EXPECT_GE(lowest, previous);
    previous = lowest;
  }
}

TEST(NodeOrdering, EveryComponentIsNumbered) {
  // Two boxes side by side without a shared node: two components of the node graph.
  flow::VolumeMesh mesh = flow::testing::box(2, BoxCells::Tetrahedra);
  const flow::VolumeMesh other = flow::testing::box(2, BoxCells::Hexahedra);
  const int offset = mesh.nodeCountTotal();
  for (auto x : other.nodes)
    mesh.nodes.push_back({x[0] + 5.0, x[1], x[2]});
  for (int c = 0; c < other.cellCount(); ++c) {
    std::vector<int> ids(other.cellNodes.begin() + other.cellOffsets[c],
                         other.cellNodes.begin() + other.cellOffsets[c + 1]);
    for (int& id : ids)
      id += offset;
    mesh.addCell(other.cellTypes[c], ids.data());
  }
  EXPECT_TRUE(isPermutation(flow::reverseCuthillMcKee(mesh)));
}

} // namespace
