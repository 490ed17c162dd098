// One side of the MPI exchange-cost benchmark; run it through mpi-exchange-cost.sh, which starts
// both sides (two mpirun jobs with an ompi-server for MPI ports, or one MPMD mpirun) for 1, 1e3,
// 1e5 and 1e6 vertices. Per window (serial-explicit), one 3D vector field travels each way
// through the Participant API; then the same two processes send the same messages with raw
// MPI_Send/MPI_Recv (over their own MPI port between separate jobs, over MPI_COMM_WORLD in MPMD).
// Finally one window in which Solid computes for 1 s measures the CPU that Fluid's wait burns.
// Fluid prints one table row. Usage: mpi-exchange-cost ports|mpmd Fluid|Solid VERTICES DIR
#include <tether/MPI.hpp>
#include <tether/tether.hpp>

#include "ExchangeBenchmarkConfig.hpp"
#include "RawMpiPort.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr int windows = 20;
using Clock = std::chrono::steady_clock;

std::string writeConfig(const std::filesystem::path& dir) {
  return tether::benchmarks::writeExchangeConfig(dir, "mpi-benchmark.xml", "mpi", windows + 2);
}

double cpuSeconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct TetherResult {
  double secondsPerWindow = 0, idleCpuShare = 0;
};

TetherResult coupled(const std::string& config, bool fluid, int n) {
  tether::Participant p(fluid ? "Fluid" : "Solid", config, 0, 1);
  std::vector<tether::VertexID> ids(n);
  std::vector<double> x(3 * static_cast<std::size_t>(n));
  if (fluid) {
    for (int i = 0; i < n; ++i)
      x[3 * i] = i;
    p.setMeshVertices("Fluid-Mesh", x, ids);
  }
  p.initialize();
  if (!fluid)
    p.getMeshVertexIDsAndCoordinates("Fluid-Mesh", ids, x);
  std::vector<double> values(3 * static_cast<std::size_t>(n), 1.0);
  TetherResult r;
  Clock::time_point start;
  for (int w = 0; p.isCouplingOngoing(); ++w) {
    if (w == 1)
      start = Clock::now();
    if (w == windows + 1) {
      r.secondsPerWindow = std::chrono::duration<double>(Clock::now() - start).count() / windows;
      if (!fluid)
        std::this_thread::sleep_for(std::chrono::seconds(1)); // a long solver step
    }
    p.readData("Fluid-Mesh", fluid ? "Displacement" : "Force", ids, p.getMaxTimeStepSize(), values);
    p.writeData("Fluid-Mesh", fluid ? "Force" : "Displacement", ids, values);
    const auto wall = Clock::now();
    const double cpu = cpuSeconds();
    p.advance(p.getMaxTimeStepSize());
    if (w == windows + 1)
      r.idleCpuShare =
          (cpuSeconds() - cpu) / std::chrono::duration<double>(Clock::now() - wall).count();
  }
  p.finalize();
  return r;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: mpi-exchange-cost ports|mpmd Fluid|Solid VERTICES DIR\n");
    return 2;
  }
  MPI_Init(&argc, &argv);
  const bool mpmd = std::string(argv[1]) == "mpmd", fluid = std::string(argv[2]) == "Fluid";
  const int n = std::atoi(argv[3]);
  const std::filesystem::path dir = argv[4];
  std::filesystem::create_directories(dir);
  const std::string config = fluid ? writeConfig(dir) : (dir / "mpi-benchmark.xml").string();
  while (!std::filesystem::exists(config))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  tether::applicationCommunicator(); // collective over the MPMD world: both sides call it
  const TetherResult t = coupled(config, fluid, n);
  double seconds;
  if (mpmd) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    seconds = tether::benchmarks::rawWindows(MPI_COMM_WORLD, 1 - rank, fluid, n, windows, 1, false);
  } else {
    MPI_Comm inter = tether::benchmarks::rawPortConnection(dir, fluid);
    seconds = tether::benchmarks::rawWindows(inter, 0, fluid, n, windows, 1, false);
    MPI_Comm_disconnect(&inter);
  }
  if (fluid)
    std::printf("%-6s %10d %14.3f %14.3f %8.2f %12.0f %%\n", mpmd ? "MPMD" : "ports", n,
                1e3 * t.secondsPerWindow, 1e3 * seconds, t.secondsPerWindow / seconds,
                100.0 * t.idleCpuShare);
  MPI_Finalize();
  return 0;
}
