#pragma once
// Domain decomposition of the flow mesh: the nodes are partitioned (PTScotch through PETSc's
// MatPartitioning, or recursive coordinate bisection), rank 0 cuts the global mesh into one
// local mesh per rank — the cells touching the rank's nodes, so one ghost layer — and sends each
// rank its piece. Afterwards no rank holds the global mesh.
#include "comm/Halo.hpp"
#include "mesh/VolumeMesh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace flow {

enum class Partitioner {
  PtScotch, // graph partitioning of the node graph: few cut edges (default)
  Rcb       // recursive coordinate bisection: no library, straight cuts
};

Partitioner partitionerFromName(const std::string& name); // "ptscotch" or "rcb"

/// Owner part (0 .. parts-1) of every node, balanced in node count.
std::vector<int> partitionNodes(const VolumeMesh& mesh, int parts, Partitioner method);

/// One rank's piece: owned nodes first (ascending global number), then the ghosts.
struct LocalMesh {
  VolumeMesh mesh;
  int owned = 0;
  std::vector<std::int64_t> globalIds; // per local node
  std::vector<int> ghostOwners;        // per ghost node
};

/// The piece of `part` of a partitioned mesh.
LocalMesh extractLocalMesh(const VolumeMesh& global, const std::vector<int>& owner, int part);

/// Collective: rank 0 passes the global mesh (freed on return), the others an empty one; every
/// rank gets its local mesh. On one rank, the whole mesh with every node owned.
LocalMesh distributeMesh(MPI_Comm comm, VolumeMesh&& globalOnRoot, Partitioner method);

/// The Halo of a local mesh (collective).
Halo makeHalo(MPI_Comm comm, const LocalMesh& local);

} // namespace flow
