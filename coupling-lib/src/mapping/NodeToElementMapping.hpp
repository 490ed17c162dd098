#pragma once
// mapping:node-to-element (Tether extension; thesis §3.3, after Brown): every fluid point X is
// tied rigidly to the nearest structural element — triangle, or quad split in two; edges in 2D;
// with no elements, the nearest structural node, the classic rigid link of a typical section.
// x is the foot point of X on the element (beyond the plate edge: the nearest boundary point),
// N_i(x) its area coordinates, r = X - x the rigid offset.
//   displacements (consistent, eqs. 3.29-3.40):  u(X) = sum N_i u_i - r x sum N_i theta_i
//   loads (conservative, the transpose, eqs. 3.41-3.44):  f_i += N_i F,  m_i += N_i (r x F)
// so sum f = sum F, sum (x_i x f_i + m_i) = sum X x F about any point, and
// f.u + m.theta = F.u(X) for all fields (virtual work), all to round-off. In 2D a rotation or
// moment is one component (about z): u(X) = sum N_i u_i + theta (-r_y, r_x), m = r_x F_y - r_y F_x.
#include "mapping/Mapping.hpp"

#include <array>
#include <string>
#include <vector>

namespace tether::mapping {

class NodeToElementMapping final : public Mapping {
public:
  /// `companion`: the rotation data (consistent) or moment data (conservative).
  NodeToElementMapping(config::MappingConstraint constraint, std::string companion,
                       std::string label);
  void computeMapping(const mesh::Mesh& from, const mesh::Mesh& to) override;
  void map(std::span<const double> in, std::span<double> out, int components) const override;
  const std::string& companionData() const override { return companion_; }
  /// Consistent: through the input mesh's rotations; conservative: producing the moments.
  void map(std::span<const double> in, std::span<double> out, int components,
           const Companion& companion) const override;
  /// Consistent: displacements from the input mesh's displacements and rotations.
  void mapWithRotations(std::span<const double> displacements, std::span<const double> rotations,
                        std::span<double> out) const;
  /// Conservative: forces and moments on the output mesh from the input mesh's forces.
  void mapWithMoments(std::span<const double> forces, std::span<double> outForces,
                      std::span<double> outMoments) const;

  /// Rotation or moment components per vertex: 3 in 3D, 1 in 2D.
  int rotationComponents() const { return dimensions_ == 3 ? 3 : 1; }

private:
  struct Link {
    int count = 0;
    std::array<int, 3> nodes{};
    std::array<double, 3> weights{};
    std::array<double, 3> offset{}; // r = X - x
  };
  std::string companion_, label_;
  int dimensions_ = 3;
  std::vector<Link> links_; // one per fluid point
  int structureNodes_ = 0;
};

} // namespace tether::mapping
