#pragma once
// <export:vtu|vtk|csv> and <watch-point>: writes a participant's meshes with their current data
// after each completed time window (every-n-time-windows) or every iteration (every-iteration).
#include "config/Configuration.hpp"
#include "mesh/Mesh.hpp"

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
  /// A participant on several ranks that exports its own part: files get ".rankN".
  void setPiece(int rank) { piece_ = ".rank" + std::to_string(rank); }
  /// Called after every coupling iteration; writes what the configuration asks for.
  void write(int window, int iteration, double time, bool windowComplete,
             const std::vector<MeshView>& meshes);

private:
  void writeVtu(const std::string& path, const MeshView& mesh) const;
  void writeVtk(const std::string& path, const MeshView& mesh) const;
  /// VTK XML polygonal data: vertices, edges as lines, triangles and quads as polygons
  /// (tetrahedra have no place in PolyData; export:vtu shows them).
  void writeVtp(const std::string& path, const MeshView& mesh) const;
  void writeCsv(const std::string& path, const MeshView& mesh) const;
  void writeWatchPoints(double time, const std::vector<MeshView>& meshes);

  std::string participant_;
  std::string piece_;
  std::vector<config::ExportConfig> exports_;
  std::vector<config::WatchPointConfig> watchPoints_;
  std::vector<int> watchVertex_; // nearest vertex per watch point, found on first use
  std::vector<std::unique_ptr<std::ofstream>> watchFiles_;
};

} // namespace tether::exporting
