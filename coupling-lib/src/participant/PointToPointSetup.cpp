// initialize() of a participant in point-to-point mode (m2n:mpi, m2n:mpi-multiple-ports or
// single-job MPMD, without enforce-gather-scatter). The meshes travel once through the primaries —
// a provided mesh as the concatenation of its ranks' parts plus their vertex counts — and the
// receiving side partitions what it received (ReceivedPartition.cpp). From then on every rank keeps
// only its part: it maps, runs the coupling scheme (norms and inner products added over the ranks)
// and exchanges its samples with the partner ranks that share its vertices.
#include "participant/ParticipantImpl.hpp"

#include "m2n/InProcessChannel.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <numeric>

namespace tether::impl {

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

template <class F> void ParticipantImpl::onEveryRank(F&& f) {
  std::string error;
  try {
    f();
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (!distribution_.distributed()) {
    if (!error.empty())
      throw Error(error);
    return;
  }
  // The first failing rank's message reaches all ranks, so none waits in a later collective.
  const std::vector<int> mine(error.begin(), error.end());
  const auto all = distribution_.gather(std::span<const int>(mine));
  std::string first;
  for (std::size_t r = 0; r < all.size() && first.empty(); ++r)
    if (!all[r].empty())
      first = std::string(all[r].begin(), all[r].end()) +
              (r == 0 ? "" : " (on rank " + std::to_string(r) + ")");
  distribution_.shareOutcome(first);
}

std::vector<std::pair<std::string, std::string>>
ParticipantImpl::exchangedMeshes(const SchemeLink& link) const {
  // (receiver, mesh) in one order both participants derive from the shared configuration.
  std::vector<std::pair<std::string, std::string>> order;
  const std::string second = link.first == name_ ? link.partner : name_;
  for (const std::string& p : {link.first, second}) {
    const std::string& other = p == link.first ? second : link.first;
    for (const auto& r : config_.findParticipant(p)->receiveMeshes)
      if (r.from == other)
        order.emplace_back(p, r.mesh);
  }
  return order;
}

void ParticipantImpl::initializePointToPoint() {
  if (distribution_.distributed() && !participantConfig_->watchPoints.empty())
    throw NotSupportedError("watch points of participant '" + name_ +
                            "' on several ranks with point-to-point exchange; set "
                            "enforce-gather-scatter=\"true\" on its m2n");
  replica_.reset(); // every rank runs the scheme itself
  connect();
  // Provided meshes: the whole mesh for the partner and how many vertices each rank holds.
  MeshCopies wholes;
  for (auto& [meshName, state] : meshes_) {
    if (!state.provided)
      continue;
    mesh::Mesh local = state.mesh;
    gatherProvidedMesh(state); // on the primary: the whole mesh, rankVertices = the blocks
    if (distribution_.isPrimary()) {
      std::vector<int>& counts = wholes.counts[meshName];
      for (const auto& block : state.rankVertices)
        counts.push_back(static_cast<int>(block.size()));
      if (counts.empty())
        counts.push_back(state.mesh.vertexCount()); // one rank
      wholes.meshes.emplace(meshName, std::move(state.mesh));
    }
    state.mesh = std::move(local);
    state.rankVertices.clear();
  }
  onPrimary([&] { exchangeMeshes(&wholes); });
  for (SchemeLink& link : links_) {
    m2n::Channel& channel = *link.channel;
    for (const auto& [receiver, meshName] : exchangedMeshes(link)) {
      MeshState& state = meshes_.at(meshName);
      if (receiver == name_) {
        partitionReceivedMesh(state, wholes.counts[meshName], channel);
        continue;
      }
      std::vector<std::vector<int>> copies;
      onPrimary([&] {
        const std::vector<int> message = channel.receiveInts();
        copies.assign(distribution_.size(), message);
      });
      adoptCommunicationMap(state, distribution_.scatter(copies), channel);
    }
    channel.connectRankPairs(); // m2n:mpi-multiple-ports: one connection per rank pair
  }
  allocateFields();
  onEveryRank([&] { computeMappings(); });
  registerCouplingData();
  for (SchemeLink& link : links_) {
    if (distribution_.distributed()) {
      link.rankSum = link.channel->rankSum();
      link.scheme->setRankSum(link.rankSum.get());
    }
    link.channel->setControlShared(true);
  }
  if (distribution_.distributed())
    exporter_->setPiece(distribution_.rank());
  if (schemes_.sendsInitialData()) {
    if (!initialDataQueried_ && distribution_.isPrimary())
      logger_.warning("participant", "the configuration initializes data sent by '" + name_ +
                                         "', but requiresInitialData() was never called");
    pushWrittenData(std::nullopt);
  }
  schemes_.initialize();
  pullReadData();
}

void ParticipantImpl::checkSameStep(double dt) {
  if (!distribution_.distributed())
    return;
  if (pointToPoint_) {
    // A reduction that watches the partner while it waits (a blocking gather would not: a
    // primary stuck in it never sees a dead partner that another rank waits for).
    double range[2] = {dt, -dt};
    links_.front().rankSum->maximum(range);
    if (range[0] != dt || -range[1] != dt)
      throw Error("participant '" + name_ + "': its ranks advanced by different time steps (" +
                  std::to_string(-range[1]) + " to " + std::to_string(range[0]) +
                  "); all ranks of a participant must advance by the same time step");
    return;
  }
  const auto steps = distribution_.gather(std::span<const double>(&dt, 1));
  std::string error;
  if (distribution_.isPrimary())
    for (int r = 1; r < distribution_.size() && error.empty(); ++r)
      if (steps[r][0] != dt)
        error = "participant '" + name_ + "': rank " + std::to_string(r) + " advanced by " +
                std::to_string(steps[r][0]) + " but rank 0 by " + std::to_string(dt) +
                "; all ranks of a participant must advance by the same time step";
  distribution_.shareOutcome(error);
}

} // namespace tether::impl
