#include "comm/Halo.hpp"

#include <cstring>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace flow {
namespace {
constexpr int haloTag = 7301;
} // namespace

Halo Halo::serial(int nodes) {
  Halo h;
  h.owned_ = nodes;
  h.globalIds_.resize(nodes);
  std::iota(h.globalIds_.begin(), h.globalIds_.end(), std::int64_t{0});
  h.rows_ = h.globalIds_;
  h.globalNodes_ = nodes;
  return h;
}

Halo::Halo(MPI_Comm comm, int owned, std::vector<std::int64_t> globalIds,
           std::vector<int> ghostOwners)
    : comm_(comm), owned_(owned), globalIds_(std::move(globalIds)) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  distributed_ = size_ > 1;
  const int local = static_cast<int>(globalIds_.size());
  if (static_cast<int>(ghostOwners.size()) != local - owned_)
    throw std::logic_error("Halo: one owner rank per ghost node expected");
  // Rows: owned nodes contiguous per rank, in rank order.
  std::int64_t mine = owned_;
  MPI_Exscan(&mine, &firstRow_, 1, MPI_INT64_T, MPI_SUM, comm_);
  if (rank_ == 0)
    firstRow_ = 0;
  MPI_Allreduce(&mine, &globalNodes_, 1, MPI_INT64_T, MPI_SUM, comm_);
  rows_.assign(local, -1);
  for (int i = 0; i < owned_; ++i)
    rows_[i] = firstRow_ + i;

  // Each rank asks the owner of each of its ghosts for it, by global id.
  std::map<int, std::vector<int>> wanted; // owner rank -> local ghost indices
  for (int g = owned_; g < local; ++g) {
    const int owner = ghostOwners[g - owned_];
    if (owner == rank_ || owner < 0 || owner >= size_)
      throw std::logic_error("Halo: ghost node " + std::to_string(globalIds_[g]) +
                             " has an invalid owner rank " + std::to_string(owner));
    wanted[owner].push_back(g);
  }
  std::vector<int> requestCounts(size_, 0), offerCounts(size_, 0);
  for (const auto& [owner, ghosts] : wanted)
    requestCounts[owner] = static_cast<int>(ghosts.size());
  MPI_Alltoall(requestCounts.data(), 1, MPI_INT, offerCounts.data(), 1, MPI_INT, comm_);
  std::vector<int> sendDispl(size_ + 1, 0), receiveDispl(size_ + 1, 0);
  for (int r = 0; r < size_; ++r) {
    sendDispl[r + 1] = sendDispl[r] + requestCounts[r];
    receiveDispl[r + 1] = receiveDispl[r] + offerCounts[r];
  }
  std::vector<std::int64_t> requests(sendDispl[size_]), asked(receiveDispl[size_]);
  for (const auto& [owner, ghosts] : wanted)
    for (std::size_t k = 0; k < ghosts.size(); ++k)
      requests[sendDispl[owner] + k] = globalIds_[ghosts[k]];
  MPI_Alltoallv(requests.data(), requestCounts.data(), sendDispl.data(), MPI_INT64_T, asked.data(),
                offerCounts.data(), receiveDispl.data(), MPI_INT64_T, comm_);
  std::unordered_map<std::int64_t, int> ownedIndex;
  for (int i = 0; i < owned_; ++i)
    ownedIndex[globalIds_[i]] = i;
  for (int r = 0; r < size_; ++r) {
    if (requestCounts[r] == 0 && offerCounts[r] == 0)
      continue;
    Neighbour n{r, {}, {}};
    for (int k = receiveDispl[r]; k < receiveDispl[r + 1]; ++k) {
      const auto it = ownedIndex.find(asked[k]);
      if (it == ownedIndex.end())
        throw std::logic_error("Halo: rank " + std::to_string(r) + " expects node " +
                               std::to_string(asked[k]) + " from rank " + std::to_string(rank_) +
                               ", which does not own it");
      n.send.push_back(it->second);
    }
    if (wanted.count(r))
      n.receive = wanted[r];
    neighbours_.push_back(std::move(n));
  }
  sendBuffers_.resize(neighbours_.size());
  receiveBuffers_.resize(neighbours_.size());
  exchange(rows_);
}

void Halo::exchangeBytes(char* values, std::size_t bytes) const {
  std::vector<MPI_Request> requests;
  requests.reserve(2 * neighbours_.size());
  for (std::size_t k = 0; k < neighbours_.size(); ++k) {
    const Neighbour& n = neighbours_[k];
    receiveBuffers_[k].resize(n.receive.size() * bytes);
    if (!n.receive.empty()) {
      requests.emplace_back();
      MPI_Irecv(receiveBuffers_[k].data(), static_cast<int>(receiveBuffers_[k].size()), MPI_BYTE,
                n.rank, haloTag, comm_, &requests.back());
    }
  }
  for (std::size_t k = 0; k < neighbours_.size(); ++k) {
    const Neighbour& n = neighbours_[k];
    sendBuffers_[k].resize(n.send.size() * bytes);
    for (std::size_t s = 0; s < n.send.size(); ++s)
      std::memcpy(sendBuffers_[k].data() + s * bytes, values + n.send[s] * bytes, bytes);
    if (!n.send.empty()) {
      requests.emplace_back();
      MPI_Isend(sendBuffers_[k].data(), static_cast<int>(sendBuffers_[k].size()), MPI_BYTE, n.rank,
                haloTag, comm_, &requests.back());
    }
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  for (std::size_t k = 0; k < neighbours_.size(); ++k) {
    const Neighbour& n = neighbours_[k];
    for (std::size_t s = 0; s < n.receive.size(); ++s)
      std::memcpy(values + n.receive[s] * bytes, receiveBuffers_[k].data() + s * bytes, bytes);
  }
}

double Halo::sum(double value) const {
  sum(&value, 1);
  return value;
}

void Halo::sum(double* values, int count) const {
  if (distributed_)
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, comm_);
}

double Halo::min(double value) const {
  if (distributed_)
    MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return value;
}

double Halo::max(double value) const {
  if (distributed_)
    MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return value;
}

bool Halo::any(bool value) const {
  int v = value ? 1 : 0;
  if (distributed_)
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MAX, comm_);
  return v != 0;
}

std::vector<double> Halo::allGather(const std::vector<double>& mine) const {
  return collect(mine, true);
}

std::vector<double> Halo::gather(const std::vector<double>& mine) const {
  return collect(mine, false);
}

std::vector<double> Halo::collect(const std::vector<double>& mine, bool everywhere) const {
  if (!distributed_)
    return mine;
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(size_), displ(size_ + 1, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  for (int r = 0; r < size_; ++r)
    displ[r + 1] = displ[r] + counts[r];
  std::vector<double> all(everywhere || rank_ == 0 ? displ[size_] : 0);
  if (everywhere)
    MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displ.data(),
                   MPI_DOUBLE, comm_);
  else
    MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displ.data(), MPI_DOUBLE,
                0, comm_);
  return all;
}

} // namespace flow
