#include "plate/PlateAnalyses.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <Eigen/SparseCholesky>

#include "bulkdata/BulkDataReader.hpp"
#include "modal/ModeTableCsv.hpp"
#include "plate/ModalAnalysis.hpp"
#include "plate/ShellVtuWriter.hpp"

namespace tether::structure {
namespace {

int modeCount(const participant::InputFile& in, const std::string& path) {
  if (int count = in.integer("modes.count"); count > 0)
    return count;
  const BulkData data = readBulkData(path);
  if (!data.eigrls.empty() && data.eigrls.begin()->second.nd)
    return *data.eigrls.begin()->second.nd;
  return 10;
}

} // namespace

void runModes(const participant::InputFile& in, const Plate& plate,
              const std::filesystem::path& output) {
  const auto start = std::chrono::steady_clock::now();
  const ModalResult modes = computeModes(plate.system, modeCount(in, in.path("model.file")));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ofstream table(output / "frequencies.csv");
  table << "mode,frequency_hz,generalized_mass\n";
  std::vector<std::pair<std::string, Vector>> fields;
  std::printf("structure-plate: %d modes in %.2f s\n  mode   frequency (Hz)   generalized mass\n",
              static_cast<int>(modes.frequencies.size()), seconds);
  for (int m = 0; m < modes.frequencies.size(); ++m) {
    std::printf("  %4d   %14.5f   %16.6g\n", m + 1, modes.frequencies(m),
                modes.generalizedMasses(m));
    table << m + 1 << ',' << modes.frequencies(m) << ',' << modes.generalizedMasses(m) << '\n';
    char name[64];
    std::snprintf(name, sizeof name, "mode%d_%.3fHz", m + 1, modes.frequencies(m));
    fields.emplace_back(name, plate.assembled.expand(modes.shapes.col(m)));
  }
  writeShellVtu(plate.model, fields, (output / "modes.vtu").string());
  // The same modes as a mode table, the input of the modal participant (modes.format = csv).
  ModeSet modeTable;
  modeTable.points = plate.model.nodes;
  for (const auto& element : plate.model.elements) {
    modeTable.triangles.push_back({element.nodes[0], element.nodes[1], element.nodes[2]});
    if (element.nodes.size() == 4)
      modeTable.triangles.push_back({element.nodes[0], element.nodes[2], element.nodes[3]});
  }
  for (int m = 0; m < modes.frequencies.size(); ++m) {
    const Vector& full = fields[m].second;
    Mode mode;
    mode.frequency = modes.frequencies(m);
    mode.generalizedMass = modes.generalizedMasses(m);
    mode.displacement.resize(3 * modeTable.pointCount());
    mode.rotation.resize(3 * modeTable.pointCount());
    for (int n = 0; n < modeTable.pointCount(); ++n) {
      mode.displacement.segment<3>(3 * n) = full.segment<3>(6 * n);
      mode.rotation.segment<3>(3 * n) = full.segment<3>(6 * n + 3);
    }
    modeTable.modes.push_back(std::move(mode));
  }
  writeModeTableCsv(modeTable, (output / "modes.csv").string());
  std::printf("structure-plate: wrote %s, %s and %s\n", (output / "frequencies.csv").c_str(),
              (output / "modes.vtu").c_str(), (output / "modes.csv").c_str());
}

void runStatic(const participant::InputFile& in, const Plate& plate,
               const std::filesystem::path& output) {
  Eigen::SimplicialLDLT<SparseMatrix> solver(plate.system.stiffness);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("static: the stiffness matrix is singular (constraints?)");
  const Vector u =
      plate.assembled.expand(solver.solve(plate.assembled.restrict(pointLoad(in, plate))));
  writeShellVtu(plate.model, {{"displacement", u}}, (output / "static.vtu").string());
  if (const int grid = in.integer("monitor.grid"); grid != 0) {
    const int n = gridIndex(plate.model, grid, "monitor.grid");
    std::printf("structure-plate: static displacement of grid %d: %.6e %.6e %.6e m, rotation %.6e "
                "%.6e %.6e rad\n",
                grid, u(6 * n), u(6 * n + 1), u(6 * n + 2), u(6 * n + 3), u(6 * n + 4),
                u(6 * n + 5));
  }
}

} // namespace tether::structure
