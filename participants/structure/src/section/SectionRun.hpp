#pragma once
// One typical-section run, step by step, without any coupling API: the standalone program and the
// coupling adapter both drive it with the loads of each step. It owns the time integrator and the
// optional prescribed-motion start (thesis §4.3 step 2, §4.4.3): forced sinusoidal pitch (or
// plunge) for a number of cycles, then release to the free response. While forced, the OTHER DOF
// is held at zero: the thesis prescribes the whole motion of the airfoil during those cycles ("the
// displacements are no longer prescribed but computed" only after them), i.e. a rigid pitching
// airfoil, the same motion the flow solver's forced-pitching case (thesis §4.4.2) runs. Loads
// acting while forced are only recorded. At the release step the integrator starts from the
// prescribed displacement and velocity at that time and the load then acting, so q and q' are
// continuous and the start is consistent with the equation of motion.
#include <memory>
#include <string>

#include "dynamics/TimeIntegrator.hpp"
#include "modal/ModalExcitation.hpp"
#include "section/TypicalSection.hpp"

namespace tether::structure {

enum class ForcingMode { None, Pitch, Plunge };

// Forced sinusoidal motion of one DOF: x(t) = amplitude sin(frequency t) for `cycles` periods.
struct ForcedMotion {
  ForcingMode mode = ForcingMode::None;
  double amplitude = 0; // pitch [rad] or plunge [m]
  double frequency = 0; // [rad/s]
  int cycles = 0;
  // The step at which the section is released: the nearest to cycles * 2 pi / frequency (0 if
  // none).
  int releaseStep(double dt) const;
  Vector displacement(double t) const; // q(t) = (h, alpha) while forced
  Vector velocity(double t) const;
};

// The whole run prescribed (forced.* keys), for identifying the aerodynamic loads: h(t) and
// alpha(t) follow the modal participant's excitation signals (a "1 - cos" pulse of one DOF, or
// separable noise in both) scaled by each DOF's amplitude; the loads are only recorded, the
// section is never released (tools/flutter: tether-flutter rom).
struct PrescribedSignal {
  ModalExcitation shape;               // unit amplitude; shape.modes: 0 = h, 1 = alpha
  Vector amplitudes = Vector::Zero(2); // h [m], alpha [rad]
  bool enabled() const { return shape.enabled(); }
  Vector displacement(double t) const;
};

// Loads prescribed in the input file: X(t) = mean + amplitude sin(frequency t), X = L or M_ea.
struct PrescribedLoads {
  double lift = 0, moment = 0;                   // [N/m], [N m/m]
  double liftAmplitude = 0, momentAmplitude = 0; // [N/m], [N m/m]
  double frequency = 0;                          // [rad/s]
  double liftAt(double t) const;
  double momentAt(double t) const;
};

struct IntegratorSettings {
  std::string name = "newmark3";
  double rhoInfinity = 0.8;
  double dt = 0;
};

class SectionRun {
public:
  // q0, v0: free initial conditions (h, alpha), used when there is no forced phase.
  SectionRun(const TypicalSection& section, const IntegratorSettings& settings,
             const ForcedMotion& forcing, const Vector& q0, const Vector& v0,
             const PrescribedSignal& prescribed = {});

  // Loads at t = 0 (thesis signs: L up, M_ea nose-up).
  void initialize(double lift, double moment);
  // One step to t_{n+1} under the loads acting at t_{n+1}.
  void advance(double lift, double moment);

  int step() const { return step_; }
  double time() const { return step_ * dt_; }
  double dt() const { return dt_; }
  int releaseStep() const { return releaseStep_; }
  // True while the motion is prescribed (steps before the release; always with a signal).
  bool forced() const { return step_ < releaseStep_; }
  bool prescribedSignal() const { return prescribed_.enabled(); }
  const Vector& displacement() const; // (h, alpha) at time()
  const Vector& velocity() const;
  double lift() const { return lift_; }
  double moment() const { return moment_; }
  const TypicalSection& section() const { return section_; }
  const TimeIntegrator& integrator() const { return *integrator_; }

  // The whole run state, for implicit coupling (checkpoint at a window start, roll back after).
  struct Checkpoint {
    int step = 0;
    double lift = 0, moment = 0;
    Vector forcedDisplacement, forcedVelocity;
    IntegratorState integrator;
  };
  Checkpoint checkpoint() const;
  void restore(const Checkpoint& saved);

private:
  void setForcedState();

  TypicalSection section_;
  ForcedMotion forcing_;
  PrescribedSignal prescribed_;
  double dt_;
  int releaseStep_;
  Vector q0_, v0_;
  std::unique_ptr<TimeIntegrator> integrator_;
  int step_ = 0;
  double lift_ = 0, moment_ = 0;
  Vector forcedDisplacement_, forcedVelocity_;
};

} // namespace tether::structure
