// A participant on several ranks, gather-scatter through the primary (see Distribution.hpp):
// meshes are gathered at initialize, written values at every advance; the primary alone maps,
// runs the schemes and talks to the partners, and sends the read values of each rank's vertices
// plus the schemes' state back after initialize and after every window end. On one rank it is
// the plain participant.
#include "participant/GatherScatterMode.hpp"

#include <tether/Error.hpp>

#include <numeric>

namespace tether::impl {

void GatherScatterMode::initialize() {
  if (!p_.distribution_.isPrimary())
    replica_ = SchemeStatus{coupling::TimeWindows(*p_.links_.front().config)};
  gatherProvidedMeshes();
  p_.connect();
  p_.onPrimary([&] { p_.exchangeMeshes(); });
  distributeReceivedMeshes();
  p_.allocateFields();
  if (p_.sendsInitialData())
    gatherWrittenData(0.0);
  p_.onPrimary([&] {
    p_.computeMappings();
    p_.registerCouplingData();
    p_.startSchemes();
  });
  shareStatusAndReadData();
}

void GatherScatterMode::advance(double dt) {
  gatherWrittenData(dt);
  if (replica_) {
    replica_->writeCheckpoint = replica_->readCheckpoint = replica_->windowComplete = false;
    replica_->windows.addStep(dt);
    if (replica_->windows.windowEndReached()) {
      p_.onPrimary([] {}); // the primary completes the window
      shareStatusAndReadData();
    }
    return;
  }
  if (!p_.stepSchemes(dt))
    return;
  p_.onPrimary([&] { p_.completeWindowHere(); });
  shareStatusAndReadData();
}

void GatherScatterMode::gatherProvidedMeshes() {
  for (auto& [meshName, state] : p_.meshes_)
    if (state.provided)
      p_.gatherProvidedMesh(state);
}

void GatherScatterMode::distributeReceivedMeshes() {
  if (!p_.distribution_.distributed())
    return;
  for (auto& [meshName, state] : p_.meshes_) {
    if (!state.received)
      continue;
    // Every rank reports its access region (empty: none); the primary answers with the
    // vertices inside it. Ranks without api-access get nothing: only the primary maps.
    const bool wantsVertices = state.received->apiAccess;
    std::vector<double> region = state.accessRegion;
    region.insert(region.begin(), wantsVertices ? 1.0 : 0.0);
    const auto regions = p_.distribution_.gather(std::span<const double>(region));
    std::vector<std::vector<double>> parts;
    if (p_.distribution_.isPrimary()) {
      const int d = state.mesh.dimensions();
      for (int r = 0; r < p_.distribution_.size(); ++r) {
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
    std::vector<double> mine = p_.distribution_.scatter(parts);
    if (!p_.distribution_.isPrimary())
      state.mesh.assign(std::move(mine), {}, {}, {}, {});
  }
}

void GatherScatterMode::gatherWrittenData(double dt) {
  if (!p_.distribution_.distributed())
    return;
  checkSameStep(dt);
  for (auto& [meshName, state] : p_.meshes_)
    for (auto& [dataName, f] : state.fields) {
      if (!f.isWritten)
        continue;
      const auto parts = p_.distribution_.gather(std::span<const double>(f.written));
      if (!p_.distribution_.isPrimary())
        continue;
      const int c = f.components;
      for (int r = 1; r < p_.distribution_.size(); ++r) {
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

void GatherScatterMode::shareStatusAndReadData() {
  if (!p_.distribution_.distributed())
    return;
  SchemeStatus status{windows()};
  if (p_.distribution_.isPrimary())
    status = {p_.schemes_.windows(), p_.schemes_.isTimeWindowComplete(),
              p_.schemes_.requiresWritingCheckpoint(), p_.schemes_.requiresReadingCheckpoint()};
  p_.distribution_.broadcast(status);
  if (!p_.distribution_.isPrimary())
    replica_ = status;
  // Read waveforms, restricted to each rank's vertices: [count, times, samples...].
  for (auto& [meshName, state] : p_.meshes_)
    for (auto& [dataName, f] : state.fields) {
      if (!f.isRead)
        continue;
      const int c = f.components;
      std::vector<std::vector<double>> parts;
      if (p_.distribution_.isPrimary())
        for (int r = 0; r < p_.distribution_.size(); ++r) {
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
      const std::vector<double> mine = p_.distribution_.scatter(parts);
      if (p_.distribution_.isPrimary())
        continue;
      const int count = static_cast<int>(mine.at(0));
      const std::size_t n = f.waveform.valueCount();
      if (mine.size() != 1 + count + count * n)
        throw Error("internal: rank " + std::to_string(p_.distribution_.rank()) + " received " +
                    std::to_string(mine.size()) + " values of '" + dataName + "'");
      auto sample = [&](int i) {
        return std::span<const double>(mine.data() + 1 + count + i * n, n);
      };
      f.waveform.setConstant(sample(0));
      for (int i = 1; i < count; ++i)
        f.waveform.append(mine[1 + i], sample(i));
    }
}

void GatherScatterMode::checkSameStep(double dt) {
  if (!p_.distribution_.distributed())
    return;
  const auto steps = p_.distribution_.gather(std::span<const double>(&dt, 1));
  std::string error;
  if (p_.distribution_.isPrimary())
    for (int r = 1; r < p_.distribution_.size() && error.empty(); ++r)
      if (steps[r][0] != dt)
        error = "participant '" + p_.name_ + "': rank " + std::to_string(r) + " advanced by " +
                std::to_string(steps[r][0]) + " but rank 0 by " + std::to_string(dt) +
                "; all ranks of a participant must advance by the same time step";
  p_.distribution_.shareOutcome(error);
}

} // namespace tether::impl
