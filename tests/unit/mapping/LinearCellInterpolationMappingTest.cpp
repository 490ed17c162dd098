// Invariants of mapping:linear-cell-interpolation: linear fields are reproduced inside the cells
// (triangles in 2D, tetrahedra in 3D) to round-off, the conservative mapping is the exact
// transpose (sums and virtual work preserved), and vertices outside every cell take the nearest
// point of the mesh (edges in 2D, the nearest vertex of a mesh of bare tetrahedra), counted.
#include "mapping/LinearCellInterpolationMapping.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

using ::testing::HasSubstr;
using tether::config::MappingConstraint;
using tether::mapping::LinearCellInterpolationMapping;
using tether::mesh::Mesh;

namespace {

// [0,2]x[0,1] with n x m squares, each split into two triangles; vertices slightly displaced
// so no cell is axis-aligned.
Mesh triangles(int n, int m) {
  Mesh mesh("Triangles", 2);
  std::vector<double> x;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) {
      const double u = 2.0 * i / n, v = 1.0 * j / m;
      const bool inner = i > 0 && i < n && j > 0 && j < m;
      x.insert(x.end(), {u + (inner ? 0.1 / n * std::sin(7.0 * v) : 0.0),
                         v + (inner ? 0.1 / m * std::cos(5.0 * u) : 0.0)});
    }
  mesh.addVertices(x);
  std::vector<int> cells;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      cells.insert(cells.end(), {a, b, c, a, c, d});
    }
  mesh.addTriangles(cells);
  return mesh;
}

// The unit cube of n^3 small cubes, each split into six tetrahedra around its main diagonal.
Mesh tetrahedra(int n) {
  Mesh mesh("Tetrahedra", 3);
  std::vector<double> x;
  const auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        x.insert(x.end(), {double(i) / n, double(j) / n, double(k) / n});
  mesh.addVertices(x);
  std::vector<int> cells;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int v0 = id(i, j, k), v7 = id(i + 1, j + 1, k + 1);
        const int path[6][2] = {
            {id(i + 1, j, k), id(i + 1, j + 1, k)}, {id(i + 1, j, k), id(i + 1, j, k + 1)},
            {id(i, j + 1, k), id(i + 1, j + 1, k)}, {id(i, j + 1, k), id(i, j + 1, k + 1)},
            {id(i, j, k + 1), id(i + 1, j, k + 1)}, {id(i, j, k + 1), id(i, j + 1, k + 1)}};
        for (const auto& p : path)
          cells.insert(cells.end(), {v0, p[0], p[1], v7});
      }
  mesh.addTetrahedra(cells);
  return mesh;
}

Mesh randomPoints(int dimensions, int count, double lo, double hi, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Mesh mesh("Points", dimensions);
  std::vector<double> x(static_cast<std::size_t>(count) * dimensions);
  for (double& c : x)
    c = u(random);
  if (dimensions == 2)
    for (int i = 0; i < count; ++i)
      x[2 * i] *= 2.0; // the triangles span [0,2] in x
  mesh.addVertices(x);
  return mesh;
}

// Two components of a linear field.
std::vector<double> linearField(const Mesh& mesh) {
  std::vector<double> f;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const auto x = mesh.vertex(v);
    const double z = mesh.dimensions() == 3 ? x[2] : 0.0;
    f.push_back(1.0 + 2.0 * x[0] - 3.0 * x[1] + 0.5 * z);
    f.push_back(-4.0 + 0.25 * x[0] + x[1] - 2.0 * z);
  }
  return f;
}

double largestDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

} // namespace

TEST(LinearCellInterpolation, ReproducesLinearFieldsInsideTriangles) {
  const Mesh cells = triangles(12, 7);
  const Mesh points = randomPoints(2, 400, 0.0, 1.0, 1);
  LinearCellInterpolationMapping m(MappingConstraint::Consistent, "test");
  m.computeMapping(cells, points);
  EXPECT_EQ(m.fallbackCount(), 0);
  EXPECT_EQ(m.report(), "");
  std::vector<double> out(points.vertexCount() * 2);
  m.map(linearField(cells), out, 2);
  EXPECT_LT(largestDifference(out, linearField(points)), 1e-13);
}

TEST(LinearCellInterpolation, ReproducesLinearFieldsInsideTetrahedra) {
  const Mesh cells = tetrahedra(5);
  Mesh points = randomPoints(3, 500, 0.0, 1.0, 2);
  points.addVertices(cells.coordinates()); // the cells' own corners, on shared faces and edges
  LinearCellInterpolationMapping m(MappingConstraint::Consistent, "test");
  m.computeMapping(cells, points);
  EXPECT_EQ(m.fallbackCount(), 0);
  std::vector<double> out(points.vertexCount() * 2);
  m.map(linearField(cells), out, 2);
  EXPECT_LT(largestDifference(out, linearField(points)), 1e-13);
}

TEST(LinearCellInterpolation, ConservativeIsTheTransposeOfConsistent) {
  const Mesh cells = tetrahedra(4);
  const Mesh points = randomPoints(3, 300, 0.0, 1.0, 3);
  LinearCellInterpolationMapping consistent(MappingConstraint::Consistent, "test");
  LinearCellInterpolationMapping conservative(MappingConstraint::Conservative, "test");
  consistent.computeMapping(cells, points);
  conservative.computeMapping(points, cells);
  std::vector<double> loads(points.vertexCount());
  std::mt19937 random(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& f : loads)
    f = u(random);
  std::vector<double> onCells(cells.vertexCount()), field(cells.vertexCount()),
      onPoints(points.vertexCount());
  conservative.map(loads, onCells, 1);
  for (std::size_t i = 0; i < field.size(); ++i)
    field[i] = u(random);
  consistent.map(field, onPoints, 1);
  const double total = std::accumulate(loads.begin(), loads.end(), 0.0);
  EXPECT_NEAR(std::accumulate(onCells.begin(), onCells.end(), 0.0), total, 1e-13);
  // Virtual work: the loads do the same work on the field wherever they are.
  EXPECT_NEAR(std::inner_product(onCells.begin(), onCells.end(), field.begin(), 0.0),
              std::inner_product(loads.begin(), loads.end(), onPoints.begin(), 0.0), 1e-12);
}

TEST(LinearCellInterpolation, OutsidePointsTakeTheNearestBoundaryPointAndAreReported) {
  const Mesh cells = triangles(4, 2);
  Mesh outside("Outside", 2);
  const double x[] = {-0.5, 0.5, 1.0, 1.25, 2.5, -1.0}; // left of, above, beyond a corner
  outside.addVertices(x);
  LinearCellInterpolationMapping m(MappingConstraint::Consistent, "mapping:test");
  m.computeMapping(cells, outside);
  EXPECT_EQ(m.fallbackCount(), 3);
  EXPECT_THAT(m.report(), HasSubstr("mapping:test: 3 vertices lie in no cell"));
  EXPECT_THAT(m.report(), HasSubstr("largest distance 1.1180"));
  // Linear along the boundary edges: the field at the foot points (0, 0.5), (1, 1), (2, 0).
  Mesh feet("Feet", 2);
  const double f[] = {0.0, 0.5, 1.0, 1.0, 2.0, 0.0};
  feet.addVertices(f);
  std::vector<double> out(6);
  m.map(linearField(cells), out, 2);
  EXPECT_LT(largestDifference(out, linearField(feet)), 1e-14);
}

TEST(LinearCellInterpolation, BareTetrahedraFallBackToTheNearestVertex) {
  const Mesh cells = tetrahedra(2);
  Mesh outside("Outside", 3);
  const double x[] = {1.2, 0.55, -0.3};
  outside.addVertices(x);
  LinearCellInterpolationMapping m(MappingConstraint::Consistent, "test");
  m.computeMapping(cells, outside);
  EXPECT_EQ(m.fallbackCount(), 1);
  std::vector<double> field(cells.vertexCount(), 0.0);
  field[2 + 3 * 1] = 7.0; // the vertex (1, 0.5, 0)
  std::vector<double> out(1);
  m.map(field, out, 1);
  EXPECT_EQ(out[0], 7.0);
}
