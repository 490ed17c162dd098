#include "config/ConfigurationParser.hpp"

#include "config/NodeReader.hpp"
#include "config/XmlDocument.hpp"

namespace tether::config {
namespace {

LogConfig parseLog(const xmlNode* node, NodeReader& r) {
  LogConfig log;
  log.enabled = r.boolean(node, "enabled", true);
  log.where = r.where(node);
  for (const xmlNode* child : elementChildren(node)) {
    LogSinkConfig sink;
    sink.type = r.text(child, "type", sink.type);
    sink.output = r.text(child, "output", sink.output);
    sink.filter = r.text(child, "filter");
    sink.format = r.text(child, "format");
    sink.enabled = r.boolean(child, "enabled", true);
    sink.where = r.where(child);
    log.sinks.push_back(sink);
  }
  return log;
}

ProfilingConfig parseProfiling(const xmlNode* node, NodeReader& r) {
  ProfilingConfig p;
  p.mode = r.text(node, "mode", p.mode);
  p.directory = r.text(node, "directory", p.directory);
  p.flushEvery = r.integer(node, "flush-every", p.flushEvery);
  p.synchronize = r.boolean(node, "synchronize", p.synchronize);
  p.where = r.where(node);
  return p;
}

DataConfig parseData(const xmlNode* node, NodeReader& r) {
  DataConfig d;
  d.name = r.text(node, "name");
  d.isVector = qualifiedName(node) == "data:vector";
  d.waveformDegree = r.integer(node, "waveform-degree", 1);
  d.where = r.where(node);
  return d;
}

MeshConfig parseMesh(const xmlNode* node, NodeReader& r) {
  MeshConfig m;
  m.name = r.text(node, "name");
  m.dimensions = r.integer(node, "dimensions", 3);
  m.where = r.where(node);
  for (const xmlNode* child : elementChildren(node)) {
    m.useData.push_back(r.text(child, "name"));
    m.useDataWhere.push_back(r.where(child));
  }
  return m;
}

MappingConfig parseMapping(const xmlNode* node, NodeReader& r) {
  MappingConfig m;
  m.method = qualifiedName(node).substr(std::string("mapping:").size());
  m.direction =
      r.text(node, "direction") == "write" ? MappingDirection::Write : MappingDirection::Read;
  const std::string constraint = r.text(node, "constraint");
  if (constraint == "conservative")
    m.constraint = MappingConstraint::Conservative;
  else if (constraint == "scaled-consistent-surface")
    m.constraint = MappingConstraint::ScaledConsistentSurface;
  else if (constraint == "scaled-consistent-volume")
    m.constraint = MappingConstraint::ScaledConsistentVolume;
  m.from = r.text(node, "from");
  m.to = r.text(node, "to");
  m.where = r.where(node);
  if (m.method.rfind("rbf", 0) == 0) {
    const std::string p = r.text(node, "polynomial", "separate");
    m.polynomial = p == "on"    ? RbfPolynomial::On
                   : p == "off" ? RbfPolynomial::Off
                                : RbfPolynomial::Separate;
    const char* dead[] = {"x-dead", "y-dead", "z-dead"};
    for (int k = 0; k < 3; ++k)
      m.deadAxes[k] = r.boolean(node, dead[k], false);
    m.solverRtol = r.number(node, "solver-rtol", 1e-9);
    // preCICE's PETSc preallocation strategy; Tether preallocates the exact non-zeros.
    if (r.text(node, "preallocation", "tree") != "tree")
      r.diagnostics().warn(r.where(node), "mapping:" + m.method, "preallocation",
                           "preallocation has no effect",
                           "Tether always preallocates the exact non-zeros");
    m.verticesPerCluster = r.integer(node, "vertices-per-cluster", 50);
    m.relativeOverlap = r.number(node, "relative-overlap", 0.15);
    m.projectToInput = r.boolean(node, "project-to-input", true);
    if (!(m.relativeOverlap < 1.0))
      r.diagnostics().report(m.where, qualifiedName(node), "relative-overlap",
                             "must be below 1 (a fraction of the cluster radius)");
    if (m.method == "rbf") {
      m.method = "rbf-pum-direct"; // preCICE v3 resolves the shorthand the same way
      m.basis.name = "compact-polynomial-c6";
    }
    for (const xmlNode* child : elementChildren(node)) {
      m.basis.name = qualifiedName(child).substr(std::string("basis-function:").size());
      m.basis.shapeParameter = r.number(child, "shape-parameter", 0.0);
      m.basis.supportRadius = r.number(child, "support-radius", 0.0);
      if (m.basis.name == "gaussian" &&
          (m.basis.shapeParameter > 0.0) == (m.basis.supportRadius > 0.0))
        r.diagnostics().report(r.where(child), "basis-function:gaussian", "shape-parameter",
                               "give either shape-parameter or support-radius, not " +
                                   std::string(m.basis.shapeParameter > 0.0 ? "both" : "neither"));
    }
  }
  if (m.method == "node-to-element") {
    m.rotationData = r.text(node, "rotation-data");
    m.momentData = r.text(node, "moment-data");
    const bool consistent = m.constraint == MappingConstraint::Consistent;
    const char* needed = consistent ? "rotation-data" : "moment-data";
    if ((consistent ? m.rotationData : m.momentData).empty())
      r.diagnostics().report(
          m.where, "mapping:node-to-element", needed,
          std::string("a ") + (consistent ? "consistent" : "conservative") +
              " node-to-element mapping needs " + needed +
              (consistent ? ": displacements of fluid points off the structure follow its rotations"
                          : ": the offset loads put moments on the structure"),
          std::string("add ") + needed + "=\"" + (consistent ? "Rotation" : "Moment") +
              "\" naming data the structure mesh uses");
  }
  if (m.method == "virtual-surface") {
    m.cells = r.integer(node, "cells", 0);
    m.smoothing = r.number(node, "smoothing", 0.0);
    if (m.cells == 1 || m.cells == 2)
      r.diagnostics().report(m.where, "mapping:virtual-surface", "cells",
                             "needs at least 3 cells per side (or 0 for automatic)");
  }
  if (m.method == "infinite-plate-spline" || m.method == "virtual-surface") {
    const std::string normal = r.text(node, "normal");
    std::size_t start = 0;
    while (!normal.empty() && start <= normal.size()) {
      const std::size_t end = std::min(normal.find(';', start), normal.size());
      try {
        m.normal.push_back(std::stod(normal.substr(start, end - start)));
      } catch (const std::exception&) {
        m.normal.clear();
        break;
      }
      start = end + 1;
    }
    if (!normal.empty() && m.normal.size() != 3)
      r.diagnostics().report(m.where, "mapping:" + m.method, "normal",
                             "must be three numbers \"x;y;z\", not \"" + normal + "\"");
  }
  if (constraint.rfind("scaled-consistent", 0) == 0)
    r.notSupported(node, "constraint", "constraint=\"" + constraint + "\"",
                   "it needs surface/volume integrals over mesh connectivity; use "
                   "constraint=\"consistent\"");
  return m;
}

WatchPointConfig parseWatchPoint(const xmlNode* node, NodeReader& r) {
  WatchPointConfig w;
  w.name = r.text(node, "name");
  w.mesh = r.text(node, "mesh");
  w.where = r.where(node);
  const std::string coordinate = r.text(node, "coordinate");
  std::size_t start = 0;
  while (start <= coordinate.size()) {
    const std::size_t end = std::min(coordinate.find(';', start), coordinate.size());
    const std::string component = coordinate.substr(start, end - start);
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(component, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || component.find_first_not_of(" \t", used) != std::string::npos) {
      r.diagnostics().report(w.where, "watch-point", "coordinate",
                             "'" + component + "' is not a number",
                             "write the components separated by ';', e.g. \"0.0;1.0;0.5\"");
      break;
    }
    w.coordinate.push_back(value);
    start = end + 1;
  }
  return w;
}

ParticipantConfig parseParticipant(const xmlNode* node, NodeReader& r) {
  ParticipantConfig p;
  p.name = r.text(node, "name");
  p.where = r.where(node);
  for (const xmlNode* child : elementChildren(node)) {
    const std::string name = qualifiedName(child);
    if (name == "provide-mesh") {
      p.provideMeshes.push_back(r.text(child, "name"));
      p.provideMeshesWhere.push_back(r.where(child));
    } else if (name == "receive-mesh") {
      ReceiveMeshConfig m;
      m.mesh = r.text(child, "name");
      m.from = r.text(child, "from");
      m.apiAccess = r.boolean(child, "api-access", m.apiAccess);
      if (r.text(child, "direct-access", "") != "") {
        // preCICE before 3.2 called api-access direct-access; preCICE 3.4 still reads it.
        m.apiAccess = r.text(child, "api-access", "") != ""
                          ? m.apiAccess
                          : r.boolean(child, "direct-access", false);
        r.diagnostics().warn(r.where(child), "receive-mesh", "direct-access", "is deprecated",
                             "it is called 'api-access' since preCICE v3.2");
      }
      m.safetyFactor = r.number(child, "safety-factor", m.safetyFactor);
      m.geometricFilter = r.text(child, "geometric-filter", m.geometricFilter);
      m.where = r.where(child);
      p.receiveMeshes.push_back(m);
    } else if (name == "write-data" || name == "read-data") {
      DataAccessConfig access{r.text(child, "name"), r.text(child, "mesh"), r.where(child)};
      (name == "write-data" ? p.writeData : p.readData).push_back(access);
    } else if (name.rfind("mapping:", 0) == 0) {
      p.mappings.push_back(parseMapping(child, r));
    } else if (name.rfind("export:", 0) == 0) {
      ExportConfig e;
      e.type = name.substr(std::string("export:").size());
      e.directory = r.text(child, "directory", e.directory);
      e.everyNTimeWindows = r.integer(child, "every-n-time-windows", e.everyNTimeWindows);
      e.everyIteration = r.boolean(child, "every-iteration", e.everyIteration);
      e.where = r.where(child);
      p.exports.push_back(e);
    } else if (name == "watch-point") {
      p.watchPoints.push_back(parseWatchPoint(child, r));
    }
  }
  return p;
}

M2NConfig parseM2N(const xmlNode* node, NodeReader& r) {
  M2NConfig m;
  const std::string name = qualifiedName(node);
  m.type = name == "m2n:mpi"                  ? M2NType::Mpi
           : name == "m2n:mpi-multiple-ports" ? M2NType::MpiMultiplePorts
                                              : M2NType::Sockets;
  m.acceptor = r.text(node, "acceptor");
  m.connector = r.text(node, "connector");
  m.exchangeDirectory = r.text(node, "exchange-directory", m.exchangeDirectory);
  m.network = r.text(node, "network", m.network);
  m.port = r.integer(node, "port", m.port);
  m.enforceGatherScatter = r.boolean(node, "enforce-gather-scatter", false);
  m.useTwoLevelInitialization = r.boolean(node, "use-two-level-initialization", false);
  // preCICE's way of setting up many rank-pair connections faster; Tether's set-up (the receiving
  // primary partitions, then the pairs connect) gives the same connections without it.
  if (m.useTwoLevelInitialization)
    r.diagnostics().warn(r.where(node), qualifiedName(node), "use-two-level-initialization",
                         "has no effect in Tether",
                         "its connection set-up makes the same connections without it");
  m.where = r.where(node);
  return m;
}

} // namespace

Configuration buildConfiguration(const xmlNode* root, const std::string& file,
                                 Diagnostics& diagnostics) {
  NodeReader r(file, diagnostics);
  Configuration config;
  config.file = file;
  // preCICE gates its experimental features behind this flag; Tether gates none.
  if (r.boolean(root, "experimental", false))
    diagnostics.warn(r.where(root), "precice-configuration", "experimental",
                     "experimental=\"true\" has no effect", "Tether has no experimental features");
  if (r.boolean(root, "allow-remeshing", false))
    r.notSupported(root, "allow-remeshing", "allow-remeshing=\"true\"",
                   "meshes are fixed after initialize() in Tether");
  AtMostOnce once;
  for (const xmlNode* child : elementChildren(root)) {
    const std::string name = qualifiedName(child);
    if (name == "log") {
      if (once.first(child, r))
        config.log = parseLog(child, r);
    } else if (name == "profiling") {
      if (once.first(child, r))
        config.profiling = parseProfiling(child, r);
    } else if (name.rfind("data:", 0) == 0) {
      config.data.push_back(parseData(child, r));
    } else if (name == "mesh") {
      config.meshes.push_back(parseMesh(child, r));
    } else if (name == "participant") {
      config.participants.push_back(parseParticipant(child, r));
    } else if (name.rfind("m2n:", 0) == 0) {
      config.m2ns.push_back(parseM2N(child, r));
    } else if (name.rfind("coupling-scheme:", 0) == 0) {
      config.couplingSchemes.push_back(parseCouplingScheme(child, r));
    }
  }
  return config;
}

} // namespace tether::config
