#include "plate/PlateInput.hpp"

#include <cstdio>
#include <stdexcept>

#include "bulkdata/BulkDataReader.hpp"
#include "plate/PlateBulkData.hpp"

namespace tether::structure {

const std::map<std::string, std::string>& plateInputKeys() {
  static const std::map<std::string, std::string> keys = [] {
    std::map<std::string, std::string> k = {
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
    };
    addCouplingKeys(k, plateCouplingKeys);
    return k;
  }();
  return keys;
}

int gridIndex(const ShellModel& model, int id, const std::string& key) {
  for (std::size_t n = 0; n < model.nodeIds.size(); ++n)
    if (model.nodeIds[n] == id)
      return static_cast<int>(n);
  throw std::runtime_error(key + " = " + std::to_string(id) + ": no such GRID in the model");
}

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

} // namespace tether::structure
