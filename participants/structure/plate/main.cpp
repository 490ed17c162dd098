// structure-plate INPUT.in: the FE plate participant. Reads a NASTRAN bulk-data model and runs
// a modal analysis, a static solution or a transient response (direct or by modal
// superposition), standalone or coupled (adapter.cpp). Input keys:
// participants/structure/README.md.
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "adapter.hpp"
#include "plate/PlateAnalyses.hpp"
#include "plate/PlateInput.hpp"
#include "plate/PlateTransient.hpp"

int main(int argc, char** argv) {
  using namespace tether::structure;
  if (argc != 2) {
    std::cerr << "usage: structure-plate INPUT.in   (keys: participants/structure/README.md)\n";
    return 2;
  }
  try {
    const participant::InputFile in(argv[1], plateInputKeys());
    const std::filesystem::path output = in.path("output.directory");
    std::filesystem::create_directories(output);
    const Plate plate = loadPlate(in);
    const std::string analysis = in.text("analysis");
    if (analysis == "modes") {
      runModes(in, plate, output);
    } else if (analysis == "static") {
      runStatic(in, plate, output);
    } else if (analysis == "transient") {
      PlateTransient transient(in, plate, output);
      if (readCouplingKeys(in, plateCouplingKeys).enabled())
        couplePlate(in, transient.integrator(), transient.interface(), transient.observer(),
                    transient.extraLoad());
      else
        transient.runStandalone();
      transient.finish();
    } else {
      throw std::runtime_error(in.file() + ": analysis must be modes, static or transient, not '" +
                               analysis + "'");
    }
  } catch (const std::exception& error) {
    std::cerr << "structure-plate: error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
