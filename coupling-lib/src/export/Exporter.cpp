#include "export/Exporter.hpp"

#include "mesh/VertexTree.hpp"

#include <tether/Error.hpp>

#include <filesystem>
#include <iomanip>

namespace tether::exporting {
namespace {

std::ofstream openFile(const std::string& path) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path);
  if (!out)
    throw Error("cannot write export file '" + path + "'; check the export directory");
  out << std::setprecision(12);
  return out;
}

// VTK cell type ids (VTK file format documentation): vertex 1, line 3, triangle 5, quad 9,
// tetra 10.
struct CellBlock {
  const std::vector<int>* ids;
  int perCell;
  int vtkType;
};

std::vector<CellBlock> cellBlocks(const mesh::Mesh& m) {
  return {{&m.edges(), 2, 3}, {&m.triangles(), 3, 5}, {&m.quads(), 4, 9}, {&m.tetrahedra(), 4, 10}};
}

void writePoint(std::ostream& out, const mesh::Mesh& m, int v) {
  auto x = m.vertex(v);
  out << x[0] << ' ' << x[1] << ' ' << (m.dimensions() == 3 ? x[2] : 0.0) << '\n';
}

// Vectors are written with 3 components (2D data padded with 0) so that ParaView shows arrows.
void writeValues(std::ostream& out, const FieldView& f, int v) {
  const int shown = f.components == 1 ? 1 : 3;
  for (int k = 0; k < shown; ++k)
    out << (k < f.components ? f.values[static_cast<std::size_t>(v) * f.components + k] : 0.0)
        << (k + 1 < shown ? ' ' : '\n');
}

// The <PointData> arrays of the VTK XML formats (vtu, vtp).
void writePointData(std::ostream& out, const MeshView& view) {
  for (const auto& f : view.fields) {
    out << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\""
        << (f.components == 1 ? 1 : 3) << "\" format=\"ascii\">\n";
    for (int v = 0; v < view.mesh->vertexCount(); ++v)
      writeValues(out, f, v);
    out << "</DataArray>\n";
  }
}

} // namespace

Exporter::Exporter(std::string participant, const config::ParticipantConfig& config)
    : participant_(std::move(participant)), exports_(config.exports),
      watchPoints_(config.watchPoints) {}

Exporter::~Exporter() = default;

void Exporter::writeInitial(const std::vector<MeshView>& meshes) {
  for (std::size_t e = 0; e < exports_.size(); ++e)
    writeAll(e, "init", 0.0, meshes);
  if (!watchPoints_.empty())
    writeWatchPoints(0.0, meshes);
}

void Exporter::write(int window, double time, bool windowComplete,
                     const std::vector<MeshView>& meshes) {
  ++iterationExports_;
  for (std::size_t e = 0; e < exports_.size(); ++e) {
    const config::ExportConfig& c = exports_[e];
    if (c.everyIteration)
      writeAll(e, "it" + std::to_string(iterationExports_), time, meshes);
    else if (windowComplete && window % c.everyNTimeWindows == 0)
      writeAll(e, "dt" + std::to_string(window), time, meshes);
  }
  if (windowComplete && !watchPoints_.empty())
    writeWatchPoints(time, meshes);
}

void Exporter::writeAll(std::size_t exportIndex, const std::string& index, double time,
                        const std::vector<MeshView>& meshes) {
  const config::ExportConfig& e = exports_[exportIndex];
  for (const auto& view : meshes) {
    const std::string stem = view.mesh->name() + "-" + participant_;
    const std::string file = stem + "." + index + piece_ + "." + e.type;
    const std::string path = e.directory + "/" + file;
    if (e.type == "vtu")
      writeVtu(path, view);
    else if (e.type == "vtk")
      writeVtk(path, view);
    else if (e.type == "vtp")
      writeVtp(path, view);
    else
      writeCsv(path, view);
    if (e.type == "csv") // ParaView reads no CSV series
      continue;
    auto& files = series_[{exportIndex, view.mesh->name()}];
    files.emplace_back(file, time);
    writeSeries(e.directory + "/" + stem + piece_ + "." + e.type + ".series", files);
  }
}

// ParaView's file-series format (JSON): the files in order with their times.
void Exporter::writeSeries(const std::string& path,
                           const std::vector<std::pair<std::string, double>>& files) const {
  std::ofstream out = openFile(path);
  out << "{ \"file-series-version\" : \"1.0\", \"files\" : [";
  for (std::size_t i = 0; i < files.size(); ++i)
    out << (i ? "," : "") << " { \"name\" : \"" << files[i].first
        << "\", \"time\" : " << files[i].second << " }";
  out << " ] }\n";
}

void Exporter::writeVtu(const std::string& path, const MeshView& view) const {
  const mesh::Mesh& m = *view.mesh;
  std::ofstream out = openFile(path);
  std::vector<int> connectivity, offsets, types;
  for (const CellBlock& b : cellBlocks(m))
    for (std::size_t i = 0; i < b.ids->size(); i += b.perCell) {
      connectivity.insert(connectivity.end(), b.ids->begin() + i, b.ids->begin() + i + b.perCell);
      offsets.push_back(static_cast<int>(connectivity.size()));
      types.push_back(b.vtkType);
    }
  if (types.empty()) // no connectivity: one vertex cell per point so the points are visible
    for (int v = 0; v < m.vertexCount(); ++v) {
      connectivity.push_back(v);
      offsets.push_back(v + 1);
      types.push_back(1);
    }
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << m.vertexCount() << "\" NumberOfCells=\""
      << types.size() << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
      << "format=\"ascii\">\n";
  for (int v = 0; v < m.vertexCount(); ++v)
    writePoint(out, m, v);
  out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" "
      << "format=\"ascii\">\n";
  for (int id : connectivity)
    out << id << ' ';
  out << "\n</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (int o : offsets)
    out << o << ' ';
  out << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int t : types)
    out << t << ' ';
  out << "\n</DataArray>\n</Cells>\n<PointData>\n";
  writePointData(out, view);
  out << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

namespace {
// One PolyData cell section (<Verts>, <Lines>, <Polys>): connectivity and running offsets.
void writeCellSection(std::ostream& out, const char* tag,
                      const std::vector<std::pair<const std::vector<int>*, int>>& blocks) {
  std::size_t count = 0;
  for (const auto& block : blocks)
    count += block.first->size();
  if (count == 0)
    return; // a section without cells is left out, as VTK writes it
  out << '<' << tag << ">\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& [ids, perCell] : blocks)
    for (int id : *ids)
      out << id << ' ';
  out << "\n</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  int offset = 0;
  for (const auto& [ids, perCell] : blocks)
    for (std::size_t i = 0; i < ids->size(); i += perCell)
      out << (offset += perCell) << ' ';
  out << "\n</DataArray>\n</" << tag << ">\n";
}
} // namespace

void Exporter::writeVtp(const std::string& path, const MeshView& view) const {
  const mesh::Mesh& m = *view.mesh;
  std::ofstream out = openFile(path);
  // Without edges or faces every point is a vertex cell, so the points are visible.
  std::vector<int> points;
  if (m.edges().empty() && m.triangles().empty() && m.quads().empty())
    for (int v = 0; v < m.vertexCount(); ++v)
      points.push_back(v);
  const std::size_t polys = m.triangles().size() / 3 + m.quads().size() / 4;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n"
      << "<Piece NumberOfPoints=\"" << m.vertexCount() << "\" NumberOfVerts=\"" << points.size()
      << "\" NumberOfLines=\"" << m.edges().size() / 2 << "\" NumberOfStrips=\"0\" NumberOfPolys=\""
      << polys << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
      << "format=\"ascii\">\n";
  for (int v = 0; v < m.vertexCount(); ++v)
    writePoint(out, m, v);
  out << "</DataArray>\n</Points>\n";
  writeCellSection(out, "Verts", {{&points, 1}});
  writeCellSection(out, "Lines", {{&m.edges(), 2}});
  writeCellSection(out, "Polys", {{&m.triangles(), 3}, {&m.quads(), 4}});
  out << "<PointData>\n";
  writePointData(out, view);
  out << "</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

void Exporter::writeVtk(const std::string& path, const MeshView& view) const {
  const mesh::Mesh& m = *view.mesh;
  std::ofstream out = openFile(path);
  out << "# vtk DataFile Version 2.0\n"
      << participant_ << " " << m.name() << "\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS "
      << m.vertexCount() << " double\n";
  for (int v = 0; v < m.vertexCount(); ++v)
    writePoint(out, m, v);
  std::size_t cells = 0, size = 0;
  for (const CellBlock& b : cellBlocks(m)) {
    cells += b.ids->size() / b.perCell;
    size += b.ids->size() + b.ids->size() / b.perCell;
  }
  out << "CELLS " << cells << ' ' << size << '\n';
  for (const CellBlock& b : cellBlocks(m))
    for (std::size_t i = 0; i < b.ids->size(); i += b.perCell) {
      out << b.perCell;
      for (int k = 0; k < b.perCell; ++k)
        out << ' ' << (*b.ids)[i + k];
      out << '\n';
    }
  out << "CELL_TYPES " << cells << '\n';
  for (const CellBlock& b : cellBlocks(m))
    for (std::size_t i = 0; i < b.ids->size(); i += b.perCell)
      out << b.vtkType << '\n';
  out << "POINT_DATA " << m.vertexCount() << '\n';
  for (const auto& f : view.fields) {
    if (f.components == 1)
      out << "SCALARS " << f.name << " double 1\nLOOKUP_TABLE default\n";
    else
      out << "VECTORS " << f.name << " double\n";
    for (int v = 0; v < m.vertexCount(); ++v)
      writeValues(out, f, v);
  }
}

void Exporter::writeCsv(const std::string& path, const MeshView& view) const {
  const mesh::Mesh& m = *view.mesh;
  std::ofstream out = openFile(path);
  static const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < m.dimensions(); ++k)
    out << (k ? ";" : "") << axes[k];
  for (const auto& f : view.fields)
    for (int k = 0; k < f.components; ++k)
      out << ';' << f.name << (f.components > 1 ? std::string(":") + std::to_string(k) : "");
  out << '\n';
  for (int v = 0; v < m.vertexCount(); ++v) {
    auto x = m.vertex(v);
    for (int k = 0; k < m.dimensions(); ++k)
      out << (k ? ";" : "") << x[k];
    for (const auto& f : view.fields)
      for (int k = 0; k < f.components; ++k)
        out << ';' << f.values[static_cast<std::size_t>(v) * f.components + k];
    out << '\n';
  }
}

// Watch points report the values at the mesh vertex nearest to the requested coordinate
// (preCICE interpolates within elements; nearest vertex needs no connectivity), in preCICE's file
// precice-<participant>-watchpoint-<name>.log: Time, the point's coordinates, then every data
// of its mesh (vector components numbered), one row at initialize and one per window.
void Exporter::writeWatchPoints(double time, const std::vector<MeshView>& meshes) {
  if (watchFiles_.empty()) {
    for (const auto& w : watchPoints_) {
      const MeshView* view = nullptr;
      for (const auto& m : meshes)
        if (m.mesh->name() == w.mesh)
          view = &m;
      if (!view)
        throw Error("watch-point '" + w.name + "': participant '" + participant_ +
                    "' has no mesh '" + w.mesh + "'");
      watchVertex_.push_back(mesh::VertexTree(*view->mesh).nearest(w.coordinate.data()));
      std::vector<std::string> columns{"Time"};
      for (int k = 0; k < view->mesh->dimensions(); ++k)
        columns.push_back("Coordinate" + std::to_string(k));
      for (const auto& f : view->fields)
        for (int k = 0; k < f.components; ++k)
          columns.push_back(f.name + (f.components > 1 ? std::to_string(k) : ""));
      watchFiles_.emplace_back("precice-" + participant_ + "-watchpoint-" + w.name + ".log",
                               columns);
    }
  }
  for (std::size_t i = 0; i < watchPoints_.size(); ++i) {
    for (const auto& m : meshes) {
      if (m.mesh->name() != watchPoints_[i].mesh)
        continue;
      utils::TextTable& out = watchFiles_[i];
      out.real(time);
      for (double x : m.mesh->vertex(watchVertex_[i]))
        out.real(x);
      for (const auto& f : m.fields)
        for (int k = 0; k < f.components; ++k)
          out.real(f.values[static_cast<std::size_t>(watchVertex_[i]) * f.components + k]);
      out.endRow();
    }
  }
}

} // namespace tether::exporting
