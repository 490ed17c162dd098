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
    if (m.from->mesh.vertexCount() > 0 && m.to->mesh.vertexCount() > 0)
      m.mapping->computeMapping(m.from->mesh, m.to->mesh);
    else
      m.active = false;
    checkCompanion(m);
    mappings_.push_back(std::move(m));
  }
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

// Maps one sample: through the rotations (consistent node-to-element), producing moments
// (conservative node-to-element), or plainly.
void ParticipantImpl::mapSample(const MappingState& m, std::span<const double> in,
                                std::span<const double> rotations, std::span<double> out,
                                std::span<double> moments, int components) const {
  if (!m.active) { // this rank holds no vertex of one side: nothing to map
    std::fill(out.begin(), out.end(), 0.0);
    std::fill(moments.begin(), moments.end(), 0.0);
  } else if (m.mapping->companionData().empty())
    m.mapping->map(in, out, components);
  else if (m.config->constraint == config::MappingConstraint::Consistent)
    m.mapping->mapWithRotations(in, rotations, out);
  else
    m.mapping->mapWithMoments(in, out, moments);
}

void ParticipantImpl::registerCouplingData() {
  for (SchemeLink& link : links_)
    for (const auto& e : link.config->exchanges) {
      // This pair's exchanges only (a multi scheme's controller has one link per member).
      if (!(e.from == name_ && e.to == link.partner) && !(e.to == name_ && e.from == link.partner))
        continue;
      Field& f = meshes_.at(e.mesh).fields.at(e.data);
      coupling::CouplingData d;
      d.data = e.data;
      d.mesh = e.mesh;
      d.components = f.components;
      d.substeps = e.substeps;
      d.initialize = e.initialize;
      d.waveform = &f.waveform;
      const MeshState& mesh = meshes_.at(e.mesh);
      for (double w : mesh.ownerWeights) // a vertex kept by several ranks counts once
        d.weights.insert(d.weights.end(), f.components, w);
      f.isSent = e.from == name_;
      link.scheme->addData(std::move(d), e.from == name_, link.partner);
    }
}

void ParticipantImpl::pushWrittenData(std::optional<double> s) {
  auto scope = profiler_.scope("mapping.write");
  auto store = [&](coupling::Waveform& w, std::span<const double> values) {
    if (s)
      w.append(*s, values);
    else
      w.setConstant(values);
  };
  for (auto& [meshName, state] : meshes_)
    for (auto& [dataName, f] : state.fields) {
      if (!f.isWritten)
        continue;
      // Written data exchanged on its own mesh goes straight into the waveform ...
      if (f.isSent && state.overlap) {
        scratch_ = f.written; // on a received mesh: the owner's value on every copy
        reconcile(state, scratch_, f.components, false);
        store(f.waveform, scratch_);
      } else if (f.isSent) {
        store(f.waveform, f.written);
      }
      // ... and through each write mapping onto the partner's mesh.
      for (auto& m : mappings_) {
        if (m.from != &state || m.config->direction != config::MappingDirection::Write)
          continue;
        const std::string& companion = m.mapping->companionData();
        if (dataName == companion)
          continue; // rotations travel with the displacements
        const auto found = m.to->fields.find(dataName);
        if (found == m.to->fields.end())
          continue; // another partner's data: the mapped mesh does not carry it
        Field& target = found->second;
        scratch_.resize(target.waveform.valueCount());
        const bool consistent = m.config->constraint == config::MappingConstraint::Consistent;
        Field* moments = !companion.empty() && !consistent ? &m.to->fields.at(companion) : nullptr;
        momentScratch_.resize(moments ? moments->waveform.valueCount() : 0);
        const std::span<const double> rotations =
            !companion.empty() && consistent
                ? std::span<const double>(state.fields.at(companion).written)
                : std::span<const double>();
        mapSample(m, f.written, rotations, scratch_, momentScratch_, f.components);
        reconcile(*m.to, scratch_, f.components, !consistent);
        store(target.waveform, scratch_);
        if (moments) {
          reconcile(*m.to, momentScratch_, moments->components, true);
          store(moments->waveform, momentScratch_);
        }
      }
    }
}

void ParticipantImpl::reconcile(MeshState& state, std::span<double> values, int components,
                                bool sum) {
  if (state.overlap)
    state.overlap->reconcile(values, components, sum);
}

void ParticipantImpl::pullReadData() {
  auto scope = profiler_.scope("mapping.read");
  for (auto& m : mappings_) {
    if (m.config->direction != config::MappingDirection::Read)
      continue;
    const std::string& companion = m.mapping->companionData();
    const bool consistent = m.config->constraint == config::MappingConstraint::Consistent;
    for (auto& [dataName, target] : m.to->fields) {
      if (!target.isRead || dataName == companion)
        continue;
      const auto found = m.from->fields.find(dataName);
      if (found == m.from->fields.end())
        continue;
      const coupling::Waveform& source = found->second.waveform;
      // node-to-element: the rotations at the same instants, or the moments produced.
      const coupling::Waveform* rotations =
          !companion.empty() && consistent ? &m.from->fields.at(companion).waveform : nullptr;
      Field* moments = !companion.empty() && !consistent ? &m.to->fields.at(companion) : nullptr;
      scratch_.resize(target.waveform.valueCount());
      momentScratch_.resize(moments ? moments->waveform.valueCount() : 0);
      rotationScratch_.resize(rotations ? rotations->valueCount() : 0);
      for (int i = 0; i < source.sampleCount(); ++i) {
        if (rotations)
          rotations->sample(source.time(i), rotationScratch_);
        mapSample(m, source.values(i), rotationScratch_, scratch_, momentScratch_,
                  target.components);
        if (i == 0)
          target.waveform.setConstant(scratch_);
        else
          target.waveform.append(source.time(i), scratch_);
        if (moments && i == 0)
          moments->waveform.setConstant(momentScratch_);
        else if (moments)
          moments->waveform.append(source.time(i), momentScratch_);
      }
    }
  }
}

} // namespace tether::impl
