// The meshes of a participant over its ranks: how many vertices this rank sees of a mesh, and a
// provided mesh gathered on the primary (gather-scatter, and point-to-point's whole copy for the
// partner).
#include "participant/ParticipantImpl.hpp"

#include <tether/Error.hpp>

#include <numeric>

namespace tether::impl {

int ParticipantImpl::localVertexCount(const MeshState& state) const {
  if (distribution_.distributed() && distribution_.isPrimary() && !state.rankVertices.empty())
    return static_cast<int>(state.rankVertices.front().size());
  return state.mesh.vertexCount();
}

void ParticipantImpl::gatherProvidedMesh(MeshState& state) {
  if (!distribution_.distributed())
    return;
  const std::string& meshName = state.config->name;
  const mesh::Mesh& local = state.mesh;
  const auto coordinates = distribution_.gather(local.coordinates());
  std::vector<std::vector<int>> lists[4];
  int k = 0;
  for (const auto* list : {&local.edges(), &local.triangles(), &local.quads(), &local.tetrahedra()})
    lists[k++] = distribution_.gather(std::span<const int>(*list));
  if (!distribution_.isPrimary())
    return;
  // Concatenate in rank order, shifting each rank's element vertex ids by its offset.
  const int d = local.dimensions();
  std::vector<double> all;
  std::vector<int> elements[4];
  int offset = 0;
  for (int r = 0; r < distribution_.size(); ++r) {
    const int count = static_cast<int>(coordinates[r].size()) / d;
    all.insert(all.end(), coordinates[r].begin(), coordinates[r].end());
    for (int e = 0; e < 4; ++e)
      for (int v : lists[e][r]) {
        if (v < 0 || v >= count)
          throw Error("mesh '" + meshName + "': rank " + std::to_string(r) +
                      " defines an element with vertex " + std::to_string(v) + ", but has only " +
                      std::to_string(count) + " vertices");
        elements[e].push_back(v + offset);
      }
    std::vector<int> ids(count);
    std::iota(ids.begin(), ids.end(), offset);
    state.rankVertices.push_back(std::move(ids));
    offset += count;
  }
  state.mesh.assign(std::move(all), std::move(elements[0]), std::move(elements[1]),
                    std::move(elements[2]), std::move(elements[3]));
  logger_.info("participant", "mesh '" + meshName + "' gathered from " +
                                  std::to_string(distribution_.size()) +
                                  " ranks: " + std::to_string(offset) + " vertices");
}

} // namespace tether::impl
