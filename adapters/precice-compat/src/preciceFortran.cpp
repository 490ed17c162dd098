// precicef_*_ (preCICE v3's Fortran entry points) over tetherc_* (Tether's C API). The work here
// is the Fortran calling convention: arguments arrive by reference, CHARACTER arguments as
// blank-padded buffers whose lengths come last, and booleans go back as INTEGER 0/1.
#include <precice/Tooling.hpp>
#include <precice/preciceFortran.hpp>

#include <tether/tetherc.h>

#include <algorithm>
#include <cstring>
#include <string>

namespace {

// A Fortran CHARACTER argument as a C string: trailing blanks and NULs are padding.
std::string fortranString(const char* text, int length) {
  std::string s(text, text + std::max(length, 0));
  const auto end = s.find_last_not_of(std::string(" \0", 2));
  s.erase(end == std::string::npos ? 0 : end + 1);
  return s;
}

} // namespace

extern "C" {

void precicef_create_(const char* participantName, const char* configFileName,
                      const int* solverProcessIndex, const int* solverProcessSize,
                      int participantNameLength, int configFileNameLength) {
  tetherc_createParticipant(fortranString(participantName, participantNameLength).c_str(),
                            fortranString(configFileName, configFileNameLength).c_str(),
                            *solverProcessIndex, *solverProcessSize);
}

void precicef_create_with_communicator_(const char* participantName, const char* configFileName,
                                        const int* solverProcessIndex, const int* solverProcessSize,
                                        const int* communicator, int participantNameLength,
                                        int configFileNameLength) {
  tetherc_createParticipant_withFortranCommunicator(
      fortranString(participantName, participantNameLength).c_str(),
      fortranString(configFileName, configFileNameLength).c_str(), *solverProcessIndex,
      *solverProcessSize, *communicator);
}

void precicef_initialize_() {
  tetherc_initialize();
}
void precicef_advance_(const double* timeStepSize) {
  tetherc_advance(*timeStepSize);
}
void precicef_finalize_() {
  tetherc_finalize();
}

void precicef_requires_reading_checkpoint_(int* isRequired) {
  *isRequired = tetherc_requiresReadingCheckpoint();
}
void precicef_requires_writing_checkpoint_(int* isRequired) {
  *isRequired = tetherc_requiresWritingCheckpoint();
}

void precicef_get_mesh_dimensions_(const char* meshName, int* dimensions, int meshNameLength) {
  *dimensions = tetherc_getMeshDimensions(fortranString(meshName, meshNameLength).c_str());
}
void precicef_get_data_dimensions_(const char* meshName, const char* dataName, int* dimensions,
                                   int meshNameLength, int dataNameLength) {
  *dimensions = tetherc_getDataDimensions(fortranString(meshName, meshNameLength).c_str(),
                                          fortranString(dataName, dataNameLength).c_str());
}
void precicef_is_coupling_ongoing_(int* isOngoing) {
  *isOngoing = tetherc_isCouplingOngoing();
}
void precicef_is_time_window_complete_(int* isComplete) {
  *isComplete = tetherc_isTimeWindowComplete();
}
void precicef_get_max_time_step_size_(double* maxTimeStepSize) {
  *maxTimeStepSize = tetherc_getMaxTimeStepSize();
}

void precicef_requires_mesh_connectivity_for_(const char* meshName, int* required,
                                              int meshNameLength) {
  *required = tetherc_requiresMeshConnectivityFor(fortranString(meshName, meshNameLength).c_str());
}
void precicef_reset_mesh_(const char* meshName, int meshNameLength) {
  tetherc_resetMesh(fortranString(meshName, meshNameLength).c_str());
}
void precicef_set_vertex_(const char* meshName, const double* coordinates, int* id,
                          int meshNameLength) {
  *id = tetherc_setMeshVertex(fortranString(meshName, meshNameLength).c_str(), coordinates);
}
void precicef_get_mesh_vertex_size_(const char* meshName, int* meshSize, int meshNameLength) {
  *meshSize = tetherc_getMeshVertexSize(fortranString(meshName, meshNameLength).c_str());
}
void precicef_set_vertices_(const char* meshName, const int* size, double* coordinates, int* ids,
                            int meshNameLength) {
  tetherc_setMeshVertices(fortranString(meshName, meshNameLength).c_str(), *size, coordinates, ids);
}
void precicef_set_edge_(const char* meshName, const int* firstVertexID, const int* secondVertexID,
                        int meshNameLength) {
  tetherc_setMeshEdge(fortranString(meshName, meshNameLength).c_str(), *firstVertexID,
                      *secondVertexID);
}
void precicef_set_mesh_edges_(const char* meshName, const int* size, const int* ids,
                              int meshNameLength) {
  tetherc_setMeshEdges(fortranString(meshName, meshNameLength).c_str(), *size, ids);
}
void precicef_set_triangle_(const char* meshName, const int* firstVertexID,
                            const int* secondVertexID, const int* thirdVertexID,
                            int meshNameLength) {
  tetherc_setMeshTriangle(fortranString(meshName, meshNameLength).c_str(), *firstVertexID,
                          *secondVertexID, *thirdVertexID);
}
void precicef_set_mesh_triangles_(const char* meshName, const int* size, const int* ids,
                                  int meshNameLength) {
  tetherc_setMeshTriangles(fortranString(meshName, meshNameLength).c_str(), *size, ids);
}
void precicef_set_quad_(const char* meshName, const int* firstVertexID, const int* secondVertexID,
                        const int* thirdVertexID, const int* fourthVertexID, int meshNameLength) {
  tetherc_setMeshQuad(fortranString(meshName, meshNameLength).c_str(), *firstVertexID,
                      *secondVertexID, *thirdVertexID, *fourthVertexID);
}
void precicef_set_mesh_quads_(const char* meshName, const int* size, const int* ids,
                              int meshNameLength) {
  tetherc_setMeshQuads(fortranString(meshName, meshNameLength).c_str(), *size, ids);
}
void precicef_set_tetrahedron_(const char* meshName, const int* firstVertexID,
                               const int* secondVertexID, const int* thirdVertexID,
                               const int* fourthVertexID, int meshNameLength) {
  tetherc_setMeshTetrahedron(fortranString(meshName, meshNameLength).c_str(), *firstVertexID,
                             *secondVertexID, *thirdVertexID, *fourthVertexID);
}
void precicef_set_tetrahedron(const char* meshName, const int* firstVertexID,
                              const int* secondVertexID, const int* thirdVertexID,
                              const int* fourthVertexID, int meshNameLength) {
  precicef_set_tetrahedron_(meshName, firstVertexID, secondVertexID, thirdVertexID, fourthVertexID,
                            meshNameLength);
}
void precicef_set_mesh_tetrahedra_(const char* meshName, const int* size, const int* ids,
                                   int meshNameLength) {
  tetherc_setMeshTetrahedra(fortranString(meshName, meshNameLength).c_str(), *size, ids);
}

// preCICE's newer names for the same calls.
void precicef_set_mesh_vertex_(const char* meshName, const double* coordinates, int* id,
                               int meshNameLength) {
  precicef_set_vertex_(meshName, coordinates, id, meshNameLength);
}
void precicef_set_mesh_vertices_(const char* meshName, const int* size, double* coordinates,
                                 int* ids, int meshNameLength) {
  precicef_set_vertices_(meshName, size, coordinates, ids, meshNameLength);
}
void precicef_set_mesh_edge_(const char* meshName, const int* firstVertexID,
                             const int* secondVertexID, int meshNameLength) {
  precicef_set_edge_(meshName, firstVertexID, secondVertexID, meshNameLength);
}
void precicef_set_mesh_triangle_(const char* meshName, const int* firstVertexID,
                                 const int* secondVertexID, const int* thirdVertexID,
                                 int meshNameLength) {
  precicef_set_triangle_(meshName, firstVertexID, secondVertexID, thirdVertexID, meshNameLength);
}
void precicef_set_mesh_quad_(const char* meshName, const int* firstVertexID,
                             const int* secondVertexID, const int* thirdVertexID,
                             const int* fourthVertexID, int meshNameLength) {
  precicef_set_quad_(meshName, firstVertexID, secondVertexID, thirdVertexID, fourthVertexID,
                     meshNameLength);
}
void precicef_set_mesh_tetrahedron_(const char* meshName, const int* firstVertexID,
                                    const int* secondVertexID, const int* thirdVertexID,
                                    const int* fourthVertexID, int meshNameLength) {
  precicef_set_tetrahedron_(meshName, firstVertexID, secondVertexID, thirdVertexID, fourthVertexID,
                            meshNameLength);
}

void precicef_requires_initial_data_(int* isRequired) {
  *isRequired = tetherc_requiresInitialData();
}
void precicef_write_data_(const char* meshName, const char* dataName, const int* size, int* ids,
                          double* values, int meshNameLength, int dataNameLength) {
  tetherc_writeData(fortranString(meshName, meshNameLength).c_str(),
                    fortranString(dataName, dataNameLength).c_str(), *size, ids, values);
}
void precicef_read_data_(const char* meshName, const char* dataName, const int* size, int* ids,
                         const double* relativeReadTime, double* values, int meshNameLength,
                         int dataNameLength) {
  tetherc_readData(fortranString(meshName, meshNameLength).c_str(),
                   fortranString(dataName, dataNameLength).c_str(), *size, ids, *relativeReadTime,
                   values);
}

void precicef_write_and_map_data_(const char* meshName, const char* dataName, const int* size,
                                  double* coordinates, double* values, int meshNameLength,
                                  int dataNameLength) {
  tetherc_writeAndMapData(fortranString(meshName, meshNameLength).c_str(),
                          fortranString(dataName, dataNameLength).c_str(), *size, coordinates,
                          values);
}
void precicef_map_and_read_data_(const char* meshName, const char* dataName, const int* size,
                                 double* coordinates, const double* relativeReadTime,
                                 double* values, int meshNameLength, int dataNameLength) {
  tetherc_mapAndReadData(fortranString(meshName, meshNameLength).c_str(),
                         fortranString(dataName, dataNameLength).c_str(), *size, coordinates,
                         *relativeReadTime, values);
}

void precicef_set_mesh_access_region_(const char* meshName, const double* boundingBox,
                                      int meshNameLength) {
  tetherc_setMeshAccessRegion(fortranString(meshName, meshNameLength).c_str(), boundingBox);
}
void precicef_get_mesh_vertex_ids_and_coordinates_(const char* meshName, const int* size, int* ids,
                                                   double* coordinates, int meshNameLength) {
  tetherc_getMeshVertexIDsAndCoordinates(fortranString(meshName, meshNameLength).c_str(), *size,
                                         ids, coordinates);
}

void precicef_requires_gradient_data_for_(const char* meshName, const char* dataName, int* required,
                                          int meshNameLength, int dataNameLength) {
  *required = tetherc_requiresGradientDataFor(fortranString(meshName, meshNameLength).c_str(),
                                              fortranString(dataName, dataNameLength).c_str());
}
void precicef_write_gradient_data_(const char* meshName, const char* dataName, const int* size,
                                   const int* ids, const double* gradients, int meshNameLength,
                                   int dataNameLength) {
  tetherc_writeGradientData(fortranString(meshName, meshNameLength).c_str(),
                            fortranString(dataName, dataNameLength).c_str(), *size, ids, gradients);
}

void precicef_start_profiling_section_(const char* sectionName, int sectionNameLength) {
  tetherc_startProfilingSection(fortranString(sectionName, sectionNameLength).c_str());
}
void precicef_stop_last_profiling_section_() {
  tetherc_stopLastProfilingSection();
}

void precicef_get_version_information_(char* versionInfo, int lengthVersionInfo) {
  const std::string information = precice::getVersionInformation();
  const std::size_t length = static_cast<std::size_t>(std::max(lengthVersionInfo, 0));
  const std::size_t copied = std::min(length, information.size());
  std::memcpy(versionInfo, information.data(), copied);
  std::memset(versionInfo + copied, ' ', length - copied);
}

} // extern "C"
