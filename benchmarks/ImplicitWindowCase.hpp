#pragma once
// The case of the implicit-window benchmarks (implicit_mpi_window_cost.cpp through Tether's API,
// precice_window_cost.cpp through preCICE's): Fluid provides its mesh, Solid its own (the same
// points) and receives Fluid's, nearest-neighbor read (Force) and write (Displacement) mappings
// on Solid, one 3D vector field each way, m2n:mpi; serial-explicit, or serial-implicit with 2
// iterations (min = max = 2) and a relative convergence measure on Displacement, no acceleration.
// `coupled<Participant>` runs one side through either API (the same member names) and returns
// the seconds per window after a warm-up window; the solvers do no work.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace tether::benchmarks::window {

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
template <class Participant, class VertexID>
double coupled(const std::string& config, bool fluid, int n) {
  Participant p(fluid ? "Fluid" : "Solid", config, 0, 1);
  const std::string mesh = fluid ? "Fluid-Mesh" : "Solid-Mesh";
  std::vector<VertexID> ids(n);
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

} // namespace tether::benchmarks::window
