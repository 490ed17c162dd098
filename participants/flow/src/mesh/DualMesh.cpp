#include "mesh/DualMesh.hpp"

#include "mesh/CellTopology.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace flow {
namespace {

Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 operator*(double s, const Vec3& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
void addTo(Vec3& a, const Vec3& b) {
  a[0] += b[0];
  a[1] += b[1];
  a[2] += b[2];
}
std::uint64_t pairKey(std::uint64_t a, std::uint64_t b) {
  return (a << 32) | b;
}
// Shoelace area of a 2D polygon given by node ids.
double signedArea(const std::vector<Vec3>& x, const int* ids, int count) {
  double twice = 0.0;
  for (int k = 0; k < count; ++k) {
    const Vec3& p = x[ids[k]];
    const Vec3& q = x[ids[(k + 1) % count]];
    twice += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * twice;
}

} // namespace

DualMesh::DualMesh(const VolumeMesh& mesh, Halo halo)
    : dimension_(mesh.dimension), halo_(std::move(halo)), markerNames_(mesh.markerNames) {
  if (halo_.local() == 0)
    halo_ = Halo::serial(mesh.nodeCountTotal());
  if (halo_.local() != mesh.nodeCountTotal())
    throw std::logic_error("DualMesh: the halo numbers a different number of nodes");
  buildTopology(mesh);
  buildPieces(mesh);
  update(mesh.nodes);
}

int DualMesh::recipe(const int* nodes, int count) {
  recipeNodes_.insert(recipeNodes_.end(), nodes, nodes + count);
  recipeOffsets_.push_back(static_cast<int>(recipeNodes_.size()));
  return static_cast<int>(recipeOffsets_.size()) - 2;
}

int DualMesh::recipe(std::initializer_list<int> nodes) {
  return recipe(nodes.begin(), static_cast<int>(nodes.size()));
}

Vec3 DualMesh::corner(const std::vector<Vec3>& x, int r) const {
  Vec3 c{0, 0, 0};
  const int begin = recipeOffsets_[r], end = recipeOffsets_[r + 1];
  for (int k = begin; k < end; ++k)
    addTo(c, x[recipeNodes_[k]]);
  return (1.0 / (end - begin)) * c;
}

// Area vector of a piece: segment (p, q) rotated clockwise in 2D, half the cross product in 3D.
Vec3 DualMesh::area(const std::vector<Vec3>& x, const Piece& piece) const {
  const Vec3 p = corner(x, piece.corners[0]), q = corner(x, piece.corners[1]);
  if (dimension_ == 2)
    return {q[1] - p[1], p[0] - q[0], 0.0};
  return 0.5 * cross(q - p, corner(x, piece.corners[2]) - p);
}

std::vector<Vec3> DualMesh::recipePoints(const std::vector<Vec3>& x) const {
  std::vector<Vec3> points(recipeOffsets_.size() - 1);
  for (std::size_t r = 0; r < points.size(); ++r)
    points[r] = corner(x, static_cast<int>(r));
  return points;
}

Vec3 DualMesh::pieceArea(const std::vector<Vec3>& points, const Piece& piece) const {
  const Vec3& p = points[piece.corners[0]];
  const Vec3& q = points[piece.corners[1]];
  if (dimension_ == 2)
    return {q[1] - p[1], p[0] - q[0], 0.0};
  return 0.5 * cross(q - p, points[piece.corners[2]] - p);
}

void DualMesh::buildTopology(const VolumeMesh& mesh) {
  std::unordered_map<std::uint64_t, int> edgeIndex;
  for (int c = 0; c < mesh.cellCount(); ++c) {
    if (cellDimension(mesh.cellTypes[c]) != dimension_)
      throw std::runtime_error("cell " + std::to_string(c) + " has the wrong dimension for a " +
                               std::to_string(dimension_) + "D mesh");
    const int* n = &mesh.cellNodes[mesh.cellOffsets[c]];
    for (const auto& e : topology(mesh.cellTypes[c]).edges) {
      const int a = std::min(n[e[0]], n[e[1]]), b = std::max(n[e[0]], n[e[1]]);
      if (edgeIndex.emplace(pairKey(a, b), static_cast<int>(edges_.size())).second)
        edges_.push_back({a, b, {0, 0, 0}});
    }
  }
  // Node neighbours from the edges (CSR).
  const int nodes = mesh.nodeCountTotal();
  neighbourOffsets_.assign(nodes + 1, 0);
  for (const auto& e : edges_) {
    ++neighbourOffsets_[e.i + 1];
    ++neighbourOffsets_[e.j + 1];
  }
  for (int i = 0; i < nodes; ++i)
    neighbourOffsets_[i + 1] += neighbourOffsets_[i];
  neighbours_.assign(neighbourOffsets_.back(), 0);
  std::vector<int> fill(neighbourOffsets_.begin(), neighbourOffsets_.end() - 1);
  for (const auto& e : edges_) {
    neighbours_[fill[e.i]++] = e.j;
    neighbours_[fill[e.j]++] = e.i;
  }
}

void DualMesh::buildPieces(const VolumeMesh& mesh) {
  const auto& x = mesh.nodes;
  std::unordered_map<std::uint64_t, int> edgeIndex;
  for (int e = 0; e < static_cast<int>(edges_.size()); ++e)
    edgeIndex[pairKey(edges_[e].i, edges_[e].j)] = e;
  // Interior pieces, oriented from i to j in the reference configuration.
  for (int c = 0; c < mesh.cellCount(); ++c) {
    const int* n = &mesh.cellNodes[mesh.cellOffsets[c]];
    const CellTopology& t = topology(mesh.cellTypes[c]);
    const int centre = recipe(n, flow::nodeCount(mesh.cellTypes[c]));
    for (std::size_t le = 0; le < t.edges.size(); ++le) {
      const int a = n[t.edges[le][0]], b = n[t.edges[le][1]];
      const int edge = edgeIndex.at(pairKey(std::min(a, b), std::max(a, b)));
      const int mid = recipe({a, b});
      const Vec3 along = x[edges_[edge].j] - x[edges_[edge].i];
      auto add = [&](Piece piece) {
        if (dot(area(x, piece), along) < 0)
          std::swap(piece.corners[0], piece.corners[1]);
        pieces_.push_back(piece);
      };
      if (dimension_ == 2) {
        // Orientation from topology, not geometry, so skewed or non-convex quads stay closed:
        // in a counter-clockwise cell the segment (midpoint -> centre) rotated clockwise points
        // along the cell edge a -> b.
        Piece piece{edge, false, -1, {mid, centre, -1}};
        const bool alongCellEdge = a == edges_[edge].i;
        if ((signedArea(x, n, flow::nodeCount(mesh.cellTypes[c])) > 0) != alongCellEdge)
          std::swap(piece.corners[0], piece.corners[1]);
        pieces_.push_back(piece);
        continue;
      }
      for (int lf : t.edgeFaces[le]) {
        const LocalFace& face = t.faces[lf];
        int ids[4];
        for (int k = 0; k < face.count; ++k)
          ids[k] = n[face.nodes[k]];
        add({edge, false, -1, {mid, recipe(ids, face.count), centre}});
      }
    }
  }
  // Boundary pieces: one entry per (node, marker); a face's pieces are oriented together, away
  // from the centre of the cell the face belongs to (found through the node-to-cell incidence).
  std::vector<int> cellsOfNodeOffsets(mesh.nodeCountTotal() + 1, 0), cellsOfNode;
  for (int c = 0; c < mesh.cellCount(); ++c)
    for (int k = mesh.cellOffsets[c]; k < mesh.cellOffsets[c + 1]; ++k)
      ++cellsOfNodeOffsets[mesh.cellNodes[k] + 1];
  for (int i = 0; i < mesh.nodeCountTotal(); ++i)
    cellsOfNodeOffsets[i + 1] += cellsOfNodeOffsets[i];
  cellsOfNode.resize(cellsOfNodeOffsets.back());
  {
    std::vector<int> fill(cellsOfNodeOffsets.begin(), cellsOfNodeOffsets.end() - 1);
    for (int c = 0; c < mesh.cellCount(); ++c)
      for (int k = mesh.cellOffsets[c]; k < mesh.cellOffsets[c + 1]; ++k)
        cellsOfNode[fill[mesh.cellNodes[k]]++] = c;
  }
  auto owningCell = [&](const int* ids, int count) {
    for (int q = cellsOfNodeOffsets[ids[0]]; q < cellsOfNodeOffsets[ids[0] + 1]; ++q) {
      const int c = cellsOfNode[q];
      const int* begin = &mesh.cellNodes[mesh.cellOffsets[c]];
      const int* end = &mesh.cellNodes[mesh.cellOffsets[c + 1]];
      bool all = true;
      for (int k = 1; k < count && all; ++k)
        all = std::find(begin, end, ids[k]) != end;
      if (all)
        return c;
    }
    return -1;
  };
  std::unordered_map<std::uint64_t, int> slot;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const int begin = mesh.faceOffsets[f], count = mesh.faceOffsets[f + 1] - begin;
    const int* ids = &mesh.faceNodes[begin];
    const int cell = owningCell(ids, count);
    if (cell < 0)
      throw std::runtime_error("boundary face " + std::to_string(f) + " (marker '" +
                               mesh.markerNames[mesh.faceMarkers[f]] +
                               "') is not a face of any cell: the boundary does not match the "
                               "volume mesh");
    const int faceCentre = recipe(ids, count);
    std::vector<Piece> facePieces;
    for (int k = 0; k < count; ++k) {
      const int node = ids[k];
      auto [it, inserted] =
          slot.emplace(pairKey(node, mesh.faceMarkers[f]), static_cast<int>(boundary_.size()));
      if (inserted)
        boundary_.push_back({node, mesh.faceMarkers[f], {0, 0, 0}});
      const int self = recipe({node});
      if (dimension_ == 2) {
        const int mid = recipe({node, ids[1 - k]});
        facePieces.push_back({it->second, true, node,
                              k == 0 ? std::array{self, mid, -1} : std::array{mid, self, -1}});
      } else {
        const int next = recipe({node, ids[(k + 1) % count]});
        const int prev = recipe({node, ids[(k + count - 1) % count]});
        facePieces.push_back({it->second, true, node, {self, next, faceCentre}});
        facePieces.push_back({it->second, true, node, {self, faceCentre, prev}});
      }
    }
    Vec3 total{0, 0, 0};
    for (const Piece& p : facePieces)
      addTo(total, area(x, p));
    const Vec3 inward = corner(x, recipe(&mesh.cellNodes[mesh.cellOffsets[cell]],
                                         mesh.cellOffsets[cell + 1] - mesh.cellOffsets[cell])) -
                        corner(x, faceCentre);
    for (Piece p : facePieces) {
      if (dot(total, inward) > 0)
        std::swap(p.corners[0], p.corners[1]);
      pieces_.push_back(p);
    }
  }
}

void DualMesh::update(const std::vector<Vec3>& nodes) {
  if (nodes.size() + 1 != neighbourOffsets_.size())
    throw std::runtime_error("DualMesh::update: node count changed");
  nodes_ = nodes;
  for (auto& e : edges_)
    e.normal = {0, 0, 0};
  for (auto& b : boundary_)
    b.normal = {0, 0, 0};
  volumes_.assign(nodes.size(), 0.0);
  // Volumes by the divergence theorem over the flat pieces, V_i = 1/d sum (x_piece - x_i).A,
  // taken relative to the node itself for round-off.
  const std::vector<Vec3> points = recipePoints(nodes);
  for (const Piece& p : pieces_) {
    const Vec3 a = pieceArea(points, p);
    Vec3 centroid = points[p.corners[0]] + points[p.corners[1]];
    if (dimension_ == 3)
      centroid = centroid + points[p.corners[2]];
    centroid = (1.0 / dimension_) * centroid;
    if (p.boundary) {
      addTo(boundary_[p.target].normal, a);
      volumes_[p.owner] += dot(centroid - nodes[p.owner], a) / dimension_;
    } else {
      DualEdge& e = edges_[p.target];
      addTo(e.normal, a);
      volumes_[e.i] += dot(centroid - nodes[e.i], a) / dimension_;
      volumes_[e.j] -= dot(centroid - nodes[e.j], a) / dimension_;
    }
  }
  for (std::size_t i = 0; i < volumes_.size(); ++i)
    if (!(volumes_[i] > 0.0))
      throw std::runtime_error("node " + std::to_string(i) + " at (" + std::to_string(nodes[i][0]) +
                               ", " + std::to_string(nodes[i][1]) + ", " +
                               std::to_string(nodes[i][2]) + ") has a dual volume of " +
                               std::to_string(volumes_[i]) + " (unused node or inverted cells)");
}

DualMesh::Metrics DualMesh::metrics() const {
  Metrics m{nodes_, {}, {}, volumes_};
  m.edgeNormals.reserve(edges_.size());
  for (const auto& e : edges_)
    m.edgeNormals.push_back(e.normal);
  m.boundaryNormals.reserve(boundary_.size());
  for (const auto& b : boundary_)
    m.boundaryNormals.push_back(b.normal);
  return m;
}

void DualMesh::restore(const Metrics& saved) {
  if (saved.nodes.size() != nodes_.size() || saved.edgeNormals.size() != edges_.size() ||
      saved.boundaryNormals.size() != boundary_.size())
    throw std::runtime_error("DualMesh::restore: the saved metrics belong to another mesh");
  nodes_ = saved.nodes;
  volumes_ = saved.volumes;
  for (std::size_t k = 0; k < edges_.size(); ++k)
    edges_[k].normal = saved.edgeNormals[k];
  for (std::size_t k = 0; k < boundary_.size(); ++k)
    boundary_[k].normal = saved.boundaryNormals[k];
}

void DualMesh::sweptVolumes(const std::vector<Vec3>& before, const std::vector<Vec3>& after,
                            std::vector<double>& edgeSwept,
                            std::vector<double>& boundarySwept) const {
  std::vector<Vec3> middle(before.size()), motion(before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    middle[i] = 0.5 * (before[i] + after[i]);
    motion[i] = after[i] - before[i];
  }
  edgeSwept.assign(edges_.size(), 0.0);
  boundarySwept.assign(boundary_.size(), 0.0);
  const std::vector<Vec3> start = recipePoints(before), mid = recipePoints(middle),
                          end = recipePoints(after), moved = recipePoints(motion);
  for (const Piece& p : pieces_) {
    // Swept volume = integral over the motion of A(t) . mean corner velocity; A(t) is linear
    // (2D) or quadratic (3D) in t, so the midpoint or Simpson rule is exact.
    Vec3 velocity = moved[p.corners[0]] + moved[p.corners[1]];
    if (dimension_ == 3)
      velocity = velocity + moved[p.corners[2]];
    velocity = (1.0 / dimension_) * velocity;
    Vec3 meanArea = pieceArea(mid, p);
    if (dimension_ == 3)
      meanArea = (1.0 / 6.0) * (pieceArea(start, p) + 4.0 * meanArea + pieceArea(end, p));
    (p.boundary ? boundarySwept : edgeSwept)[p.target] += dot(meanArea, velocity);
  }
}

double DualMesh::closureError() const {
  std::vector<Vec3> sum(volumes_.size(), Vec3{0, 0, 0});
  std::vector<double> surface(volumes_.size(), 0.0);
  auto norm = [](const Vec3& v) { return std::sqrt(dot(v, v)); };
  for (const auto& e : edges_) {
    addTo(sum[e.i], e.normal);
    addTo(sum[e.j], -1.0 * e.normal);
    surface[e.i] += norm(e.normal);
    surface[e.j] += norm(e.normal);
  }
  for (const auto& b : boundary_) {
    addTo(sum[b.node], b.normal);
    surface[b.node] += norm(b.normal);
  }
  double worst = 0.0;
  for (int i = 0; i < ownedCount(); ++i)
    worst = std::max(worst, norm(sum[i]) / surface[i]);
  return halo_.max(worst);
}

} // namespace flow
