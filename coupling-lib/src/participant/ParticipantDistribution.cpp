// A participant on several ranks, gather-scatter through the primary (see Distribution.hpp):
// meshes are gathered at initialize, written values at every advance, and the read values of
// each rank's vertices plus the scheme's state are sent back after initialize and after every
// window end.
#include "participant/ParticipantImpl.hpp"

#include <tether/Error.hpp>

#include <numeric>

namespace tether::impl {

const coupling::TimeWindows& ParticipantImpl::windows() const {
  return replica_ ? replica_->windows : schemes_.windows();
}

int ParticipantImpl::localVertexCount(const MeshState& state) const {
  if (distribution_.distributed() && distribution_.isPrimary() && !state.rankVertices.empty())
    return static_cast<int>(state.rankVertices.front().size());
  return state.mesh.vertexCount();
}

void ParticipantImpl::gatherProvidedMeshes() {
  for (auto& [meshName, state] : meshes_)
    if (state.provided)
      gatherProvidedMesh(state);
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

void ParticipantImpl::distributeReceivedMeshes() {
  if (!distribution_.distributed())
    return;
  for (auto& [meshName, state] : meshes_) {
    if (!state.received)
      continue;
    // Every rank reports its access region (empty: none); the primary answers with the
    // vertices inside it. Ranks without api-access get nothing: only the primary maps.
    const bool wantsVertices = state.received->apiAccess;
    std::vector<double> region = state.accessRegion;
    region.insert(region.begin(), wantsVertices ? 1.0 : 0.0);
    const auto regions = distribution_.gather(std::span<const double>(region));
    std::vector<std::vector<double>> parts;
    if (distribution_.isPrimary()) {
      const int d = state.mesh.dimensions();
      for (int r = 0; r < distribution_.size(); ++r) {
        std::vector<int> ids;
        if (r == 0) {
          ids.resize(state.mesh.vertexCount());
          std::iota(ids.begin(), ids.end(), 0);
        } else if (regions[r].at(0) == 1.0) {
          for (int v = 0; v < state.mesh.vertexCount(); ++v) {
            auto x = state.mesh.vertex(v);
            bool inside = true;
            for (int k = 0; k < d && regions[r].size() > 1; ++k)
              inside = inside && x[k] >= regions[r][1 + 2 * k] && x[k] <= regions[r][2 + 2 * k];
            if (inside)
              ids.push_back(v);
          }
        }
        std::vector<double> coordinates;
        for (int v : ids) {
          auto x = state.mesh.vertex(v);
          coordinates.insert(coordinates.end(), x.begin(), x.end());
        }
        parts.push_back(std::move(coordinates));
        state.rankVertices.push_back(std::move(ids));
      }
    }
    std::vector<double> mine = distribution_.scatter(parts);
    if (!distribution_.isPrimary())
      state.mesh.assign(std::move(mine), {}, {}, {}, {});
  }
}

void ParticipantImpl::gatherWrittenData(double dt) {
  if (!distribution_.distributed())
    return;
  checkSameStep(dt);
  for (auto& [meshName, state] : meshes_)
    for (auto& [dataName, f] : state.fields) {
      if (!f.isWritten)
        continue;
      const auto parts = distribution_.gather(std::span<const double>(f.written));
      if (!distribution_.isPrimary())
        continue;
      const int c = f.components;
      for (int r = 1; r < distribution_.size(); ++r) {
        const auto& ids = state.rankVertices.at(r);
        if (parts[r].size() != ids.size() * c)
          throw Error("internal: rank " + std::to_string(r) + " wrote " +
                      std::to_string(parts[r].size()) + " values of '" + dataName + "'");
        for (std::size_t i = 0; i < ids.size(); ++i)
          for (int k = 0; k < c; ++k)
            f.written[static_cast<std::size_t>(ids[i]) * c + k] = parts[r][i * c + k];
      }
    }
}

void ParticipantImpl::shareStatusAndReadData() {
  if (!distribution_.distributed())
    return;
  SchemeStatus status{windows()};
  if (distribution_.isPrimary())
    status = {schemes_.windows(), schemes_.isTimeWindowComplete(),
              schemes_.requiresWritingCheckpoint(), schemes_.requiresReadingCheckpoint()};
  distribution_.broadcast(status);
  if (!distribution_.isPrimary())
    replica_ = status;
  // Read waveforms, restricted to each rank's vertices: [count, times, samples...].
  for (auto& [meshName, state] : meshes_)
    for (auto& [dataName, f] : state.fields) {
      if (!f.isRead)
        continue;
      const int c = f.components;
      std::vector<std::vector<double>> parts;
      if (distribution_.isPrimary())
        for (int r = 0; r < distribution_.size(); ++r) {
          const coupling::Waveform& w = f.waveform;
          std::vector<double> part{static_cast<double>(w.sampleCount())};
          for (int i = 0; i < w.sampleCount(); ++i)
            part.push_back(w.time(i));
          if (r > 0)
            for (int i = 0; i < w.sampleCount(); ++i)
              for (int v : state.rankVertices.at(r))
                for (int k = 0; k < c; ++k)
                  part.push_back(w.values(i)[static_cast<std::size_t>(v) * c + k]);
          parts.push_back(std::move(part));
        }
      const std::vector<double> mine = distribution_.scatter(parts);
      if (distribution_.isPrimary())
        continue;
      const int count = static_cast<int>(mine.at(0));
      const std::size_t n = f.waveform.valueCount();
      if (mine.size() != 1 + count + count * n)
        throw Error("internal: rank " + std::to_string(distribution_.rank()) + " received " +
                    std::to_string(mine.size()) + " values of '" + dataName + "'");
      auto sample = [&](int i) {
        return std::span<const double>(mine.data() + 1 + count + i * n, n);
      };
      f.waveform.setConstant(sample(0));
      for (int i = 1; i < count; ++i)
        f.waveform.append(mine[1 + i], sample(i));
    }
}

} // namespace tether::impl
