#pragma once
// A bidirectional, ordered message channel between two participants. The coupling scheme only
// knows this interface; transports (in-process now, MPI ports / MPMD / sockets later) implement
// it. Messages are whole buffers: one per data field per exchange, never per vertex.
#include "m2n/CommunicationMap.hpp"
#include "utils/RankSum.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace tether::m2n {

class Channel {
public:
  virtual ~Channel() = default;

  virtual void send(std::span<const double> values) = 0;
  virtual void send(std::span<const int> values) = 0;
  /// Blocks until the next message arrives; its size must equal values.size(). Implemented
  /// once here on top of receiveDoubles()/receiveInts(), for every transport.
  /// Transports that can receive straight into `values` override these.
  virtual void receive(std::span<double> values) { copyChecked(receiveDoubles(), values); }
  virtual void receive(std::span<int> values) { copyChecked(receiveInts(), values); }
  /// Blocks until the next message arrives and returns it whole.
  virtual std::vector<double> receiveDoubles() = 0;
  virtual std::vector<int> receiveInts() = 0;

  /// One sample of a field on `mesh`: this rank's values (vertex-major, `components` each).
  /// Whole-buffer transports send it as one message; the point-to-point exchange of a
  /// participant on several ranks sends each partner rank the values of the vertices they share.
  virtual void sendSample(const std::string& mesh, int components, std::span<const double> values) {
    (void)mesh, (void)components;
    send(values);
  }
  virtual void receiveSample(const std::string& mesh, int components, std::span<double> values) {
    (void)mesh, (void)components;
    receive(values);
  }

  /// Point-to-point transports: the vertices this rank exchanges with each partner rank for
  /// data on `mesh`. Others never get here (the participant asks pointToPoint() first).
  virtual bool pointToPoint() const { return false; }
  /// Point-to-point: while false (the set-up) control messages reach only the primary; once
  /// true (the coupling scheme runs on every rank) the primary shares them with all ranks.
  virtual void setControlShared(bool shared) { (void)shared; }
  /// After all communication maps are set: connections per rank pair, if the transport has them
  /// (m2n:mpi-multiple-ports). Every rank of both participants calls it at the same point.
  virtual void connectRankPairs() {}
  virtual void setCommunicationMap(const std::string& mesh, CommunicationMap map) {
    (void)map;
    throw Error("internal: the transport to '" + partner() +
                "' has no point-to-point exchange (mesh '" + mesh + "')");
  }

  /// Point-to-point: the sums over this participant's ranks (utils::MpiRankSum), their waits
  /// watching this channel's partner; nullptr where the transport has no ranks of its own.
  /// The channel must outlive it.
  virtual std::unique_ptr<utils::RankSum> rankSum() { return nullptr; }

  /// Name of the partner participant, for messages.
  virtual const std::string& partner() const = 0;
  /// Ends the connection; further sends are errors, the partner's receives fail cleanly.
  virtual void close() = 0;

protected:
  [[noreturn]] void sizeMismatch(std::size_t expected, std::size_t received) const {
    throw Error("expected " + std::to_string(expected) + " values from '" + partner() +
                "' but received " + std::to_string(received) +
                "; do both participants use the same configuration and meshes?");
  }

private:
  template <class T> void copyChecked(const std::vector<T>& message, std::span<T> values) {
    if (message.size() != values.size())
      sizeMismatch(values.size(), message.size());
    std::copy(message.begin(), message.end(), values.begin());
  }
};

} // namespace tether::m2n
