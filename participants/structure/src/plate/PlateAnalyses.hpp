#pragma once
// The FE plate's standalone analyses (analysis = modes | static): the natural modes — written as
// frequencies.csv, modes.vtu and the mode table modes.csv the modal participant reads — and the
// static response to the load.* point load (static.vtu).
#include <filesystem>

#include "InputFile.hpp"
#include "plate/PlateInput.hpp"

namespace tether::structure {

void runModes(const participant::InputFile& in, const Plate& plate,
              const std::filesystem::path& output);
void runStatic(const participant::InputFile& in, const Plate& plate,
               const std::filesystem::path& output);

} // namespace tether::structure
