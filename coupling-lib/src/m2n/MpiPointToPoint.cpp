// MpiChannel's point-to-point part: field samples rank to rank by communication map, the
// per-rank-pair connections of m2n:mpi-multiple-ports.
#include "m2n/MpiLink.hpp"

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <thread>

namespace tether::m2n::detail {
namespace {

// MPI_Comm_accept / MPI_Comm_connect cannot time out: a partner that died between the primaries'
// port exchange and the pair connections would leave a rank waiting forever. This thread ends
// the process with a message after the connect timeout instead (mpirun then ends its job).
class Watchdog {
public:
  Watchdog(double seconds, std::string message)
      : message_(std::move(message)), thread_([this, seconds] {
          std::unique_lock<std::mutex> lock(mutex_);
          if (!wake_.wait_for(lock, std::chrono::duration<double>(seconds),
                              [this] { return done_; })) {
            std::fprintf(stderr, "%s\n", message_.c_str());
            std::fflush(stderr);
            std::_Exit(1);
          }
        }) {}
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }

private:
  std::string message_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_; // last: starts once the members above exist
};

} // namespace

void MpiChannel::sendSample(const std::string& mesh, int components,
                            std::span<const double> values) {
  if (!pointToPoint())
    return send(values);
  const Plan& plan = planOf(mesh);
  const CommunicationMap& map = plan.map;
  const std::size_t c = components;
  if (static_cast<std::size_t>(plan.largestSent + 1) * c > values.size())
    throw Error("internal: communication map of mesh '" + mesh + "' exceeds the sample");
  buffers_.resize(std::max(buffers_.size(), map.sendRanks.size()));
  requests_.assign(map.sendRanks.size(), MPI_REQUEST_NULL);
  for (std::size_t k = 0; k < map.sendRanks.size(); ++k) {
    const std::vector<int>& vertices = map.sendVertices[k];
    const double* data = values.data() + std::max(plan.sendRuns[k], 0) * c;
    if (plan.sendRuns[k] < 0) {
      std::vector<double>& buffer = buffers_[k];
      buffer.resize(vertices.size() * c);
      for (std::size_t i = 0; i < vertices.size(); ++i)
        std::copy_n(values.data() + vertices[i] * c, c, buffer.data() + i * c);
      data = buffer.data();
    }
    const auto [comm, peer] = route(map.sendRanks[k]);
    check(MPI_Isend(data, static_cast<int>(vertices.size() * c), MPI_DOUBLE, peer, samplesTag, comm,
                    &requests_[k]),
          "send to");
  }
  waitAll(requests_, statuses_, "send its data");
}

void MpiChannel::receiveSample(const std::string& mesh, int components, std::span<double> values) {
  if (!pointToPoint())
    return receive(values);
  Plan& plan = planOf(mesh);
  const CommunicationMap& map = plan.map;
  const std::size_t c = components;
  const int vertexCount = static_cast<int>(values.size() / c);
  if (plan.vertexCount != vertexCount)
    findUncovered(plan, vertexCount);
  buffers_.resize(std::max(buffers_.size(), map.receiveRanks.size()));
  requests_.assign(map.receiveRanks.size(), MPI_REQUEST_NULL);
  std::vector<std::size_t> expected(map.receiveRanks.size());
  for (std::size_t k = 0; k < map.receiveRanks.size(); ++k) {
    expected[k] = map.receiveVertices[k].size() * c;
    double* data = values.data() + std::max(plan.receiveRuns[k], 0) * c;
    if (plan.receiveRuns[k] < 0) {
      buffers_[k].resize(expected[k]);
      data = buffers_[k].data();
    }
    const auto [comm, peer] = route(map.receiveRanks[k]);
    check(MPI_Irecv(data, static_cast<int>(expected[k]), MPI_DOUBLE, peer, samplesTag, comm,
                    &requests_[k]),
          "receive from");
  }
  // Vertices no partner rank sends (outside every partner rank's part) are zero.
  for (const auto& [begin, end] : plan.uncovered)
    std::fill(values.begin() + begin * c, values.begin() + end * c, 0.0);
  waitAll(requests_, statuses_, "receive data");
  for (std::size_t k = 0; k < map.receiveRanks.size(); ++k) {
    int count = 0;
    MPI_Get_count(&statuses_[k], MPI_DOUBLE, &count);
    if (static_cast<std::size_t>(count) != expected[k])
      sizeMismatch(expected[k], count);
    if (plan.receiveRuns[k] >= 0)
      continue;
    const std::vector<int>& vertices = map.receiveVertices[k];
    for (std::size_t i = 0; i < vertices.size(); ++i)
      std::copy_n(buffers_[k].data() + i * c, c, values.data() + vertices[i] * c);
  }
}

// m2n:mpi-multiple-ports: one MPI port and connection per pair of ranks that share vertices.
// The acceptor's ranks open a port per partner rank; the primaries pass the names on; then each
// rank accepts (or connects) its pairs in ascending partner rank: the globally smallest open
// pair is always next on both of its ends, so the sequence cannot deadlock.
void MpiChannel::connectRankPairs() {
  if (!perPair_)
    return;
  const Watchdog watchdog(timeoutSeconds_, "tether: '" + self_ + "' rank " + std::to_string(rank_) +
                                               " could not connect its rank " + "pairs with '" +
                                               partner_ + "' over " + transport_ + " within " +
                                               std::to_string(static_cast<int>(timeoutSeconds_)) +
                                               " s (TETHER_CONNECT_TIMEOUT); did '" + partner_ +
                                               "' fail during initialize()?");
  std::vector<int> peers;
  for (const auto& [mesh, plan] : plans_)
    for (const auto* ranks : {&plan.map.sendRanks, &plan.map.receiveRanks})
      peers.insert(peers.end(), ranks->begin(), ranks->end());
  std::sort(peers.begin(), peers.end());
  peers.erase(std::unique(peers.begin(), peers.end()), peers.end());
  // Port names as one text per rank: "peer name\n" lines.
  std::string mine;
  std::map<int, std::string> ports;
  if (acceptor_)
    for (int peer : peers) {
      char port[MPI_MAX_PORT_NAME] = {};
      MPI_Open_port(MPI_INFO_NULL, port);
      ports[peer] = port;
      mine += std::to_string(peer) + " " + port + "\n";
    }
  // The acceptor's primary gathers its ranks' texts and sends them (with the rank of each);
  // the connector's primary hands each of its ranks the lines addressed to it.
  const int ranks = size_;
  std::vector<std::string> perRank(ranks);
  if (acceptor_) {
    int length = static_cast<int>(mine.size());
    std::vector<int> lengths(ranks, length), offsets(ranks + 1, 0);
    if (intra_ != MPI_COMM_NULL)
      MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, intra_);
    for (int r = 0; r < ranks; ++r)
      offsets[r + 1] = offsets[r] + lengths[r];
    std::string all(offsets.back(), '\0');
    if (intra_ != MPI_COMM_NULL)
      MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(),
                  MPI_CHAR, 0, intra_);
    else
      all = mine;
    if (rank_ == 0) {
      std::vector<int> message; // [rank, length, chars...] per acceptor rank
      for (int r = 0; r < ranks; ++r) {
        message.insert(message.end(), {r, lengths[r]});
        message.insert(message.end(), all.begin() + offsets[r], all.begin() + offsets[r + 1]);
      }
      send(std::span<const int>(message));
    }
  } else {
    std::string text; // this rank's lines: "acceptorRank name\n"
    std::vector<int> lengths(ranks, 0), offsets(ranks + 1, 0);
    std::string all;
    if (rank_ == 0) {
      const std::vector<int> message = take<int>(MPI_INT, intsTag);
      for (std::size_t at = 0; at + 1 < message.size();) {
        const int acceptorRank = message[at], length = message[at + 1];
        const std::string lines(message.begin() + at + 2, message.begin() + at + 2 + length);
        at += 2 + length;
        std::istringstream in(lines);
        for (std::string peer, name; in >> peer >> name;)
          perRank.at(std::stoi(peer)) += std::to_string(acceptorRank) + " " + name + "\n";
      }
      for (int r = 0; r < ranks; ++r) {
        lengths[r] = static_cast<int>(perRank[r].size());
        offsets[r + 1] = offsets[r] + lengths[r];
        all += perRank[r];
      }
    }
    int length = lengths[0];
    if (intra_ != MPI_COMM_NULL) {
      MPI_Scatter(lengths.data(), 1, MPI_INT, &length, 1, MPI_INT, 0, intra_);
      text.resize(length);
      MPI_Scatterv(all.data(), lengths.data(), offsets.data(), MPI_CHAR, text.data(), length,
                   MPI_CHAR, 0, intra_);
    } else {
      text = all;
    }
    std::istringstream in(text);
    for (std::string peer, name; in >> peer >> name;)
      ports[std::stoi(peer)] = name;
  }
  for (int peer : peers) {
    const auto found = ports.find(peer);
    if (found == ports.end())
      throw Error("internal: '" + self_ + "' has no port for rank " + std::to_string(peer) +
                  " of '" + partner_ + "'");
    MPI_Comm pair = MPI_COMM_NULL;
    const int rc =
        acceptor_ ? MPI_Comm_accept(found->second.c_str(), MPI_INFO_NULL, 0, MPI_COMM_SELF, &pair)
                  : MPI_Comm_connect(found->second.c_str(), MPI_INFO_NULL, 0, MPI_COMM_SELF, &pair);
    if (acceptor_)
      MPI_Close_port(found->second.c_str());
    if (rc != MPI_SUCCESS)
      throw Error("'" + self_ + "' rank " + std::to_string(rank_) + " could not connect to rank " +
                  std::to_string(peer) + " of '" + partner_ + "' over " + transport_);
    MPI_Comm_set_errhandler(pair, MPI_ERRORS_RETURN);
    pairs_[peer] = pair;
  }
}

} // namespace tether::m2n::detail
