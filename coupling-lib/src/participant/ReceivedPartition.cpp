// Point-to-point mode, the receiving side of a mesh: what this rank needs of it, and the
// partition's messages — the receiving primary gathers every rank's needs, partitions the mesh
// (partition/ReceivedMeshPartition: what each rank keeps, who owns what, the overlap, the
// communication maps with the provider's ranks), sends the provider its half and scatters the
// parts.
#include "participant/ParticipantImpl.hpp"

#include <tether/Error.hpp>

#include "partition/ReceivedMeshPartition.hpp"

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

std::vector<double> ParticipantImpl::receivedMeshNeeds(const MeshState& state) const {
  using partition::Box;
  const Box everything = partition::everything(state.mesh.dimensions());
  if (!distribution_.distributed())
    return partition::Needs{{everything}, {everything}}.encode(); // one rank keeps everything
  partition::Needs needs;
  if (state.received->apiAccess) {
    needs.wanted.push_back(state.accessRegion.empty() ? everything : state.accessRegion);
    if (!state.accessRegion.empty())
      needs.core.push_back(state.accessRegion);
  }
  for (const auto& c : participantConfig_->mappings) {
    const std::string* other = c.from == state.config->name ? &c.to
                               : c.to == state.config->name ? &c.from
                                                            : nullptr;
    if (!other)
      continue;
    const MeshState& mine = meshes_.at(*other);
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
  return needs.encode();
}

void ParticipantImpl::partitionReceivedMesh(MeshState& state,
                                            const std::vector<int>& providerCounts,
                                            m2n::Channel& provider) {
  const auto requests = distribution_.gather(std::span<const double>(receivedMeshNeeds(state)));
  const int ranks = distribution_.size();
  std::vector<std::vector<int>> intParts;
  std::vector<std::vector<double>> coordinateParts;
  if (distribution_.isPrimary()) {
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
    logger_.info("participant", "mesh '" + state.config->name + "' partitioned over " +
                                    std::to_string(ranks) + " ranks for point-to-point exchange");
  }
  partition::RankPart mine = partition::decodeRankPart(distribution_.scatter(intParts), ranks);
  std::vector<double> coordinates = distribution_.scatter(coordinateParts);
  m2n::CommunicationMap map;
  for (std::size_t y = 0; y < mine.fromProvider.size(); ++y)
    addPeer(map, static_cast<int>(y), std::move(mine.toProvider[y]),
            std::move(mine.fromProvider[y]));
  state.mesh.assign(std::move(coordinates), std::move(mine.elements[0]),
                    std::move(mine.elements[1]), std::move(mine.elements[2]),
                    std::move(mine.elements[3]));
  state.ownerWeights.assign(mine.owned.begin(), mine.owned.end());
  // One rank keeps each vertex once: nothing to reconcile (and no copy of written values).
  if (distribution_.distributed())
    state.overlap = std::make_unique<OverlapExchange>(distribution_.comm(), std::move(mine.toOwner),
                                                      std::move(mine.fromHolders));
  provider.setCommunicationMap(state.config->name, std::move(map));
}

void ParticipantImpl::adoptCommunicationMap(MeshState& state, const std::vector<int>& message,
                                            m2n::Channel& receiver) {
  partition::RankMaps mine =
      partition::decodeProviderMaps(message, distribution_.size(), distribution_.rank());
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
