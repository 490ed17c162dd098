#pragma once
// The raw-MPI side of the MPI benchmarks: between two mpirun jobs our own MPI port, published in
// DIR the same way Tether does (a temporary file renamed), accepted by Fluid, connected by Solid;
// and the timed Send/Recv windows that move the messages a coupled window moves.
#include <mpi.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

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

/// Seconds per window of raw blocking MPI_Send/MPI_Recv with `peer`, after a warm-up window: per
/// exchange a 3D vector field of n vertices each way (Fluid sends first), plus the 3-int flag of
/// an implicit iteration when `flag`.
inline double rawWindows(MPI_Comm comm, int peer, bool fluid, int n, int windows, int exchanges,
                         bool flag) {
  std::vector<double> buffer(3 * static_cast<std::size_t>(n), 1.0);
  const int count = static_cast<int>(buffer.size());
  int message[3] = {0, 0, 0};
  std::chrono::steady_clock::time_point start;
  for (int w = 0; w <= windows; ++w) {
    if (w == 1)
      start = std::chrono::steady_clock::now();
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
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / windows;
}

} // namespace tether::benchmarks
