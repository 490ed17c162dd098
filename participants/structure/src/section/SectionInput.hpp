#pragma once
// The typical-section input file (key = value, participant::InputFile; every key is documented in
// participants/structure/README.md, "Typical section"). Angles are given in degrees in the file
// and held in radians here; everything else is SI.
#include <map>
#include <string>

#include "section/SectionRun.hpp"
#include "section/TypicalSection.hpp"

namespace tether::structure {

struct SectionCoupling {
  std::string config; // empty: standalone
  std::string participant = "Structure";
  std::string mesh = "Structure-Mesh";
  std::string displacement = "Displacement", rotation = "Rotation";
  std::string force = "Force", moment = "Moment";
  double span = 1; // the fluid's loads are divided by it (a 3D slab of this span -> per unit span)
  bool enabled() const { return !config.empty(); }
};

struct SectionSetup {
  SectionProperties properties;
  IntegratorSettings integrator;
  int steps = 0; // standalone run length (the coupling decides it when coupled)
  Vector initialDisplacement = Vector::Zero(2); // (h [m], alpha [rad])
  Vector initialVelocity = Vector::Zero(2);     // (h' [m/s], alpha' [rad/s])
  PrescribedLoads loads;
  ForcedMotion forcing;
  PrescribedSignal prescribed; // forced.*: the whole run prescribed (excludes `forcing`)
  std::string csv;             // output path (relative to the input file's folder)
  int printEvery = 100;
  SectionCoupling coupling;
};

// Every accepted key with its default ("" = required, "-" = not given).
const std::map<std::string, std::string>& sectionInputKeys();

// Reads and checks `path`; errors are std::runtime_error "FILE:LINE: 'key': problem" (without the
// line for a missing key).
SectionSetup readSectionInput(const std::string& path);

} // namespace tether::structure
