#pragma once
// The modal participant's input file (key = value, participant::InputFile; every key is
// documented in participants/structure/README.md, "Modal model"). Everything is SI.
#include <map>

#include "coupling-keys/CouplingSettings.hpp"
#include <string>
#include <vector>

#include "modal/ModalExcitation.hpp"
#include "modal/ModeSet.hpp"

namespace tether::structure {

enum class ModalLoadKind { none, impulse, constant };

// A "dead" force (fixed direction and size) at one interface point, standalone runs only: the
// thesis (§5.3) starts its flutter runs with an impulse on the mid-chord point of the wing tip.
struct ModalLoad {
  ModalLoadKind kind = ModalLoadKind::none;
  int point = -1;                                  // the point nearest to load.position
  Eigen::Vector3d force = Eigen::Vector3d::Zero(); // N, global
  double duration = 0; // s (impulse): acts at the time levels t < duration
};

struct ModalSetup {
  ModeSet modes;                // the selected modes, frequencies and damping applied
  std::vector<int> modeNumbers; // their numbers in the mode file (1-based), for output headers
  std::string integrator;       // newmark3 or generalized-alpha
  double rhoInfinity = 0.8;
  double dt = 0;
  int steps = 0;                               // standalone run length
  Vector initialDisplacement, initialVelocity; // modal coordinates
  ModalLoad load;
  int monitorPoint = 0;        // its displacement goes into the history
  std::string outputDirectory; // relative paths are taken from the input file's folder
  int outputEvery = 1;         // history row every n steps
  int printEvery = 100;        // progress line every n steps (0: none)
  CouplingSettings coupling;   // rotation/moment "" = off
  ModalExcitation excitation;  // forced.*: prescribed motion (coupled only), loads only recorded
};

// The modal model's coupling.* keys: rotations and moments may be switched off (none), e.g. for
// mode tables without rotations.
inline constexpr CouplingKeyOptions modalCouplingKeys{.rotationMayBeNone = true};

// Every accepted key with its default ("" = required, "-" = not given).
const std::map<std::string, std::string>& modalInputKeys();

// Reads and checks `path` (and the mode file it names); errors are std::runtime_error
// "FILE:LINE: 'key': problem".
ModalSetup readModalInput(const std::string& path);

// The generalized load P(t) = G_u' F of the standalone dead force at time t.
Vector standaloneModalLoad(const ModalSetup& setup, double time);

} // namespace tether::structure
