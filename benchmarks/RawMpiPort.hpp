#pragma once
// The raw-MPI side of the MPI benchmarks between two mpirun jobs: our own MPI port, published in
// DIR the same way Tether does (a temporary file renamed), accepted by Fluid, connected by Solid.
#include <mpi.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace tether::benchmarks {

inline MPI_Comm rawPortConnection(const std::filesystem::path& dir, bool fluid) {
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

} // namespace tether::benchmarks
