#pragma once
// The 2-DOF typical wing section (thesis §2.2.1, eqs. 2.4-2.12; Isogai's case A in
// docs/reference/isogai-case-a.md) as a SecondOrderSystem for q = (h, alpha):
//   m h''       + S_alpha alpha'' + B_h h'         + K_h h         = -L
//   S_alpha h'' + I_alpha alpha'' + B_alpha alpha' + K_alpha alpha = M_ea
// with the thesis' signs: h plunge of the elastic axis positive DOWN, alpha pitch about the elastic
// axis positive NOSE-UP, L lift positive up, M_ea moment about the elastic axis positive nose-up.
// Everything per unit span, SI. The coupling signs (Displacement_y = -h, ...) live in the adapter.
#include <array>

#include "dynamics/SecondOrderSystem.hpp"

namespace tether::structure {

// Dimensional properties per unit span.
struct SectionProperties {
  double semichord = 0;          // b [m]
  double elasticAxis = 0;        // a: elastic axis in semichords from mid-chord, positive aft
  double mass = 0;               // m [kg/m]
  double staticMoment = 0;       // S_alpha = m x_alpha b [kg m/m], positive: centre of gravity aft
  double inertia = 0;            // I_alpha about the elastic axis [kg m²/m]
  double plungeStiffness = 0;    // K_h [N/m per m]
  double pitchStiffness = 0;     // K_alpha [N m/rad per m]
  double plungeDampingRatio = 0; // zeta_h (of the uncoupled plunge oscillator)
  double pitchDampingRatio = 0;  // zeta_alpha (of the uncoupled pitch oscillator)
};

// Non-dimensional description (thesis eqs. 2.9-2.12).
struct NondimensionalSection {
  double semichord = 0;       // b [m]
  double elasticAxis = 0;     // a
  double staticUnbalance = 0; // x_alpha = S_alpha / (m b)
  double gyrationRadius2 = 0; // r_alpha² = I_alpha / (m b²)
  double frequencyRatio = 0;  // omega_h / omega_alpha (uncoupled)
  double massRatio = 0;       // mu = m / (pi rho b²)
  double density = 0;         // rho, free stream [kg/m³]
  double pitchFrequency = 0;  // omega_alpha, uncoupled [rad/s]
  double plungeDampingRatio = 0;
  double pitchDampingRatio = 0;
};

// omega_alpha from the speed index V* = U / (b omega_alpha sqrt(mu)) at free-stream speed U.
double pitchFrequencyFromSpeedIndex(double speedIndex, double speed, double semichord,
                                    double massRatio);

// m = mu pi rho b², S_alpha = m x_alpha b, I_alpha = m r_alpha² b², K_alpha = I_alpha omega_alpha²,
// K_h = m omega_h² with omega_h = ratio * omega_alpha.
SectionProperties dimensional(const NondimensionalSection& section);

class TypicalSection {
public:
  // Throws std::invalid_argument for non-physical properties (m, I_alpha <= 0, m I_alpha <= S²,
  // negative stiffness or damping, b <= 0).
  explicit TypicalSection(const SectionProperties& properties);

  const SectionProperties& properties() const { return properties_; }
  // M = [m S; S I], K = diag(K_h, K_alpha), B = diag(2 zeta_h m omega_h, 2 zeta_alpha I
  // omega_alpha) with the uncoupled omega_h = sqrt(K_h/m), omega_alpha = sqrt(K_alpha/I_alpha):
  // each ratio is the damping ratio of its own DOF with the other one held fixed (the usual
  // typical-section damping, e.g. Lee, Price & Wong 1999). B stays diagonal, so it does not couple
  // h and alpha.
  SecondOrderSystem system() const;

  // The undamped coupled natural frequencies [rad/s], ascending: the roots of
  // det(K - omega² M) = 0, (m I - S²) omega⁴ - (m K_alpha + I K_h) omega² + K_h K_alpha = 0.
  std::array<double, 2> naturalFrequencies() const;
  double plungeFrequency() const; // uncoupled omega_h = sqrt(K_h / m)
  double pitchFrequency() const;  // uncoupled omega_alpha = sqrt(K_alpha / I_alpha)

  // Elastic-axis position in the 2D frame (x aft from the leading edge): x_ea = b (1 + a).
  double elasticAxisX() const { return properties_.semichord * (1.0 + properties_.elasticAxis); }

  // The generalized load for q = (h, alpha): P = (-L, M_ea) (eqs. 2.4-2.5).
  Vector load(double lift, double moment) const;

private:
  SectionProperties properties_;
};

} // namespace tether::structure
