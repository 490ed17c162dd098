#pragma once
// The local numbering of a mesh distributed over MPI ranks, and the ghost exchange.
//
// Each rank owns a set of nodes and holds, besides them, one layer of ghost nodes: the other
// nodes of every cell that touches an owned node. Local numbering puts the owned nodes first
// (0 .. owned-1) and the ghosts after them. Metrics, residuals and Jacobian rows are complete
// for owned nodes only; ghost values are copies refreshed from their owners by exchange().
// A default-constructed Halo is serial: every node is owned and nothing is communicated.
#include <mpi.h>

#include <cstdint>
#include <type_traits>
#include <vector>

namespace flow {

class Halo {
public:
  Halo() = default;
  /// Serial numbering of n nodes.
  static Halo serial(int nodes);
  /// Collective over comm. globalIds: the mesh-file node number of every local node (owned
  /// first); ghostOwners: the rank owning each ghost (size = local - owned).
  Halo(MPI_Comm comm, int owned, std::vector<std::int64_t> globalIds, std::vector<int> ghostOwners);

  bool distributed() const { return distributed_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  int owned() const { return owned_; }
  int local() const { return static_cast<int>(globalIds_.size()); }
  bool isOwned(int localNode) const { return localNode < owned_; }
  /// Mesh-file node number of a local node.
  std::int64_t globalId(int localNode) const { return globalIds_[localNode]; }
  const std::vector<std::int64_t>& globalIds() const { return globalIds_; }
  /// Row block of each local node in the distributed PETSc matrices: owned nodes of rank r are
  /// numbered contiguously from firstRow() of that rank.
  const std::vector<std::int64_t>& rows() const { return rows_; }
  std::int64_t firstRow() const { return firstRow_; }
  std::int64_t globalNodes() const { return globalNodes_; }
  /// Nodes this rank sends to / receives from each neighbour rank in exchange().
  int neighbourRanks() const { return static_cast<int>(neighbours_.size()); }

  /// Copies every owned value to the ranks that hold the node as a ghost (collective).
  template <class T> void exchange(std::vector<T>& values) const {
    static_assert(std::is_trivially_copyable_v<T>);
    if (distributed_)
      exchangeBytes(reinterpret_cast<char*>(values.data()), sizeof(T));
  }
  /// Sums over all ranks (collective; identity when serial).
  double sum(double value) const;
  void sum(double* values, int count) const;
  double min(double value) const;
  double max(double value) const;
  bool any(bool value) const;
  /// Every rank's values concatenated in rank order, on every rank (collective).
  std::vector<double> allGather(const std::vector<double>& mine) const;
  /// The same on rank 0 only (the other ranks get an empty vector).
  std::vector<double> gather(const std::vector<double>& mine) const;

private:
  void exchangeBytes(char* values, std::size_t bytesPerNode) const;
  std::vector<double> collect(const std::vector<double>& mine, bool everywhere) const;

  bool distributed_ = false;
  MPI_Comm comm_ = MPI_COMM_SELF;
  int rank_ = 0, size_ = 1, owned_ = 0;
  std::vector<std::int64_t> globalIds_, rows_;
  std::int64_t firstRow_ = 0, globalNodes_ = 0;
  struct Neighbour {
    int rank;
    std::vector<int> send, receive; // local node indices
  };
  std::vector<Neighbour> neighbours_;
  mutable std::vector<std::vector<char>> sendBuffers_, receiveBuffers_;
};

} // namespace flow
