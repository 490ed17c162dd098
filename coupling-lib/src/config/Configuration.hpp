#pragma once
// The typed result of reading a preCICE v3 configuration file. Plain structs only: nothing
// outside src/config/ touches XML. Every struct remembers where it was declared so that later
// checks (and runtime errors) can point at the line.
#include <tether/Error.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tether::config {

struct SourceLocation {
  std::string file;
  int line = 0;
};

// ---- log and profiling ----
struct LogSinkConfig {
  std::string type = "stream";   // "stream" or "file"
  std::string output = "stdout"; // stream: "stdout"/"stderr"; file: a path
  std::string filter;            // preCICE/boost.log filter, e.g. "%Severity% > debug"
  std::string format;            // e.g. "---[precice] %ColorizedSeverity% %Message%"
  bool enabled = true;
  SourceLocation where;
};

struct LogConfig {
  bool enabled = true;
  std::vector<LogSinkConfig> sinks;
  SourceLocation where;
};

struct ProfilingConfig {
  std::string mode = "fundamental"; // "off", "fundamental", "all"
  std::string directory = ".";
  int flushEvery = 50;
  bool synchronize = false;
  SourceLocation where;
};

// ---- data and meshes ----
struct DataConfig {
  std::string name;
  bool isVector = false; // data:vector (mesh dimensions components) or data:scalar (1)
  int waveformDegree = 1;
  SourceLocation where;
};

struct MeshConfig {
  std::string name;
  int dimensions = 3; // 2 or 3
  std::vector<std::string> useData;
  std::vector<SourceLocation> useDataWhere; // parallel to useData: the <use-data> lines
  SourceLocation where;
};

// ---- participants ----
struct ReceiveMeshConfig {
  std::string mesh;
  std::string from;
  bool apiAccess = false;
  double safetyFactor = 0.5;
  std::string geometricFilter = "on-secondary-ranks";
  SourceLocation where;
};

struct DataAccessConfig { // write-data / read-data
  std::string data;
  std::string mesh;
  SourceLocation where;
};

enum class MappingDirection { Read, Write };
enum class MappingConstraint {
  Consistent,
  Conservative,
  ScaledConsistentSurface,
  ScaledConsistentVolume
};

/// The basis function of an RBF mapping (<basis-function:NAME .../>).
struct BasisFunctionConfig {
  std::string name;          // e.g. "thin-plate-splines", "compact-polynomial-c6"
  double shapeParameter = 0; // 0: not given
  double supportRadius = 0;  // 0: not given
};

enum class RbfPolynomial { Separate, On, Off };

struct MappingConfig {
  std::string
      method; // tag suffix: "nearest-neighbor", "nearest-projection", "rbf-global-direct", ...
  MappingDirection direction = MappingDirection::Read;
  MappingConstraint constraint = MappingConstraint::Consistent;
  std::string from;
  std::string to;
  SourceLocation where;
  // RBF mappings
  BasisFunctionConfig basis;
  RbfPolynomial polynomial = RbfPolynomial::Separate;
  bool deadAxes[3] = {false, false, false};
  double solverRtol = 1e-9;    // rbf-global-iterative
  int verticesPerCluster = 50; // rbf-pum-direct
  double relativeOverlap = 0.15;
  bool projectToInput = true;
  // infinite-plate-spline, virtual-surface: the plate normal, empty = fitted
  std::vector<double> normal;
  int cells = 0;          // virtual-surface: elements per side, 0 = automatic
  double smoothing = 0.0; // virtual-surface: 0 = exact interpolation
  // node-to-element: the structure's rotations (consistent) / the moments produced (conservative)
  std::string rotationData;
  std::string momentData;
};

struct ExportConfig {
  std::string type; // "vtu", "vtk", "csv"
  std::string directory = ".";
  int everyNTimeWindows = 1;
  bool everyIteration = false;
  SourceLocation where;
};

struct WatchPointConfig {
  std::string name;
  std::string mesh;
  std::vector<double> coordinate; // parsed from "x;y[;z]"
  SourceLocation where;
};

struct ParticipantConfig {
  std::string name;
  std::vector<std::string> provideMeshes;
  std::vector<SourceLocation> provideMeshesWhere; // parallel to provideMeshes
  std::vector<ReceiveMeshConfig> receiveMeshes;
  std::vector<DataAccessConfig> writeData;
  std::vector<DataAccessConfig> readData;
  std::vector<MappingConfig> mappings;
  std::vector<ExportConfig> exports;
  std::vector<WatchPointConfig> watchPoints;
  SourceLocation where;
};

// ---- communication ----
enum class M2NType { Mpi, MpiMultiplePorts, Sockets };

struct M2NConfig {
  M2NType type = M2NType::Sockets;
  std::string acceptor;
  std::string connector;
  std::string exchangeDirectory = ".";
  std::string network = "lo"; // sockets only
  int port = 0;               // sockets only; 0 = any free port
  bool enforceGatherScatter = false;
  bool useTwoLevelInitialization = false;
  SourceLocation where;
};

// ---- coupling ----
enum class SchemeType { SerialExplicit, ParallelExplicit, SerialImplicit, ParallelImplicit, Multi };

struct ExchangeConfig {
  std::string data;
  std::string mesh;
  std::string from;
  std::string to;
  bool initialize = false;
  bool substeps = true;
  SourceLocation where;
};

enum class MeasureType { Absolute, Relative, ResidualRelative, AbsoluteOrRelative };

struct ConvergenceMeasureConfig {
  MeasureType type = MeasureType::Relative;
  std::string data;
  std::string mesh;
  double limit = 0.0;    // absolute, relative, residual-relative
  double absLimit = 0.0; // absolute-or-relative
  double relLimit = 0.0; // absolute-or-relative
  bool strict = false;   // fail if not converged within max-iterations
  bool suffices = false; // this measure alone suffices for convergence
  SourceLocation where;
};

enum class AccelerationType { Constant, Aitken, IQNILS, IQNIMVJ };
enum class ImvjRestart { None, Zero, SVD };
enum class FilterType { None, QR1, QR1Absolute, QR2, QR3 };
enum class PreconditionerType { Constant, Value, Residual, ResidualSum };

struct AccelerationDataConfig {
  std::string data;
  std::string mesh;
  double scaling = 1.0; // used by the "constant" preconditioner
  SourceLocation where;
};

struct AccelerationConfig {
  AccelerationType type = AccelerationType::Constant;
  double relaxation = 0.5; // constant: <relaxation value>; aitken/IQN: <initial-relaxation value>
  bool enforceInitialRelaxation = false;
  int maxUsedIterations = 100; // IQN-ILS
  int timeWindowsReused = 10;  // IQN-ILS
  FilterType filter = FilterType::QR2;
  double filterLimit = 1e-2;
  PreconditionerType preconditioner = PreconditionerType::ResidualSum;
  int preconditionerFreezeAfter = -1;          // -1: never freeze
  bool preconditionerUpdateOnThreshold = true; // residual-sum: update past a factor of 10 only
  ImvjRestart imvjRestart = ImvjRestart::SVD;  // IQN-IMVJ
  int imvjChunkSize = 8;
  double imvjTruncation = 0.0; // RS-SVD; 0 without <imvj-restart-mode> (preCICE)
  std::vector<AccelerationDataConfig> data;
  SourceLocation where;
};

struct CouplingSchemeConfig {
  SchemeType type = SchemeType::SerialExplicit;
  std::string first;                             // two-participant schemes
  std::string second;                            // two-participant schemes
  std::vector<std::string> participants;         // coupling-scheme:multi, in order
  std::string controller;                        // coupling-scheme:multi
  std::vector<SourceLocation> participantWheres; // coupling-scheme:multi, per participant
  std::optional<double> maxTime;
  std::optional<int> maxTimeWindows;
  double timeWindowSize = -1.0;
  int minIterations = 1;  // implicit only
  int maxIterations = -1; // implicit only; required there
  std::vector<ExchangeConfig> exchanges;
  std::vector<ConvergenceMeasureConfig> measures;
  std::optional<AccelerationConfig> acceleration;
  SourceLocation where;
  SourceLocation participantsWhere; // the <participants> child; where == this if it is missing

  bool isImplicit() const {
    return type == SchemeType::SerialImplicit || type == SchemeType::ParallelImplicit ||
           type == SchemeType::Multi;
  }
  bool isMulti() const { return type == SchemeType::Multi; }
  /// Every participant of the scheme.
  std::vector<std::string> members() const {
    return isMulti() ? participants : std::vector<std::string>{first, second};
  }
  bool involves(const std::string& p) const;
  /// The pairs that exchange, as (first, second): the scheme's two participants, or in a multi
  /// scheme each other participant with the controller (the controller plays the second,
  /// measuring and accelerating).
  std::vector<std::pair<std::string, std::string>> pairs() const;
  bool isSerial() const {
    return type == SchemeType::SerialExplicit || type == SchemeType::SerialImplicit;
  }
};

struct Configuration {
  std::string file;
  LogConfig log;
  ProfilingConfig profiling;
  std::vector<DataConfig> data;
  std::vector<MeshConfig> meshes;
  std::vector<ParticipantConfig> participants;
  std::vector<M2NConfig> m2ns;
  std::vector<CouplingSchemeConfig> couplingSchemes;
  /// What preCICE accepts but is deprecated or likely a slip, as "file:line: <element> ...";
  /// the participant logs them, `tether validate` prints them.
  std::vector<std::string> warnings;

  const DataConfig* findData(const std::string& name) const;
  const MeshConfig* findMesh(const std::string& name) const;
  const ParticipantConfig* findParticipant(const std::string& name) const;
  /// The coupling schemes this participant takes part in, in configuration order.
  std::vector<const CouplingSchemeConfig*>
  findCouplingSchemesOf(const std::string& participant) const;
  /// The m2n connecting a and b (in either role), or nullptr.
  const M2NConfig* findM2N(const std::string& a, const std::string& b) const;
};

/// Reads `path`, validates it against the XSD in precice-config-schema/ and runs the semantic
/// checks. Throws tether::ConfigError (file:line, element, attribute, problem, hint) on the first
/// problem, NotSupportedError-style ConfigErrors for preCICE features Tether lacks.
Configuration parseConfiguration(const std::string& path);

/// Same, but collects every schema and semantic problem found instead of stopping at the first.
/// An empty vector means the file is valid. Used by `tether validate`.
std::vector<ConfigError> validateConfiguration(const std::string& path,
                                               const std::string& participant = {});

/// The configuration reference (Markdown), generated from the annotations in the XSD.
std::string configurationReference();

} // namespace tether::config
