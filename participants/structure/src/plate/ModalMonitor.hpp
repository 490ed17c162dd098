#pragma once
// The response of a transient run in the structure's own wind-off modes: q = Phi' M u for
// mass-normalized shapes Phi, one row per step in a CSV. A flutter tool identifies every
// aeroelastic mode's damping from these coordinates instead of from one point's motion (where
// the modes overlap and a node line can hide one of them).
#include <fstream>
#include <string>

#include "dynamics/SecondOrderSystem.hpp"
#include "plate/ModalAnalysis.hpp"

namespace tether::structure {

class ModalMonitor {
public:
  // modes: mass-normalized (computeModes' default) in the DOFs of `system`.
  ModalMonitor(const SecondOrderSystem& system, ModalResult modes, const std::string& path);
  // u: the displacements in the system's DOFs.
  void record(double time, const Vector& u);
  int count() const { return static_cast<int>(modes_.frequencies.size()); }

private:
  Eigen::MatrixXd projector_; // Phi' M: modal coordinates from displacements
  ModalResult modes_;
  std::ofstream out_;
};

} // namespace tether::structure
