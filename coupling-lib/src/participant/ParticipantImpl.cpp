// Lifecycle of a participant: construction (configuration), initialize (connect, exchange
// meshes, set up mappings and the coupling scheme), advance, finalize.
#include "participant/ParticipantImpl.hpp"

#include "participant/GatherScatterMode.hpp"
#include "participant/PointToPointMode.hpp"

#include "m2n/InProcessChannel.hpp"
#include "m2n/MpiChannel.hpp"
#include "m2n/SocketChannel.hpp"
#include "utils/Mpi.hpp"

#include <tether/Error.hpp>

#include <cmath>
#include <cstdlib>

namespace tether::impl {

namespace {
double connectTimeout() {
  // TETHER_CONNECT_TIMEOUT (seconds) bounds only the connection set-up, never a receive.
  const char* timeout = std::getenv("TETHER_CONNECT_TIMEOUT");
  const double seconds = timeout ? std::atof(timeout) : 300.0;
  return seconds > 0 ? seconds : 300.0;
}
} // namespace

ParticipantImpl::ParticipantImpl(std::string_view name, std::string_view configFile, int rank,
                                 int size, const void* communicator)
    : name_(name), rank_(rank), size_(size), logger_(name_, rank), profiler_(name_, rank, size) {
  if (size < 1 || rank < 0 || rank >= size)
    throw Error("Participant '" + name_ + "': solverProcessIndex " + std::to_string(rank) +
                " must lie in 0.." + std::to_string(size - 1) + " for solverProcessSize " +
                std::to_string(size));
  if (size > 1) {
    if (m2n::inProcessCouplingActive())
      throw NotSupportedError("a participant on several ranks inside a tether::InProcessCoupling");
    utils::mpi::ensureInitialized();
    mpiUsed_ = true;
    MPI_Comm comm =
        communicator ? *static_cast<const MPI_Comm*>(communicator) : utils::mpi::applicationComm();
    int commRank = 0, commSize = 0;
    MPI_Comm_rank(comm, &commRank);
    MPI_Comm_size(comm, &commSize);
    if (commRank != rank || commSize != size)
      throw Error("Participant '" + name_ + "': solverProcessIndex " + std::to_string(rank) +
                  " / solverProcessSize " + std::to_string(size) +
                  " do not match the communicator (rank " + std::to_string(commRank) + " of " +
                  std::to_string(commSize) +
                  "); pass the solver's own communicator (MPMD launches: tether/MPI.hpp)");
    MPI_Comm own = MPI_COMM_NULL;
    MPI_Comm_dup(comm, &own);
    distribution_ = Distribution(own);
  }
  config_ = config::parseConfiguration(std::string(configFile));
  participantConfig_ = config_.findParticipant(name_);
  if (!participantConfig_) {
    std::string names;
    for (const auto& p : config_.participants)
      names += (names.empty() ? "'" : ", '") + p.name + "'";
    throw Error("participant '" + name_ + "' is not defined in " + config_.file + "; it defines " +
                names);
  }
  for (const config::CouplingSchemeConfig* s : config_.findCouplingSchemesOf(name_))
    for (const auto& [first, second] : s->pairs()) {
      if (first != name_ && second != name_)
        continue;
      SchemeLink& link = links_.emplace_back();
      link.config = s;
      link.first = first;
      link.partner = first == name_ ? second : first;
    }
  if (links_.empty())
    throw Error("participant '" + name_ + "' takes part in no coupling scheme in " + config_.file);
  logger_.configure(config_.log);
  for (const std::string& w : config_.warnings)
    logger_.warning("config", w);
  profiler_.configure(config_.profiling);
  profiler_.start("construction", true);

  for (const std::string& m : participantConfig_->provideMeshes)
    meshes_.emplace(m, MeshState(*config_.findMesh(m))).first->second.provided = true;
  for (const auto& r : participantConfig_->receiveMeshes)
    meshes_.emplace(r.mesh, MeshState(*config_.findMesh(r.mesh))).first->second.received = &r;
  for (const auto& w : participantConfig_->writeData)
    meshes_.at(w.mesh).fields[w.data].isWritten = true;
  for (const auto& r : participantConfig_->readData)
    meshes_.at(r.mesh).fields[r.data].isRead = true;
  for (auto& [meshName, state] : meshes_)
    for (const std::string& d : state.config->useData) {
      DataContext& f = state.fields[d];
      f.config = config_.findData(d);
      f.components = f.config->isVector ? state.config->dimensions : 1;
      f.waveform.setDegree(f.config->waveformDegree);
    }
  exporter_ = std::make_unique<exporting::Exporter>(name_, *participantConfig_);
  profiler_.stop();
  logger_.info("participant", "configured from " + config_.file + " (" +
                                  std::to_string(meshes_.size()) + " meshes)");
}

ParticipantImpl::~ParticipantImpl() {
  // A participant destroyed without finalize() (e.g. by an exception) still closes its channel,
  // so the partner fails with a clear message instead of waiting, and keeps its profile.
  for (SchemeLink& link : links_) {
    try {
      if (link.channel) {
        link.channel->close();
      } else if (m2n::inProcessCouplingActive()) {
        // Failed before connecting: tell a partner that already waits, instead of letting it
        // run into its timeout.
        m2n::connectInProcess(name_, link.partner)->close();
      }
    } catch (...) {
    }
  }
  try {
    while (profiler_.openSections() > 0)
      profiler_.stop();
    profiler_.write();
  } catch (...) {
  }
}

void ParticipantImpl::synchronizeRanks() {
  // <profiling synchronize="true">, preCICE's intra-participant synchronization: the ranks meet
  // before a timed call, so its time holds no rank's waiting for another.
  if (config_.profiling.synchronize && distribution_.distributed())
    MPI_Barrier(distribution_.comm());
}

void ParticipantImpl::requireState(State expected, const char* method) const {
  if (state_ == expected)
    return;
  static const char* names[] = {"before initialize()", "after initialize()", "after finalize()"};
  throw Error(std::string(method) + " must be called " + names[static_cast<int>(expected)] +
              ", but participant '" + name_ + "' is " + names[static_cast<int>(state_)]);
}

void ParticipantImpl::initialize() {
  requireState(State::Constructed, "initialize()");
  synchronizeRanks();
  auto scope = profiler_.scope("initialize", true);
  // One scheme per configuration; a multi scheme's controller has one link per other member.
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (i == 0 || links_[i - 1].config != links_[i].config)
      schemeStates_.push_back(
          std::make_unique<coupling::CouplingScheme>(*links_[i].config, name_, logger_, profiler_));
    links_[i].scheme = schemeStates_.back().get();
  }
  for (auto& scheme : schemeStates_)
    scheme->setSynchronizedExchanges(config_.profiling.synchronize);
  pointToPoint_ = usesPointToPoint();
  if (pointToPoint_)
    mode_ = std::make_unique<PointToPointMode>(*this);
  else
    mode_ = std::make_unique<GatherScatterMode>(*this);
  mode_->initialize();
  if (distribution_.isPrimary())
    for (auto& scheme : schemeStates_)
      scheme->writeIterationLogs();
  // Exports are written where the window ends run: the primary, or every rank point-to-point.
  if (exporter_->active() && (pointToPoint_ || distribution_.isPrimary()))
    exporter_->writeInitial(meshViews(true));
  state_ = State::Initialized;
  std::string partners;
  for (const SchemeLink& link : links_)
    partners += (partners.empty() ? "'" : ", '") + link.partner + "'";
  logger_.info("participant",
               std::string("initialized") + (pointToPoint_ ? " (point-to-point exchange)" : "") +
                   ": coupling with " + partners + ", " + std::to_string(windows().totalWindows()) +
                   " time windows of " + std::to_string(windows().windowSize()));
}

void ParticipantImpl::connect() {
  for (SchemeLink& link : links_) {
    connect(link);
    if (link.channel)
      link.scheme->setChannel(link.partner, *link.channel);
  }
  // Gather-scatter: only the primary holds channels and runs the schemes.
  if (links_.front().channel)
    for (auto& scheme : schemeStates_)
      schemes_.add(*scheme);
}

void ParticipantImpl::connect(SchemeLink& link) {
  auto scope = profiler_.scope("m2n.connect", true);
  const std::string& partner = link.partner;
  if (m2n::inProcessCouplingActive()) {
    link.channel = m2n::connectInProcess(name_, partner);
    return;
  }
  const config::M2NConfig* m2n = config_.findM2N(name_, partner);
  if (m2n->type == config::M2NType::Sockets) {
    onPrimary([&] { connectPrimary(link); });
    return;
  }
  // MPI transports: every rank takes part in the set-up (it is collective for m2n:mpi and MPMD).
  utils::mpi::ensureInitialized();
  mpiUsed_ = true;
  const MPI_Comm own = distribution_.distributed() ? distribution_.comm() : MPI_COMM_SELF;
  const bool mpmd = utils::mpi::isMpmd();
  const std::string transport =
      mpmd ? "MPI within this MPMD job"
           : (m2n->type == config::M2NType::Mpi ? "m2n:mpi" : "m2n:mpi-multiple-ports");
  logger_.info("m2n", "connecting to '" + partner + "' over " + transport +
                          (mpmd ? "" : " (exchange directory '" + m2n->exchangeDirectory + "')"));
  auto make = [&] {
    link.channel = mpmd ? m2n::connectMpmd(name_, partner, own, pointToPoint_)
                        : m2n::connectMpiPorts(*m2n, name_, own, connectTimeout(), pointToPoint_);
  };
  // Collective set-ups share their failures themselves; a primary-only one through onPrimary.
  if (mpmd || m2n->type == config::M2NType::Mpi || pointToPoint_)
    make();
  else
    onPrimary(make);
  logger_.info("m2n", "connected to '" + partner + "'");
}

void ParticipantImpl::connectPrimary(SchemeLink& link) {
  const config::M2NConfig* m2n = config_.findM2N(name_, link.partner);
  logger_.info("m2n", "connecting to '" + link.partner +
                          "' over m2n:sockets (exchange directory '" + m2n->exchangeDirectory +
                          "')");
  link.channel = m2n::connectSockets(*m2n, name_, connectTimeout());
  logger_.info("m2n", "connected to '" + link.partner + "'");
}

void ParticipantImpl::advance(double dt) {
  requireState(State::Initialized, "advance()");
  if (!windows().ongoing())
    throw Error("advance() called on participant '" + name_ +
                "' after the coupling has ended; check isCouplingOngoing() before advancing");
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw Error("advance(" + std::to_string(dt) + "): the time step size must be positive");
  const double allowed = windows().remaining();
  if (dt > allowed * (1.0 + 1e-10))
    throw Error("advance(" + std::to_string(dt) + ") exceeds the maximum time step size " +
                std::to_string(allowed) +
                " of the current time window; call "
                "getMaxTimeStepSize() and limit the solver's step to it");
  synchronizeRanks();
  auto scope = profiler_.scope("advance", true);
  mode_->advance(dt);
}

bool ParticipantImpl::usesPointToPoint() const {
  if (m2n::inProcessCouplingActive())
    return false;
  // m2n:mpi, m2n:mpi-multiple-ports, or MPMD (which connect() detects).
  auto pointToPoint = [&](const SchemeLink& link) {
    const config::M2NConfig* m2n = config_.findM2N(name_, link.partner);
    return m2n && !m2n->enforceGatherScatter && m2n->type != config::M2NType::Sockets;
  };
  const bool all = std::all_of(links_.begin(), links_.end(), pointToPoint);
  const bool none = std::none_of(links_.begin(), links_.end(), pointToPoint);
  // On one rank the two modes move the same data; on several, one mode serves all partners.
  if (!all && !none && distribution_.distributed())
    throw NotSupportedError("participant '" + name_ +
                            "' on several ranks exchanges point-to-point with some partners and "
                            "gather-scatter with others (m2n:sockets or enforce-gather-scatter); "
                            "give all its m2n the same kind");
  return all;
}

const coupling::TimeWindows& ParticipantImpl::windows() const {
  return mode_->windows();
}

void ParticipantImpl::startSchemes() {
  if (sendsInitialData()) {
    if (!initialDataQueried_ && distribution_.isPrimary())
      logger_.warning("participant", "the configuration initializes data sent by '" + name_ +
                                         "', but requiresInitialData() was never called");
    pushWrittenData(std::nullopt);
  }
  schemes_.initialize();
  pullReadData();
}

bool ParticipantImpl::stepSchemes(double dt) {
  schemes_.clearStepFlags();
  schemes_.addStep(dt);
  const auto& windows = schemes_.windows();
  pushWrittenData(windows.normalized(windows.elapsed()));
  return schemes_.windowEndReached();
}

void ParticipantImpl::completeWindowHere() {
  const auto& windows = schemes_.windows();
  const int window = windows.window();
  const double windowEndTime = windows.windowStart() + windows.windowSize();
  schemes_.completeWindow();
  pullReadData();
  if (exporter_->active()) {
    auto exportScope = profiler_.scope("export");
    const bool complete = schemes_.isTimeWindowComplete();
    exporter_->write(window, windowEndTime, complete, meshViews(complete));
  }
}

std::vector<exporting::MeshView> ParticipantImpl::meshViews(bool atWindowStart) const {
  std::vector<exporting::MeshView> views;
  for (const auto& [meshName, state] : meshes_) {
    exporting::MeshView view{&state.mesh, {}};
    for (const auto& [dataName, f] : state.fields)
      if (f.waveform.valueCount() == state.mesh.vertexCount() * f.components)
        view.fields.push_back({dataName, f.components,
                               f.isWritten     ? std::span<const double>(f.written)
                               : atWindowStart ? f.waveform.values(0)
                                               : f.waveform.last()});
    views.push_back(std::move(view));
  }
  return views;
}

void ParticipantImpl::finalize() {
  if (state_ == State::Finalized)
    throw Error("finalize() called twice on participant '" + name_ + "'");
  {
    auto scope = profiler_.scope("finalize", true);
    // In configuration order, as they were connected: a close that waits for the partner's
    // goodbye meets it.
    for (SchemeLink& link : links_) {
      if (link.channel)
        link.channel->close();
      link.rankSum.reset();
      link.channel.reset();
    }
    if (distribution_.distributed()) {
      MPI_Comm own = distribution_.comm();
      MPI_Barrier(own); // no rank leaves before the primary said goodbye to the partner
      MPI_Comm_free(&own);
      distribution_ = Distribution();
    }
    if (mpiUsed_)
      utils::mpi::finalizeIfOwned();
  }
  state_ = State::Finalized;
  const std::string file = profiler_.write();
  if (!file.empty())
    logger_.info("profiling", "timings written to " + file + "\n" + profiler_.summary());
}

bool ParticipantImpl::isCouplingOngoing() const {
  requireState(State::Initialized, "isCouplingOngoing()");
  return windows().ongoing();
}

bool ParticipantImpl::isTimeWindowComplete() const {
  requireState(State::Initialized, "isTimeWindowComplete()");
  return mode_->isTimeWindowComplete();
}

double ParticipantImpl::getMaxTimeStepSize() const {
  requireState(State::Initialized, "getMaxTimeStepSize()");
  return windows().ongoing() ? windows().remaining() : 0.0;
}

bool ParticipantImpl::requiresInitialData() {
  requireState(State::Constructed, "requiresInitialData()");
  initialDataQueried_ = true;
  return sendsInitialData();
}

bool ParticipantImpl::sendsInitialData() const {
  for (const SchemeLink& link : links_)
    for (const auto& e : link.config->exchanges)
      if (e.from == name_ && e.initialize)
        return true;
  return false;
}

bool ParticipantImpl::requiresWritingCheckpoint() {
  requireState(State::Initialized, "requiresWritingCheckpoint()");
  return mode_->requiresWritingCheckpoint();
}

bool ParticipantImpl::requiresReadingCheckpoint() {
  requireState(State::Initialized, "requiresReadingCheckpoint()");
  return mode_->requiresReadingCheckpoint();
}

void ParticipantImpl::startProfilingSection(std::string_view name) {
  profiler_.start(std::string(name), true);
}

void ParticipantImpl::stopLastProfilingSection() {
  profiler_.stop();
}

} // namespace tether::impl
