#pragma once
// Prescribed modal motion for identifying the aerodynamic forces (forced.* keys): the modal
// coordinates follow a given signal and the loads the flow returns are only recorded, as the
// generalized aerodynamic forces Q = G_u' F (+ G_r' M) of the motion. A reduced-order flutter
// model is identified from q(t) and Q(t) (tools/flutter: tether-flutter rom).
#include <string>
#include <vector>

#include "dynamics/TimeIntegrator.hpp"

namespace tether::structure {

enum class ExcitationSignal { none, pulse, noise };

struct ModalExcitation {
  ExcitationSignal signal = ExcitationSignal::none;
  std::vector<int> modes; // indices into the selected modes that move (pulse: exactly one)
  double amplitude = 0;   // modal coordinate (pulse: its peak; noise: the knots' largest value)
  double width = 0;       // s: the pulse's length, or the noise's knot spacing
  double start = 0;       // s: the motion starts here (the flow's steady state before)
  unsigned seed = 1;      // noise: the sequence of mode j uses seed + j (mode number)
  std::vector<int> modeNumbers; // numbers of all selected modes (the noise seeds)
  bool enabled() const { return signal != ExcitationSignal::none; }
  // The modal coordinates at `time` (`count` selected modes).
  Vector at(double time, int count) const;
};

// "none", "pulse" or "noise"; throws std::invalid_argument naming the valid ones otherwise.
ExcitationSignal excitationSignal(const std::string& name);

// A TimeIntegrator that integrates nothing: each step sets the displacement to the excitation
// at the new time and keeps the load it was given, with the step's start in previousDisplacement
// and previousLoad — so an observer sees (q_n, the load answering q_n) after each window of a
// serial-explicit coupling in which the structure goes first.
class PrescribedModalMotion : public TimeIntegrator {
public:
  PrescribedModalMotion(ModalExcitation excitation, int modes, double dt);
  void initialize(const Vector& q0, const Vector& v0, const Vector& load0) override;
  void advance(const Vector& loadNext) override;
  double discreteEnergy() const override { return 0.0; }

private:
  ModalExcitation excitation_;
  int modes_;
};

} // namespace tether::structure
