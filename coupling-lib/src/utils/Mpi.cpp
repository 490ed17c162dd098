#include "utils/Mpi.hpp"

#include <tether/Error.hpp>

#include <cstdlib>
#include <cstring>
#include <vector>

namespace tether::utils::mpi {
namespace {
std::vector<void (*)()> hooks;
bool owned = false;
int mpmdState = -1; // -1 unknown, 0 no, 1 yes
MPI_Comm appComm = MPI_COMM_NULL;
} // namespace

bool isInitialized() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
}

void ensureInitialized() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized)
    return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw Error("MPI_Init failed; Tether needs MPI for m2n:mpi or a participant on several ranks");
  owned = true;
}

void beforeFinalize(void (*hook)()) {
  hooks.push_back(hook);
}

void finalizeIfOwned() {
  if (!owned || !isInitialized())
    return;
  for (auto hook : hooks)
    hook();
  hooks.clear();
  if (appComm != MPI_COMM_NULL && appComm != MPI_COMM_WORLD)
    MPI_Comm_free(&appComm);
  appComm = MPI_COMM_NULL;
  MPI_Finalize();
  owned = false;
}

bool isMpmd() {
  if (mpmdState >= 0)
    return mpmdState == 1;
  ensureInitialized();
  int* appnum = nullptr;
  int found = 0;
  MPI_Comm_get_attr(MPI_COMM_WORLD, MPI_APPNUM, &appnum, &found);
  const int mine = found && appnum ? *appnum : 0;
  int highest = 0;
  MPI_Allreduce(&mine, &highest, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  mpmdState = highest > 0 ? 1 : 0;
  if (mpmdState == 1)
    MPI_Comm_split(MPI_COMM_WORLD, mine, 0, &appComm);
  else
    appComm = MPI_COMM_WORLD;
  return mpmdState == 1;
}

MPI_Comm applicationComm() {
  isMpmd();
  return appComm;
}

int worldRankOfLeader(const std::string& announced, const std::string& wanted) {
  constexpr std::size_t width = 256;
  if (announced.size() >= width || wanted.size() >= width)
    throw Error("participant names longer than 255 characters are not supported with MPI");
  // One table per process, gathered at the first call: a participant connects to each of its
  // partners in turn, and the others' processes make fewer calls, so a gather per call would
  // not match up over MPI_COMM_WORLD.
  static std::vector<char> all;
  static std::string announcedFirst;
  int worldSize = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &worldSize);
  if (all.empty()) {
    std::vector<char> mine(width, '\0');
    std::memcpy(mine.data(), announced.data(), announced.size());
    all.resize(width * worldSize);
    MPI_Allgather(mine.data(), static_cast<int>(width), MPI_CHAR, all.data(),
                  static_cast<int>(width), MPI_CHAR, MPI_COMM_WORLD);
    announcedFirst = announced;
  } else if (announced != announcedFirst) {
    throw Error("internal: a process announced two participant names in one MPMD job");
  }
  for (int r = 0; r < worldSize; ++r)
    if (!wanted.empty() && wanted == std::string(all.data() + static_cast<std::size_t>(r) * width))
      return r;
  return -1;
}

bool hasNameServer() {
  if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr && std::getenv("OMPI_MCA_ess") == nullptr) {
    char version[MPI_MAX_LIBRARY_VERSION_STRING];
    int length = 0;
    MPI_Get_library_version(version, &length);
    if (std::strstr(version, "Open MPI") == nullptr)
      return true; // another MPI: its own name service rules apply
  }
  return std::getenv("OMPI_MCA_pmix_server_uri") != nullptr;
}

} // namespace tether::utils::mpi

namespace tether::detail {
MPI_Fint applicationCommunicatorHandle() {
  return MPI_Comm_c2f(utils::mpi::applicationComm());
}
} // namespace tether::detail
