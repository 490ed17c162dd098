#ifndef TETHER_TETHERC_H
#define TETHER_TETHERC_H
/* Tether's C API: one tether::Participant per process, driven by plain C functions.
 *
 * The functions mirror tether::Participant (and so preCICE v3's precicec_* functions) one to one:
 * array arguments carry an explicit count of vertices (or edges, triangles, ...), the arrays'
 * lengths follow from it and the mesh's or data's dimensions, booleans are int (0 or 1), names are
 * NUL-terminated strings. Vertex ids are int.
 *
 * Errors: a C caller cannot catch C++ exceptions, so every function prints the error (naming the
 * function) to stderr and ends the process with exit status 1 — as preCICE's C bindings do. A
 * function called before tetherc_createParticipant or after tetherc_finalize is such an error. */

#ifdef __cplusplus
extern "C" {
#endif

/* --- construction and steering --- */
/* Reads and validates the configuration; solverProcessIndex is this process' rank within the
 * solver, 0 <= index < solverProcessSize. */
void tetherc_createParticipant(const char* participantName, const char* configFileName,
                               int solverProcessIndex, int solverProcessSize);
/* As above; communicator points to the solver's MPI_Comm (e.g. &comm). */
void tetherc_createParticipant_withCommunicator(const char* participantName,
                                                const char* configFileName, int solverProcessIndex,
                                                int solverProcessSize, void* communicator);
/* As above, from Fortran: fortranCommunicator is the Fortran MPI handle (an INTEGER from
 * `use mpi`, or comm%MPI_VAL with mpi_f08), converted with MPI_Comm_f2c. */
void tetherc_createParticipant_withFortranCommunicator(const char* participantName,
                                                       const char* configFileName,
                                                       int solverProcessIndex,
                                                       int solverProcessSize,
                                                       int fortranCommunicator);
void tetherc_initialize(void);
void tetherc_advance(double computedTimeStepSize);
/* Ends the coupling and destroys the participant. */
void tetherc_finalize(void);

/* --- status --- */
int tetherc_getMeshDimensions(const char* meshName);
int tetherc_getDataDimensions(const char* meshName, const char* dataName);
int tetherc_isCouplingOngoing(void);
int tetherc_isTimeWindowComplete(void);
double tetherc_getMaxTimeStepSize(void);

/* --- requirements --- */
int tetherc_requiresInitialData(void);
int tetherc_requiresWritingCheckpoint(void);
int tetherc_requiresReadingCheckpoint(void);

/* --- mesh --- */
int tetherc_requiresMeshConnectivityFor(const char* meshName);
void tetherc_resetMesh(const char* meshName);
/* position: getMeshDimensions(meshName) coordinates. Returns the vertex id. */
int tetherc_setMeshVertex(const char* meshName, const double* position);
int tetherc_getMeshVertexSize(const char* meshName);
/* positions: size x dimensions, vertex by vertex; ids: size, filled. */
void tetherc_setMeshVertices(const char* meshName, int size, const double* positions, int* ids);
void tetherc_setMeshEdge(const char* meshName, int firstVertexID, int secondVertexID);
/* vertices: 2 ids per edge. */
void tetherc_setMeshEdges(const char* meshName, int size, const int* vertices);
void tetherc_setMeshTriangle(const char* meshName, int firstVertexID, int secondVertexID,
                             int thirdVertexID);
/* vertices: 3 ids per triangle. */
void tetherc_setMeshTriangles(const char* meshName, int size, const int* vertices);
void tetherc_setMeshQuad(const char* meshName, int firstVertexID, int secondVertexID,
                         int thirdVertexID, int fourthVertexID);
/* vertices: 4 ids per quad. */
void tetherc_setMeshQuads(const char* meshName, int size, const int* vertices);
void tetherc_setMeshTetrahedron(const char* meshName, int firstVertexID, int secondVertexID,
                                int thirdVertexID, int fourthVertexID);
/* vertices: 4 ids per tetrahedron. */
void tetherc_setMeshTetrahedra(const char* meshName, int size, const int* vertices);

/* --- data --- */
/* values: size x getDataDimensions(meshName, dataName), vertex by vertex. */
void tetherc_writeData(const char* meshName, const char* dataName, int size, const int* ids,
                       const double* values);
void tetherc_readData(const char* meshName, const char* dataName, int size, const int* ids,
                      double relativeReadTime, double* values);

/* --- just-in-time mapping --- */
/* coordinates: size x mesh dimensions; values: size x data dimensions. */
void tetherc_writeAndMapData(const char* meshName, const char* dataName, int size,
                             const double* coordinates, const double* values);
void tetherc_mapAndReadData(const char* meshName, const char* dataName, int size,
                            const double* coordinates, double relativeReadTime, double* values);

/* --- direct access to received meshes --- */
/* boundingBox: min and max per dimension (x_min, x_max, y_min, y_max[, z_min, z_max]). */
void tetherc_setMeshAccessRegion(const char* meshName, const double* boundingBox);
/* ids: size; coordinates: size x dimensions (size = getMeshVertexSize). */
void tetherc_getMeshVertexIDsAndCoordinates(const char* meshName, int size, int* ids,
                                            double* coordinates);

/* --- gradients --- */
int tetherc_requiresGradientDataFor(const char* meshName, const char* dataName);
/* gradients: size x data dimensions x mesh dimensions. */
void tetherc_writeGradientData(const char* meshName, const char* dataName, int size, const int* ids,
                               const double* gradients);

/* --- profiling and version --- */
void tetherc_startProfilingSection(const char* sectionName);
void tetherc_stopLastProfilingSection(void);
/* A static string: Tether's version and the preCICE API it follows. */
const char* tetherc_getVersionInformation(void);

#ifdef __cplusplus
}
#endif

#endif /* TETHER_TETHERC_H */
