// flow-solver INPUT [PETSc options] — runs the flow case described by INPUT (see
// participants/flow/README.md). PETSc options such as -flow_ksp_type or -flow_pc_type are
// passed through unchanged. Under mpirun -np N the mesh is distributed over the N ranks; rank 0
// prints the progress and writes the files.
#include "adapter.hpp"
#include "app/FlowCase.hpp"

#include <iostream>

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: flow-solver INPUT [PETSc options]\n"
                 "       mpirun -np N flow-solver INPUT   (the mesh distributed over N ranks)\n";
    return 2;
  }
  const std::string input = argv[1];
  int rank = 0, size = 1;
  const auto report = [&](const std::exception& e) {
    std::cerr << "flow-solver" << (size > 1 ? " (rank " + std::to_string(rank) + ")" : "") << ": "
              << e.what() << '\n';
  };
  int status = 0;
  try {
    flow::PetscSession petsc(&argc, &argv);
    // Errors are reported inside the session, before MPI_Finalize: finalizing synchronizes the
    // ranks, so every rank has said why it stops before mpirun sees the first one exit non-zero
    // (reported after finalizing, the others' messages could be cut off by mpirun's abort).
    try {
      const participant::InputFile peek(input, flow::flowCaseKeys());
      const bool coupled = peek.text("run.mode") == "coupled";
      // Coupled: this program's own ranks (an MPMD launch shares MPI_COMM_WORLD with the partner).
      const MPI_Comm comm = coupled ? flow::flowCommunicator() : MPI_COMM_WORLD;
      MPI_Comm_rank(comm, &rank);
      MPI_Comm_size(comm, &size);
      std::ostream silent(nullptr); // ranks other than 0 print nothing
      std::ostream& progress = rank == 0 ? std::cout : silent;
      if (coupled)
        flow::runCoupledFlowCase(input, progress, comm);
      else
        flow::runFlowCase(input, progress, comm);
    } catch (const std::exception& e) {
      report(e);
      status = 1;
    }
  } catch (const std::exception& e) { // PETSc/MPI start-up
    report(e);
    status = 1;
  }
  return status;
}
