// Python bindings of tether::Participant (pybind11): `import tether`. Method names are the
// snake_case ones of preCICE v3's Python bindings (pyprecice), so a pyprecice adapter can run on
// Tether with `import tether as precice`; arrays are numpy arrays of shape (vertices, dimensions)
// (or (vertices,) for scalar data), and errors are Python exceptions: RuntimeError carrying the
// library's message, ValueError for arrays of the wrong shape. Not bound (yet): the constructor
// with an MPI communicator (it would need mpi4py, which is not a dependency).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <tether/Version.hpp>
#include <tether/tether.hpp>

#include <memory>
#include <span>
#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<int, py::array::c_style | py::array::forcecast>;

std::span<const double> view(const Doubles& a) {
  return {a.data(), static_cast<std::size_t>(a.size())};
}
std::span<const int> view(const Ints& a) {
  return {a.data(), static_cast<std::size_t>(a.size())};
}

// Rows of `width` values: checks that `a` holds a whole number of them and returns the count.
std::size_t rows(const py::array& a, std::size_t width, const char* what) {
  const std::size_t size = static_cast<std::size_t>(a.size());
  if (width == 0 || size % width != 0)
    throw py::value_error(std::string(what) + ": " + std::to_string(size) +
                          " values are not a whole number of rows of " + std::to_string(width));
  return size / width;
}

// A fresh array of shape (n, width), or (n,) for width 1 (scalar data), as pyprecice returns.
Doubles table(std::size_t n, std::size_t width) {
  if (width == 1)
    return Doubles({static_cast<py::ssize_t>(n)});
  return Doubles({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(width)});
}

std::span<double> view(Doubles& a) {
  return {a.mutable_data(), static_cast<std::size_t>(a.size())};
}

class PyParticipant {
public:
  PyParticipant(const std::string& name, const std::string& config, int rank, int size)
      : p_(std::make_unique<tether::Participant>(name, config, rank, size)) {}

  tether::Participant& p() {
    if (!p_)
      throw std::runtime_error("the participant was finalized");
    return *p_;
  }
  std::size_t meshDims(const std::string& mesh) {
    return static_cast<std::size_t>(p().getMeshDimensions(mesh));
  }
  std::size_t dataDims(const std::string& mesh, const std::string& data) {
    return static_cast<std::size_t>(p().getDataDimensions(mesh, data));
  }

  Ints setMeshVertices(const std::string& mesh, const Doubles& positions) {
    const std::size_t n = rows(positions, meshDims(mesh), "set_mesh_vertices positions");
    Ints ids({static_cast<py::ssize_t>(n)});
    p().setMeshVertices(mesh, view(positions),
                        std::span<int>(ids.mutable_data(), static_cast<std::size_t>(n)));
    return ids;
  }

  void writeData(const std::string& mesh, const std::string& data, const Ints& ids,
                 const Doubles& values) {
    const std::size_t n = rows(values, dataDims(mesh, data), "write_data values");
    if (n != static_cast<std::size_t>(ids.size()))
      throw py::value_error("write_data: " + std::to_string(ids.size()) + " vertex ids but " +
                            std::to_string(n) + " rows of values");
    p().writeData(mesh, data, view(ids), view(values));
  }

  Doubles readData(const std::string& mesh, const std::string& data, const Ints& ids,
                   double relativeReadTime) {
    Doubles values = table(static_cast<std::size_t>(ids.size()), dataDims(mesh, data));
    p().readData(mesh, data, view(ids), relativeReadTime, view(values));
    return values;
  }

  void writeAndMapData(const std::string& mesh, const std::string& data, const Doubles& coordinates,
                       const Doubles& values) {
    const std::size_t n = rows(coordinates, meshDims(mesh), "write_and_map_data coordinates");
    if (rows(values, dataDims(mesh, data), "write_and_map_data values") != n)
      throw py::value_error("write_and_map_data: coordinates and values differ in rows");
    p().writeAndMapData(mesh, data, view(coordinates), view(values));
  }

  Doubles mapAndReadData(const std::string& mesh, const std::string& data,
                         const Doubles& coordinates, double relativeReadTime) {
    const std::size_t n = rows(coordinates, meshDims(mesh), "map_and_read_data coordinates");
    Doubles values = table(n, dataDims(mesh, data));
    p().mapAndReadData(mesh, data, view(coordinates), relativeReadTime, view(values));
    return values;
  }

  py::tuple getMeshVertexIdsAndCoordinates(const std::string& mesh) {
    const std::size_t n = static_cast<std::size_t>(p().getMeshVertexSize(mesh));
    Ints ids({static_cast<py::ssize_t>(n)});
    Doubles coordinates({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(meshDims(mesh))});
    p().getMeshVertexIDsAndCoordinates(mesh, std::span<int>(ids.mutable_data(), n),
                                       view(coordinates));
    return py::make_tuple(ids, coordinates);
  }

  void writeGradientData(const std::string& mesh, const std::string& data, const Ints& ids,
                         const Doubles& gradients) {
    const std::size_t n =
        rows(gradients, dataDims(mesh, data) * meshDims(mesh), "write_gradient_data gradients");
    if (n != static_cast<std::size_t>(ids.size()))
      throw py::value_error("write_gradient_data: ids and gradients differ in rows");
    p().writeGradientData(mesh, data, view(ids), view(gradients));
  }

  void elements(const std::string& mesh, const Ints& vertices, std::size_t per,
                void (tether::Participant::*set)(std::string_view, std::span<const int>)) {
    rows(vertices, per, "vertex ids of the elements");
    (p().*set)(mesh, view(vertices));
  }

  void finalize() {
    p().finalize();
    p_.reset();
  }

private:
  std::unique_ptr<tether::Participant> p_;
};

} // namespace

PYBIND11_MODULE(tether, m) {
  m.doc() = "Tether: coupling for fluid-structure interaction (preCICE v3 API, pyprecice names)";
  m.attr("__version__") = TETHER_VERSION;
  m.def("get_version_information", [] { return std::string("Tether ") + TETHER_VERSION; });
  using P = PyParticipant;
  py::class_<P>(m, "Participant")
      .def(py::init<const std::string&, const std::string&, int, int>(),
           py::arg("participant_name"), py::arg("configuration_file_name"),
           py::arg("solver_process_index") = 0, py::arg("solver_process_size") = 1)
      // The blocking calls wait for the partner: let other Python threads (and Ctrl-C
      // handlers) run meanwhile.
      .def(
          "initialize", [](P& s) { s.p().initialize(); }, py::call_guard<py::gil_scoped_release>())
      .def(
          "advance", [](P& s, double dt) { s.p().advance(dt); }, py::arg("computed_time_step_size"),
          py::call_guard<py::gil_scoped_release>())
      .def("finalize", &P::finalize, py::call_guard<py::gil_scoped_release>())
      .def("get_mesh_dimensions",
           [](P& s, const std::string& mesh) { return s.p().getMeshDimensions(mesh); })
      .def("get_data_dimensions",
           [](P& s, const std::string& mesh, const std::string& data) {
             return s.p().getDataDimensions(mesh, data);
           })
      .def("is_coupling_ongoing", [](P& s) { return s.p().isCouplingOngoing(); })
      .def("is_time_window_complete", [](P& s) { return s.p().isTimeWindowComplete(); })
      .def("get_max_time_step_size", [](P& s) { return s.p().getMaxTimeStepSize(); })
      .def("requires_initial_data", [](P& s) { return s.p().requiresInitialData(); })
      .def("requires_writing_checkpoint", [](P& s) { return s.p().requiresWritingCheckpoint(); })
      .def("requires_reading_checkpoint", [](P& s) { return s.p().requiresReadingCheckpoint(); })
      .def("requires_mesh_connectivity_for",
           [](P& s, const std::string& mesh) { return s.p().requiresMeshConnectivityFor(mesh); })
      .def("reset_mesh", [](P& s, const std::string& mesh) { s.p().resetMesh(mesh); })
      .def("set_mesh_vertex",
           [](P& s, const std::string& mesh, const Doubles& position) {
             if (static_cast<std::size_t>(position.size()) != s.meshDims(mesh))
               throw py::value_error(
                   "set_mesh_vertex position: " + std::to_string(position.size()) +
                   " values for a " + std::to_string(s.meshDims(mesh)) + "-dimensional mesh");
             return s.p().setMeshVertex(mesh, view(position));
           })
      .def("get_mesh_vertex_size",
           [](P& s, const std::string& mesh) { return s.p().getMeshVertexSize(mesh); })
      .def("set_mesh_vertices", &P::setMeshVertices, py::arg("mesh_name"), py::arg("positions"))
      .def("set_mesh_edge",
           [](P& s, const std::string& mesh, int a, int b) { s.p().setMeshEdge(mesh, a, b); })
      .def("set_mesh_edges",
           [](P& s, const std::string& mesh, const Ints& v) {
             s.elements(mesh, v, 2, &tether::Participant::setMeshEdges);
           })
      .def("set_mesh_triangle", [](P& s, const std::string& mesh, int a, int b,
                                   int c) { s.p().setMeshTriangle(mesh, a, b, c); })
      .def("set_mesh_triangles",
           [](P& s, const std::string& mesh, const Ints& v) {
             s.elements(mesh, v, 3, &tether::Participant::setMeshTriangles);
           })
      .def("set_mesh_quad", [](P& s, const std::string& mesh, int a, int b, int c,
                               int d) { s.p().setMeshQuad(mesh, a, b, c, d); })
      .def("set_mesh_quads",
           [](P& s, const std::string& mesh, const Ints& v) {
             s.elements(mesh, v, 4, &tether::Participant::setMeshQuads);
           })
      .def("set_mesh_tetrahedron", [](P& s, const std::string& mesh, int a, int b, int c,
                                      int d) { s.p().setMeshTetrahedron(mesh, a, b, c, d); })
      .def("set_mesh_tetrahedra",
           [](P& s, const std::string& mesh, const Ints& v) {
             s.elements(mesh, v, 4, &tether::Participant::setMeshTetrahedra);
           })
      .def("write_data", &P::writeData, py::arg("mesh_name"), py::arg("data_name"),
           py::arg("vertex_ids"), py::arg("values"))
      .def("read_data", &P::readData, py::arg("mesh_name"), py::arg("data_name"),
           py::arg("vertex_ids"), py::arg("relative_read_time"))
      .def("write_and_map_data", &P::writeAndMapData)
      .def("map_and_read_data", &P::mapAndReadData)
      .def("set_mesh_access_region",
           [](P& s, const std::string& mesh, const Doubles& box) {
             if (static_cast<std::size_t>(box.size()) != 2 * s.meshDims(mesh))
               throw py::value_error("set_mesh_access_region: the bounding box needs 2 values per "
                                     "dimension (min, max)");
             s.p().setMeshAccessRegion(mesh, view(box));
           })
      .def("get_mesh_vertex_ids_and_coordinates", &P::getMeshVertexIdsAndCoordinates)
      .def("requires_gradient_data_for",
           [](P& s, const std::string& mesh, const std::string& data) {
             return s.p().requiresGradientDataFor(mesh, data);
           })
      .def("write_gradient_data", &P::writeGradientData)
      .def("start_profiling_section",
           [](P& s, const std::string& name) { s.p().startProfilingSection(name); })
      .def("stop_last_profiling_section", [](P& s) { s.p().stopLastProfilingSection(); });
}
