// A participant in point-to-point mode (m2n:mpi, m2n:mpi-multiple-ports or single-job MPMD,
// without enforce-gather-scatter). The meshes travel once through the primaries — a provided mesh
// as the concatenation of its ranks' parts plus their vertex counts — and the receiving side
// partitions what it received: its primary gathers every rank's needs, partitions the mesh
// (partition/ReceivedMeshPartition: what each rank keeps, who owns what, the overlap, the
// communication maps with the provider's ranks), sends the provider its half and scatters the
// parts. From then on every rank keeps only its part: it maps, runs the coupling schemes (norms
// and inner products added over the ranks) and exchanges its samples with the partner ranks that
// share its vertices.
#include "participant/PointToPointMode.hpp"

#include "partition/ReceivedMeshPartition.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <numeric>

namespace tether::impl {
namespace {

// A partner rank's lists; ranks without shared vertices are left out of the map.
void addPeer(m2n::CommunicationMap& map, int rank, std::vector<int> sends,
             std::vector<int> receives) {
  if (!sends.empty()) {
    map.sendRanks.push_back(rank);
    map.sendVertices.push_back(std::move(sends));
  }
  if (!receives.empty()) {
    map.receiveRanks.push_back(rank);
    map.receiveVertices.push_back(std::move(receives));
  }
}

} // namespace

template <class F> void PointToPointMode::onEveryRank(F&& f) {
  std::string error;
  try {
    f();
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (!p_.distribution_.distributed()) {
    if (!error.empty())
      throw Error(error);
    return;
  }
  // The first failing rank's message reaches all ranks, so none waits in a later collective.
  const std::vector<int> mine(error.begin(), error.end());
  const auto all = p_.distribution_.gather(std::span<const int>(mine));
  std::string first;
  for (std::size_t r = 0; r < all.size() && first.empty(); ++r)
    if (!all[r].empty())
      first = std::string(all[r].begin(), all[r].end()) +
              (r == 0 ? "" : " (on rank " + std::to_string(r) + ")");
  p_.distribution_.shareOutcome(first);
}

std::vector<std::pair<std::string, std::string>>
PointToPointMode::exchangedMeshes(const SchemeLink& link) const {
  // (receiver, mesh) in one order both participants derive from the shared configuration.
  std::vector<std::pair<std::string, std::string>> order;
  const std::string second = link.first == p_.name_ ? link.partner : p_.name_;
  for (const std::string& p : {link.first, second}) {
    const std::string& other = p == link.first ? second : link.first;
    for (const auto& r : p_.config_.findParticipant(p)->receiveMeshes)
      if (r.from == other)
        order.emplace_back(p, r.mesh);
  }
  return order;
}

void PointToPointMode::initialize() {
  if (p_.distribution_.distributed() && !p_.participantConfig_->watchPoints.empty())
    throw NotSupportedError("watch points of participant '" + p_.name_ +
                            "' on several ranks with point-to-point exchange; set "
                            "enforce-gather-scatter=\"true\" on its m2n");
  p_.connect();
  // Provided meshes: the whole mesh for the partner and how many vertices each rank holds.
  MeshCopies wholes;
  for (auto& [meshName, state] : p_.meshes_) {
    if (!state.provided)
      continue;
    mesh::Mesh local = state.mesh;
    p_.gatherProvidedMesh(state); // on the primary: the whole mesh, rankVertices = the blocks
    if (p_.distribution_.isPrimary()) {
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
  p_.onPrimary([&] { p_.exchangeMeshes(&wholes); });
  for (SchemeLink& link : p_.links_) {
    m2n::Channel& channel = *link.channel;
    for (const auto& [receiver, meshName] : exchangedMeshes(link)) {
      MeshState& state = p_.meshes_.at(meshName);
      if (receiver == p_.name_) {
        partitionReceivedMesh(state, wholes.counts[meshName], channel);
        continue;
      }
      std::vector<std::vector<int>> copies;
      p_.onPrimary([&] {
        const std::vector<int> message = channel.receiveInts();
        copies.assign(p_.distribution_.size(), message);
      });
      adoptCommunicationMap(state, p_.distribution_.scatter(copies), channel);
    }
    channel.connectRankPairs(); // m2n:mpi-multiple-ports: one connection per rank pair
  }
  p_.allocateFields();
  onEveryRank([&] { p_.computeMappings(); });
  p_.registerCouplingData();
  for (SchemeLink& link : p_.links_) {
    if (p_.distribution_.distributed()) {
      link.rankSum = link.channel->rankSum();
      link.scheme->setRankSum(link.rankSum.get());
    }
    link.channel->setControlShared(true);
  }
  if (p_.distribution_.distributed())
    p_.exporter_->setPiece(p_.distribution_.rank());
  p_.startSchemes();
}

void PointToPointMode::advance(double dt) {
  checkSameStep(dt);
  if (p_.stepSchemes(dt))
    p_.completeWindowHere();
}

void PointToPointMode::checkSameStep(double dt) {
  if (!p_.distribution_.distributed())
    return;
  // A reduction that watches the partner while it waits (a blocking gather would not: a
  // primary stuck in it never sees a dead partner that another rank waits for).
  double range[2] = {dt, -dt};
  p_.links_.front().rankSum->maximum(range);
  if (range[0] != dt || -range[1] != dt)
    throw Error("participant '" + p_.name_ + "': its ranks advanced by different time steps (" +
                std::to_string(-range[1]) + " to " + std::to_string(range[0]) +
                "); all ranks of a participant must advance by the same time step");
}

std::vector<double> PointToPointMode::receivedMeshNeeds(const MeshState& state) const {
  using partition::Box;
  const Box everything = partition::everything(state.mesh.dimensions());
  if (!p_.distribution_.distributed())
    return partition::Needs{{everything}, {everything}}.encode(); // one rank keeps everything
  partition::Needs needs;
  if (state.received->apiAccess) {
    needs.wanted.push_back(state.accessRegion.empty() ? everything : state.accessRegion);
    if (!state.accessRegion.empty())
      needs.core.push_back(state.accessRegion);
  }
  for (const auto& c : p_.participantConfig_->mappings) {
    const std::string* other = c.from == state.config->name ? &c.to
                               : c.to == state.config->name ? &c.from
                                                            : nullptr;
    if (!other)
      continue;
    const MeshState& mine = p_.meshes_.at(*other);
    if (!mine.provided) {
      needs.wanted.push_back(everything); // between two received meshes: keep all
      continue;
    }
    const Box box = partition::boundingBox(mine.mesh);
    if (box.empty())
      continue; // this rank holds none of that mesh: it needs nothing for the mapping
    needs.wanted.push_back(partition::enlarged(box, state.received->safetyFactor));
    needs.core.push_back(box);
  }
  // geometric-filter="no-filter": every rank keeps the whole mesh (ownership still follows the
  // core boxes, so each vertex counts once); the two filtering places preCICE distinguishes
  // give the same parts here, where the receiving primary partitions.
  if (state.received->geometricFilter == "no-filter")
    needs.wanted.assign(1, everything);
  return needs.encode();
}

void PointToPointMode::partitionReceivedMesh(MeshState& state,
                                             const std::vector<int>& providerCounts,
                                             m2n::Channel& provider) {
  const auto requests = p_.distribution_.gather(std::span<const double>(receivedMeshNeeds(state)));
  const int ranks = p_.distribution_.size();
  std::vector<std::vector<int>> intParts;
  std::vector<std::vector<double>> coordinateParts;
  if (p_.distribution_.isPrimary()) {
    const mesh::Mesh& global = state.mesh;
    std::vector<partition::Needs> needs;
    for (int r = 0; r < ranks; ++r)
      needs.push_back(partition::Needs::decode(requests[r], global.dimensions(), r));
    const partition::Partition parts =
        partition::partitionReceivedMesh(global, needs, providerCounts);
    for (const partition::RankPart& part : parts.ranks) {
      intParts.push_back(partition::encodeRankPart(part));
      std::vector<double> coordinates;
      for (int v : part.kept) {
        auto x = global.vertex(v);
        coordinates.insert(coordinates.end(), x.begin(), x.end());
      }
      coordinateParts.push_back(std::move(coordinates));
    }
    provider.send(std::span<const int>(partition::encodeProviderMaps(parts.provider)));
    p_.logger_.info("participant", "mesh '" + state.config->name + "' partitioned over " +
                                       std::to_string(ranks) +
                                       " ranks for point-to-point exchange");
  }
  partition::RankPart mine = partition::decodeRankPart(p_.distribution_.scatter(intParts), ranks);
  std::vector<double> coordinates = p_.distribution_.scatter(coordinateParts);
  m2n::CommunicationMap map;
  for (std::size_t y = 0; y < mine.fromProvider.size(); ++y)
    addPeer(map, static_cast<int>(y), std::move(mine.toProvider[y]),
            std::move(mine.fromProvider[y]));
  state.mesh.assign(std::move(coordinates), std::move(mine.elements[0]),
                    std::move(mine.elements[1]), std::move(mine.elements[2]),
                    std::move(mine.elements[3]));
  state.ownerWeights.assign(mine.owned.begin(), mine.owned.end());
  // One rank keeps each vertex once: nothing to reconcile (and no copy of written values).
  if (p_.distribution_.distributed())
    state.overlap = std::make_unique<OverlapExchange>(
        p_.distribution_.comm(), std::move(mine.toOwner), std::move(mine.fromHolders));
  provider.setCommunicationMap(state.config->name, std::move(map));
}

void PointToPointMode::adoptCommunicationMap(MeshState& state, const std::vector<int>& message,
                                             m2n::Channel& receiver) {
  partition::RankMaps mine =
      partition::decodeProviderMaps(message, p_.distribution_.size(), p_.distribution_.rank());
  m2n::CommunicationMap map;
  for (std::size_t x = 0; x < mine.sends.size(); ++x)
    addPeer(map, static_cast<int>(x), std::move(mine.sends[x]), std::move(mine.receives[x]));
  for (const auto& list : {map.sendVertices, map.receiveVertices})
    for (const auto& l : list)
      for (int v : l)
        if (v < 0 || v >= state.mesh.vertexCount())
          throw Error("internal: communication map of mesh '" + state.config->name +
                      "' names vertex " + std::to_string(v));
  receiver.setCommunicationMap(state.config->name, std::move(map));
}

} // namespace tether::impl
