#include "utils/MpiRankSum.hpp"

#include <algorithm>
#include <vector>

namespace tether::utils {

MpiRankSum::MpiRankSum(MPI_Comm ranks, Wait wait) : ranks_(ranks), wait_(std::move(wait)) {
  if (ranks_ != MPI_COMM_NULL)
    MPI_Comm_rank(ranks_, &rank_);
}

void MpiRankSum::reduce(std::span<double> values, MPI_Op op) {
  if (ranks_ == MPI_COMM_NULL)
    return;
  const int count = static_cast<int>(values.size());
  std::vector<double> totals(values.size());
  MPI_Request request;
  MPI_Ireduce(values.data(), totals.data(), count, MPI_DOUBLE, op, 0, ranks_, &request);
  wait_(request, "combine values over its ranks");
  if (rank_ == 0)
    std::copy(totals.begin(), totals.end(), values.begin());
  MPI_Ibcast(values.data(), count, MPI_DOUBLE, 0, ranks_, &request);
  wait_(request, "share a message with its ranks");
}

} // namespace tether::utils
