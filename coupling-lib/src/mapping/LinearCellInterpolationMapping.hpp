#pragma once
// mapping:linear-cell-interpolation (preCICE v3, https://precice.org/configuration-mapping.html)
// — a volume mapping: each queried vertex lies in a cell of the other mesh (a triangle in 2D, a
// tetrahedron in 3D) and interpolates linearly from the cell's corners with its barycentric
// coordinates, so a linear field is mapped exactly. A vertex in no cell (outside the meshed
// domain) falls back as preCICE's does, onto the nearest point of the mesh's edges or faces
// (nearest-projection), or onto the nearest vertex when the mesh has only cells.
#include "mapping/SparseMapping.hpp"

#include <string>

namespace tether::mapping {

class LinearCellInterpolationMapping final : public SparseMapping {
public:
  /// `label` names the mapping in errors and the fallback report.
  LinearCellInterpolationMapping(config::MappingConstraint constraint, std::string label)
      : SparseMapping(constraint), label_(std::move(label)) {}
  void computeMapping(const mesh::Mesh& from, const mesh::Mesh& to) override;
  std::string report() const override;
  /// Queried vertices outside every cell at the last computeMapping (they took the fallback).
  int fallbackCount() const { return fallbackCount_; }

private:
  std::string label_;
  int fallbackCount_ = 0;
  double largestFallbackDistance_ = 0.0;
};

} // namespace tether::mapping
