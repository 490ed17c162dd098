#pragma once
// The modal participant's output: a CSV history (time, modal coordinates, displacement of the
// monitored point) and a progress line now and then; shared by the standalone and coupled runs.
#include <fstream>
#include <ostream>
#include <string>

#include "dynamics/TimeIntegrator.hpp"
#include "modal/ModalInput.hpp"

namespace tether::structure {

class ModalHistory {
public:
  // Creates setup.outputDirectory and opens history.csv in it.
  ModalHistory(const ModalSetup& setup, std::ostream& log);

  // Records the state after a completed step (and the initial state at step 0).
  void record(const TimeIntegrator& integrator);
  const std::string& path() const { return path_; }

private:
  const ModalSetup& setup_;
  std::ostream& log_;
  std::string path_;
  std::ofstream csv_;
  SparseMatrix monitor_; // 3 x modes: the monitored point's rows of G_u
};

// A prescribed-motion run's record, forced-motion.csv: time, the modal coordinates q_j and the
// generalized aerodynamic forces Q_j = G_u' F (+ G_r' M) that answer them, one row per window.
class GeneralizedForceHistory {
public:
  GeneralizedForceHistory(const ModalSetup& setup);
  void record(double time, const Vector& q, const Vector& load);
  const std::string& path() const { return path_; }

private:
  std::string path_;
  std::ofstream csv_;
};

} // namespace tether::structure
