// The flow of every data value: a participant writes it on a mesh, optionally a write mapping
// moves it to a received mesh, an exchange sends it to the other participant, optionally a read
// mapping moves it to that participant's own mesh, where it is read. A broken link in this chain
// is almost always a configuration mistake (preCICE reports most of them only at runtime).
#include "config/SemanticChecks.hpp"

#include <algorithm>

namespace tether::config {
namespace {

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

/// Meshes `mesh` reaches through p's mappings of `direction`, plus `mesh` itself. For write
/// mappings that is from `mesh` to their `to`; for read mappings from their `from` to `mesh`.
std::vector<std::string> linkedMeshes(const ParticipantConfig& p, const std::string& mesh,
                                      MappingDirection direction, bool forward) {
  std::vector<std::string> meshes{mesh};
  for (const MappingConfig& m : p.mappings) {
    if (m.direction != direction)
      continue;
    if (forward && m.from == mesh)
      meshes.push_back(m.to);
    if (!forward && m.to == mesh)
      meshes.push_back(m.from);
  }
  return meshes;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

template <typename Predicate> bool anyExchange(const Configuration& config, Predicate predicate) {
  for (const CouplingSchemeConfig& s : config.couplingSchemes) {
    if (std::any_of(s.exchanges.begin(), s.exchanges.end(), predicate))
      return true;
  }
  return false;
}

/// Only accesses and exchanges whose names all resolve take part; the others were already reported
/// by the definition checks and would only produce follow-up noise here.
bool sound(const CheckContext& c, const ParticipantConfig& p, const std::string& data,
           const std::string& mesh) {
  const MeshConfig* m = c.config.findMesh(mesh);
  return c.config.findData(data) != nullptr && m != nullptr && c.meshUsesData(*m, data) &&
         c.uses(p, mesh);
}

bool writes(const ParticipantConfig& p, const std::string& data, const std::string& mesh) {
  return std::any_of(p.writeData.begin(), p.writeData.end(),
                     [&](const DataAccessConfig& w) { return w.data == data && w.mesh == mesh; });
}
bool reads(const ParticipantConfig& p, const std::string& data, const std::string& mesh) {
  return std::any_of(p.readData.begin(), p.readData.end(),
                     [&](const DataAccessConfig& r) { return r.data == data && r.mesh == mesh; });
}

void checkWrittenDataIsSent(CheckContext& c, const ParticipantConfig& p) {
  for (const DataAccessConfig& w : p.writeData) {
    if (!sound(c, p, w.data, w.mesh))
      continue;
    const std::vector<std::string> meshes = linkedMeshes(p, w.mesh, MappingDirection::Write, true);
    const bool sent = anyExchange(c.config, [&](const ExchangeConfig& e) {
      return e.from == p.name && e.data == w.data && contains(meshes, e.mesh);
    });
    // A warning, as preCICE accepts it: the values may be meant for an export only.
    if (!sent)
      c.diagnostics.warn(w.where, "write-data", "name",
                         "data " + quoted(w.data) + " written by " + quoted(p.name) + " on mesh " +
                             quoted(w.mesh) + " is never exchanged",
                         "add <exchange data=\"" + w.data + "\" mesh=\"" + meshes.back() +
                             "\" from=\"" + p.name + "\" to=\"...\"/> to its coupling scheme");
  }
}

void checkReadDataArrives(CheckContext& c, const ParticipantConfig& p) {
  for (const DataAccessConfig& r : p.readData) {
    if (!sound(c, p, r.data, r.mesh))
      continue;
    const std::vector<std::string> meshes = linkedMeshes(p, r.mesh, MappingDirection::Read, false);
    const bool arrives = anyExchange(c.config, [&](const ExchangeConfig& e) {
      return e.to == p.name && e.data == r.data && contains(meshes, e.mesh);
    });
    if (!arrives)
      c.diagnostics.report(r.where, "read-data", "name",
                           "data " + quoted(r.data) + " read by " + quoted(p.name) + " on mesh " +
                               quoted(r.mesh) + " never arrives: no exchange sends it to " +
                               quoted(p.name),
                           "add <exchange data=\"" + r.data + "\" mesh=\"" + meshes.back() +
                               "\" from=\"...\" to=\"" + p.name + "\"/> to its coupling scheme");
  }
}

void checkExchangedDataIsWrittenAndRead(CheckContext& c, const ExchangeConfig& e) {
  const ParticipantConfig* from = c.config.findParticipant(e.from);
  const ParticipantConfig* to = c.config.findParticipant(e.to);
  if (from == nullptr || to == nullptr || from == to || !sound(c, *from, e.data, e.mesh) ||
      !sound(c, *to, e.data, e.mesh))
    return; // reported by the coupling-scheme checks
  // Written on e.mesh itself, or on a mesh whose write mapping ends on e.mesh.
  const std::vector<std::string> sources =
      linkedMeshes(*from, e.mesh, MappingDirection::Write, false);
  const bool written = std::any_of(sources.begin(), sources.end(), [&](const std::string& m) {
    return writes(*from, e.data, m) &&
           (m == e.mesh || contains(linkedMeshes(*from, m, MappingDirection::Write, true), e.mesh));
  });
  // ... or produced as the moments of a node-to-element load mapping onto e.mesh.
  const bool moments =
      std::any_of(from->mappings.begin(), from->mappings.end(), [&](const MappingConfig& m) {
        return m.method == "node-to-element" && m.to == e.mesh && m.momentData == e.data;
      });
  if (!written && !moments)
    c.diagnostics.report(e.where, "exchange", "data",
                         "participant " + quoted(e.from) + " sends data " + quoted(e.data) +
                             " on mesh " + quoted(e.mesh) + ", but nobody writes it",
                         "add <write-data name=\"" + e.data + "\" mesh=\"...\"/> to participant " +
                             quoted(e.from));
  // Read on e.mesh itself, or on a mesh a read mapping from e.mesh ends on.
  const std::vector<std::string> targets = linkedMeshes(*to, e.mesh, MappingDirection::Read, true);
  const bool read =
      std::any_of(targets.begin(), targets.end(),
                  [&](const std::string& m) { return reads(*to, e.data, m); }) ||
      std::any_of(to->mappings.begin(), to->mappings.end(), [&](const MappingConfig& m) {
        return m.method == "node-to-element" && m.from == e.mesh &&
               m.rotationData == e.data; // the rotations a displacement mapping uses
      });
  if ((written || moments) && !read)
    c.diagnostics.report(e.where, "exchange", "data",
                         "data " + quoted(e.data) + " on mesh " + quoted(e.mesh) +
                             " is received by " + quoted(e.to) + " but never read",
                         "add <read-data name=\"" + e.data + "\" mesh=\"...\"/> to participant " +
                             quoted(e.to) + ", or remove the exchange");
}

// node-to-element needs the structure's rotations to arrive (consistent) and sends the moments
// it produces (conservative), on the structure mesh.
void checkNodeToElementCompanions(CheckContext& c, const ParticipantConfig& p) {
  for (const MappingConfig& m : p.mappings) {
    if (m.method != "node-to-element")
      continue;
    const bool consistent = m.constraint == MappingConstraint::Consistent;
    const std::string& data = consistent ? m.rotationData : m.momentData;
    const std::string& mesh = consistent ? m.from : m.to;
    if (data.empty())
      continue; // reported by the parser
    const MeshConfig* meshConfig = c.config.findMesh(mesh);
    if (c.config.findData(data) == nullptr || meshConfig == nullptr ||
        !c.meshUsesData(*meshConfig, data)) {
      c.diagnostics.report(m.where, "mapping:node-to-element",
                           consistent ? "rotation-data" : "moment-data",
                           "data " + quoted(data) + " is not used by mesh " + quoted(mesh),
                           "define <data:" + std::string("vector") + " name=\"" + data +
                               "\"/> (data:scalar in 2D) and add <use-data name=\"" + data +
                               "\"/> to mesh " + quoted(mesh));
      continue;
    }
    const bool exchanged = anyExchange(c.config, [&](const ExchangeConfig& e) {
      return e.data == data && e.mesh == mesh && (consistent ? e.to : e.from) == p.name;
    });
    if (!exchanged)
      c.diagnostics.report(
          m.where, "mapping:node-to-element", consistent ? "rotation-data" : "moment-data",
          consistent ? "the rotations " + quoted(data) + " on mesh " + quoted(mesh) +
                           " never arrive at " + quoted(p.name)
                     : "the moments " + quoted(data) + " this mapping puts on mesh " +
                           quoted(mesh) + " are never sent",
          "add <exchange data=\"" + data + "\" mesh=\"" + mesh + "\" from=\"" +
              (consistent ? std::string("...") : p.name) + "\" to=\"" +
              (consistent ? p.name : std::string("...")) + "\"/> to its coupling scheme");
  }
}

} // namespace

void checkDataFlow(CheckContext& c) {
  for (const ParticipantConfig& p : c.config.participants) {
    checkWrittenDataIsSent(c, p);
    checkReadDataArrives(c, p);
    checkNodeToElementCompanions(c, p);
  }
  for (const CouplingSchemeConfig& s : c.config.couplingSchemes) {
    for (const ExchangeConfig& e : s.exchanges)
      checkExchangedDataIsWrittenAndRead(c, e);
  }
}

} // namespace tether::config
