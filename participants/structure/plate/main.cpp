// structure-plate INPUT.in: the FE plate participant. Reads a NASTRAN bulk-data model and runs
// a modal analysis, a static solution or a transient response (direct or by modal
// superposition), standalone or coupled. Input keys: participants/structure/README.md.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <Eigen/SparseCholesky>

#include "InputFile.hpp"
#include "adapter.hpp"
#include "bulkdata/BulkDataReader.hpp"
#include "modal/ModeTableCsv.hpp"
#include "plate/ModalAnalysis.hpp"
#include "plate/ModalMonitor.hpp"
#include "plate/PlateBulkData.hpp"
#include "plate/PlateInterface.hpp"
#include "plate/ShellVtuWriter.hpp"

namespace tether::structure {
namespace {

const std::map<std::string, std::string>& plateKeys() {
  static const std::map<std::string, std::string> keys = {
      {"model.file", ""},
      {"model.spc_set", "0"},
      {"model.mass", "consistent"},
      {"analysis", "modes"},
      {"modes.count", "0"},
      {"output.directory", "output"},
      {"transient.method", "direct"},
      {"transient.modes", "10"},
      {"time.step", "0.001"},
      {"time.steps", "100"},
      {"integrator", "newmark3"},
      {"integrator.rho_infinity", "0.8"},
      {"load.grid", "0"},
      {"load.force", "0 0 0"},
      {"load.moment", "0 0 0"},
      {"load.duration", "0"},
      {"load.shape", "constant"}, // over load.duration: constant or half-sine
      {"monitor.grid", "0"},
      {"monitor.w_grids", "-"}, // more GRIDs whose w (z displacement) goes to history.csv
      {"monitor.modes", "0"},   // transient: the response in N wind-off modes (modal-history.csv)
      {"coupling.config", "none"},
      {"coupling.participant", "Structure"},
      {"coupling.mesh", "Structure-Mesh"},
      {"coupling.displacement", "Displacement"},
      {"coupling.rotation", "Rotation"},
      {"coupling.force", "Force"},
      {"coupling.moment", "Moment"},
  };
  return keys;
}

int gridIndex(const ShellModel& model, int id, const std::string& key) {
  for (std::size_t n = 0; n < model.nodeIds.size(); ++n)
    if (model.nodeIds[n] == id)
      return static_cast<int>(n);
  throw std::runtime_error(key + " = " + std::to_string(id) + ": no such GRID in the model");
}

struct Plate {
  ShellModel model;
  AssembledShell assembled;
  SecondOrderSystem system;
};

Plate loadPlate(const participant::InputFile& in) {
  const BulkData data = readBulkData(in.path("model.file"));
  for (const auto& [name, card] : data.ignoredCards)
    std::printf("structure-plate: warning: %d %s card(s) ignored (first at %s:%d)\n", card.count,
                name.c_str(), card.first.file.c_str(), card.first.line);
  Plate plate;
  plate.model = shellModelFromBulkData(data, in.integer("model.spc_set"));
  const std::string mass = in.text("model.mass");
  if (mass != "consistent" && mass != "lumped")
    throw std::runtime_error(in.file() + ": model.mass must be consistent or lumped, not '" + mass +
                             "'");
  plate.model.massMatrix = mass == "lumped" ? MassMatrix::lumped : MassMatrix::consistent;
  plate.assembled = assembleShell(plate.model);
  plate.system = plate.assembled.reducedSystem();
  std::printf(
      "structure-plate: %zu grids, %zu elements, %d free DOFs (%d without stiffness held)\n",
      plate.model.nodes.size(), plate.model.elements.size(), static_cast<int>(plate.system.size()),
      plate.assembled.automaticallyConstrained);
  if (!data.eigrls.empty() && data.eigrls.begin()->second.nd && in.integer("modes.count") == 0)
    std::printf("structure-plate: EIGRL asks for %d modes\n", *data.eigrls.begin()->second.nd);
  return plate;
}

int modeCount(const participant::InputFile& in, const std::string& path) {
  if (int count = in.integer("modes.count"); count > 0)
    return count;
  const BulkData data = readBulkData(path);
  if (!data.eigrls.empty() && data.eigrls.begin()->second.nd)
    return *data.eigrls.begin()->second.nd;
  return 10;
}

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

// The point load of the load.* keys as a full 6-per-node vector.
Vector pointLoad(const participant::InputFile& in, const Plate& plate) {
  Vector full = Vector::Zero(plate.model.dofCount());
  if (const int grid = in.integer("load.grid"); grid != 0) {
    const int n = gridIndex(plate.model, grid, "load.grid");
    const auto f = in.vector3("load.force"), m = in.vector3("load.moment");
    for (int c = 0; c < 3; ++c) {
      full(6 * n + c) = f[c];
      full(6 * n + 3 + c) = m[c];
    }
  }
  return full;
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

void runTransient(const participant::InputFile& in, const Plate& plate,
                  const std::filesystem::path& output) {
  const std::string method = in.text("transient.method");
  if (method != "direct" && method != "modal")
    throw std::runtime_error(in.file() + ": transient.method must be direct or modal, not '" +
                             method + "'");
  // Modal superposition: q = Phi eta with mass-normalized modes, so M = I and K = diag(omega^2).
  SecondOrderSystem system = plate.system;
  Eigen::MatrixXd basis;
  if (method == "modal") {
    const ModalResult modes = computeModes(plate.system, in.integer("transient.modes"));
    basis = modes.shapes;
    const auto count = basis.cols();
    system.mass = Eigen::MatrixXd::Identity(count, count).sparseView();
    Vector omega2 = (2 * M_PI * modes.frequencies).array().square();
    system.stiffness = Eigen::MatrixXd(omega2.asDiagonal()).sparseView();
    system.damping.resize(count, count);
    std::printf("structure-plate: modal superposition of %d modes (%.3f .. %.3f Hz)\n",
                static_cast<int>(count), modes.frequencies(0), modes.frequencies(count - 1));
  }
  const Eigen::MatrixXd* modal = method == "modal" ? &basis : nullptr;
  const StructuralInterface interface = plateInterface(plate.model, plate.assembled, modal);
  auto toSystem = [&](const Vector& fullLoad) {
    const Vector reduced = plate.assembled.restrict(fullLoad);
    return modal ? Vector(basis.transpose() * reduced) : reduced;
  };
  auto toFull = [&](const Vector& q) {
    return plate.assembled.expand(modal ? Vector(basis * q) : q);
  };

  const double dt = in.number("time.step");
  auto integrator =
      makeTimeIntegrator(in.text("integrator"), system, dt, in.number("integrator.rho_infinity"));
  const Vector zero = Vector::Zero(system.size());
  const Vector load = pointLoad(in, plate);
  const double duration = in.number("load.duration");
  const std::string shape = in.text("load.shape");
  if (shape != "constant" && shape != "half-sine")
    in.fail("load.shape", "must be constant or half-sine, not '" + shape + "'");
  if (shape == "half-sine" && !(duration > 0))
    in.fail("load.shape", "a half-sine needs load.duration > 0");
  // A half-sine pulse excites little above 1/duration: no ringing of the mesh's highest modes,
  // which the three-level Newmark scheme does not damp.
  auto loadAt = [&](double t) {
    if (duration > 0 && t >= duration - 1e-12 * dt)
      return zero;
    const double factor = shape == "half-sine" ? std::sin(M_PI * t / duration) : 1.0;
    return Vector(factor * toSystem(load));
  };
  integrator->initialize(zero, zero, loadAt(0));

  const int monitor = in.integer("monitor.grid")
                          ? gridIndex(plate.model, in.integer("monitor.grid"), "monitor.grid")
                          : -1;
  // More grids' vertical displacement, e.g. the tip's leading and trailing edge.
  std::vector<int> extra, extraIds;
  if (in.text("monitor.w_grids") != "-") {
    std::istringstream ids(in.text("monitor.w_grids"));
    for (std::string id; ids >> id;) {
      int grid = 0;
      try {
        grid = std::stoi(id);
      } catch (const std::exception&) {
        in.fail("monitor.w_grids", "'" + id + "' is not a GRID id");
      }
      extra.push_back(gridIndex(plate.model, grid, "monitor.w_grids"));
      extraIds.push_back(grid);
    }
  }
  std::ofstream history(output / "history.csv");
  history << "time,u,v,w,rx,ry,rz";
  for (const int id : extraIds)
    history << ",w_" << id;
  history << '\n';
  history.precision(12);
  std::unique_ptr<ModalMonitor> modalMonitor;
  if (const int count = in.integer("monitor.modes"); count > 0)
    modalMonitor = std::make_unique<ModalMonitor>(plate.system, computeModes(plate.system, count),
                                                  (output / "modal-history.csv").string());
  auto record = [&](double t, const TimeIntegrator& state, const Vector&) {
    if (modalMonitor)
      modalMonitor->record(t, modal ? Vector(basis * state.displacement()) : state.displacement());
    if (monitor < 0 && extra.empty())
      return;
    const Vector full = toFull(state.displacement());
    history << t;
    for (int c = 0; c < 6; ++c)
      history << ',' << (monitor >= 0 ? full(6 * monitor + c) : 0.0);
    for (const int n : extra)
      history << ',' << full(6 * n + 2);
    history << '\n';
  };
  record(0, *integrator, zero);
  const auto start = std::chrono::steady_clock::now();
  if (in.text("coupling.config") != "none") {
    couplePlate(in, *integrator, interface, record, loadAt);
  } else {
    const int steps = in.integer("time.steps");
    for (int step = 1; step <= steps; ++step) {
      integrator->advance(loadAt(step * dt));
      record(integrator->time(), *integrator, zero);
      if (step % std::max(1, steps / 10) == 0 || step == steps)
        std::printf("structure-plate: step %d / %d, t = %.5g s\n", step, steps, integrator->time());
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeShellVtu(plate.model, {{"displacement", toFull(integrator->displacement())}},
                (output / "final.vtu").string());
  std::printf("structure-plate: transient done in %.3f s; wrote %s\n", seconds,
              (output / "history.csv").c_str());
}

} // namespace
} // namespace tether::structure

int main(int argc, char** argv) {
  using namespace tether::structure;
  if (argc != 2) {
    std::cerr << "usage: structure-plate INPUT.in   (keys: participants/structure/README.md)\n";
    return 2;
  }
  try {
    const participant::InputFile in(argv[1], plateKeys());
    const std::filesystem::path output = in.path("output.directory");
    std::filesystem::create_directories(output);
    const Plate plate = loadPlate(in);
    const std::string analysis = in.text("analysis");
    if (analysis == "modes")
      runModes(in, plate, output);
    else if (analysis == "static")
      runStatic(in, plate, output);
    else if (analysis == "transient")
      runTransient(in, plate, output);
    else
      throw std::runtime_error(in.file() + ": analysis must be modes, static or transient, not '" +
                               analysis + "'");
  } catch (const std::exception& error) {
    std::cerr << "structure-plate: error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
