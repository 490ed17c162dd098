#include "mesh/DualMesh.hpp"
#include "BoxMeshes.hpp"

#include <gtest/gtest.h>

#include <numeric>

using flow::DualMesh;
using flow::testing::BoxCells;

namespace {
double total(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0);
}
} // namespace

TEST(DualMesh, TwoDimensionalDualCellsCloseAndTileTheDomain) {
  for (bool triangles : {false, true}) {
    flow::VolumeMesh mesh = flow::testing::rectangle(7, 5, 2.0, 1.0, triangles);
    flow::testing::jiggle(mesh, 0.05, {2.0, 1.0, 0.0});
    const DualMesh dual(mesh);
    EXPECT_LT(dual.closureError(), 1e-14) << (triangles ? "triangles" : "quads");
    EXPECT_NEAR(total(dual.volumes()), 2.0, 1e-13);
    EXPECT_EQ(dual.edges().size(), triangles ? 7u * 6 + 8 * 5 + 7 * 5 : 7u * 6 + 8 * 5);
  }
}

TEST(DualMesh, ThreeDimensionalDualCellsCloseForEveryCellType) {
  for (BoxCells cells :
       {BoxCells::Hexahedra, BoxCells::Prisms, BoxCells::Tetrahedra, BoxCells::Pyramids}) {
    flow::VolumeMesh mesh = flow::testing::box(4, cells);
    flow::testing::jiggle(mesh, 0.03, {1.0, 1.0, 1.0});
    const DualMesh dual(mesh);
    EXPECT_LT(dual.closureError(), 1e-13) << static_cast<int>(cells);
    EXPECT_NEAR(total(dual.volumes()), 1.0, 1e-12) << static_cast<int>(cells);
  }
}

TEST(DualMesh, BoundaryNormalsPointOutOfTheDomain) {
  const DualMesh dual(flow::testing::rectangle(4, 4, 1.0, 1.0, true));
  for (const auto& b : dual.boundary()) {
    const auto& x = dual.nodes()[b.node];
    const double outward = (x[0] - 0.5) * b.normal[0] + (x[1] - 0.5) * b.normal[1];
    EXPECT_GT(outward, 0.0);
  }
}

TEST(DualMesh, RestoredMetricsAreTheBitsOfRecomputedOnes) {
  flow::VolumeMesh mesh = flow::testing::box(3, BoxCells::Prisms);
  flow::testing::jiggle(mesh, 0.03, {1.0, 1.0, 1.0});
  DualMesh dual(mesh);
  const DualMesh::Metrics saved = dual.metrics();
  std::vector<flow::Vec3> moved = saved.nodes;
  for (auto& x : moved)
    x[2] += 0.01 * x[0] * x[1];
  dual.update(moved);
  ASSERT_NE(dual.volumes(), saved.volumes); // the move changed the metrics
  dual.restore(saved);
  DualMesh recomputed(mesh);
  recomputed.update(saved.nodes);
  EXPECT_EQ(dual.nodes(), recomputed.nodes());
  EXPECT_EQ(dual.volumes(), recomputed.volumes());
  for (std::size_t k = 0; k < dual.edges().size(); ++k)
    EXPECT_EQ(dual.edges()[k].normal, recomputed.edges()[k].normal) << "edge " << k;
  for (std::size_t k = 0; k < dual.boundary().size(); ++k)
    EXPECT_EQ(dual.boundary()[k].normal, recomputed.boundary()[k].normal) << "boundary " << k;
  DualMesh other(flow::testing::box(2, BoxCells::Prisms));
  EXPECT_THROW(other.restore(saved), std::runtime_error);
}
