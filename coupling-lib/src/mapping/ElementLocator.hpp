#pragma once
// Finds, for any point, the nearest element of a mesh and the foot point on it as barycentric
// weights of the element's vertices: triangles (quads split in two) in 3D, edges in 2D or where
// a mesh has no faces. Points beyond the boundary get the nearest boundary point. The search is
// exact: a k-d tree over element centroids returns every element whose centroid lies within
// (distance to a first candidate + largest element radius). Used by nearest-projection and
// node-to-element.
#include "mesh/Mesh.hpp"
#include "mesh/VertexTree.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace tether::mapping {

class ElementLocator {
public:
  struct Foot {
    int count = 0;                   // vertices used (1 on a mesh of bare vertices, 2 or 3)
    std::array<int, 3> vertices{};   // mesh vertex ids
    std::array<double, 3> weights{}; // barycentric weights, summing to 1
    double distance = 0.0;           // from the located point to the foot point
    /// Appends the foot as one row of interpolation weights (SparseMapping's CSR columns).
    void appendTo(std::vector<int>& columns, std::vector<double>& rowWeights) const {
      columns.insert(columns.end(), vertices.begin(), vertices.begin() + count);
      rowWeights.insert(rowWeights.end(), weights.begin(), weights.begin() + count);
    }
  };

  /// `label` names the mapping in errors. With `bareVertices`, a mesh without connectivity is
  /// allowed: every point then goes to its nearest vertex.
  ElementLocator(const mesh::Mesh& mesh, const std::string& label, bool bareVertices = false);
  ~ElementLocator();

  Foot locate(const double* point) const;

private:
  const mesh::Mesh& mesh_;
  int corners_ = 3; // 3 triangles, 2 segments, 1 bare vertices
  std::vector<int> elements_;
  double largestRadius_ = 0.0;
  std::vector<double> radius_; // per element: centroid to farthest corner
  std::unique_ptr<mesh::Mesh> centroids_;
  std::unique_ptr<mesh::VertexTree> tree_;
};

} // namespace tether::mapping
