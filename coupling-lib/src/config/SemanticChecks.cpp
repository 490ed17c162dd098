// Semantic checks of definitions: unique names, meshes, participants and their use of meshes,
// data and mappings, watch points, m2n. Rules follow https://precice.org/configuration-basics.html
#include "config/SemanticChecks.hpp"

#include "config/Suggestions.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace tether::config {

std::vector<std::string> CheckContext::dataNames() const {
  std::vector<std::string> names;
  for (const DataConfig& d : config.data)
    names.push_back(d.name);
  return names;
}
std::vector<std::string> CheckContext::meshNames() const {
  std::vector<std::string> names;
  for (const MeshConfig& m : config.meshes)
    names.push_back(m.name);
  return names;
}
std::vector<std::string> CheckContext::participantNames() const {
  std::vector<std::string> names;
  for (const ParticipantConfig& p : config.participants)
    names.push_back(p.name);
  return names;
}
bool CheckContext::provides(const ParticipantConfig& p, const std::string& mesh) {
  return std::find(p.provideMeshes.begin(), p.provideMeshes.end(), mesh) != p.provideMeshes.end();
}
bool CheckContext::receives(const ParticipantConfig& p, const std::string& mesh) {
  return std::any_of(p.receiveMeshes.begin(), p.receiveMeshes.end(),
                     [&](const ReceiveMeshConfig& r) { return r.mesh == mesh; });
}
bool CheckContext::meshUsesData(const MeshConfig& mesh, const std::string& data) {
  return std::find(mesh.useData.begin(), mesh.useData.end(), data) != mesh.useData.end();
}
const ParticipantConfig* CheckContext::providerOf(const std::string& mesh) const {
  for (const ParticipantConfig& p : config.participants) {
    if (provides(p, mesh))
      return &p;
  }
  return nullptr;
}
std::vector<std::string> CheckContext::meshesOf(const ParticipantConfig& p) {
  std::vector<std::string> meshes = p.provideMeshes;
  for (const ReceiveMeshConfig& r : p.receiveMeshes)
    meshes.push_back(r.mesh);
  return meshes;
}

namespace {

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

template <typename Items, typename Name, typename Element>
void checkUnique(CheckContext& c, const Items& items, const std::string& kind, Name name,
                 Element element) {
  std::map<std::string, int> firstLine;
  for (const auto& item : items) {
    const auto [it, inserted] = firstLine.emplace(name(item), item.where.line);
    if (!inserted)
      c.diagnostics.report(item.where, element(item), "name",
                           kind + " " + quoted(name(item)) + " is defined twice",
                           "the first definition is on line " + std::to_string(it->second));
  }
}

void checkMeshes(CheckContext& c) {
  const std::vector<std::string> data = c.dataNames();
  for (const MeshConfig& mesh : c.config.meshes) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < mesh.useData.size(); ++i) {
      const std::string& name = mesh.useData[i];
      const SourceLocation& where =
          i < mesh.useDataWhere.size() ? mesh.useDataWhere[i] : mesh.where;
      if (c.config.findData(name) == nullptr)
        c.diagnostics.report(where, "use-data", "name", "data " + quoted(name) + " is not defined",
                             suggestName(name, data));
      else if (!seen.insert(name).second)
        c.diagnostics.report(where, "use-data", "name",
                             "mesh " + quoted(mesh.name) + " uses data " + quoted(name) + " twice");
    }
  }
}

/// A mesh reference by a participant: must be defined and provided or received by it.
bool checkMeshOfParticipant(CheckContext& c, const ParticipantConfig& p, const std::string& mesh,
                            const SourceLocation& where, const std::string& element,
                            const std::string& attribute) {
  if (c.config.findMesh(mesh) == nullptr) {
    std::vector<std::string> candidates = c.meshesOf(p);
    std::string hint = didYouMean(mesh, candidates);
    c.diagnostics.report(where, element, attribute, "mesh " + quoted(mesh) + " is not defined",
                         hint.empty() ? suggestName(mesh, c.meshNames()) : hint);
    return false;
  }
  if (!c.uses(p, mesh)) {
    c.diagnostics.report(where, element, attribute,
                         "participant " + quoted(p.name) + " neither provides nor receives mesh " +
                             quoted(mesh),
                         "add <provide-mesh name=\"" + mesh + "\"/> or <receive-mesh name=\"" +
                             mesh + "\" from=\"...\"/> to participant " + quoted(p.name));
    return false;
  }
  return true;
}

void checkProvidedAndReceived(CheckContext& c, const ParticipantConfig& p,
                              std::map<std::string, std::string>& providers) {
  for (std::size_t i = 0; i < p.provideMeshes.size(); ++i) {
    const std::string& mesh = p.provideMeshes[i];
    const SourceLocation& where =
        i < p.provideMeshesWhere.size() ? p.provideMeshesWhere[i] : p.where;
    if (c.config.findMesh(mesh) == nullptr) {
      c.diagnostics.report(where, "provide-mesh", "name",
                           "mesh " + quoted(mesh) + " is not defined",
                           suggestName(mesh, c.meshNames()));
      continue;
    }
    const auto [it, inserted] = providers.emplace(mesh, p.name);
    if (!inserted)
      c.diagnostics.report(where, "provide-mesh", "name",
                           "mesh " + quoted(mesh) + " is already provided by participant " +
                               quoted(it->second),
                           "a mesh has exactly one provider; the others use <receive-mesh name=\"" +
                               mesh + "\" from=\"" + it->second + "\"/>");
  }
  std::set<std::string> received;
  for (const ReceiveMeshConfig& r : p.receiveMeshes) {
    if (c.config.findMesh(r.mesh) == nullptr) {
      c.diagnostics.report(r.where, "receive-mesh", "name",
                           "mesh " + quoted(r.mesh) + " is not defined",
                           suggestName(r.mesh, c.meshNames()));
      continue;
    }
    if (!received.insert(r.mesh).second)
      c.diagnostics.report(r.where, "receive-mesh", "name",
                           "mesh " + quoted(r.mesh) + " is received twice");
    if (c.provides(p, r.mesh))
      c.diagnostics.report(r.where, "receive-mesh", "name",
                           "participant " + quoted(p.name) + " both provides and receives mesh " +
                               quoted(r.mesh),
                           "remove either the <provide-mesh> or the <receive-mesh>");
    const ParticipantConfig* from = c.config.findParticipant(r.from);
    if (from == nullptr) {
      c.diagnostics.report(r.where, "receive-mesh", "from",
                           "participant " + quoted(r.from) + " is not defined",
                           suggestName(r.from, c.participantNames()));
    } else if (from == &p) {
      c.diagnostics.report(r.where, "receive-mesh", "from",
                           "participant " + quoted(p.name) + " cannot receive a mesh from itself");
    } else if (!c.provides(*from, r.mesh)) {
      const ParticipantConfig* provider = c.providerOf(r.mesh);
      c.diagnostics.report(
          r.where, "receive-mesh", "from",
          "participant " + quoted(r.from) + " does not provide mesh " + quoted(r.mesh),
          provider != nullptr ? "it is provided by " + quoted(provider->name)
                              : "no participant provides it; add <provide-mesh name=\"" + r.mesh +
                                    "\"/> to " + quoted(r.from));
    }
  }
}

void checkDataAccess(CheckContext& c, const ParticipantConfig& p) {
  std::set<std::pair<std::string, std::string>> written, read;
  for (int pass = 0; pass < 2; ++pass) {
    const bool writing = pass == 0;
    const char* element = writing ? "write-data" : "read-data";
    for (const DataAccessConfig& access : writing ? p.writeData : p.readData) {
      if (c.config.findData(access.data) == nullptr) {
        c.diagnostics.report(access.where, element, "name",
                             "data " + quoted(access.data) + " is not defined",
                             suggestName(access.data, c.dataNames()));
        continue;
      }
      if (!checkMeshOfParticipant(c, p, access.mesh, access.where, element, "mesh"))
        continue;
      const MeshConfig* mesh = c.config.findMesh(access.mesh);
      if (!c.meshUsesData(*mesh, access.data)) {
        c.diagnostics.report(
            access.where, element, "name",
            "mesh " + quoted(access.mesh) + " does not use data " + quoted(access.data),
            "add <use-data name=\"" + access.data + "\"/> to <mesh name=\"" + access.mesh +
                "\"> (line " + std::to_string(mesh->where.line) + ")");
        continue;
      }
      const std::pair key{access.data, access.mesh};
      if (!(writing ? written : read).insert(key).second)
        c.diagnostics.report(access.where, element, "name",
                             "data " + quoted(access.data) + " on mesh " + quoted(access.mesh) +
                                 " is listed twice");
      else if (!writing && written.count(key) != 0)
        // preCICE forbids this: the participant would read back what it just wrote.
        c.diagnostics.report(access.where, element, "name",
                             "participant " + quoted(p.name) + " both writes and reads data " +
                                 quoted(access.data) + " on mesh " + quoted(access.mesh),
                             "a participant either writes or reads one data on one mesh");
    }
  }
}

void checkMappings(CheckContext& c, const ParticipantConfig& p) {
  std::map<std::tuple<MappingDirection, std::string, std::string>, int> seen;
  for (const MappingConfig& m : p.mappings) {
    const std::string element = "mapping:" + m.method;
    if (!checkMeshOfParticipant(c, p, m.from, m.where, element, "from") ||
        !checkMeshOfParticipant(c, p, m.to, m.where, element, "to"))
      continue;
    if (m.from == m.to) {
      c.diagnostics.report(m.where, element, "to", "maps mesh " + quoted(m.from) + " onto itself",
                           "a mapping connects a provided mesh with a received one");
      continue;
    }
    const bool write = m.direction == MappingDirection::Write;
    const bool fromProvided = c.provides(p, m.from);
    const bool toProvided = c.provides(p, m.to);
    // preCICE: write mappings go provided -> received, read mappings received -> provided.
    if (fromProvided != write || toProvided == write) {
      const char* from = write ? " provides" : " receives";
      const char* to = write ? " receives" : " provides";
      c.diagnostics.report(m.where, element, "direction",
                           std::string("direction=\"") + (write ? "write" : "read") +
                               "\" needs 'from' to be a mesh participant " + quoted(p.name) + from +
                               " and 'to' a mesh it" + to + ", but " + quoted(m.from) +
                               (fromProvided ? " is provided" : " is received") + " and " +
                               quoted(m.to) + (toProvided ? " is provided" : " is received"),
                           fromProvided == toProvided
                               ? "map between one provided and one received mesh"
                               : std::string("swap 'from' and 'to', or use direction=\"") +
                                     (write ? "read" : "write") + "\"");
      continue;
    }
    if (c.config.findMesh(m.from)->dimensions != c.config.findMesh(m.to)->dimensions)
      c.diagnostics.report(m.where, element, "to",
                           "meshes " + quoted(m.from) + " and " + quoted(m.to) +
                               " have different dimensions");
    const auto [it, inserted] = seen.emplace(std::tuple{m.direction, m.from, m.to}, m.where.line);
    if (!inserted)
      c.diagnostics.report(m.where, element, "",
                           "the same " + std::string(write ? "write" : "read") + " mapping from " +
                               quoted(m.from) + " to " + quoted(m.to) + " is defined twice",
                           "the first one is on line " + std::to_string(it->second));
  }
}

void checkWatchPoints(CheckContext& c, const ParticipantConfig& p) {
  for (const WatchPointConfig& w : p.watchPoints) {
    if (!checkMeshOfParticipant(c, p, w.mesh, w.where, "watch-point", "mesh"))
      continue;
    const int dims = c.config.findMesh(w.mesh)->dimensions;
    if (!w.coordinate.empty() && static_cast<int>(w.coordinate.size()) != dims)
      c.diagnostics.report(w.where, "watch-point", "coordinate",
                           "has " + std::to_string(w.coordinate.size()) + " components, but mesh " +
                               quoted(w.mesh) + " has " + std::to_string(dims) + " dimensions",
                           "give exactly " + std::to_string(dims) + " components separated by ';'");
  }
}

void checkM2Ns(CheckContext& c) {
  std::map<std::set<std::string>, int> pairs;
  for (const M2NConfig& m : c.config.m2ns) {
    const std::string element = m.type == M2NType::Sockets ? "m2n:sockets"
                                : m.type == M2NType::Mpi   ? "m2n:mpi"
                                                           : "m2n:mpi-multiple-ports";
    bool defined = true;
    for (const auto& [attribute, name] :
         {std::pair{"acceptor", m.acceptor}, {"connector", m.connector}}) {
      if (c.config.findParticipant(name) == nullptr) {
        c.diagnostics.report(m.where, element, attribute,
                             "participant " + quoted(name) + " is not defined",
                             suggestName(name, c.participantNames()));
        defined = false;
      }
    }
    if (!defined)
      continue;
    if (m.acceptor == m.connector) {
      c.diagnostics.report(m.where, element, "connector",
                           "acceptor and connector are both " + quoted(m.acceptor),
                           "an m2n connects two different participants");
      continue;
    }
    const auto [it, inserted] = pairs.emplace(std::set{m.acceptor, m.connector}, m.where.line);
    if (!inserted)
      c.diagnostics.report(m.where, element, "",
                           "participants " + quoted(m.acceptor) + " and " + quoted(m.connector) +
                               " are connected twice",
                           "the first m2n is on line " + std::to_string(it->second));
  }
}

} // namespace

void checkDefinitions(CheckContext& c) {
  const auto dataElement = [](const DataConfig& d) {
    return d.isVector ? "data:vector" : "data:scalar";
  };
  checkUnique(
      c, c.config.data, "data", [](const DataConfig& d) { return d.name; }, dataElement);
  checkUnique(
      c, c.config.meshes, "mesh", [](const MeshConfig& m) { return m.name; },
      [](const MeshConfig&) { return "mesh"; });
  checkUnique(
      c, c.config.participants, "participant", [](const ParticipantConfig& p) { return p.name; },
      [](const ParticipantConfig&) { return "participant"; });
  checkMeshes(c);
  std::map<std::string, std::string> providers;
  for (const ParticipantConfig& p : c.config.participants)
    checkProvidedAndReceived(c, p, providers);
  for (const ParticipantConfig& p : c.config.participants) {
    checkDataAccess(c, p);
    checkMappings(c, p);
    checkWatchPoints(c, p);
  }
  checkM2Ns(c);
}

void checkSemantics(const Configuration& config, Diagnostics& diagnostics) {
  CheckContext context{config, diagnostics};
  checkDefinitions(context);
  checkCouplingSchemes(context);
  checkCompositions(context);
  checkDataFlow(context);
}

} // namespace tether::config
