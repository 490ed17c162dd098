#pragma once
// Point-to-point mode, the receiving side of a mesh, as pure numerics (no MPI, no channel): from
// what every receiving rank needs — the bounding boxes of its mappings' meshes enlarged by the
// receive-mesh's safety-factor, its access region — which part of the provider's whole mesh each
// rank keeps (every vertex inside one of its wanted boxes, plus every vertex of an element that
// reaches into them, so mappings see whole elements), who owns each kept vertex (the lowest rank
// whose un-enlarged core box holds it, else the lowest rank that keeps it), the overlap between
// the receiving ranks, and the communication maps with the provider's ranks. The participant
// gathers the needs, calls partitionReceivedMesh on its primary and ships the parts
// (encodeRankPart / decodeRankPart, encodeProviderMaps).
#include <span>
#include <vector>

#include "mesh/Mesh.hpp"

namespace tether::partition {

using Box = std::vector<double>; // [min_0, max_0, min_1, max_1, ...]

/// The vertices' bounding box; empty for a mesh without vertices.
Box boundingBox(const mesh::Mesh& mesh);
/// Every side moved out by `factor` times the longest side (preCICE's safety-factor rule).
Box enlarged(Box box, double factor);
/// x inside the closed box (box holds 2 x.size() values).
bool inside(const double* box, std::span<const double> x);
/// A box holding all of space.
Box everything(int dimensions);

/// What one rank needs of a received mesh. "Wanted" decides what it keeps, "core" (not
/// enlarged) who owns a vertex.
struct Needs {
  std::vector<Box> wanted, core;
  /// [wanted count, core count, wanted boxes..., core boxes...]
  std::vector<double> encode() const;
  /// Throws tether::Error naming `rank` for a malformed message.
  static Needs decode(std::span<const double> message, int dimensions, int rank);
};

/// One receiving rank's part. Local ids number its kept vertices in ascending global id.
struct RankPart {
  std::vector<int> kept;        // global ids
  std::vector<int> owned;       // per kept vertex: 1 if this rank owns it
  std::vector<int> elements[4]; // edges, triangles, quads, tetrahedra wholly kept, local ids
  // Overlap, per receiving rank z: this rank's local ids of the copies it sends to their owner
  // z, and of its own vertices whose copies z holds.
  std::vector<std::vector<int>> toOwner, fromHolders;
  // Per provider rank y: the local ids this rank receives from y (its kept vertices in y's
  // block), and those it sends to y (the ones it owns there).
  std::vector<std::vector<int>> fromProvider, toProvider;
};

/// The provider's half of the maps: for each provider rank y and receiving rank r, the ids in
/// y's local numbering that y sends to r and that it receives from r.
struct ProviderMaps {
  int receivingRanks = 0;
  std::vector<std::vector<std::vector<int>>> sends, receives; // [y][r]
};

struct Partition {
  std::vector<RankPart> ranks;
  ProviderMaps provider;
};

/// The partition of `global` (the provider's whole mesh, its ranks' blocks in order:
/// providerCounts vertices each) over needs.size() receiving ranks. Throws tether::Error when the
/// counts do not add up to the mesh.
Partition partitionReceivedMesh(const mesh::Mesh& global, const std::vector<Needs>& needs,
                                std::span<const int> providerCounts);

/// The messages the participant ships: one int message per receiving rank (the coordinates go
/// separately, in `kept`'s order), and one for the provider's primary.
std::vector<int> encodeRankPart(const RankPart& part);
RankPart decodeRankPart(const std::vector<int>& message, int receivingRanks);
std::vector<int> encodeProviderMaps(const ProviderMaps& maps);
/// The provider's rank `rank` of `providerRanks`: per receiving rank x, what it sends to x and
/// receives from x (its local ids), from encodeProviderMaps' message.
struct RankMaps {
  std::vector<std::vector<int>> sends, receives; // [x]
};
RankMaps decodeProviderMaps(const std::vector<int>& message, int providerRanks, int rank);

} // namespace tether::partition
