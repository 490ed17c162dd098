#include "mapping/ElementLocator.hpp"

#include "mapping/Projection.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace tether::mapping {
namespace {

// Elements projected onto: vertex triples (triangles) or pairs (segments), flattened.
struct Elements {
  int corners = 3;
  std::vector<int> vertices;
  int count() const { return static_cast<int>(vertices.size()) / corners; }
};

Elements elementsOf(const mesh::Mesh& m, const std::string& label) {
  Elements e;
  if (m.dimensions() == 3 && (!m.triangles().empty() || !m.quads().empty())) {
    e.vertices = m.triangles();
    const auto& q = m.quads();
    for (std::size_t i = 0; i + 3 < q.size(); i += 4) // two triangles per quad
      e.vertices.insert(e.vertices.end(), {q[i], q[i + 1], q[i + 2], q[i], q[i + 2], q[i + 3]});
    return e;
  }
  e.corners = 2;
  e.vertices = m.edges();
  if (e.vertices.empty() && m.dimensions() == 2) {
    // 2D meshes given as faces: project onto their (unique) edges.
    std::set<std::pair<int, int>> unique;
    auto add = [&](const std::vector<int>& list, int n) {
      for (std::size_t i = 0; i + n - 1 < list.size(); i += n)
        for (int k = 0; k < n; ++k) {
          const int a = list[i + k], b = list[i + (k + 1) % n];
          unique.insert({std::min(a, b), std::max(a, b)});
        }
    };
    add(m.triangles(), 3);
    add(m.quads(), 4);
    for (const auto& [a, b] : unique)
      e.vertices.insert(e.vertices.end(), {a, b});
  }
  if (e.vertices.empty())
    throw Error(label + ": mesh '" + m.name() + "' has no " +
                (m.dimensions() == 3 ? "triangles, quads or edges" : "edges") +
                " to project onto; define its connectivity (setMeshTriangles, setMeshQuads, "
                "setMeshEdges) or use mapping:nearest-neighbor");
  return e;
}

const double* at(const mesh::Mesh& m, int v) {
  return m.coordinates().data() + static_cast<std::size_t>(v) * m.dimensions();
}

tether::mapping::Foot footOn(const int* elementVertices, int corners, int element,
                             const mesh::Mesh& m, const double* p) {
  const int* v = elementVertices + static_cast<std::size_t>(element) * corners;
  return corners == 3 ? closestOnTriangle(p, at(m, v[0]), at(m, v[1]), at(m, v[2]), m.dimensions())
                      : closestOnSegment(p, at(m, v[0]), at(m, v[1]), m.dimensions());
}

// Rejects elements without length or area: their foot points would be undefined.
void checkElements(const Elements& e, const mesh::Mesh& m, const std::string& label) {
  const int d = m.dimensions();
  double scale = 0.0; // squared extent of the mesh, for a relative tolerance
  for (int k = 0; k < d; ++k) {
    double lo = 1e300, hi = -1e300;
    for (int v = 0; v < m.vertexCount(); ++v) {
      lo = std::min(lo, at(m, v)[k]);
      hi = std::max(hi, at(m, v)[k]);
    }
    scale += (hi - lo) * (hi - lo);
  }
  for (int i = 0; i < e.count(); ++i) {
    const int* v = e.vertices.data() + static_cast<std::size_t>(i) * e.corners;
    double u[3] = {0, 0, 0}, w[3] = {0, 0, 0};
    for (int k = 0; k < d; ++k) {
      u[k] = at(m, v[1])[k] - at(m, v[0])[k];
      if (e.corners == 3)
        w[k] = at(m, v[2])[k] - at(m, v[0])[k];
    }
    double size2 = 0.0;
    if (e.corners == 2) {
      size2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    } else {
      const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                           u[0] * w[1] - u[1] * w[0]};
      size2 = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }
    if (!(size2 > 1e-24 * scale))
      throw Error(label + ": mesh '" + m.name() + "' has a degenerate " +
                  (e.corners == 3 ? "triangle" : "edge") + " (vertices " + std::to_string(v[0]) +
                  ", " + std::to_string(v[1]) +
                  (e.corners == 3 ? ", " + std::to_string(v[2]) : std::string()) + ") without " +
                  (e.corners == 3 ? "area" : "length") + "; remove it or merge its vertices");
  }
}

} // namespace

ElementLocator::ElementLocator(const mesh::Mesh& m, const std::string& label, bool bareVertices)
    : mesh_(m) {
  if (m.vertexCount() == 0)
    throw Error(label + ": mesh '" + m.name() + "' has no vertices");
  const bool hasConnectivity = !m.edges().empty() || !m.triangles().empty() || !m.quads().empty();
  if (bareVertices && !hasConnectivity) {
    corners_ = 1;
    tree_ = std::make_unique<mesh::VertexTree>(m);
    return;
  }
  const Elements e = elementsOf(m, label);
  checkElements(e, m, label);
  corners_ = e.corners;
  elements_ = e.vertices;
  const int d = m.dimensions();
  std::vector<double> c(static_cast<std::size_t>(e.count()) * d, 0.0);
  for (int i = 0; i < e.count(); ++i) {
    const int* v = e.vertices.data() + static_cast<std::size_t>(i) * e.corners;
    for (int j = 0; j < e.corners; ++j)
      for (int k = 0; k < d; ++k)
        c[i * d + k] += at(m, v[j])[k] / e.corners;
    double radius = 0.0;
    for (int j = 0; j < e.corners; ++j) {
      double r2 = 0.0;
      for (int k = 0; k < d; ++k)
        r2 += std::pow(at(m, v[j])[k] - c[i * d + k], 2);
      radius = std::max(radius, std::sqrt(r2));
    }
    radius_.push_back(radius);
    largestRadius_ = std::max(largestRadius_, radius);
  }
  centroids_ = std::make_unique<mesh::Mesh>("centroids of " + m.name(), d);
  centroids_->addVertices(c);
  tree_ = std::make_unique<mesh::VertexTree>(*centroids_);
}

ElementLocator::~ElementLocator() = default;

ElementLocator::Foot ElementLocator::locate(const double* p) const {
  Foot result;
  if (corners_ == 1) {
    result.count = 1;
    result.vertices[0] = tree_->nearest(p);
    result.weights[0] = 1.0;
    double squared = 0.0;
    for (int k = 0; k < mesh_.dimensions(); ++k)
      squared += std::pow(at(mesh_, result.vertices[0])[k] - p[k], 2);
    result.distance = std::sqrt(squared);
    return result;
  }
  int best = tree_->nearest(p);
  tether::mapping::Foot bestFoot = footOn(elements_.data(), corners_, best, mesh_, p);
  // Any element closer than bestFoot has its centroid within this radius.
  thread_local std::vector<int> candidates;
  thread_local std::vector<double> centroidDistances;
  tree_->within(p, std::sqrt(bestFoot.squaredDistance) + largestRadius_, candidates,
                &centroidDistances);
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const int candidate = candidates[c];
    // No point of an element is closer than its centroid distance minus its radius.
    const double bound = std::sqrt(centroidDistances[c]) - radius_[candidate];
    if (bound > 0.0 && bound * bound > bestFoot.squaredDistance)
      continue;
    const tether::mapping::Foot foot = footOn(elements_.data(), corners_, candidate, mesh_, p);
    if (foot.squaredDistance < bestFoot.squaredDistance ||
        (foot.squaredDistance == bestFoot.squaredDistance && candidate < best)) {
      best = candidate;
      bestFoot = foot;
    }
  }
  const int* v = elements_.data() + static_cast<std::size_t>(best) * corners_;
  for (int j = 0; j < corners_; ++j)
    if (bestFoot.weights[j] != 0.0) {
      result.vertices[result.count] = v[j];
      result.weights[result.count] = bestFoot.weights[j];
      ++result.count;
    }
  result.distance = std::sqrt(bestFoot.squaredDistance);
  return result;
}

} // namespace tether::mapping
