#pragma once
// The typical-section input file (key = value, participant::InputFile; every key is documented in
// participants/structure/README.md, "Typical section"). Angles are given in degrees in the file
// and held in radians here; everything else is SI.
#include <map>
#include <string>

#include "coupling-keys/CouplingSettings.hpp"
#include "section/SectionRun.hpp"
#include "section/TypicalSection.hpp"

namespace tether::structure {

// The section's coupling.* keys: it always exchanges rotations and moments (the rigid link),
// and takes coupling.span.
inline constexpr CouplingKeyOptions sectionCouplingKeys{.rotationMayBeNone = false, .span = true};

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
  CouplingSettings coupling;
};

// Every accepted key with its default ("" = required, "-" = not given).
const std::map<std::string, std::string>& sectionInputKeys();

// Reads and checks `path`; errors are std::runtime_error "FILE:LINE: 'key': problem" (without the
// line for a missing key).
SectionSetup readSectionInput(const std::string& path);

} // namespace tether::structure
