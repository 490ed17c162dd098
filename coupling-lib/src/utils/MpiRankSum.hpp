#pragma once
// Sums and maxima over the ranks of one participant on MPI (utils::RankSum): reduced to the
// primary, then broadcast, so every rank holds bit-identical totals (an allreduce may round
// differently per rank, and the ranks must decide alike). Non-blocking collectives completed by
// `wait` — the transport's watched wait, which notices a dead partner or another rank's abort
// while it waits (a blocking collective would not: a rank stuck in it never learns that the
// partner another rank waits for has gone).
#include "utils/RankSum.hpp"

#include <mpi.h>

#include <functional>

namespace tether::utils {

class MpiRankSum final : public RankSum {
public:
  using Wait = std::function<void(MPI_Request& request, const char* what)>;
  /// `ranks`: the participant's ranks (MPI_COMM_NULL: one rank, nothing to combine).
  MpiRankSum(MPI_Comm ranks, Wait wait);

  void sum(std::span<double> values) override { reduce(values, MPI_SUM); }
  void maximum(std::span<double> values) override { reduce(values, MPI_MAX); }

private:
  void reduce(std::span<double> values, MPI_Op op);

  MPI_Comm ranks_;
  int rank_ = 0;
  Wait wait_;
};

} // namespace tether::utils
