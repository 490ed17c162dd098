#pragma once
// The FE plate program's input (participants/structure/README.md, "FE plate"): its keys, and the
// model they name — the NASTRAN bulk data read, assembled and reduced to the free DOFs.
#include <map>
#include <string>

#include "InputFile.hpp"
#include "coupling-keys/CouplingSettings.hpp"
#include "plate/ShellAssembly.hpp"
#include "plate/ShellModel.hpp"

namespace tether::structure {

// The plate's coupling.* keys: rotations and moments may be switched off (none).
inline constexpr CouplingKeyOptions plateCouplingKeys{.rotationMayBeNone = true};

// Every accepted key with its default ("" = required, "-" = not given).
const std::map<std::string, std::string>& plateInputKeys();

struct Plate {
  ShellModel model;
  AssembledShell assembled;
  SecondOrderSystem system; // the free DOFs
};

// Reads model.file, model.spc_set and model.mass; prints the model's size and ignored cards.
Plate loadPlate(const participant::InputFile& in);

// The node index of GRID `id`; throws naming `key` if the model has no such GRID.
int gridIndex(const ShellModel& model, int id, const std::string& key);

// The point load of the load.* keys as a full 6-per-node vector (zero without load.grid).
Vector pointLoad(const participant::InputFile& in, const Plate& plate);

} // namespace tether::structure
