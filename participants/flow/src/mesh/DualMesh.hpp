#pragma once
// Median-dual metrics of a VolumeMesh for a vertex-centred finite-volume scheme with edge-based
// loops (Barth 1994; Blazek, "Computational Fluid Dynamics", §5.2): each primal edge (i, j)
// carries the area vector of the dual face between nodes i and j, each node the volume of its
// dual cell, each boundary node the outward area vector of its share of every boundary face.
// Closure holds for every node: sum_j n_ij + sum_boundary n_i = 0 (tested).
#include "comm/Halo.hpp"
#include "mesh/VolumeMesh.hpp"

#include <array>
#include <vector>

namespace flow {

using Vec3 = std::array<double, 3>;

struct DualEdge {
  int i, j;    // i < j
  Vec3 normal; // dual face area vector, oriented from i to j
};

struct BoundaryVertex {
  int node;
  int marker;
  Vec3 normal; // outward area vector of the node's share of this marker's faces
};

class DualMesh {
public:
  /// `halo`: the numbering of a distributed mesh (parallel/MeshDistribution.hpp); by default
  /// serial. The metrics of ghost nodes are incomplete; only owned nodes' are used.
  explicit DualMesh(const VolumeMesh& mesh, Halo halo = {});
  /// Recomputes all metrics for moved node coordinates (same connectivity).
  void update(const std::vector<Vec3>& nodes);
  /// Every quantity update() computes, for a checkpoint: restoring copies them back instead of
  /// recomputing (a coupled run restores each non-final sub-iteration; the recomputation was a
  /// tenth of its time) and gives the same bits as update(nodes).
  struct Metrics {
    std::vector<Vec3> nodes, edgeNormals, boundaryNormals;
    std::vector<double> volumes;
  };
  Metrics metrics() const;
  void restore(const Metrics& saved);
  /// Volumes swept by each dual face while the nodes move linearly from `before` to `after`,
  /// signed like the face's area vector (edges: i -> j; boundary: outward). Exact, so that
  /// V_i(after) - V_i(before) = sum of the swept volumes of its faces: the discrete geometric
  /// conservation law (thesis §2.3.2, eq. 2.20; Thomas & Lombard 1979) holds to round-off.
  void sweptVolumes(const std::vector<Vec3>& before, const std::vector<Vec3>& after,
                    std::vector<double>& edgeSwept, std::vector<double>& boundarySwept) const;

  int dimension() const { return dimension_; }
  int nodeCount() const { return static_cast<int>(volumes_.size()); }
  /// Owned nodes come first: 0 .. ownedCount()-1.
  int ownedCount() const { return halo_.owned(); }
  const Halo& halo() const { return halo_; }
  const std::vector<Vec3>& nodes() const { return nodes_; }
  const std::vector<DualEdge>& edges() const { return edges_; }
  const std::vector<double>& volumes() const { return volumes_; }
  const std::vector<BoundaryVertex>& boundary() const { return boundary_; }
  const std::vector<std::string>& markerNames() const { return markerNames_; }
  /// Node neighbours (CSR), for the Jacobian's sparsity.
  const std::vector<int>& neighbourOffsets() const { return neighbourOffsets_; }
  const std::vector<int>& neighbours() const { return neighbours_; }
  /// Largest |sum of an owned node's dual-face area vectors| relative to its surface: ~1e-16 if
  /// closed (over all ranks).
  double closureError() const;

private:
  // One flat piece of a dual face: a segment (2D) or triangle (3D) whose corners are means of
  // node sets (edge midpoints, face centres, cell centres), stored in the orientation of its
  // target's area vector.
  struct Piece {
    int target; // edge index, or boundary slot
    bool boundary;
    int owner;                  // boundary: the node; edges: unused
    std::array<int, 3> corners; // recipe indices
  };
  void buildTopology(const VolumeMesh& mesh);
  void buildPieces(const VolumeMesh& mesh);
  int recipe(std::initializer_list<int> nodes);
  int recipe(const int* nodes, int count);
  Vec3 corner(const std::vector<Vec3>& x, int recipe) const;
  Vec3 area(const std::vector<Vec3>& x, const Piece& p) const;
  // Every recipe's point for one set of node positions, computed as corner() does: a recipe is
  // shared by the pieces around it, so once per recipe instead of per piece corner (the geometry
  // update was a third of a coupled flow step).
  std::vector<Vec3> recipePoints(const std::vector<Vec3>& x) const;
  Vec3 pieceArea(const std::vector<Vec3>& points, const Piece& p) const;

  int dimension_;
  Halo halo_;
  std::vector<Vec3> nodes_;
  std::vector<DualEdge> edges_;
  std::vector<double> volumes_;
  std::vector<BoundaryVertex> boundary_;
  std::vector<std::string> markerNames_;
  std::vector<int> neighbourOffsets_, neighbours_;
  std::vector<int> recipeOffsets_ = {0}, recipeNodes_;
  std::vector<Piece> pieces_;
};

} // namespace flow
