#pragma once
// One Dirichlet problem of the edge-based (median-dual) Laplacian for one displacement
// component: sum_j w_ij (u_j - u_i) = 0 at every unknown node i, over the edges given. The
// nodes that are not unknowns are Dirichlet data, read from the displacement field at solve
// time; edges left out of the list carry no flux, which is how a zone gets its natural
// (zero-normal-derivative) boundary. The matrix is SPD once every connected group of unknowns
// touches a Dirichlet node: PETSc CG preconditioned by hypre BoomerAMG, matrix and AMG
// hierarchy set up once here, only the right-hand side changes per solve.
// PETSc options prefix "deform_" (e.g. -deform_ksp_monitor, -deform_pc_hypre_boomeramg_...).
#include "comm/Halo.hpp"
#include "mesh/DualMesh.hpp"

#include <petscksp.h>

#include <string>
#include <vector>

namespace flow {

struct WeightedEdge {
  int i, j;
  double weight; // > 0
};

class LaplaceSystem {
public:
  /// unknown[i] != 0: node i is solved for. Edges without an unknown end are ignored.
  /// Distributed (halo): each rank assembles the rows of its owned unknowns; `unknown` must
  /// agree with the owners' for ghost nodes. halo must outlive the system.
  LaplaceSystem(const std::vector<WeightedEdge>& edges, const std::vector<char>& unknown,
                double relativeTolerance, int maxIterations, std::string name, const Halo& halo);
  ~LaplaceSystem();
  LaplaceSystem(const LaplaceSystem&) = delete;
  LaplaceSystem& operator=(const LaplaceSystem&) = delete;

  /// Reads the Dirichlet values of component k from u, writes the unknowns' component k.
  /// Starts from zero every time, so the result depends on the data only (not on the call
  /// history: repeated coupling iterations of one time window give identical meshes). Throws
  /// std::runtime_error with the KSP reason if CG did not converge. Returns CG iterations.
  /// Distributed: collective; u's ghost entries must be current and are refreshed on return.
  int solve(std::vector<Vec3>& u, int component) const;

  /// Unknowns of this rank (all of them on one rank).
  int unknownCount() const { return static_cast<int>(nodeOfRow_.size()); }

private:
  struct Coupling {
    int row, node; // the unknown's row, the Dirichlet node
    double weight;
  };
  std::string name_;
  const Halo& halo_;
  std::int64_t globalUnknowns_ = 0;
  std::vector<int> nodeOfRow_;
  std::vector<Coupling> couplings_;
  Mat matrix_ = nullptr;
  KSP ksp_ = nullptr;
  Vec rhs_ = nullptr, solution_ = nullptr;
};

} // namespace flow
