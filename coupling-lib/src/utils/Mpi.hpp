#pragma once
// The MPI environment of a participant. Tether initializes MPI only when it needs it (an MPI
// transport or a participant on several ranks) and nobody else has, and then also finalizes
// it. In a single-job MPMD launch (mpirun -np 2 A : -np 2 B) MPI_COMM_WORLD holds several
// applications; each finds its own ranks by MPI_APPNUM.
#include <mpi.h>

#include <string>

namespace tether::utils::mpi {

/// Initializes MPI unless it already is; later calls are no-ops.
void ensureInitialized();
/// Finalizes MPI if ensureInitialized() started it and it is still running; first runs the
/// hooks registered with beforeFinalize (PETSc must end before MPI).
void finalizeIfOwned();
/// Registers `hook` to run before Tether finalizes MPI.
void beforeFinalize(void (*hook)());
bool isInitialized();

/// True if this process runs under an MPMD launch with several applications in MPI_COMM_WORLD.
/// Collective over MPI_COMM_WORLD at its first call (then cached).
bool isMpmd();
/// This application's ranks: MPI_COMM_WORLD, or its part of it in an MPMD launch.
MPI_Comm applicationComm();
/// World rank of the process that announced `wanted`, or -1 if none did. Collective over
/// MPI_COMM_WORLD at its first call (then cached): each participant's primary rank announces its
/// name, other ranks "".
int worldRankOfLeader(const std::string& announced, const std::string& wanted);

/// True if this OpenMPI process was started with an ompi-server (mpirun --ompi-server ...),
/// which MPI_Comm_connect/accept across separate mpirun jobs needs. Non-OpenMPI MPIs: true.
bool hasNameServer();

} // namespace tether::utils::mpi
