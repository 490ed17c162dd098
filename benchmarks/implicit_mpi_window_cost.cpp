// One side of the implicit-window benchmark over MPI; run it through implicit-window-mpi.sh,
// which starts both sides (two mpirun jobs with an ompi-server for MPI ports, or one MPMD mpirun)
// for 1e3, 1e4, 1e5 and 1e6 vertices. The case of issue 25: Fluid provides its mesh, Solid its own
// (the same points) and receives Fluid's, nearest-neighbor read (Force) and write (Displacement)
// mappings on Solid, one 3D vector field each way. Timed per window, after a warm-up:
//   explicit  serial-explicit, one exchange each way;
//   implicit  serial-implicit, 2 iterations (min = max = 2), a relative convergence measure on
//             Displacement, no acceleration;
//   raw       MPI_Send/MPI_Recv between the same two processes moving the same messages (per
//             exchange a field each way, per implicit iteration also the 3-int convergence flag).
// The solvers do no work. Fluid prints one table row.
// Usage: implicit-mpi-window-cost ports|mpmd Fluid|Solid VERTICES DIR
#include <tether/MPI.hpp>
#include <tether/tether.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr int windows = 10;
constexpr int iterations = 2;
using Clock = std::chrono::steady_clock;

std::string writeConfig(const std::filesystem::path& dir, bool implicit) {
  const std::string name = implicit ? "implicit.xml" : "explicit.xml";
  const std::string scheme = implicit ? "serial-implicit" : "serial-explicit";
  const auto temporary = dir / (name + ".tmp");
  std::ofstream(temporary)
      << R"(<?xml version="1.0"?>
<precice-configuration>
  <log enabled="false"/>
  <profiling mode="off"/>
  <data:vector name="Force"/>
  <data:vector name="Displacement"/>
  <mesh name="Fluid-Mesh" dimensions="3"><use-data name="Force"/><use-data name="Displacement"/></mesh>
  <mesh name="Solid-Mesh" dimensions="3"><use-data name="Force"/><use-data name="Displacement"/></mesh>
  <participant name="Fluid">
    <provide-mesh name="Fluid-Mesh"/>
    <write-data name="Force" mesh="Fluid-Mesh"/>
    <read-data name="Displacement" mesh="Fluid-Mesh"/>
  </participant>
  <participant name="Solid">
    <provide-mesh name="Solid-Mesh"/>
    <receive-mesh name="Fluid-Mesh" from="Fluid"/>
    <mapping:nearest-neighbor direction="read" from="Fluid-Mesh" to="Solid-Mesh" constraint="consistent"/>
    <mapping:nearest-neighbor direction="write" from="Solid-Mesh" to="Fluid-Mesh" constraint="consistent"/>
    <read-data name="Force" mesh="Solid-Mesh"/>
    <write-data name="Displacement" mesh="Solid-Mesh"/>
  </participant>
  <m2n:mpi acceptor="Fluid" connector="Solid" exchange-directory=")"
      << dir.string() << R"("/>
  <coupling-scheme:)"
      << scheme << R"(>
    <participants first="Fluid" second="Solid"/>
    <max-time-windows value=")"
      << windows + 1 << R"("/>
    <time-window-size value="1"/>
)"
      << (implicit ? "    <max-iterations value=\"2\"/>\n    <min-iterations value=\"2\"/>\n"
                     "    <relative-convergence-measure data=\"Displacement\" mesh=\"Fluid-Mesh\" "
                     "limit=\"1e-6\"/>\n"
                   : "")
      << R"(    <exchange data="Force" mesh="Fluid-Mesh" from="Fluid" to="Solid"/>
    <exchange data="Displacement" mesh="Fluid-Mesh" from="Solid" to="Fluid"/>
  </coupling-scheme:)"
      << scheme << R"(>
</precice-configuration>
)";
  const auto path = dir / name;
  std::filesystem::rename(temporary, path);
  return path.string();
}

std::string waitForConfig(const std::filesystem::path& dir, bool implicit, bool fluid) {
  if (fluid)
    return writeConfig(dir, implicit);
  const auto path = dir / (implicit ? "implicit.xml" : "explicit.xml");
  while (!std::filesystem::exists(path))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return path.string();
}

/// Seconds per window through the Participant API (window 1 is the warm-up).
double coupled(const std::string& config, bool fluid, int n) {
  tether::Participant p(fluid ? "Fluid" : "Solid", config, 0, 1);
  const std::string mesh = fluid ? "Fluid-Mesh" : "Solid-Mesh";
  std::vector<tether::VertexID> ids(n);
  std::vector<double> x(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    x[3 * i] = i;
  p.setMeshVertices(mesh, x, ids);
  p.initialize();
  std::vector<double> values(3 * static_cast<std::size_t>(n), 1.0);
  Clock::time_point start;
  int window = 0;
  while (p.isCouplingOngoing()) {
    if (p.requiresWritingCheckpoint() && ++window == 2)
      start = Clock::now();
    if (!p.requiresWritingCheckpoint() && !p.requiresReadingCheckpoint() && ++window == 2)
      start = Clock::now(); // explicit: no checkpoints, every advance is a window
    p.readData(mesh, fluid ? "Displacement" : "Force", ids, p.getMaxTimeStepSize(), values);
    values[0] += 1e-3; // the iterates differ, as a solver's would
    p.writeData(mesh, fluid ? "Force" : "Displacement", ids, values);
    p.advance(p.getMaxTimeStepSize());
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  p.finalize();
  return seconds / windows;
}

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

MPI_Comm rawPortConnection(const std::filesystem::path& dir, bool fluid) {
  const auto file = dir / "raw-port";
  MPI_Comm inter;
  if (fluid) {
    char port[MPI_MAX_PORT_NAME];
    MPI_Open_port(MPI_INFO_NULL, port);
    std::ofstream(dir / "raw-port.tmp") << port << '\n';
    std::filesystem::rename(dir / "raw-port.tmp", file);
    MPI_Comm_accept(port, MPI_INFO_NULL, 0, MPI_COMM_SELF, &inter);
    MPI_Close_port(port);
  } else {
    std::string port;
    for (int i = 0; i < 3000 && !(std::ifstream(file) >> port); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::filesystem::remove(file);
    MPI_Comm_connect(port.c_str(), MPI_INFO_NULL, 0, MPI_COMM_SELF, &inter);
  }
  return inter;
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
  const double explicitWindow = coupled(waitForConfig(dir, false, fluid), fluid, n);
  const double implicitWindow = coupled(waitForConfig(dir, true, fluid), fluid, n);
  MPI_Comm comm = MPI_COMM_WORLD;
  int peer = 0;
  if (mpmd) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    peer = 1 - rank;
  } else {
    comm = rawPortConnection(dir, fluid);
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
