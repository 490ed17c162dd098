#pragma once
// The Fortran entry points of preCICE v3 (precicef_*_), implemented by Tether over its C API.
// A Fortran program calls them as external subroutines (`call precicef_create(name, config, rank,
// size)`): every argument by reference, and after them the hidden lengths of the CHARACTER
// arguments in their order. Names are trimmed of trailing blanks and NULs. Booleans are INTEGER
// 0/1. An error prints "tetherc: tetherc_<function>: <cause>" and ends the process with status 1.
//
// The hidden lengths are declared int, as in preCICE's header; gfortran passes them as size_t,
// which on x86-64 and AArch64 arrives intact in the int for any length below 2^31.
#include <precice/export.h>

#ifdef __cplusplus
extern "C" {
#endif

PRECICE_API void precicef_create_(const char* participantName, const char* configFileName,
                                  const int* solverProcessIndex, const int* solverProcessSize,
                                  int participantNameLength, int configFileNameLength);
/// `communicator` is a Fortran MPI handle (INTEGER), converted with MPI_Comm_f2c.
PRECICE_API void
precicef_create_with_communicator_(const char* participantName, const char* configFileName,
                                   const int* solverProcessIndex, const int* solverProcessSize,
                                   const int* communicator, int participantNameLength,
                                   int configFileNameLength);

PRECICE_API void precicef_initialize_();
PRECICE_API void precicef_advance_(const double* timeStepSize);
PRECICE_API void precicef_finalize_();

PRECICE_API void precicef_requires_reading_checkpoint_(int* isRequired);
PRECICE_API void precicef_requires_writing_checkpoint_(int* isRequired);

PRECICE_API void precicef_get_mesh_dimensions_(const char* meshName, int* dimensions,
                                               int meshNameLength);
PRECICE_API void precicef_get_data_dimensions_(const char* meshName, const char* dataName,
                                               int* dimensions, int meshNameLength,
                                               int dataNameLength);
PRECICE_API void precicef_is_coupling_ongoing_(int* isOngoing);
PRECICE_API void precicef_is_time_window_complete_(int* isComplete);
PRECICE_API void precicef_get_max_time_step_size_(double* maxTimeStepSize);

PRECICE_API void precicef_requires_mesh_connectivity_for_(const char* meshName, int* required,
                                                          int meshNameLength);
PRECICE_API void precicef_reset_mesh_(const char* meshName, int meshNameLength);
PRECICE_API void precicef_set_vertex_(const char* meshName, const double* coordinates, int* id,
                                      int meshNameLength);
PRECICE_API void precicef_get_mesh_vertex_size_(const char* meshName, int* meshSize,
                                                int meshNameLength);
PRECICE_API void precicef_set_vertices_(const char* meshName, const int* size, double* coordinates,
                                        int* ids, int meshNameLength);
PRECICE_API void precicef_set_edge_(const char* meshName, const int* firstVertexID,
                                    const int* secondVertexID, int meshNameLength);
PRECICE_API void precicef_set_mesh_edges_(const char* meshName, const int* size, const int* ids,
                                          int meshNameLength);
PRECICE_API void precicef_set_triangle_(const char* meshName, const int* firstVertexID,
                                        const int* secondVertexID, const int* thirdVertexID,
                                        int meshNameLength);
PRECICE_API void precicef_set_mesh_triangles_(const char* meshName, const int* size, const int* ids,
                                              int meshNameLength);
PRECICE_API void precicef_set_quad_(const char* meshName, const int* firstVertexID,
                                    const int* secondVertexID, const int* thirdVertexID,
                                    const int* fourthVertexID, int meshNameLength);
PRECICE_API void precicef_set_mesh_quads_(const char* meshName, const int* size, const int* ids,
                                          int meshNameLength);
/// Exported under both names: preCICE's own header spells this one without the trailing
/// underscore (which a Fortran compiler never calls), Fortran code needs the underscored one.
PRECICE_API void precicef_set_tetrahedron(const char* meshName, const int* firstVertexID,
                                          const int* secondVertexID, const int* thirdVertexID,
                                          const int* fourthVertexID, int meshNameLength);
PRECICE_API void precicef_set_tetrahedron_(const char* meshName, const int* firstVertexID,
                                           const int* secondVertexID, const int* thirdVertexID,
                                           const int* fourthVertexID, int meshNameLength);
// The names of preCICE after 3.4 (the ones above stay, as preCICE keeps them, deprecated).
PRECICE_API void precicef_set_mesh_vertex_(const char* meshName, const double* coordinates, int* id,
                                           int meshNameLength);
PRECICE_API void precicef_set_mesh_vertices_(const char* meshName, const int* size,
                                             double* coordinates, int* ids, int meshNameLength);
PRECICE_API void precicef_set_mesh_edge_(const char* meshName, const int* firstVertexID,
                                         const int* secondVertexID, int meshNameLength);
PRECICE_API void precicef_set_mesh_triangle_(const char* meshName, const int* firstVertexID,
                                             const int* secondVertexID, const int* thirdVertexID,
                                             int meshNameLength);
PRECICE_API void precicef_set_mesh_quad_(const char* meshName, const int* firstVertexID,
                                         const int* secondVertexID, const int* thirdVertexID,
                                         const int* fourthVertexID, int meshNameLength);
PRECICE_API void precicef_set_mesh_tetrahedron_(const char* meshName, const int* firstVertexID,
                                                const int* secondVertexID, const int* thirdVertexID,
                                                const int* fourthVertexID, int meshNameLength);
PRECICE_API void precicef_set_mesh_tetrahedra_(const char* meshName, const int* size,
                                               const int* ids, int meshNameLength);

PRECICE_API void precicef_requires_initial_data_(int* isRequired);
PRECICE_API void precicef_write_data_(const char* meshName, const char* dataName, const int* size,
                                      int* ids, double* values, int meshNameLength,
                                      int dataNameLength);
PRECICE_API void precicef_read_data_(const char* meshName, const char* dataName, const int* size,
                                     int* ids, const double* relativeReadTime, double* values,
                                     int meshNameLength, int dataNameLength);

PRECICE_API void precicef_write_and_map_data_(const char* meshName, const char* dataName,
                                              const int* size, double* coordinates, double* values,
                                              int meshNameLength, int dataNameLength);
PRECICE_API void precicef_map_and_read_data_(const char* meshName, const char* dataName,
                                             const int* size, double* coordinates,
                                             const double* relativeReadTime, double* values,
                                             int meshNameLength, int dataNameLength);

PRECICE_API void precicef_set_mesh_access_region_(const char* meshName, const double* boundingBox,
                                                  int meshNameLength);
/// `size` by reference, as a Fortran caller passes it (preCICE up to 3.2 declared it by value).
PRECICE_API void precicef_get_mesh_vertex_ids_and_coordinates_(const char* meshName,
                                                               const int* size, int* ids,
                                                               double* coordinates,
                                                               int meshNameLength);

PRECICE_API void precicef_requires_gradient_data_for_(const char* meshName, const char* dataName,
                                                      int* required, int meshNameLength,
                                                      int dataNameLength);
PRECICE_API void precicef_write_gradient_data_(const char* meshName, const char* dataName,
                                               const int* size, const int* ids,
                                               const double* gradients, int meshNameLength,
                                               int dataNameLength);

PRECICE_API void precicef_start_profiling_section_(const char* sectionName, int sectionNameLength);
PRECICE_API void precicef_stop_last_profiling_section_();

/// Copies "version;revision;configuration" into versionInfo, padded with blanks (truncated if the
/// buffer is shorter).
PRECICE_API void precicef_get_version_information_(char* versionInfo, int lengthVersionInfo);

#ifdef __cplusplus
}
#endif
