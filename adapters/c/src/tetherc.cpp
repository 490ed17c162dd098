// The C API (tether/tetherc.h) over one tether::Participant per process. Every entry point runs
// its body through `guarded`, which turns a C++ exception into a message on stderr and exit(1):
// exceptions must not unwind through C frames, and a C solver has no way to handle them.
#include "tether/tetherc.h"

#include <mpi.h>

#include <tether/Version.hpp>
#include <tether/tether.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

namespace {

std::unique_ptr<tether::Participant> participant;

tether::Participant& current(const char* function) {
  if (!participant)
    throw std::logic_error(std::string("no participant: call tetherc_createParticipant before ") +
                           function +
                           (function == std::string("tetherc_finalize")
                                ? " (or tetherc_finalize was called twice)"
                                : " (or it was called after tetherc_finalize)"));
  return *participant;
}

// Runs body(function): the body names the entry point through its argument, since __func__
// inside a lambda is the lambda's own "operator()".
template <class Body> auto guarded(const char* function, Body&& body) -> decltype(body(function)) {
  try {
    return body(function);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tetherc: %s: %s\n", function, e.what());
  } catch (...) {
    std::fprintf(stderr, "tetherc: %s: unknown error\n", function);
  }
  std::fflush(stderr);
  std::exit(EXIT_FAILURE);
}

std::size_t count(int size, const char* what) {
  if (size < 0)
    throw std::invalid_argument(std::string("negative number of ") + what + " (" +
                                std::to_string(size) + ")");
  return static_cast<std::size_t>(size);
}

const char* name(const char* text, const char* what) {
  if (text == nullptr)
    throw std::invalid_argument(std::string("the ") + what + " is a null pointer");
  return text;
}

std::size_t meshDimensions(const tether::Participant& p, const char* meshName) {
  return static_cast<std::size_t>(p.getMeshDimensions(meshName));
}

std::size_t dataDimensions(const tether::Participant& p, const char* meshName,
                           const char* dataName) {
  return static_cast<std::size_t>(p.getDataDimensions(meshName, dataName));
}

} // namespace

extern "C" {

void tetherc_createParticipant(const char* participantName, const char* configFileName,
                               int solverProcessIndex, int solverProcessSize) {
  guarded(__func__, [&](const char*) {
    if (participant)
      throw std::logic_error("a participant exists already: one per process");
    participant = std::make_unique<tether::Participant>(
        name(participantName, "participant name"), name(configFileName, "configuration file name"),
        solverProcessIndex, solverProcessSize);
  });
}

void tetherc_createParticipant_withCommunicator(const char* participantName,
                                                const char* configFileName, int solverProcessIndex,
                                                int solverProcessSize, void* communicator) {
  guarded(__func__, [&](const char*) {
    if (participant)
      throw std::logic_error("a participant exists already: one per process");
    participant = std::make_unique<tether::Participant>(
        name(participantName, "participant name"), name(configFileName, "configuration file name"),
        solverProcessIndex, solverProcessSize, communicator);
  });
}

void tetherc_createParticipant_withFortranCommunicator(const char* participantName,
                                                       const char* configFileName,
                                                       int solverProcessIndex,
                                                       int solverProcessSize,
                                                       int fortranCommunicator) {
  // The C handle must outlive the call: keep it beside the participant (one per process).
  static MPI_Comm communicator;
  communicator = MPI_Comm_f2c(static_cast<MPI_Fint>(fortranCommunicator));
  tetherc_createParticipant_withCommunicator(participantName, configFileName, solverProcessIndex,
                                             solverProcessSize, &communicator);
}

void tetherc_initialize(void) {
  guarded(__func__, [&](const char* fn) { current(fn).initialize(); });
}

void tetherc_advance(double computedTimeStepSize) {
  guarded(__func__, [&](const char* fn) { current(fn).advance(computedTimeStepSize); });
}

void tetherc_finalize(void) {
  guarded(__func__, [&](const char* fn) {
    current(fn).finalize();
    participant.reset();
  });
}

int tetherc_getMeshDimensions(const char* meshName) {
  return guarded(__func__, [&](const char* fn) { return current(fn).getMeshDimensions(meshName); });
}

int tetherc_getDataDimensions(const char* meshName, const char* dataName) {
  return guarded(__func__,
                 [&](const char* fn) { return current(fn).getDataDimensions(meshName, dataName); });
}

int tetherc_isCouplingOngoing(void) {
  return guarded(__func__, [&](const char* fn) { return current(fn).isCouplingOngoing() ? 1 : 0; });
}

int tetherc_isTimeWindowComplete(void) {
  return guarded(__func__,
                 [&](const char* fn) { return current(fn).isTimeWindowComplete() ? 1 : 0; });
}

double tetherc_getMaxTimeStepSize(void) {
  return guarded(__func__, [&](const char* fn) { return current(fn).getMaxTimeStepSize(); });
}

int tetherc_requiresInitialData(void) {
  return guarded(__func__,
                 [&](const char* fn) { return current(fn).requiresInitialData() ? 1 : 0; });
}

int tetherc_requiresWritingCheckpoint(void) {
  return guarded(__func__,
                 [&](const char* fn) { return current(fn).requiresWritingCheckpoint() ? 1 : 0; });
}

int tetherc_requiresReadingCheckpoint(void) {
  return guarded(__func__,
                 [&](const char* fn) { return current(fn).requiresReadingCheckpoint() ? 1 : 0; });
}

int tetherc_requiresMeshConnectivityFor(const char* meshName) {
  return guarded(__func__, [&](const char* fn) {
    return current(fn).requiresMeshConnectivityFor(meshName) ? 1 : 0;
  });
}

void tetherc_resetMesh(const char* meshName) {
  guarded(__func__, [&](const char* fn) { current(fn).resetMesh(meshName); });
}

int tetherc_setMeshVertex(const char* meshName, const double* position) {
  return guarded(__func__, [&](const char* fn) {
    auto& p = current(fn);
    return p.setMeshVertex(meshName, std::span(position, meshDimensions(p, meshName)));
  });
}

int tetherc_getMeshVertexSize(const char* meshName) {
  return guarded(__func__, [&](const char* fn) { return current(fn).getMeshVertexSize(meshName); });
}

void tetherc_setMeshVertices(const char* meshName, int size, const double* positions, int* ids) {
  guarded(__func__, [&](const char* fn) {
    auto& p = current(fn);
    const std::size_t n = count(size, "vertices");
    p.setMeshVertices(meshName, std::span(positions, n * meshDimensions(p, meshName)),
                      std::span(ids, n));
  });
}

void tetherc_setMeshEdge(const char* meshName, int firstVertexID, int secondVertexID) {
  guarded(__func__, [&](const char* fn) {
    current(fn).setMeshEdge(meshName, firstVertexID, secondVertexID);
  });
}

void tetherc_setMeshEdges(const char* meshName, int size, const int* vertices) {
  guarded(__func__, [&](const char* fn) {
    current(fn).setMeshEdges(meshName, std::span(vertices, 2 * count(size, "edges")));
  });
}

void tetherc_setMeshTriangle(const char* meshName, int firstVertexID, int secondVertexID,
                             int thirdVertexID) {
  guarded(__func__, [&](const char* fn) {
    current(fn).setMeshTriangle(meshName, firstVertexID, secondVertexID, thirdVertexID);
  });
}

void tetherc_setMeshTriangles(const char* meshName, int size, const int* vertices) {
  guarded(__func__, [&](const char* fn) {
    current(fn).setMeshTriangles(meshName, std::span(vertices, 3 * count(size, "triangles")));
  });
}

void tetherc_setMeshQuad(const char* meshName, int firstVertexID, int secondVertexID,
                         int thirdVertexID, int fourthVertexID) {
  guarded(__func__, [&](const char* fn) {
    current(fn).setMeshQuad(meshName, firstVertexID, secondVertexID, thirdVertexID, fourthVertexID);
  });
}

void tetherc_setMeshQuads(const char* meshName, int size, const int* vertices) {
  guarded(__func__, [&](const char* fn) {
    current(fn).setMeshQuads(meshName, std::span(vertices, 4 * count(size, "quads")));
  });
}

void tetherc_setMeshTetrahedron(const char* meshName, int firstVertexID, int secondVertexID,
                                int thirdVertexID, int fourthVertexID) {
  guarded(__func__, [&](const char* fn) {
    current(fn).setMeshTetrahedron(meshName, firstVertexID, secondVertexID, thirdVertexID,
                                   fourthVertexID);
  });
}

void tetherc_setMeshTetrahedra(const char* meshName, int size, const int* vertices) {
  guarded(__func__, [&](const char* fn) {
    current(fn).setMeshTetrahedra(meshName, std::span(vertices, 4 * count(size, "tetrahedra")));
  });
}

void tetherc_writeData(const char* meshName, const char* dataName, int size, const int* ids,
                       const double* values) {
  guarded(__func__, [&](const char* fn) {
    auto& p = current(fn);
    const std::size_t n = count(size, "vertices");
    p.writeData(meshName, dataName, std::span(ids, n),
                std::span(values, n * dataDimensions(p, meshName, dataName)));
  });
}

void tetherc_readData(const char* meshName, const char* dataName, int size, const int* ids,
                      double relativeReadTime, double* values) {
  guarded(__func__, [&](const char* fn) {
    auto& p = current(fn);
    const std::size_t n = count(size, "vertices");
    p.readData(meshName, dataName, std::span(ids, n), relativeReadTime,
               std::span(values, n * dataDimensions(p, meshName, dataName)));
  });
}

void tetherc_writeAndMapData(const char* meshName, const char* dataName, int size,
                             const double* coordinates, const double* values) {
  guarded(__func__, [&](const char* fn) {
    auto& p = current(fn);
    const std::size_t n = count(size, "points");
    p.writeAndMapData(meshName, dataName, std::span(coordinates, n * meshDimensions(p, meshName)),
                      std::span(values, n * dataDimensions(p, meshName, dataName)));
  });
}

void tetherc_mapAndReadData(const char* meshName, const char* dataName, int size,
                            const double* coordinates, double relativeReadTime, double* values) {
  guarded(__func__, [&](const char* fn) {
    auto& p = current(fn);
    const std::size_t n = count(size, "points");
    p.mapAndReadData(meshName, dataName, std::span(coordinates, n * meshDimensions(p, meshName)),
                     relativeReadTime,
                     std::span(values, n * dataDimensions(p, meshName, dataName)));
  });
}

void tetherc_setMeshAccessRegion(const char* meshName, const double* boundingBox) {
  guarded(__func__, [&](const char* fn) {
    auto& p = current(fn);
    p.setMeshAccessRegion(meshName, std::span(boundingBox, 2 * meshDimensions(p, meshName)));
  });
}

void tetherc_getMeshVertexIDsAndCoordinates(const char* meshName, int size, int* ids,
                                            double* coordinates) {
  guarded(__func__, [&](const char* fn) {
    auto& p = current(fn);
    const std::size_t n = count(size, "vertices");
    p.getMeshVertexIDsAndCoordinates(meshName, std::span(ids, n),
                                     std::span(coordinates, n * meshDimensions(p, meshName)));
  });
}

int tetherc_requiresGradientDataFor(const char* meshName, const char* dataName) {
  return guarded(__func__, [&](const char* fn) {
    return current(fn).requiresGradientDataFor(meshName, dataName) ? 1 : 0;
  });
}

void tetherc_writeGradientData(const char* meshName, const char* dataName, int size, const int* ids,
                               const double* gradients) {
  guarded(__func__, [&](const char* fn) {
    auto& p = current(fn);
    const std::size_t n = count(size, "vertices");
    p.writeGradientData(meshName, dataName, std::span(ids, n),
                        std::span(gradients, n * dataDimensions(p, meshName, dataName) *
                                                 meshDimensions(p, meshName)));
  });
}

void tetherc_startProfilingSection(const char* sectionName) {
  guarded(__func__, [&](const char* fn) { current(fn).startProfilingSection(sectionName); });
}

void tetherc_stopLastProfilingSection(void) {
  guarded(__func__, [&](const char* fn) { current(fn).stopLastProfilingSection(); });
}

const char* tetherc_getVersionInformation(void) {
  return "Tether " TETHER_VERSION " (C API following preCICE v3's precicec_*)";
}

} // extern "C"
