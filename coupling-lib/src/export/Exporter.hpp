#pragma once
// <export:vtu|vtp|vtk|csv> and <watch-point>: writes a participant's meshes with their current
// data at initialize, after each completed time window (every-n-time-windows) or every iteration
// (every-iteration), under preCICE's names: MESH-PARTICIPANT.init.vtu, .dtN (window N), .itK
// (the K-th iteration export), a piece of a participant on several ranks with "_R" (its rank);
// and, for the VTK formats, the ParaView time series MESH-PARTICIPANT.vtu.series, rewritten
// after every file so that an interrupted run keeps a readable series.
#include "config/Configuration.hpp"
#include "mesh/Mesh.hpp"
#include "utils/TextTable.hpp"

#include <fstream>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace tether::exporting {

struct FieldView {
  std::string name;
  int components;
  std::span<const double> values; // vertexCount * components
};

struct MeshView {
  const mesh::Mesh* mesh;
  std::vector<FieldView> fields;
};

class Exporter {
public:
  Exporter(std::string participant, const config::ParticipantConfig& config);
  ~Exporter();

  bool active() const { return !exports_.empty() || !watchPoints_.empty(); }
  /// A participant on several ranks that exports its own part: files get "_R" (its rank).
  void setPiece(int rank) { piece_ = "_" + std::to_string(rank); }
  /// The state at initialize (time 0): MESH-PARTICIPANT.init files and the first row of every
  /// watch point, as preCICE writes them.
  void writeInitial(const std::vector<MeshView>& meshes);
  /// Called after every coupling iteration; writes what the configuration asks for.
  void write(int window, double time, bool windowComplete, const std::vector<MeshView>& meshes);

private:
  void writeVtu(const std::string& path, const MeshView& mesh) const;
  void writeVtk(const std::string& path, const MeshView& mesh) const;
  /// VTK XML polygonal data: vertices, edges as lines, triangles and quads as polygons
  /// (tetrahedra have no place in PolyData; export:vtu shows them).
  void writeVtp(const std::string& path, const MeshView& mesh) const;
  void writeCsv(const std::string& path, const MeshView& mesh) const;
  void writeWatchPoints(double time, const std::vector<MeshView>& meshes);
  /// One export of every mesh as MESH-PARTICIPANT.<index>, recorded in its series.
  void writeAll(std::size_t exportIndex, const std::string& index, double time,
                const std::vector<MeshView>& meshes);
  void writeSeries(const std::string& path,
                   const std::vector<std::pair<std::string, double>>& files) const;

  std::string participant_;
  std::string piece_;
  std::vector<config::ExportConfig> exports_;
  std::vector<config::WatchPointConfig> watchPoints_;
  std::vector<int> watchVertex_; // nearest vertex per watch point, found on first use
  std::vector<utils::TextTable> watchFiles_;
  int iterationExports_ = 0;
  // Per export and mesh: the files written so far and their times (for the .series file).
  std::map<std::pair<std::size_t, std::string>, std::vector<std::pair<std::string, double>>>
      series_;
};

} // namespace tether::exporting
