#pragma once
// The MPI channel itself (internal to m2n/): control messages between the primaries, waits that
// watch the partner, and — in point-to-point mode — samples rank to rank (MpiPointToPoint.cpp)
// and the participant's sums over its ranks. Built by connectMpiPorts / connectMpmd
// (MpiChannel.cpp), which document the transports.
#include "m2n/Channel.hpp"
#include "m2n/Rendezvous.hpp"
#include "utils/MpiRankSum.hpp"

#include <tether/Error.hpp>

#include <mpi.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <ctime>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace tether::m2n::detail {

using Clock = std::chrono::steady_clock;
constexpr int doublesTag = 1, intsTag = 2, samplesTag = 3, abortTag = 4;
constexpr char goodbye = 'G';

class MpiChannel final : public Channel {
public:
  /// `inter` joins the two participants: their primaries only (gather-scatter) or all their
  /// ranks (point-to-point, `intra` = this participant's ranks; MPI_COMM_NULL on one rank or
  /// with gather-scatter). `watch` is the rendezvous socket on a primary, -1 elsewhere.
  /// `pairs` (m2n:mpi-multiple-ports, point-to-point): `inter` joins the primaries only (null
  /// on the other ranks) and samples travel over one connection per rank pair, made by
  /// connectRankPairs() once the communication maps are known; `acceptor` says which side
  /// opens the ports.
  MpiChannel(MPI_Comm inter, MPI_Comm intra, bool pointToPoint, int watch, std::string self,
             std::string partner, std::string transport, bool pairs = false, bool acceptor = false,
             double timeoutSeconds = 300.0)
      : inter_(inter), watch_(watch), self_(std::move(self)), partner_(std::move(partner)),
        transport_(std::move(transport)), perPair_(pairs), acceptor_(acceptor),
        timeoutSeconds_(timeoutSeconds) {
    if (inter_ != MPI_COMM_NULL)
      MPI_Comm_set_errhandler(inter_, MPI_ERRORS_RETURN);
    if (pointToPoint && !perPair_) {
      // Samples travel on their own communicator, so a control probe never matches one.
      MPI_Comm_dup(inter_, &samples_);
      MPI_Comm_set_errhandler(samples_, MPI_ERRORS_RETURN);
    }
    if (intra != MPI_COMM_NULL) {
      MPI_Comm_dup(intra, &intra_);
      MPI_Comm_rank(intra_, &rank_);
      MPI_Comm_size(intra_, &size_);
    }
  }
  ~MpiChannel() override { abandon(); }

  // Control messages (counts, times, convergence) come from and go to the partner's primary;
  // in point-to-point mode the primary shares what it received with the other ranks.
  void send(std::span<const double> v) override {
    if (rank_ == 0)
      post(v.data(), v.size(), MPI_DOUBLE, doublesTag);
  }
  void send(std::span<const int> v) override {
    if (rank_ == 0)
      post(v.data(), v.size(), MPI_INT, intsTag);
  }
  void receive(std::span<double> v) override {
    if (intra_ == MPI_COMM_NULL || !shareControl_)
      return takeInto(v.data(), v.size(), MPI_DOUBLE, doublesTag);
    Channel::receive(v); // the shared message, size-checked
  }
  void receive(std::span<int> v) override {
    if (intra_ == MPI_COMM_NULL || !shareControl_)
      return takeInto(v.data(), v.size(), MPI_INT, intsTag);
    Channel::receive(v);
  }
  std::vector<double> receiveDoubles() override {
    return takeShared<double>(MPI_DOUBLE, doublesTag);
  }
  std::vector<int> receiveInts() override { return takeShared<int>(MPI_INT, intsTag); }
  const std::string& partner() const override { return partner_; }

  bool pointToPoint() const override { return samples_ != MPI_COMM_NULL || perPair_; }
  void connectRankPairs() override;
  void setControlShared(bool shared) override { shareControl_ = shared; }
  void setCommunicationMap(const std::string& mesh, CommunicationMap map) override {
    Plan& plan = plans_[mesh];
    for (const auto& v : map.sendVertices) {
      plan.sendRuns.push_back(runStart(v));
      for (int vertex : v)
        plan.largestSent = std::max(plan.largestSent, vertex);
    }
    for (const auto& v : map.receiveVertices)
      plan.receiveRuns.push_back(runStart(v));
    plan.map = std::move(map);
  }
  void sendSample(const std::string& mesh, int components, std::span<const double> values) override;
  void receiveSample(const std::string& mesh, int components, std::span<double> values) override;

  /// The participant's sums over its ranks, completed by this channel's watched waits.
  std::unique_ptr<utils::RankSum> rankSum() override {
    return std::make_unique<utils::MpiRankSum>(
        intra_, [this](MPI_Request& request, const char* what) { waitOne(request, what); });
  }

  /// Finalize: say goodbye, wait for the partner's (or its end), then release the connection.
  void close() override {
    if (released_)
      return;
    if (watch_ >= 0) {
      ::send(watch_, &goodbye, 1, MSG_NOSIGNAL);
      while (!partnerSaidGoodbye_ && !partnerEnded_) {
        int flag = 0;
        MPI_Iprobe(0, MPI_ANY_TAG, inter_, &flag, MPI_STATUS_IGNORE); // keeps MPI progressing
        if (waitReadable(watch_, 100))
          readSideChannel();
      }
    }
    release();
  }
  /// Destruction without finalize (an exception): end at once; the partner sees end of stream.
  void abandon() {
    if (released_)
      return;
    release();
  }

private:
  void release() {
    if (watch_ >= 0) {
      ::shutdown(watch_, SHUT_RDWR);
      ::close(watch_);
      watch_ = -1;
    }
    for (auto& [peer, comm] : pairs_)
      MPI_Comm_free(&comm);
    pairs_.clear();
    for (MPI_Comm* c : {&samples_, &intra_, &inter_})
      if (*c != MPI_COMM_NULL)
        MPI_Comm_free(c);
    released_ = true;
  }

  // Reads what the side channel holds: goodbyes, or the end of stream of a partner that died.
  void readSideChannel() {
    char byte = 0;
    const ssize_t n = ::recv(watch_, &byte, 1, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR))
      partnerEnded_ = true;
    else if (n == 1 && byte == goodbye)
      partnerSaidGoodbye_ = true;
  }

  // Only a primary watches the rendezvous socket. When it finds the partner gone it tells this
  // participant's other ranks, which may be waiting for a partner rank that will never send.
  void failAll(const std::string& message) {
    if (intra_ != MPI_COMM_NULL && !abortSent_) {
      abortSent_ = true;
      abortMessage_ = message;
      for (int r = 0; r < size_; ++r)
        if (r != rank_) {
          MPI_Request request;
          MPI_Isend(abortMessage_.data(), static_cast<int>(abortMessage_.size()), MPI_CHAR, r,
                    abortTag, intra_, &request);
          MPI_Request_free(&request);
        }
    }
    throw Error(message);
  }
  void checkAbortNotice() {
    if (intra_ == MPI_COMM_NULL)
      return;
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, abortTag, intra_, &flag, &status);
    if (!flag)
      return;
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string message(length, '\0');
    MPI_Recv(message.data(), length, MPI_CHAR, status.MPI_SOURCE, abortTag, intra_,
             MPI_STATUS_IGNORE);
    throw Error(message + " (rank " + std::to_string(status.MPI_SOURCE) + " of '" + self_ +
                "' noticed; this is rank " + std::to_string(rank_) + ")");
  }

  // Waits until done() holds: spins for 2 ms (a partner that answers soon costs no latency;
  // a sleep would cost the kernel's timer slack, ~50 us, each time), then sleeps in growing
  // steps of at most 1 ms (a long wait costs no CPU). The side channel wakes the sleep at once
  // when the partner ends.
  // done() may consume what it waits for (a matched probe), so every call that returns true
  // ends the wait at once: calling it again would lose a message.
  void waitFor(const std::function<bool()>& done, const char* what) {
    const auto start = Clock::now();
    Clock::time_point goodbyeSeen{}, endSeen{};
    while (!done()) {
      const auto waited = Clock::now() - start;
      if (waited < std::chrono::milliseconds(2))
        continue;
      checkAbortNotice();
      const long sleepNs = std::clamp<long>(
          std::chrono::duration_cast<std::chrono::nanoseconds>(waited).count() / 20, 5000, 1000000);
      if (watch_ >= 0 && !partnerSaidGoodbye_ && !partnerEnded_) {
        pollfd p{watch_, POLLIN, 0};
        const timespec ts{0, sleepNs};
        if (::ppoll(&p, 1, &ts, nullptr) > 0)
          readSideChannel();
      } else {
        std::this_thread::sleep_for(std::chrono::nanoseconds(sleepNs));
      }
      if (partnerEnded_ && !partnerSaidGoodbye_) {
        // What it sent before it ended may still be on its way (MPI's own connection is not
        // the side channel): give it a second before calling the partner gone.
        if (endSeen == Clock::time_point{})
          endSeen = Clock::now();
        if (Clock::now() - endSeen < std::chrono::seconds(1))
          continue;
        if (done())
          return;
        failAll("'" + partner_ + "' ended (failed or was killed) while '" + self_ +
                "' was waiting to " + what + " over " + transport_);
      }
      if (partnerSaidGoodbye_) {
        // Messages sent before the goodbye may still be in flight: give them two seconds.
        if (goodbyeSeen == Clock::time_point{})
          goodbyeSeen = Clock::now();
        else if (Clock::now() - goodbyeSeen > std::chrono::seconds(2)) {
          if (done())
            return;
          failAll("'" + partner_ + "' finalized while '" + self_ + "' was waiting to " + what +
                  " over " + transport_ +
                  "; the two participants disagree on the number of time windows or "
                  "iterations");
        }
      }
    }
  }
  void waitAll(std::vector<MPI_Request>& requests, std::vector<MPI_Status>& statuses,
               const char* what) {
    statuses.resize(requests.size());
    waitFor(
        [&] {
          int flag = 0;
          check(MPI_Testall(static_cast<int>(requests.size()), requests.data(), &flag,
                            statuses.data()),
                what);
          return flag != 0;
        },
        what);
  }

  void check(int rc, const char* what) const {
    if (rc == MPI_SUCCESS)
      return;
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(rc, text, &length);
    throw Error("'" + self_ + "' failed to " + what + " '" + partner_ + "' over " + transport_ +
                ": " + std::string(text, length));
  }

  void post(const void* data, std::size_t count, MPI_Datatype type, int tag) {
    if (inter_ == MPI_COMM_NULL)
      throw Error("'" + self_ + "' sent data to '" + partner_ + "' after closing the connection");
    MPI_Request request;
    check(MPI_Isend(data, static_cast<int>(count), type, 0, tag, inter_, &request), "send to");
    waitFor(
        [&] {
          int flag = 0;
          check(MPI_Test(&request, &flag, MPI_STATUS_IGNORE), "send to");
          return flag != 0;
        },
        "send its data");
  }

  // Waits for the next message, checks its type; returns its handle and element count.
  std::pair<MPI_Message, int> probe(MPI_Datatype type, int tag) {
    if (inter_ == MPI_COMM_NULL)
      throw Error("'" + self_ + "' waits for '" + partner_ + "' after closing the connection");
    MPI_Message message = MPI_MESSAGE_NULL;
    MPI_Status status;
    waitFor(
        [&] {
          int flag = 0;
          check(MPI_Improbe(0, MPI_ANY_TAG, inter_, &flag, &message, &status), "receive from");
          return flag != 0;
        },
        "receive data");
    if (status.MPI_TAG != tag)
      throw Error("internal: message from '" + partner_ + "' to '" + self_ +
                  "' has an unexpected type; the two participants are out of step");
    int count = 0;
    MPI_Get_count(&status, type, &count);
    return {message, count};
  }

  template <class T> std::vector<T> take(MPI_Datatype type, int tag) {
    auto [message, count] = probe(type, tag);
    std::vector<T> values(count);
    check(MPI_Mrecv(values.data(), count, type, &message, MPI_STATUS_IGNORE), "receive from");
    return values;
  }

  /// take() on the primary; point-to-point mode hands the message (or the primary's failure)
  /// to the other ranks, which run the same scheme and need the same control messages.
  template <class T> std::vector<T> takeShared(MPI_Datatype type, int tag) {
    if (intra_ == MPI_COMM_NULL || !shareControl_)
      return take<T>(type, tag);
    std::vector<T> values;
    std::string error;
    if (rank_ == 0) {
      try {
        values = take<T>(type, tag);
      } catch (const Error& e) {
        error = e.what();
      }
    }
    int header[2] = {static_cast<int>(error.size()), static_cast<int>(values.size())};
    broadcast(header, 2, MPI_INT);
    if (header[0] > 0) {
      error.resize(header[0]);
      broadcast(error.data(), header[0], MPI_CHAR);
      throw Error(error);
    }
    values.resize(header[1]);
    broadcast(values.data(), header[1], type);
    return values;
  }
  void broadcast(void* data, int count, MPI_Datatype type) {
    MPI_Request request;
    MPI_Ibcast(data, count, type, 0, intra_, &request);
    waitOne(request, "share a message with its ranks");
  }
  void waitOne(MPI_Request& request, const char* what) {
    waitFor(
        [&] {
          int flag = 0;
          MPI_Test(&request, &flag, MPI_STATUS_IGNORE);
          return flag != 0;
        },
        what);
  }

  template <class T> void takeInto(T* data, std::size_t size, MPI_Datatype type, int tag) {
    auto [message, count] = probe(type, tag);
    if (static_cast<std::size_t>(count) != size) {
      std::vector<T> discard(count);
      MPI_Mrecv(discard.data(), count, type, &message, MPI_STATUS_IGNORE);
      sizeMismatch(size, count);
    }
    check(MPI_Mrecv(data, count, type, &message, MPI_STATUS_IGNORE), "receive from");
  }

  /// Where the samples for a partner rank go: the all-ranks communicator, or that pair's own.
  std::pair<MPI_Comm, int> route(int partnerRank) const {
    if (!perPair_)
      return {samples_, partnerRank};
    const auto found = pairs_.find(partnerRank);
    if (found == pairs_.end())
      throw Error("internal: no connection to rank " + std::to_string(partnerRank) + " of '" +
                  partner_ + "'");
    return {found->second, 0};
  }

  // A vertex list that is one ascending run (first, first+1, ...) is sent from and received
  // into the sample's own buffer: no packing (1 + 1 ranks, and block partitions, mostly).
  struct Plan {
    CommunicationMap map;
    std::vector<int> sendRuns, receiveRuns;     // first vertex of the run, -1: not one run
    int largestSent = -1;                       // vertex index, checked against each sample
    int vertexCount = -1;                       // of the last sample received: uncovered is for it
    std::vector<std::pair<int, int>> uncovered; // [begin, end) vertices no partner rank sends
  };
  static int runStart(const std::vector<int>& v) {
    for (std::size_t i = 1; i < v.size(); ++i)
      if (v[i] != v[0] + static_cast<int>(i))
        return -1;
    return v.empty() ? -1 : v[0];
  }
  static void findUncovered(Plan& plan, int vertexCount) {
    std::vector<char> covered(vertexCount, 0);
    for (const auto& list : plan.map.receiveVertices)
      for (int v : list)
        covered.at(v) = 1;
    plan.uncovered.clear();
    for (int v = 0; v < vertexCount;) {
      if (covered[v]) {
        ++v;
        continue;
      }
      const int begin = v;
      while (v < vertexCount && !covered[v])
        ++v;
      plan.uncovered.emplace_back(begin, v);
    }
    plan.vertexCount = vertexCount;
  }

  Plan& planOf(const std::string& mesh) {
    const auto found = plans_.find(mesh);
    if (found == plans_.end())
      throw Error("internal: no point-to-point communication map for mesh '" + mesh + "'");
    return found->second;
  }

  MPI_Comm inter_;
  MPI_Comm samples_ = MPI_COMM_NULL; // point-to-point field samples
  MPI_Comm intra_ = MPI_COMM_NULL;   // this participant's ranks (point-to-point only)
  int rank_ = 0, size_ = 1;
  int watch_; // rendezvous socket on a primary between jobs, -1 otherwise
  std::string self_, partner_, transport_;
  bool partnerEnded_ = false, partnerSaidGoodbye_ = false;
  bool abortSent_ = false;
  bool shareControl_ = false;
  bool released_ = false;
  bool perPair_ = false, acceptor_ = false;
  double timeoutSeconds_;         // of the rank-pair connections (multiple ports)
  std::map<int, MPI_Comm> pairs_; // partner rank -> its own connection (multiple ports)
  std::string abortMessage_;      // alive until the notices are sent
  std::map<std::string, Plan, std::less<>> plans_;
  std::vector<std::vector<double>> buffers_; // one per partner rank of the current sample
  std::vector<MPI_Request> requests_;
  std::vector<MPI_Status> statuses_;
};

} // namespace tether::m2n::detail
