// initialize() steps: mesh exchange, field allocation, mappings, coupling-data registration.
#include "participant/ParticipantImpl.hpp"

#include <tether/Error.hpp>

#include <algorithm>

namespace tether::impl {
namespace {

void sendMesh(m2n::Channel& channel, const mesh::Mesh& m) {
  std::vector<int> header = {
      m.vertexCount(), static_cast<int>(m.edges().size()), static_cast<int>(m.triangles().size()),
      static_cast<int>(m.quads().size()), static_cast<int>(m.tetrahedra().size())};
  for (const auto* list : {&m.edges(), &m.triangles(), &m.quads(), &m.tetrahedra()})
    header.insert(header.end(), list->begin(), list->end());
  channel.send(std::span<const int>(header));
  channel.send(m.coordinates());
}

void receiveMesh(m2n::Channel& channel, mesh::Mesh& m) {
  const std::vector<int> header = channel.receiveInts();
  std::vector<double> coordinates = channel.receiveDoubles();
  if (header.size() < 5 ||
      coordinates.size() != static_cast<std::size_t>(header[0]) * m.dimensions())
    throw Error("mesh '" + m.name() + "' received from '" + channel.partner() +
                "' is malformed; do both participants use the same configuration?");
  std::vector<int> lists[4];
  std::size_t at = 5;
  for (int k = 0; k < 4; ++k) {
    lists[k].assign(header.begin() + at, header.begin() + at + header[1 + k]);
    at += header[1 + k];
  }
  m.assign(std::move(coordinates), std::move(lists[0]), std::move(lists[1]), std::move(lists[2]),
           std::move(lists[3]));
}

} // namespace

void ParticipantImpl::exchangeMeshes(MeshCopies* wholes) {
  auto scope = profiler_.scope("m2n.meshes");
  for (SchemeLink& link : links_)
    exchangeMeshes(link, wholes);
}

void ParticipantImpl::exchangeMeshes(SchemeLink& link, MeshCopies* wholes) {
  const std::string& partner = link.partner;
  m2n::Channel& channel = *link.channel;
  const config::ParticipantConfig* partnerConfig = config_.findParticipant(partner);
  auto sendAll = [&] {
    for (const auto& r : partnerConfig->receiveMeshes) {
      if (r.from != name_)
        continue;
      if (!wholes) {
        sendMesh(channel, meshes_.at(r.mesh).mesh);
        continue;
      }
      // Point-to-point: the whole mesh, then how many of its vertices each rank holds.
      sendMesh(channel, wholes->meshes.at(r.mesh));
      channel.send(std::span<const int>(wholes->counts.at(r.mesh)));
    }
  };
  auto receiveAll = [&] {
    for (auto& [meshName, state] : meshes_) {
      if (!state.received || state.received->from != partner)
        continue;
      receiveMesh(channel, state.mesh);
      if (wholes)
        wholes->counts[meshName] = channel.receiveInts();
      logger_.info("participant", "received mesh '" + meshName + "' from '" + partner + "': " +
                                      std::to_string(state.mesh.vertexCount()) + " vertices");
    }
  };
  // The first participant speaks first: a fixed order that cannot deadlock on any transport.
  if (link.isFirst()) {
    sendAll();
    receiveAll();
  } else {
    receiveAll();
    sendAll();
  }
}

void ParticipantImpl::allocateFields() {
  for (auto& [meshName, state] : meshes_)
    for (auto& [dataName, f] : state.fields) {
      const int n = state.mesh.vertexCount() * f.components;
      f.waveform.resize(n);
      if (f.written.size() > static_cast<std::size_t>(n))
        throw Error("internal: data '" + dataName + "' holds more values than mesh '" + meshName +
                    "' has vertices");
      f.written.resize(n, 0.0);
    }
}

void ParticipantImpl::computeMappings() {
  auto scope = profiler_.scope("mapping.setup");
  // Point-to-point on several ranks a rank may hold no vertex of one side (it maps nothing);
  // only a side without vertices on every rank is an error. Counted before any mapping can
  // fail, so no rank waits in the sum.
  const auto& configs = participantConfig_->mappings;
  std::vector<int> totals;
  for (const auto& c : configs)
    totals.insert(totals.end(),
                  {meshes_.at(c.from).mesh.vertexCount(), meshes_.at(c.to).mesh.vertexCount()});
  if (pointToPoint_ && distribution_.distributed())
    MPI_Allreduce(MPI_IN_PLACE, totals.data(), static_cast<int>(totals.size()), MPI_INT, MPI_SUM,
                  distribution_.comm());
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const auto& c = configs[i];
    MappingState m{&c, mapping::createMapping(c), &meshes_.at(c.from), &meshes_.at(c.to)};
    if (totals[2 * i] == 0 || totals[2 * i + 1] == 0)
      throw Error("mapping from mesh '" + c.from + "' to mesh '" + c.to + "' (" + c.where.file +
                  ":" + std::to_string(c.where.line) + "): mesh '" +
                  (totals[2 * i] == 0 ? c.from : c.to) +
                  "' has no vertices; define its vertices before initialize()");
    if (m.from->mesh.vertexCount() > 0 && m.to->mesh.vertexCount() > 0) {
      m.mapping->computeMapping(m.from->mesh, m.to->mesh);
      if (const std::string report = m.mapping->report(); !report.empty())
        logger_.info("mapping", report);
    } else
      m.active = false;
    checkCompanion(m);
    mappings_.push_back(std::move(m));
  }
  linkDataContexts();
}

void ParticipantImpl::checkCompanion(const MappingState& m) const {
  const std::string& companion = m.mapping->companionData();
  if (companion.empty())
    return;
  const config::MappingConfig& c = *m.config;
  const bool consistent = c.constraint == config::MappingConstraint::Consistent;
  const MeshState& mesh = consistent ? *m.from : *m.to;
  const std::string where = " (" + c.where.file + ":" + std::to_string(c.where.line) + ")";
  const auto found = mesh.fields.find(companion);
  if (found == mesh.fields.end())
    throw Error("mapping:node-to-element" + where + ": mesh '" + mesh.config->name +
                "' does not use data '" + companion + "'");
  const int expected = mesh.mesh.dimensions() == 3 ? 3 : 1;
  if (found->second.components != expected)
    throw Error("mapping:node-to-element" + where + ": data '" + companion + "' must be " +
                (expected == 3 ? "a data:vector in 3D" : "a data:scalar in 2D (rotation about z)") +
                ", it has " + std::to_string(found->second.components) + " components");
  // Conservative: one load field per mapping, or their moments would overwrite each other.
  if (!consistent) {
    int loads = 0;
    for (const auto& [name, f] : m.from->fields)
      loads += name != companion && m.to->fields.count(name) &&
               (c.direction == config::MappingDirection::Write ? f.isWritten : true);
    if (loads > 1)
      throw Error("mapping:node-to-element" + where +
                  ": maps more than one load field, whose moments would overwrite each other in '" +
                  companion + "'; use one node-to-element mapping per load field");
  }
}

void ParticipantImpl::registerCouplingData() {
  // A field sent in several schemes moves on with the scheme that completes its window last:
  // the implicit one first, then the explicit ones in configuration order (SchemeComposition).
  auto order = [&](const config::CouplingSchemeConfig* s) {
    const auto index = s - config_.couplingSchemes.data();
    return (s->isImplicit() ? 0 : 1) * static_cast<long>(config_.couplingSchemes.size()) + index;
  };
  std::map<std::pair<std::string, std::string>, const config::CouplingSchemeConfig*> mover;
  for (const SchemeLink& link : links_)
    for (const auto& e : link.config->exchanges)
      if (e.from == name_) {
        auto& m = mover[{e.data, e.mesh}];
        if (!m || order(link.config) > order(m))
          m = link.config;
      }
  for (SchemeLink& link : links_)
    for (const auto& e : link.config->exchanges) {
      // This pair's exchanges only (a multi scheme's controller has one link per member).
      if (!(e.from == name_ && e.to == link.partner) && !(e.to == name_ && e.from == link.partner))
        continue;
      DataContext& f = meshes_.at(e.mesh).fields.at(e.data);
      coupling::CouplingData d;
      d.data = e.data;
      d.mesh = e.mesh;
      d.components = f.components;
      d.substeps = e.substeps;
      d.initialize = e.initialize;
      d.waveform = &f.waveform;
      if (e.from == name_)
        d.movesWaveform = mover.at({e.data, e.mesh}) == link.config;
      const MeshState& mesh = meshes_.at(e.mesh);
      for (double w : mesh.ownerWeights) // a vertex kept by several ranks counts once
        d.weights.insert(d.weights.end(), f.components, w);
      f.isSent = e.from == name_;
      link.scheme->addData(std::move(d), e.from == name_, link.partner);
    }
}

void ParticipantImpl::linkDataContexts() {
  for (auto& [meshName, state] : meshes_)
    for (auto& [dataName, f] : state.fields) {
      f.overlap = state.overlap.get();
      f.writeMappings.clear();
      f.readMappings.clear();
    }
  for (const MappingState& m : mappings_) {
    const std::string& companion = m.mapping->companionData();
    const bool consistent = m.config->constraint == config::MappingConstraint::Consistent;
    const bool write = m.config->direction == config::MappingDirection::Write;
    for (auto& [dataName, from] : m.from->fields) {
      if (dataName == companion) // rotations travel with the displacements
        continue;
      const auto to = m.to->fields.find(dataName);
      if (to == m.to->fields.end())
        continue; // another partner's data: the mapped mesh does not carry it
      if (write ? !from.isWritten : !to->second.isRead)
        continue;
      MappedField mapped;
      mapped.mapping = m.active ? m.mapping.get() : nullptr;
      mapped.source = &from;
      mapped.target = &to->second;
      mapped.conservative = !consistent;
      if (!companion.empty() && consistent)
        mapped.rotations = &m.from->fields.at(companion);
      if (!companion.empty() && !consistent)
        mapped.moments = &m.to->fields.at(companion);
      (write ? from.writeMappings : to->second.readMappings).push_back(mapped);
    }
  }
}

void ParticipantImpl::pushWrittenData(std::optional<double> s) {
  auto scope = profiler_.scope("mapping.write");
  for (auto& [meshName, state] : meshes_)
    for (auto& [dataName, f] : state.fields)
      if (f.isWritten)
        f.pushWritten(s);
}

void ParticipantImpl::pullReadData() {
  auto scope = profiler_.scope("mapping.read");
  for (auto& [meshName, state] : meshes_)
    for (auto& [dataName, f] : state.fields)
      if (f.isRead)
        f.pullRead();
}

} // namespace tether::impl
