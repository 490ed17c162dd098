#include "parallel/MeshDistribution.hpp"

#include "mesh/CellTopology.hpp"
#include "mesh/NodeOrdering.hpp"

#include <petscmat.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace flow {
namespace {

void check(PetscErrorCode code, const char* what) {
  if (code != 0)
    throw std::runtime_error(std::string("PETSc failed in ") + what +
                             " while partitioning the "
                             "mesh (error " +
                             std::to_string(static_cast<int>(code)) + ")");
}

std::vector<int> ptscotchPartition(const VolumeMesh& mesh, int parts) {
  std::vector<int> offsets, adjacency;
  nodeGraph(mesh, offsets, adjacency);
  const PetscInt n = mesh.nodeCountTotal();
  // MatCreateMPIAdj takes ownership of PetscMalloc'ed arrays.
  PetscInt *ia, *ja;
  check(PetscMalloc1(offsets.size(), &ia), "PetscMalloc1");
  check(PetscMalloc1(std::max<std::size_t>(adjacency.size(), 1), &ja), "PetscMalloc1");
  std::copy(offsets.begin(), offsets.end(), ia);
  std::copy(adjacency.begin(), adjacency.end(), ja);
  Mat graph;
  check(MatCreateMPIAdj(PETSC_COMM_SELF, n, n, ia, ja, nullptr, &graph), "MatCreateMPIAdj");
  MatPartitioning partitioning;
  check(MatPartitioningCreate(PETSC_COMM_SELF, &partitioning), "MatPartitioningCreate");
  check(MatPartitioningSetAdjacency(partitioning, graph), "MatPartitioningSetAdjacency");
  check(MatPartitioningSetNParts(partitioning, parts), "MatPartitioningSetNParts");
  check(MatPartitioningSetType(partitioning, MATPARTITIONINGPTSCOTCH), "MatPartitioningSetType");
  IS result;
  check(MatPartitioningApply(partitioning, &result), "MatPartitioningApply");
  const PetscInt* part;
  check(ISGetIndices(result, &part), "ISGetIndices");
  std::vector<int> owner(part, part + n);
  check(ISRestoreIndices(result, &part), "ISRestoreIndices");
  ISDestroy(&result);
  MatPartitioningDestroy(&partitioning);
  MatDestroy(&graph);
  return owner;
}

// Recursive coordinate bisection: split the longest extent at the weighted median.
void bisect(const VolumeMesh& mesh, std::vector<int>& nodes, int firstPart, int parts,
            std::vector<int>& owner) {
  if (parts == 1) {
    for (int i : nodes)
      owner[i] = firstPart;
    return;
  }
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (int i : nodes)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], mesh.nodes[i][d]);
      hi[d] = std::max(hi[d], mesh.nodes[i][d]);
    }
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (hi[d] - lo[d] > hi[axis] - lo[axis])
      axis = d;
  const int leftParts = parts / 2;
  const std::size_t cut = nodes.size() * leftParts / parts;
  // Ties broken by node number, so the cut is deterministic.
  std::nth_element(nodes.begin(), nodes.begin() + cut, nodes.end(), [&](int a, int b) {
    return mesh.nodes[a][axis] < mesh.nodes[b][axis] ||
           (mesh.nodes[a][axis] == mesh.nodes[b][axis] && a < b);
  });
  std::vector<int> left(nodes.begin(), nodes.begin() + cut),
      right(nodes.begin() + cut, nodes.end());
  bisect(mesh, left, firstPart, leftParts, owner);
  bisect(mesh, right, firstPart + leftParts, parts - leftParts, owner);
}

// Byte stream for sending a local mesh.
struct Writer {
  std::vector<char> bytes;
  template <class T> void put(const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    append(&n, sizeof n);
    append(v.data(), n * sizeof(T));
  }
  void append(const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    bytes.insert(bytes.end(), c, c + n);
  }
};
struct Reader {
  const std::vector<char>& bytes;
  std::size_t at = 0;
  template <class T> void get(std::vector<T>& v) {
    std::uint64_t n;
    std::memcpy(&n, bytes.data() + at, sizeof n);
    at += sizeof n;
    v.resize(n);
    std::memcpy(v.data(), bytes.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  }
};

std::vector<char> pack(const LocalMesh& m) {
  Writer w;
  w.put(std::vector<int>{m.mesh.dimension, m.owned});
  w.put(m.mesh.nodes);
  w.put(m.mesh.cellTypes);
  w.put(m.mesh.cellOffsets);
  w.put(m.mesh.cellNodes);
  w.put(m.mesh.faceOffsets);
  w.put(m.mesh.faceNodes);
  w.put(m.mesh.faceMarkers);
  std::string names;
  for (const auto& s : m.mesh.markerNames)
    names += s + '\n';
  w.put(std::vector<char>(names.begin(), names.end()));
  w.put(m.globalIds);
  w.put(m.ghostOwners);
  return std::move(w.bytes);
}

LocalMesh unpack(const std::vector<char>& bytes) {
  Reader r{bytes};
  LocalMesh m;
  std::vector<int> header;
  r.get(header);
  m.mesh.dimension = header[0];
  m.owned = header[1];
  r.get(m.mesh.nodes);
  r.get(m.mesh.cellTypes);
  r.get(m.mesh.cellOffsets);
  r.get(m.mesh.cellNodes);
  r.get(m.mesh.faceOffsets);
  r.get(m.mesh.faceNodes);
  r.get(m.mesh.faceMarkers);
  std::vector<char> names;
  r.get(names);
  std::string name;
  for (char c : names)
    if (c == '\n') {
      m.mesh.markerNames.push_back(name);
      name.clear();
    } else {
      name += c;
    }
  r.get(m.globalIds);
  r.get(m.ghostOwners);
  return m;
}

} // namespace

Partitioner partitionerFromName(const std::string& name) {
  if (name == "ptscotch")
    return Partitioner::PtScotch;
  if (name == "rcb")
    return Partitioner::Rcb;
  throw std::runtime_error("unknown partitioner '" + name + "': use ptscotch or rcb");
}

std::vector<int> partitionNodes(const VolumeMesh& mesh, int parts, Partitioner method) {
  if (parts < 1)
    throw std::logic_error("partitionNodes: at least one part");
  if (parts == 1)
    return std::vector<int>(mesh.nodeCountTotal(), 0);
  if (method == Partitioner::PtScotch)
    return ptscotchPartition(mesh, parts);
  std::vector<int> owner(mesh.nodeCountTotal(), 0), nodes(mesh.nodeCountTotal());
  std::iota(nodes.begin(), nodes.end(), 0);
  bisect(mesh, nodes, 0, parts, owner);
  return owner;
}

LocalMesh extractLocalMesh(const VolumeMesh& global, const std::vector<int>& owner, int part) {
  LocalMesh local;
  local.mesh.dimension = global.dimension;
  local.mesh.markerNames = global.markerNames;
  const int n = global.nodeCountTotal();
  auto touchesPart = [&](const int* nodes, int count) {
    for (int k = 0; k < count; ++k)
      if (owner[nodes[k]] == part)
        return true;
    return false;
  };
  std::vector<int> cells, faces;
  std::vector<char> present(n, 0);
  for (int c = 0; c < global.cellCount(); ++c) {
    const int* nodes = &global.cellNodes[global.cellOffsets[c]];
    const int count = global.cellOffsets[c + 1] - global.cellOffsets[c];
    if (touchesPart(nodes, count)) {
      cells.push_back(c);
      for (int k = 0; k < count; ++k)
        present[nodes[k]] = 1;
    }
  }
  for (int f = 0; f < global.faceCount(); ++f) {
    const int* nodes = &global.faceNodes[global.faceOffsets[f]];
    if (touchesPart(nodes, global.faceOffsets[f + 1] - global.faceOffsets[f]))
      faces.push_back(f);
  }
  // Owned nodes first, then ghosts, each in ascending global order.
  std::vector<int> localIndex(n, -1);
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < n; ++i)
      if (present[i] && (owner[i] == part) == (pass == 0)) {
        localIndex[i] = static_cast<int>(local.globalIds.size());
        local.globalIds.push_back(i);
        local.mesh.nodes.push_back(global.nodes[i]);
        if (pass == 1)
          local.ghostOwners.push_back(owner[i]);
        else
          ++local.owned;
      }
  std::vector<int> ids;
  for (int c : cells) {
    ids.clear();
    for (int k = global.cellOffsets[c]; k < global.cellOffsets[c + 1]; ++k)
      ids.push_back(localIndex[global.cellNodes[k]]);
    local.mesh.addCell(global.cellTypes[c], ids.data());
  }
  for (int f : faces) {
    ids.clear();
    for (int k = global.faceOffsets[f]; k < global.faceOffsets[f + 1]; ++k)
      ids.push_back(localIndex[global.faceNodes[k]]);
    local.mesh.addFace(global.faceMarkers[f], ids.data(), static_cast<int>(ids.size()));
  }
  return local;
}

LocalMesh distributeMesh(MPI_Comm comm, VolumeMesh&& globalOnRoot, Partitioner method) {
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  if (size == 1) {
    LocalMesh local;
    local.mesh = std::move(globalOnRoot);
    local.owned = local.mesh.nodeCountTotal();
    local.globalIds.resize(local.owned);
    std::iota(local.globalIds.begin(), local.globalIds.end(), std::int64_t{0});
    return local;
  }
  constexpr int tag = 7302;
  if (rank == 0) {
    const std::vector<int> owner = partitionNodes(globalOnRoot, size, method);
    for (int r = 1; r < size; ++r) {
      const std::vector<char> bytes = pack(extractLocalMesh(globalOnRoot, owner, r));
      const std::uint64_t count = bytes.size();
      MPI_Send(&count, 1, MPI_UINT64_T, r, tag, comm);
      MPI_Send(bytes.data(), static_cast<int>(count), MPI_BYTE, r, tag, comm);
    }
    LocalMesh mine = extractLocalMesh(globalOnRoot, owner, 0);
    globalOnRoot = VolumeMesh{};
    return mine;
  }
  std::uint64_t count;
  MPI_Recv(&count, 1, MPI_UINT64_T, 0, tag, comm, MPI_STATUS_IGNORE);
  std::vector<char> bytes(count);
  MPI_Recv(bytes.data(), static_cast<int>(count), MPI_BYTE, 0, tag, comm, MPI_STATUS_IGNORE);
  globalOnRoot = VolumeMesh{};
  return unpack(bytes);
}

Halo makeHalo(MPI_Comm comm, const LocalMesh& local) {
  return Halo(comm, local.owned, local.globalIds, local.ghostOwners);
}

} // namespace flow
