#pragma once
// Mesh deformation for the ALE flow solver: given the displacement of every wall node, the new
// coordinates of every node. Constructed once on the reference mesh (whatever does not depend
// on the displacement — node sets, wall distances, matrices, AMG hierarchies — is built here);
// deform() is then called once per time step / coupling iteration and always deforms the
// reference mesh (never the previous result), so the mesh is a function of the wall shape only
// and repeated calls with the same data give identical meshes.
//
// Methods (DeformationSettings::method):
//  * two-zone-laplace (default): thesis §3.1.8, eq. 3.16 (see TwoZoneLaplace.hpp);
//  * inverse-distance: explicit IDW interpolation (see InverseDistance.hpp);
//  * rigid: the whole mesh (far field included) follows the best rigid motion of the wall
//    (see RigidFit.hpp) — for rigid bodies, e.g. a pitching and plunging airfoil.
// Fixed nodes never move and symmetry nodes keep their normal component at zero (except under
// `rigid`); wall nodes land exactly on reference + given displacement. In 2D the out-of-plane
// displacement of non-wall nodes is zero.
#include "comm/Halo.hpp"
#include "deform/DeformationNodes.hpp"
#include "mesh/DualMesh.hpp"
#include "mesh/VolumeMesh.hpp"

#include <memory>
#include <string>
#include <vector>

namespace flow {

enum class DeformationMethod { TwoZoneLaplace, InverseDistance, Rigid };

/// "two-zone-laplace", "inverse-distance", "rigid"; throws std::invalid_argument otherwise.
DeformationMethod deformationMethod(const std::string& name);
std::string deformationMethodName(DeformationMethod method);

struct DeformationSettings {
  DeformationMethod method = DeformationMethod::TwoZoneLaplace;

  // two-zone-laplace. The inner zone is the nodes within innerZoneDistance of the nearest wall
  // node; 0 = innerZoneFraction x body size (largest extent of the wall's bounding box: the
  // chord of an airfoil), capped at half the far field's nearest distance to the wall so that
  // an outer zone remains. Half a chord keeps the boundary layer and the near field moving
  // with the body, while the far field (20 chords on the thesis mesh) absorbs the motion.
  double innerZoneDistance = 0.0;
  double innerZoneFraction = 0.5;
  // w_ij *= (V_mean / V_ij)^this (1/volume stiffening). Without it (0) the edge weights of the
  // stretched boundary-layer cells let the far field's motion leak to the wall: on the coarse
  // C-mesh slab under bending 3 cells at the TE inverted; with 1 the worst ratio is 0.88.
  double stiffeningExponent = 1.0;
  double relativeTolerance = 1e-10; // CG, per solve
  int maxIterations = 1000;

  // inverse-distance: w_i = A_i [(L/r)^a + (alpha L/r)^b], L = body size (InverseDistance.hpp).
  double idwFarExponent = 3.0;  // a
  double idwNearExponent = 5.0; // b
  double idwNearFraction = 0.2; // alpha
  // Displacement decays smoothly to zero at this wall distance; 0 = the far field's nearest
  // distance to the wall (no decay if there is no far field).
  double idwDecayRadius = 0.0;
};

class TwoZoneLaplace;
class InverseDistance;

class MeshDeformation {
public:
  /// halo: the numbering of a distributed mesh (default serial). Distributed, every rank
  /// deforms its local mesh: the wall as a whole (all ranks' owned wall nodes) sets the wall
  /// distances, the rigid fit and the IDW sums; the Laplace solves are distributed.
  MeshDeformation(const VolumeMesh& mesh, const DeformationMarkers& markers,
                  const DeformationSettings& settings = {}, Halo halo = {});
  MeshDeformation(const VolumeMesh& mesh, DeformationNodes nodes,
                  const DeformationSettings& settings = {}, Halo halo = {});
  ~MeshDeformation();
  MeshDeformation(const MeshDeformation&) = delete;
  MeshDeformation& operator=(const MeshDeformation&) = delete;

  /// New coordinates of all nodes; wallDisplacements[k] belongs to node wallNodes()[k].
  /// Distributed: collective; only the owned wall nodes' entries are read (ghosts take their
  /// owners' values).
  std::vector<Vec3> deform(const std::vector<Vec3>& wallDisplacements) const;

  const DeformationSettings& settings() const { return settings_; }
  const DeformationNodes& nodes() const { return nodes_; }
  const std::vector<int>& wallNodes() const { return nodes_.wall; }
  const std::vector<Vec3>& referenceNodes() const { return reference_; }
  double bodySize() const { return bodySize_; }
  /// Distance of every node to its nearest wall node (empty for `rigid`).
  const std::vector<double>& wallDistance() const { return wallDistance_; }
  /// two-zone-laplace: the inner zone's distance and nodes (wall nodes excluded).
  double innerZoneDistance() const { return innerDistance_; }
  const std::vector<int>& innerZoneNodes() const;
  /// two-zone-laplace: CG iterations (all components, both zones) of the last deform().
  int lastIterations() const { return lastIterations_; }

private:
  void build(const VolumeMesh& mesh);
  /// The owned wall nodes' values of every rank, in rank order (the whole wall).
  std::vector<Vec3> wholeWall(const std::vector<Vec3>& wallValues) const;

  DeformationSettings settings_;
  Halo halo_;
  int ownedWall_ = 0; // owned wall nodes: a prefix of nodes_.wall (owned nodes number first)
  DeformationNodes nodes_;
  int dimension_;
  std::vector<Vec3> reference_;
  std::vector<Vec3> wallReference_; // the whole wall
  std::vector<double> wallDistance_;
  double bodySize_ = 0.0, innerDistance_ = 0.0;
  std::unique_ptr<TwoZoneLaplace> laplace_;
  std::unique_ptr<InverseDistance> idw_;
  mutable int lastIterations_ = 0;
};

} // namespace flow
