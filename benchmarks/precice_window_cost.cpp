// One side of the implicit-window case (ImplicitWindowCase.hpp) through preCICE's own API,
// explicit then implicit windows over m2n:mpi between two mpirun jobs. Built here against
// adapters/precice-compat (Tether underneath); benchmarks/precice-side-by-side.sh also builds
// this same source against a preCICE installation and runs both. Fluid prints one line:
// "<vertices> <explicit ms> <implicit ms>". Usage: precice-window-cost Fluid|Solid VERTICES DIR
#include <precice/precice.hpp>

#include <mpi.h>

#include "ImplicitWindowCase.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: precice-window-cost Fluid|Solid VERTICES DIR\n");
    return 2;
  }
  using namespace tether::benchmarks::window;
  MPI_Init(&argc, &argv);
  const bool fluid = std::string(argv[1]) == "Fluid";
  const int n = std::atoi(argv[2]);
  const std::filesystem::path dir = argv[3];
  std::filesystem::create_directories(dir);
  const double explicitWindow =
      coupled<precice::Participant, precice::VertexID>(waitForConfig(dir, false, fluid), fluid, n);
  const double implicitWindow =
      coupled<precice::Participant, precice::VertexID>(waitForConfig(dir, true, fluid), fluid, n);
  if (fluid)
    std::printf("%d %.3f %.3f\n", n, 1e3 * explicitWindow, 1e3 * implicitWindow);
  MPI_Finalize();
  return 0;
}
