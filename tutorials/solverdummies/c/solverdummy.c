/* solverdummy-c CONFIG PARTICIPANT [VERTICES] — the solverdummy protocol in C, through Tether's C
 * API (tether/tetherc.h). It couples with the C++ solverdummy (and any other language's) over the
 * same configuration: each side writes what it read plus one. Serial (one process per side). */
#include <tether/tetherc.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    fprintf(stderr, "usage: solverdummy-c CONFIG SolverOne|SolverTwo [VERTICES]\n");
    return 2;
  }
  const char* config = argv[1];
  const char* name = argv[2];
  const int vertices = argc == 4 ? atoi(argv[3]) : 3;
  if (vertices < 1) {
    fprintf(stderr, "solverdummy-c: VERTICES must be a positive number, not '%s'\n", argv[3]);
    return 2;
  }
  const int isOne = strcmp(name, "SolverOne") == 0;
  const char* mesh = isOne ? "SolverOne-Mesh" : "SolverTwo-Mesh";
  const char* writeName = isOne ? "Data-One" : "Data-Two";
  const char* readName = isOne ? "Data-Two" : "Data-One";

  tetherc_createParticipant(name, config, 0, 1);
  const int dimensions = tetherc_getMeshDimensions(mesh);
  double* positions = malloc(sizeof(double) * vertices * dimensions);
  int* ids = malloc(sizeof(int) * vertices);
  for (int v = 0; v < vertices; ++v)
    for (int d = 0; d < dimensions; ++d)
      positions[v * dimensions + d] = v;
  tetherc_setMeshVertices(mesh, vertices, positions, ids);

  const int dataDimensions = tetherc_getDataDimensions(mesh, writeName);
  if (tetherc_getDataDimensions(mesh, readName) != dataDimensions) {
    fprintf(stderr,
            "solverdummy-c: %s and %s must have the same dimensions (the dummy writes what "
            "it read plus one)\n",
            writeName, readName);
    return 1;
  }
  const int values = vertices * dataDimensions;
  double* readValues = calloc(values, sizeof(double));
  double* writeValues = malloc(sizeof(double) * values);
  for (int i = 0; i < values; ++i)
    writeValues[i] = i / dataDimensions;

  if (tetherc_requiresInitialData())
    tetherc_writeData(mesh, writeName, vertices, ids, writeValues);
  tetherc_initialize();

  int timeWindows = 0, solverCalls = 0, checkpointReads = 0;
  while (tetherc_isCouplingOngoing()) {
    if (tetherc_requiresWritingCheckpoint())
      printf("%s: writing iteration checkpoint\n", name);
    const double dt = tetherc_getMaxTimeStepSize();
    tetherc_readData(mesh, readName, vertices, ids, dt, readValues);
    for (int i = 0; i < values; ++i)
      writeValues[i] = readValues[i] + 1.0;
    tetherc_writeData(mesh, writeName, vertices, ids, writeValues);
    tetherc_advance(dt);
    ++solverCalls;
    if (tetherc_requiresReadingCheckpoint()) {
      ++checkpointReads;
      printf("%s: reading iteration checkpoint\n", name);
    } else if (tetherc_isTimeWindowComplete()) {
      ++timeWindows;
      printf("%s: advancing in time\n", name);
    }
  }
  tetherc_finalize();

  printf("%s: %d time windows, %d solver calls, %d repeated iterations; last values read:", name,
         timeWindows, solverCalls, checkpointReads);
  for (int i = 0; i < values; ++i)
    printf(" %g", readValues[i]);
  printf("\n");
  free(positions);
  free(ids);
  free(readValues);
  free(writeValues);
  return 0;
}
