// calculix-modes: the CalculiX adapter of the structural side (issue #10). It turns the plate model
// of the native FE solver (NASTRAN bulk data, participants/structure) into a CalculiX deck, runs
// `ccx` for the natural modes, reads the frequencies and mode shapes back, derives the rotations
// from the shapes, and writes the mode table that the modal participant (structure-modal,
// modes.format = csv) couples like the native plate — node-to-element with rotations.
//
//   calculix-modes --plate PLATE.bdf --out DIR [--element S8R|S4] [--modes N] [--ccx PATH]
//
// DIR receives plate.inp (the deck), CalculiX's plate.dat/plate.frd/ccx.log, frequencies.csv and
// modes.csv (the mode table, the corner nodes of the plate as points).
#include "CalculixDeck.hpp"
#include "CalculixResults.hpp"
#include "ModeSlopes.hpp"

#include "bulkdata/BulkDataReader.hpp"
#include "modal/ModeTableCsv.hpp"
#include "plate/PlateBulkData.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace fs = std::filesystem;
using namespace tether;

namespace {

int usage(int code) {
  (code ? std::cerr : std::cout)
      << "usage: calculix-modes --plate PLATE.bdf --out DIR [--element S8R|S4] [--modes N] "
         "[--ccx PATH]\n"
         "  Modal analysis of a NASTRAN shell plate with CalculiX; writes DIR/modes.csv for\n"
         "  structure-modal (modes.format = csv). Quadrilateral elements only (S3 locks).\n";
  return code;
}

// Runs `ccx -i job` in `dir` with its output in dir/ccx.log, without a shell (any path works).
// Returns the exit status; 127 when ccx cannot be started.
int runCcx(const std::string& ccx, const fs::path& dir, const std::string& job) {
  const pid_t pid = fork();
  if (pid < 0)
    return 127;
  if (pid == 0) {
    const int log = open((dir / "ccx.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log < 0 || chdir(dir.c_str()) != 0)
      _exit(127);
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    setenv("OMP_NUM_THREADS", "1", 1);
    execlp(ccx.c_str(), ccx.c_str(), "-i", job.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

} // namespace

int main(int argc, char** argv) {
  std::string plate, out, ccx = "ccx";
  calculix::ShellElement element = calculix::ShellElement::S8R;
  int modeCount = 6;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "calculix-modes: " << arg << " needs a value\n";
        std::exit(usage(2));
      }
      return argv[++i];
    };
    if (arg == "--plate")
      plate = value();
    else if (arg == "--out")
      out = value();
    else if (arg == "--ccx")
      ccx = value();
    else if (arg == "--modes")
      modeCount = std::stoi(value());
    else if (arg == "--element") {
      const std::string kind = value();
      if (kind != "S8R" && kind != "S4") {
        std::cerr << "calculix-modes: --element " << kind << ": valid: S8R, S4\n";
        return 2;
      }
      element = kind == "S8R" ? calculix::ShellElement::S8R : calculix::ShellElement::S4;
    } else if (arg == "-h" || arg == "--help")
      return usage(0);
    else {
      std::cerr << "calculix-modes: unknown argument " << arg << '\n';
      return usage(2);
    }
  }
  if (plate.empty() || out.empty() || modeCount < 1)
    return usage(2);

  try {
    const auto start = std::chrono::steady_clock::now();
    const structure::ShellModel model =
        structure::shellModelFromBulkData(structure::readBulkData(plate));
    const calculix::CalculixMesh mesh = calculix::calculixMesh(model, element);
    fs::create_directories(out);
    calculix::writeCalculixDeck(model, mesh, modeCount, (fs::path(out) / "plate.inp").string());
    std::printf("calculix-modes: %s -> %zu nodes, %zu %s elements; running %s\n", plate.c_str(),
                mesh.nodes.size(), mesh.elements.size(),
                element == calculix::ShellElement::S8R ? "S8R" : "S4", ccx.c_str());
    std::fflush(stdout);
    const int status = runCcx(ccx, out, "plate");
    if (status != 0) {
      std::cerr << "calculix-modes: " << ccx << " failed (status " << status << "); see "
                << (fs::path(out) / "ccx.log").string()
                << (status == 127 ? " — is CalculiX installed (Debian package calculix-ccx, "
                                    "scripts/install-dependencies)?"
                                  : "")
                << '\n';
      return 1;
    }
    const std::vector<double> frequencies =
        calculix::readFrequencies((fs::path(out) / "plate.dat").string());
    const std::vector<Eigen::VectorXd> shapes = calculix::readModeShapes(
        (fs::path(out) / "plate.frd").string(), static_cast<int>(mesh.nodes.size()));
    if (shapes.size() != frequencies.size())
      throw std::runtime_error("CalculiX wrote " + std::to_string(frequencies.size()) +
                               " frequencies but " + std::to_string(shapes.size()) + " shapes");

    structure::ModeSet set;
    set.points = model.nodes;
    for (const auto& e : model.elements) { // the quadrilaterals split for the mapping's triangles
      set.triangles.push_back({e.nodes[0], e.nodes[1], e.nodes[2]});
      set.triangles.push_back({e.nodes[0], e.nodes[2], e.nodes[3]});
    }
    std::ofstream table(fs::path(out) / "frequencies.csv");
    table << "mode,frequency_hz,generalized_mass\n";
    std::printf("  mode   frequency (Hz)\n");
    for (std::size_t m = 0; m < shapes.size(); ++m) {
      structure::Mode mode;
      mode.frequency = frequencies[m];
      mode.generalizedMass = 1.0; // CalculiX normalizes to unit generalized mass
      mode.displacement = shapes[m].head(3 * mesh.cornerCount);
      mode.rotation = calculix::rotationsFromDisplacements(mesh, shapes[m]);
      set.modes.push_back(std::move(mode));
      std::printf("  %4zu   %14.5f\n", m + 1, frequencies[m]);
      table << m + 1 << ',' << frequencies[m] << ",1\n";
    }
    structure::writeModeTableCsv(set, (fs::path(out) / "modes.csv").string());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("calculix-modes: %zu modes in %.2f s; wrote %s\n", shapes.size(), seconds,
                (fs::path(out) / "modes.csv").c_str());
  } catch (const std::exception& e) {
    std::cerr << "calculix-modes: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
