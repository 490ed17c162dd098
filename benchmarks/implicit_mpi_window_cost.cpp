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

/// Raw MPI: per exchange the field each way, plus the convergence flag in implicit iterations.
double raw(MPI_Comm comm, int peer, bool fluid, int n, int exchanges, bool flag) {
  std::vector<double> buffer(3 * static_cast<std::size_t>(n), 1.0);
  const int count = static_cast<int>(buffer.size());
  int message[3] = {0, 0, 0};
  Clock::time_point start;
  for (int w = 0; w <= windows; ++w) {
    if (w == 1)
      start = Clock::now();
    for (int e = 0; e < exchanges; ++e) {
      if (fluid) {
        MPI_Send(buffer.data(), count, MPI_DOUBLE, peer, 0, comm);
        if (flag)
          MPI_Recv(message, 3, MPI_INT, peer, 1, comm, MPI_STATUS_IGNORE);
        MPI_Recv(buffer.data(), count, MPI_DOUBLE, peer, 0, comm, MPI_STATUS_IGNORE);
      } else {
        MPI_Recv(buffer.data(), count, MPI_DOUBLE, peer, 0, comm, MPI_STATUS_IGNORE);
        if (flag)
          MPI_Send(message, 3, MPI_INT, peer, 1, comm);
        MPI_Send(buffer.data(), count, MPI_DOUBLE, peer, 0, comm);
      }
    }
  }
  return std::chrono::duration<double>(Clock::now() - start).count() / windows;
}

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
  const double rawExplicit = raw(comm, peer, fluid, n, 1, false);
  const double rawImplicit = raw(comm, peer, fluid, n, iterations, true);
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
