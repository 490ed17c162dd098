// One side of the implicit-window benchmark over MPI; run it through implicit-window-mpi.sh,
// which starts both sides (two mpirun jobs with an ompi-server for MPI ports, or one MPMD mpirun)
// for 1e3, 1e4, 1e5 and 1e6 vertices. The case (ImplicitWindowCase.hpp) timed per window as
// serial-explicit and as serial-implicit through Tether's API, and as raw MPI_Send/MPI_Recv
// between the same two processes moving the same messages (per exchange a field each way, per
// implicit iteration also the 3-int convergence flag). Fluid prints one table row.
// Usage: implicit-mpi-window-cost ports|mpmd Fluid|Solid VERTICES DIR
#include <tether/MPI.hpp>
#include <tether/tether.hpp>

#include "ImplicitWindowCase.hpp"
#include "RawMpiPort.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace tether::benchmarks::window;

} // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: implicit-mpi-window-cost ports|mpmd Fluid|Solid VERTICES DIR\n");
    return 2;
  }
  MPI_Init(&argc, &argv);
  const bool mpmd = std::string(argv[1]) == "mpmd", fluid = std::string(argv[2]) == "Fluid";
  const int n = std::atoi(argv[3]);
  const std::filesystem::path dir = argv[4];
  std::filesystem::create_directories(dir);
  tether::applicationCommunicator(); // collective over the MPMD world: both sides call it
  const double explicitWindow =
      coupled<tether::Participant, tether::VertexID>(waitForConfig(dir, false, fluid), fluid, n);
  const double implicitWindow =
      coupled<tether::Participant, tether::VertexID>(waitForConfig(dir, true, fluid), fluid, n);
  MPI_Comm comm = MPI_COMM_WORLD;
  int peer = 0;
  if (mpmd) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    peer = 1 - rank;
  } else {
    comm = tether::benchmarks::rawPortConnection(dir, fluid);
  }
  const double rawExplicit =
      tether::benchmarks::rawWindows(comm, peer, fluid, n, windows, 1, false);
  const double rawImplicit =
      tether::benchmarks::rawWindows(comm, peer, fluid, n, windows, iterations, true);
  if (!mpmd)
    MPI_Comm_disconnect(&comm);
  if (fluid)
    std::printf("%-6s %9d %12.3f %10.3f %7.2f %12.3f %10.3f %7.2f %10.2f\n",
                mpmd ? "MPMD" : "ports", n, 1e3 * explicitWindow, 1e3 * rawExplicit,
                explicitWindow / rawExplicit, 1e3 * implicitWindow, 1e3 * rawImplicit,
                implicitWindow / rawImplicit, implicitWindow / (iterations * explicitWindow));
  MPI_Finalize();
  return 0;
}
