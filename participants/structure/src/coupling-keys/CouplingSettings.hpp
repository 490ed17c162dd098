#pragma once
// The coupling.* keys every structure program takes (participants/structure/README.md),
// declared and read here once: the configuration (not given, or "none": the program runs on its
// own), the participant and mesh names, and the names of the data it writes and reads. No
// coupling-library code: the programs' adapters take these settings to tether::Participant.
#include <map>
#include <string>

#include "InputFile.hpp"

namespace tether::structure {

struct CouplingSettings {
  std::string configuration; // preCICE v3 XML; empty: standalone
  std::string participant = "Structure";
  std::string mesh = "Structure-Mesh";
  std::string displacement = "Displacement";
  std::string rotation = "Rotation"; // empty: not written
  std::string force = "Force";
  std::string moment = "Moment"; // empty: not read
  double span = 1; // the typical section: the read loads are divided by it (a 3D slab)
  bool enabled() const { return !configuration.empty(); }
};

// Which of the optional keys a program has.
struct CouplingKeyOptions {
  bool rotationMayBeNone = false; // coupling.rotation / coupling.moment = none: not exchanged
  bool span = false;              // coupling.span
};

// The keys with their defaults, added to a program's key table.
void addCouplingKeys(std::map<std::string, std::string>& keys, CouplingKeyOptions options = {});

// The settings from an input file whose key table had addCouplingKeys(options); errors name the
// file and line (participant::InputFile::fail).
CouplingSettings readCouplingKeys(const participant::InputFile& in,
                                  CouplingKeyOptions options = {});

} // namespace tether::structure
