// The mesh and data methods of the API, with the checks that turn misuse into clear errors.
#include "participant/ParticipantImpl.hpp"

#include <tether/Error.hpp>

#include <cmath>
#include <utility>

namespace tether::impl {
namespace {
std::string quoted(std::string_view s) {
  return "'" + std::string(s) + "'";
}
} // namespace

const MeshState& ParticipantImpl::meshState(std::string_view mesh, const char* method) const {
  const auto it = meshes_.find(mesh);
  if (it != meshes_.end())
    return it->second;
  std::string known;
  for (const auto& [name, state] : meshes_)
    known += (known.empty() ? "" : ", ") + quoted(name);
  throw Error(std::string(method) + ": participant '" + name_ + "' uses no mesh " + quoted(mesh) +
              "; it provides or receives " + (known.empty() ? "none" : known));
}

MeshState& ParticipantImpl::meshState(std::string_view mesh, const char* method) {
  return const_cast<MeshState&>(std::as_const(*this).meshState(mesh, method));
}

MeshState& ParticipantImpl::providedMesh(std::string_view mesh, const char* method) {
  MeshState& state = meshState(mesh, method);
  if (!state.provided)
    throw Error(std::string(method) + ": mesh " + quoted(mesh) + " is received by '" + name_ +
                "', not provided; only provided meshes can be defined by the solver");
  requireState(State::Constructed, method);
  return state;
}

const DataContext& ParticipantImpl::field(const MeshState& mesh, std::string_view data,
                                          const char* method) const {
  const auto it = mesh.fields.find(data);
  if (it != mesh.fields.end())
    return it->second;
  std::string known;
  for (const auto& [name, f] : mesh.fields)
    known += (known.empty() ? "" : ", ") + quoted(name);
  throw Error(std::string(method) + ": mesh '" + mesh.mesh.name() + "' carries no data " +
              quoted(data) + "; it uses " + (known.empty() ? "none" : known));
}

DataContext& ParticipantImpl::field(MeshState& mesh, std::string_view data, const char* method) {
  return const_cast<DataContext&>(std::as_const(*this).field(mesh, data, method));
}

void ParticipantImpl::checkIds(const MeshState& mesh, std::span<const int> ids,
                               const char* method) const {
  const int n = localVertexCount(mesh);
  for (int id : ids)
    if (id < 0 || id >= n)
      throw Error(std::string(method) + ": vertex id " + std::to_string(id) +
                  " is out of range "
                  "for mesh '" +
                  mesh.mesh.name() + "', which has " + std::to_string(n) + " vertices");
}

int ParticipantImpl::getMeshDimensions(std::string_view mesh) const {
  return meshState(mesh, "getMeshDimensions()").mesh.dimensions();
}

int ParticipantImpl::getDataDimensions(std::string_view mesh, std::string_view data) const {
  return field(meshState(mesh, "getDataDimensions()"), data, "getDataDimensions()").components;
}

bool ParticipantImpl::requiresMeshConnectivityFor(std::string_view mesh) const {
  const MeshState& state = meshState(mesh, "requiresMeshConnectivityFor()");
  // VTU/VTK exports draw the connectivity.
  for (const auto& e : participantConfig_->exports)
    if (state.provided && (e.type == "vtu" || e.type == "vtk"))
      return true;
  // Projections need the elements of the mesh they project onto, whichever participant maps:
  // the mesh mapped from (consistent) or to (conservative).
  for (const auto& p : config_.participants)
    for (const auto& m : p.mappings)
      if ((m.method == "nearest-projection" || m.method == "node-to-element" ||
           m.method == "linear-cell-interpolation") &&
          (m.constraint == config::MappingConstraint::Conservative ? m.to : m.from) == mesh)
        return true;
  return false;
}

int ParticipantImpl::setMeshVertex(std::string_view mesh, std::span<const double> position) {
  MeshState& state = providedMesh(mesh, "setMeshVertex()");
  if (position.size() != static_cast<std::size_t>(state.mesh.dimensions()))
    throw Error("setMeshVertex(): mesh " + quoted(mesh) + " is " +
                std::to_string(state.mesh.dimensions()) + "-dimensional but the position has " +
                std::to_string(position.size()) + " coordinates");
  return state.mesh.addVertices(position);
}

int ParticipantImpl::getMeshVertexSize(std::string_view mesh) const {
  const MeshState& state = meshState(mesh, "getMeshVertexSize()");
  if (state.received && state_ == State::Constructed)
    throw Error("getMeshVertexSize(): mesh " + quoted(mesh) + " is received from '" +
                state.received->from + "' and known only after initialize()");
  if (state.received)
    return static_cast<int>(accessibleVertices(state).size());
  return localVertexCount(state);
}

void ParticipantImpl::setMeshVertices(std::string_view mesh, std::span<const double> positions,
                                      std::span<int> ids) {
  MeshState& state = providedMesh(mesh, "setMeshVertices()");
  const std::size_t d = state.mesh.dimensions();
  if (positions.size() != ids.size() * d)
    throw Error("setMeshVertices(): mesh " + quoted(mesh) + " is " + std::to_string(d) +
                "-dimensional, so " + std::to_string(ids.size()) + " ids need " +
                std::to_string(ids.size() * d) + " coordinates, not " +
                std::to_string(positions.size()));
  const int first = state.mesh.addVertices(positions);
  for (std::size_t i = 0; i < ids.size(); ++i)
    ids[i] = first + static_cast<int>(i);
}

void ParticipantImpl::setMeshElements(std::string_view mesh, Element kind,
                                      std::span<const int> vertices) {
  MeshState& state = providedMesh(mesh, "setMeshEdge/Triangle/Quad/Tetrahedron()");
  switch (kind) {
  case Element::Edge:
    state.mesh.addEdges(vertices);
    break;
  case Element::Triangle:
    state.mesh.addTriangles(vertices);
    break;
  case Element::Quad:
    state.mesh.addQuads(vertices);
    break;
  case Element::Tetrahedron:
    state.mesh.addTetrahedra(vertices);
    break;
  }
}

std::vector<int> ParticipantImpl::accessibleVertices(const MeshState& state) const {
  std::vector<int> ids;
  const int d = state.mesh.dimensions();
  for (int v = 0; v < localVertexCount(state); ++v) {
    auto x = state.mesh.vertex(v);
    bool inside = true;
    for (int k = 0; k < d && !state.accessRegion.empty(); ++k)
      inside = inside && x[k] >= state.accessRegion[2 * k] && x[k] <= state.accessRegion[2 * k + 1];
    if (inside)
      ids.push_back(v);
  }
  return ids;
}

void ParticipantImpl::setMeshAccessRegion(std::string_view mesh, std::span<const double> box) {
  MeshState& state = meshState(mesh, "setMeshAccessRegion()");
  requireState(State::Constructed, "setMeshAccessRegion()");
  if (!state.received || !state.received->apiAccess)
    throw Error("setMeshAccessRegion(): mesh " + quoted(mesh) +
                " needs <receive-mesh ... api-access=\"true\"> in participant '" + name_ + "'");
  if (box.size() != 2u * state.mesh.dimensions())
    throw Error("setMeshAccessRegion(): the bounding box of a " +
                std::to_string(state.mesh.dimensions()) + "D mesh has " +
                std::to_string(2 * state.mesh.dimensions()) + " values (min, max per axis)");
  for (int k = 0; k < state.mesh.dimensions(); ++k)
    if (box[2 * k] > box[2 * k + 1])
      throw Error("setMeshAccessRegion(): minimum exceeds maximum on axis " + std::to_string(k));
  state.accessRegion.assign(box.begin(), box.end());
}

void ParticipantImpl::getMeshVertexIDsAndCoordinates(std::string_view mesh, std::span<int> ids,
                                                     std::span<double> coordinates) const {
  const MeshState& state = meshState(mesh, "getMeshVertexIDsAndCoordinates()");
  if (state.received && !state.received->apiAccess)
    throw Error("getMeshVertexIDsAndCoordinates(): mesh " + quoted(mesh) +
                " needs <receive-mesh ... api-access=\"true\"> in participant '" + name_ + "'");
  if (state.received)
    requireState(State::Initialized, "getMeshVertexIDsAndCoordinates()");
  const std::vector<int> accessible = accessibleVertices(state);
  const std::size_t d = state.mesh.dimensions();
  if (ids.size() != accessible.size() || coordinates.size() != accessible.size() * d)
    throw Error("getMeshVertexIDsAndCoordinates(): mesh " + quoted(mesh) + " has " +
                std::to_string(accessible.size()) + " accessible vertices; pass " +
                std::to_string(accessible.size()) + " ids and " +
                std::to_string(accessible.size() * d) + " coordinates (getMeshVertexSize())");
  for (std::size_t i = 0; i < accessible.size(); ++i) {
    ids[i] = accessible[i];
    auto x = state.mesh.vertex(accessible[i]);
    std::copy(x.begin(), x.end(), coordinates.begin() + i * d);
  }
}

void ParticipantImpl::writeData(std::string_view mesh, std::string_view data,
                                std::span<const int> ids, std::span<const double> values) {
  const char* method = "writeData()";
  if (state_ == State::Finalized)
    requireState(State::Initialized, method);
  MeshState& state = meshState(mesh, method);
  DataContext& f = field(state, data, method);
  if (!f.isWritten)
    throw Error("writeData(): participant '" + name_ + "' does not write data " + quoted(data) +
                " on mesh " + quoted(mesh) + "; add <write-data name=\"" + std::string(data) +
                "\" mesh=\"" + std::string(mesh) + "\"/> to the configuration");
  if (state_ == State::Constructed && !sendsInitialData())
    throw Error("writeData() before initialize() is only for initial data, and participant '" +
                name_ + "' sends none (set initialize=\"true\" on the exchange)");
  const std::size_t c = f.components;
  if (values.size() != ids.size() * c)
    throw Error("writeData(): data " + quoted(data) + " has " + std::to_string(c) +
                " components, so " + std::to_string(ids.size()) + " vertices need " +
                std::to_string(ids.size() * c) + " values, not " + std::to_string(values.size()));
  checkIds(state, ids, method);
  f.written.resize(static_cast<std::size_t>(state.mesh.vertexCount()) * c, 0.0);
  for (std::size_t i = 0; i < ids.size(); ++i)
    for (std::size_t k = 0; k < c; ++k) {
      const double v = values[i * c + k];
      if (!std::isfinite(v))
        throw Error("writeData(): value " + std::to_string(v) + " of data " + quoted(data) +
                    " at vertex " + std::to_string(ids[i]) + " is not finite");
      f.written[ids[i] * c + k] = v;
    }
}

void ParticipantImpl::readData(std::string_view mesh, std::string_view data,
                               std::span<const int> ids, double relativeReadTime,
                               std::span<double> values) const {
  const char* method = "readData()";
  requireState(State::Initialized, method);
  const MeshState& state = meshState(mesh, method);
  const DataContext& f = field(state, data, method);
  if (!f.isRead)
    throw Error("readData(): participant '" + name_ + "' does not read data " + quoted(data) +
                " on mesh " + quoted(mesh) + "; add <read-data name=\"" + std::string(data) +
                "\" mesh=\"" + std::string(mesh) + "\"/> to the configuration");
  const std::size_t c = f.components;
  if (values.size() != ids.size() * c)
    throw Error("readData(): data " + quoted(data) + " has " + std::to_string(c) +
                " components, so " + std::to_string(ids.size()) + " vertices need a buffer of " +
                std::to_string(ids.size() * c) + " values, not " + std::to_string(values.size()));
  checkIds(state, ids, method);
  const auto& windows = this->windows();
  const double maxStep = windows.ongoing() ? windows.remaining() : 0.0;
  if (relativeReadTime < 0.0 || relativeReadTime > maxStep * (1.0 + 1e-10) + 1e-300)
    throw Error("readData(): relativeReadTime " + std::to_string(relativeReadTime) +
                " lies outside the current time window; use 0 <= relativeReadTime <= " +
                std::to_string(maxStep) + " (getMaxTimeStepSize())");
  const double s =
      windows.ongoing() ? windows.normalized(windows.elapsed() + relativeReadTime) : 1.0;
  f.waveform.sample(s, ids, f.components, values);
}

bool ParticipantImpl::requiresGradientDataFor(std::string_view mesh, std::string_view data) const {
  field(meshState(mesh, "requiresGradientDataFor()"), data, "requiresGradientDataFor()");
  return false; // no mapping Tether implements uses gradients
}

} // namespace tether::impl
