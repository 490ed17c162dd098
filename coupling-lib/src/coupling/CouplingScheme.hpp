#pragma once
// The coupling scheme of one participant: a state machine over (time window, iteration) for
// serial/parallel x explicit/implicit coupling and multi-coupling (preCICE v3 semantics). It
// exchanges waveforms with its peers over their Channels, measures convergence and runs the
// acceleration; it knows nothing of MPI, meshes or mappings — the participant maps before writing
// into and after reading from the CouplingData it registered.
// Peers: the other participant of a two-participant scheme; in coupling-scheme:multi the
// controller for every other participant (which then acts as the first participant of a
// parallel-implicit scheme), and every other participant for the controller (which receives all
// iterates, measures and accelerates over all of them, and answers each).
#include "acceleration/Acceleration.hpp"
#include "config/Configuration.hpp"
#include "coupling/ConvergenceMeasure.hpp"
#include "coupling/CouplingData.hpp"
#include "coupling/IterationLogs.hpp"
#include "coupling/TimeWindows.hpp"
#include "m2n/Channel.hpp"
#include "utils/Logger.hpp"
#include "utils/Profiler.hpp"
#include "utils/RankSum.hpp"

#include <memory>
#include <vector>

namespace tether::coupling {

class CouplingScheme {
public:
  CouplingScheme(const config::CouplingSchemeConfig& config, std::string localParticipant,
                 utils::Logger& logger, utils::Profiler& profiler);

  /// Data spread over the ranks of the participant (point-to-point exchange): every rank runs
  /// the scheme on its part and `ranks` adds convergence norms and acceleration inner products
  /// over them. Before initialize(); `ranks` must outlive the scheme.
  void setRankSum(utils::RankSum* ranks) { ranks_ = ranks; }
  /// <profiling synchronize="true">: before the data of an exchange, the two sides shake hands
  /// (preCICE's inter-participant synchronization), so the timed exchange holds no waiting.
  void setSynchronizedExchanges(bool on) { synchronized_ = on; }

  /// Registers a field this participant sends to (`sends`) or receives from `peer`. Before
  /// initialize().
  void addData(CouplingData data, bool sends, const std::string& peer);
  /// The channel to `peer`; every peer needs one before initialize(). It must outlive the scheme.
  void setChannel(const std::string& peer, m2n::Channel& channel);

  /// First participant of a two-participant scheme, or a non-controller of a multi scheme.
  bool isFirst() const { return isFirst_; }

  /// Exchanges initial data and, for the second participant of a serial scheme, receives the
  /// first window's data. The start samples of sent fields must hold the initial values.
  void initialize();
  /// Accounts for a solver step of size dt (already checked against maxTimeStepSize()).
  void addStep(double dt) { windows_.addStep(dt); }
  bool windowEndReached() const { return windows_.windowEndReached(); }
  /// At a window end: exchanges, measures convergence, accelerates, and moves on or repeats.
  void completeWindow();
  /// An explicit scheme whose participant repeats the window for another (implicit) scheme:
  /// back to the window start, the samples written in it dropped, nothing exchanged.
  void holdWindow();

  const TimeWindows& windows() const { return windows_; }
  bool isCouplingOngoing() const { return windows_.ongoing(); }
  bool isTimeWindowComplete() const { return windowComplete_; }
  double maxTimeStepSize() const { return windows_.remaining(); }
  int iteration() const { return iteration_; }
  bool isImplicit() const { return config_.isImplicit(); }
  bool requiresWritingCheckpoint() const { return writeCheckpoint_; }
  bool requiresReadingCheckpoint() const { return readCheckpoint_; }
  /// Writes preCICE's iterations (and, measuring, convergence) log of this implicit scheme in
  /// the working directory; called on one rank of the participant.
  void writeIterationLogs();
  /// Clears the checkpoint flags at the start of a solver step.
  /// At every advance(): the checkpoint requests and "window complete" describe the last step only.
  void clearStepFlags() { writeCheckpoint_ = readCheckpoint_ = windowComplete_ = false; }

private:
  struct Peer {
    std::string name;
    m2n::Channel* channel = nullptr;
    std::vector<CouplingData> sends, receives;
  };
  // FieldExchange.cpp: the wire format, per peer.
  void sendFields(Peer& peer);
  void receiveFields(Peer& peer, bool lagged);
  void sendInitialFields(Peer& peer);
  void receiveInitialFields(Peer& peer);
  void sendConvergence(Peer& peer, bool converged);
  bool receiveConvergence(Peer& peer);
  /// The handshake of setSynchronizedExchanges: sender ack → ← ack → receiver.
  void handshake(Peer& peer, bool sender);
  void receiveAll(bool lagged);
  void initializeMeasuresAndAcceleration();
  Peer& only() { return peers_.front(); } // two-participant schemes and non-controllers
  /// Second participant of an implicit scheme: measure, accelerate, decide.
  bool measureAndAccelerate();
  void gatherAccelerated(); // window ends and previous iterates into the acceleration buffers
  void accelerate();
  void moveToNextWindow();
  void startIterations();
  CouplingData* find(const std::string& data, const std::string& mesh);
  /// Whether d is received from a peer (otherwise it is sent to one).
  bool isReceived(const CouplingData& d) const;
  template <class F> void forEachData(F&& f);

  config::CouplingSchemeConfig config_;
  std::string local_;
  config::SchemeType type_; // a multi scheme runs as parallel-implicit
  bool isFirst_;
  utils::Logger& logger_;
  utils::Profiler& profiler_;
  TimeWindows windows_;
  std::vector<Peer> peers_;
  utils::RankSum* ranks_ = nullptr;
  bool synchronized_ = false;
  std::vector<ConvergenceMeasure> measures_;
  std::vector<acceleration::InnerProducts> measureProducts_; // one per measure
  acceleration::InnerProducts accelerationProducts_;
  std::unique_ptr<acceleration::Acceleration> acceleration_;
  std::vector<CouplingData*> accelerated_;
  std::vector<double> accelerationValues_, accelerationPrevious_; // reused buffers
  std::vector<double> messageBuffer_; // reused for every field message sent or received
  std::vector<double> zeros_;         // the first measurement's previous iterate
  int iteration_ = 1;
  int totalIterations_ = 0;
  std::unique_ptr<IterationLogs> logs_;
  bool windowComplete_ = false;
  bool maxIterationsReached_ = false; // known to the second participant only
  bool writeCheckpoint_ = false;
  bool readCheckpoint_ = false;
};

} // namespace tether::coupling
