#pragma once
// ParticipantImpl sequences the modules for one participant: configuration -> meshes and fields
// -> mappings -> coupling scheme -> exports. It holds no numerics of its own.
#include "config/Configuration.hpp"
#include "coupling/CouplingScheme.hpp"
#include "coupling/SchemeComposition.hpp"
#include "export/Exporter.hpp"
#include "m2n/Channel.hpp"
#include "mapping/Mapping.hpp"
#include "mesh/Mesh.hpp"
#include "participant/DataContext.hpp"
#include "participant/Distribution.hpp"
#include "participant/ExchangeMode.hpp"
#include "participant/OverlapExchange.hpp"
#include "utils/Logger.hpp"
#include "utils/Profiler.hpp"

#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tether::impl {

struct MeshState {
  explicit MeshState(const config::MeshConfig& c) : config(&c), mesh(c.name, c.dimensions) {}
  const config::MeshConfig* config;
  mesh::Mesh mesh;
  bool provided = false;
  const config::ReceiveMeshConfig* received = nullptr;
  std::vector<double> accessRegion; // setMeshAccessRegion bounding box, empty = all
  // Distributed participants, primary rank: the global vertex ids each rank holds, in that
  // rank's local order (provided meshes: the rank's block; received: its access region).
  std::vector<std::vector<int>> rankVertices;
  // Point-to-point mode, received meshes: 1 for each kept vertex this rank owns, 0 for
  // another rank's (empty: all owned), and how the copies of the shared ones are reconciled.
  std::vector<double> ownerWeights;
  std::unique_ptr<OverlapExchange> overlap;
  std::map<std::string, DataContext, std::less<>> fields;
};

struct MappingState {
  const config::MappingConfig* config;
  std::unique_ptr<mapping::Mapping> mapping;
  MeshState* from;
  MeshState* to;
  bool active = true; // false: this rank holds no vertex of one side (point-to-point mode)
};

/// Point-to-point set-up, on the primary: the whole provided meshes for the partner and how
/// many vertices each rank holds.
struct MeshCopies {
  std::map<std::string, mesh::Mesh, std::less<>> meshes;
  std::map<std::string, std::vector<int>, std::less<>> counts;
};

/// One partner of this participant: the scheme that couples them, which of the two is that
/// pair's first (it speaks first in set-up messages), the channel, and the sums over this
/// participant's ranks that watch that channel.
struct SchemeLink {
  const config::CouplingSchemeConfig* config = nullptr;
  std::string partner;
  std::string first; // of the pair (a multi scheme: the participant that is not the controller)
  std::unique_ptr<m2n::Channel> channel;
  std::unique_ptr<utils::RankSum> rankSum; // from the channel; declared after it, so it goes first
  coupling::CouplingScheme* scheme = nullptr; // owned by the participant's schemeStates_
  bool isFirst() const { return first != partner; }
};

enum class State { Constructed, Initialized, Finalized };

/// What the non-primary ranks of a distributed participant know of the coupling scheme, sent
/// by the primary after initialize and after every window end.
struct SchemeStatus {
  coupling::TimeWindows windows;
  bool windowComplete = false;
  bool writeCheckpoint = false;
  bool readCheckpoint = false;
};

class ParticipantImpl {
  friend class GatherScatterMode;
  friend class PointToPointMode;

public:
  /// `communicator` points to an MPI_Comm (nullptr: MPI_COMM_WORLD, or this application's part
  /// of it in an MPMD launch); used only when size > 1 or the m2n is MPI.
  ParticipantImpl(std::string_view name, std::string_view configFile, int rank, int size,
                  const void* communicator = nullptr);
  ~ParticipantImpl();

  void initialize();
  void advance(double dt);
  void finalize();

  int getMeshDimensions(std::string_view mesh) const;
  int getDataDimensions(std::string_view mesh, std::string_view data) const;
  bool isCouplingOngoing() const;
  bool isTimeWindowComplete() const;
  double getMaxTimeStepSize() const;
  bool requiresInitialData();
  bool requiresWritingCheckpoint();
  bool requiresReadingCheckpoint();

  bool requiresMeshConnectivityFor(std::string_view mesh) const;
  int setMeshVertex(std::string_view mesh, std::span<const double> position);
  int getMeshVertexSize(std::string_view mesh) const;
  void setMeshVertices(std::string_view mesh, std::span<const double> positions,
                       std::span<int> ids);
  enum class Element { Edge, Triangle, Quad, Tetrahedron };
  void setMeshElements(std::string_view mesh, Element kind, std::span<const int> vertices);
  void setMeshAccessRegion(std::string_view mesh, std::span<const double> box);
  void getMeshVertexIDsAndCoordinates(std::string_view mesh, std::span<int> ids,
                                      std::span<double> coordinates) const;

  void writeData(std::string_view mesh, std::string_view data, std::span<const int> ids,
                 std::span<const double> values);
  void readData(std::string_view mesh, std::string_view data, std::span<const int> ids,
                double relativeReadTime, std::span<double> values) const;
  bool requiresGradientDataFor(std::string_view mesh, std::string_view data) const;

  void startProfilingSection(std::string_view name);
  void stopLastProfilingSection();

private:
  MeshState& meshState(std::string_view mesh, const char* method);
  const MeshState& meshState(std::string_view mesh, const char* method) const;
  MeshState& providedMesh(std::string_view mesh, const char* method);
  DataContext& field(MeshState& mesh, std::string_view data, const char* method);
  const DataContext& field(const MeshState& mesh, std::string_view data, const char* method) const;
  void requireState(State expected, const char* method) const;
  void synchronizeRanks();
  bool sendsInitialData() const;
  void checkIds(const MeshState& mesh, std::span<const int> ids, const char* method) const;
  std::vector<int> accessibleVertices(const MeshState& mesh) const;

  /// Visible vertex count of a mesh on this rank (a primary's global mesh holds all ranks').
  int localVertexCount(const MeshState& mesh) const;
  const coupling::TimeWindows& windows() const;
  /// Runs f on the primary; its failure reaches every rank (the primary rethrows its own).
  template <class F> void onPrimary(F&& f);
  /// The whole provided mesh on the primary, rankVertices = each rank's block (no-op on one).
  void gatherProvidedMesh(MeshState& state);
  /// Point-to-point for every partner (m2n:mpi, m2n:mpi-multiple-ports, MPMD), else
  /// gather-scatter; mixed partners only on one rank.
  bool usesPointToPoint() const;

  // initialize() steps
  /// Connects to every partner, in configuration order (one global order: no circular wait).
  void connect();
  void connect(SchemeLink& link);
  void connectPrimary(SchemeLink& link);
  /// The initial data pushed, the schemes' initialize, the first read data mapped — where the
  /// schemes run (the primary, or every rank in point-to-point mode).
  void startSchemes();
  /// A solver step where the schemes run: step flags cleared, dt added, the written data pushed
  /// as a sample. True at a window end.
  bool stepSchemes(double dt);
  /// Runs the scheme's window end, maps the received data and exports — on the primary, or on
  /// every rank in point-to-point mode.
  void completeWindowHere();
  /// Every mesh with its current data, for export: the written values, and of the other data
  /// the last sample — or, `atWindowStart` (at initialize, and when a window has just completed,
  /// so a partner may already have sent the next window's first iterate), the window's start
  /// sample, which is then the value at the export's time.
  std::vector<exporting::MeshView> meshViews(bool atWindowStart) const;
  /// `wholes` (point-to-point mode): the whole provided meshes to send, with rank counts.
  void exchangeMeshes(MeshCopies* wholes = nullptr);
  void exchangeMeshes(SchemeLink& link, MeshCopies* wholes);
  void allocateFields();
  void computeMappings();
  void registerCouplingData();
  /// Maps written values into the exchanged fields: as the start sample (initial data) or as a
  /// new sample at normalised window time s.
  void pushWrittenData(std::optional<double> s);
  /// Maps received waveforms onto the meshes the solver reads from.
  void pullReadData();
  void checkCompanion(const MappingState& m) const;
  /// Gives every field the mappings that feed it or that it feeds (after computeMappings) and
  /// its mesh's overlap.
  void linkDataContexts();

  std::string name_;
  int rank_;
  int size_;
  Distribution distribution_;
  bool mpiUsed_ = false;
  bool pointToPoint_ = false; // every rank exchanges its own part (m2n:mpi, MPMD)
  config::Configuration config_;
  const config::ParticipantConfig* participantConfig_ = nullptr;
  utils::Logger logger_;
  mutable utils::Profiler profiler_;
  std::map<std::string, MeshState, std::less<>> meshes_;
  std::vector<MappingState> mappings_;
  std::vector<SchemeLink> links_; // one per partner, in configuration order
  std::vector<std::unique_ptr<coupling::CouplingScheme>> schemeStates_; // one per scheme
  coupling::SchemeComposition schemes_;                                 // the schemes acting as one
  std::unique_ptr<exporting::Exporter> exporter_;
  std::unique_ptr<ExchangeMode> mode_; // from initialize()
  State state_ = State::Constructed;
  bool initialDataQueried_ = false;
};

template <class F> void ParticipantImpl::onPrimary(F&& f) {
  if (!distribution_.distributed()) {
    f();
    return;
  }
  std::exception_ptr failure;
  std::string error;
  if (distribution_.isPrimary()) {
    try {
      f();
    } catch (const std::exception& e) {
      failure = std::current_exception();
      error = e.what();
    }
  }
  if (failure) {
    try {
      distribution_.shareOutcome(error);
    } catch (const Error&) {
    }
    std::rethrow_exception(failure);
  }
  distribution_.shareOutcome(error);
}

} // namespace tether::impl
