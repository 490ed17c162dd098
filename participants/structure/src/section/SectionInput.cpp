#include "section/SectionInput.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "InputFile.hpp"

namespace tether::structure {
using participant::InputFile;

const std::map<std::string, std::string>& sectionInputKeys() {
  static const std::map<std::string, std::string> keys = [] {
    std::map<std::string, std::string> k = {
        {"section.parameters", "nondimensional"}, // nondimensional or dimensional
        {"section.semichord", ""},                // b [m]
        {"section.a", ""},                        // elastic axis, semichords aft of mid-chord
        // non-dimensional (thesis eqs. 2.9-2.12)
        {"section.x_alpha", "-"},
        {"section.r_alpha2", "-"},
        {"section.frequency_ratio", "-"}, // omega_h / omega_alpha
        {"section.mass_ratio", "-"},      // mu
        {"section.density", "-"},         // rho [kg/m³]
        {"section.omega_alpha", "-"},     // [rad/s]; or omega_h; or speed_index with speed
        {"section.omega_h", "-"},
        {"section.speed_index", "-"}, // V* = U / (b omega_alpha sqrt(mu))
        {"section.speed", "-"},       // U [m/s]
        // dimensional, per unit span
        {"section.mass", "-"},
        {"section.static_moment", "-"},
        {"section.inertia", "-"},
        {"section.k_h", "-"},
        {"section.k_alpha", "-"},
        // structural damping ratios of the uncoupled DOFs
        {"section.zeta_h", "0"},
        {"section.zeta_alpha", "0"},
        {"time.integrator", "newmark3"}, // newmark3 or generalized-alpha
        {"time.rho_infinity", "0.8"},
        {"time.dt", "-"},               // [s]; else from steps_per_period
        {"time.steps_per_period", "-"}, // of the uncoupled plunge frequency (thesis); 100
        {"time.steps", "1000"},
        {"initial.h", "0"},              // [m], positive down
        {"initial.alpha", "0"},          // [deg], nose-up
        {"initial.h_velocity", "0"},     // [m/s]
        {"initial.alpha_velocity", "0"}, // [deg/s]
        {"load.lift", "0"},              // [N/m], up
        {"load.moment", "0"},            // [N m/m], nose-up about the elastic axis
        {"load.lift_amplitude", "0"},
        {"load.moment_amplitude", "0"},
        {"load.frequency", "0"},    // [rad/s]
        {"forcing.mode", "none"},   // none, pitch or plunge
        {"forcing.amplitude", "1"}, // [deg] for pitch, [m] for plunge
        {"forcing.frequency", "-"}, // [rad/s]; default omega_h
        {"forcing.cycles", "3"},
        {"forced.signal", "none"},       // none, pulse or noise: the whole run prescribed
        {"forced.h_amplitude", "0"},     // [m]
        {"forced.alpha_amplitude", "0"}, // [deg]
        {"forced.width", "-"},           // [s]: the pulse's length or the noise's knot spacing
        {"forced.start", "0"},           // [s]
        {"forced.seed", "1"},
        {"output.csv", "section.csv"},
        {"output.print_every", "100"},
    };
    addCouplingKeys(k, sectionCouplingKeys);
    return k;
  }();
  return keys;
}

namespace {

class Reader {
public:
  explicit Reader(const std::string& path) : in_(path, sectionInputKeys()) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    in_.fail(key, problem);
  }
  bool given(const std::string& key) const { return in_.text(key) != "-"; }
  double number(const std::string& key) const { return in_.number(key); }
  double positive(const std::string& key) const {
    const double x = in_.number(key);
    if (!(x > 0))
      fail(key, "must be positive, not " + in_.text(key));
    return x;
  }
  double nonNegative(const std::string& key) const {
    const double x = in_.number(key);
    if (!(x >= 0))
      fail(key, "must not be negative, not " + in_.text(key));
    return x;
  }
  double required(const std::string& key, const std::string& because) const {
    if (!given(key))
      fail(key, "is required " + because);
    return in_.number(key);
  }
  void forbid(const std::string& key, const std::string& because) const {
    if (given(key))
      fail(key, "does not apply " + because);
  }
  const InputFile& file() const { return in_; }

private:
  InputFile in_;
};

constexpr double degree = std::numbers::pi / 180.0;

SectionProperties readNondimensional(const Reader& r) {
  const std::string why = "with section.parameters = nondimensional";
  for (const char* key : {"section.mass", "section.static_moment", "section.inertia", "section.k_h",
                          "section.k_alpha"})
    r.forbid(key, why);
  NondimensionalSection s;
  s.semichord = r.positive("section.semichord");
  s.elasticAxis = r.number("section.a");
  s.staticUnbalance = r.required("section.x_alpha", why);
  s.gyrationRadius2 = r.required("section.r_alpha2", why);
  if (!(s.gyrationRadius2 > s.staticUnbalance * s.staticUnbalance))
    r.fail("section.r_alpha2", "must exceed x_alpha² (or the mass matrix is singular)");
  s.frequencyRatio = r.required("section.frequency_ratio", why);
  if (!(s.frequencyRatio > 0))
    r.fail("section.frequency_ratio", "must be positive");
  s.massRatio = r.required("section.mass_ratio", why);
  if (!(s.massRatio > 0))
    r.fail("section.mass_ratio", "must be positive");
  s.density = r.required("section.density", why);
  if (!(s.density > 0))
    r.fail("section.density", "must be positive");
  const int ways =
      r.given("section.omega_alpha") + r.given("section.omega_h") + r.given("section.speed_index");
  if (ways != 1)
    r.fail(r.given("section.omega_alpha") ? "section.omega_alpha" : "section.omega_h",
           "give exactly one of section.omega_alpha, section.omega_h or section.speed_index "
           "(with section.speed)");
  if (r.given("section.omega_alpha")) {
    s.pitchFrequency = r.positive("section.omega_alpha");
    r.forbid("section.speed", "without section.speed_index");
  } else if (r.given("section.omega_h")) {
    s.pitchFrequency = r.positive("section.omega_h") / s.frequencyRatio;
    r.forbid("section.speed", "without section.speed_index");
  } else {
    const double speedIndex = r.positive("section.speed_index");
    r.required("section.speed", "with section.speed_index");
    s.pitchFrequency = pitchFrequencyFromSpeedIndex(speedIndex, r.positive("section.speed"),
                                                    s.semichord, s.massRatio);
  }
  s.plungeDampingRatio = r.nonNegative("section.zeta_h");
  s.pitchDampingRatio = r.nonNegative("section.zeta_alpha");
  return dimensional(s);
}

SectionProperties readDimensional(const Reader& r) {
  const std::string why = "with section.parameters = dimensional";
  for (const char* key : {"section.x_alpha", "section.r_alpha2", "section.frequency_ratio",
                          "section.mass_ratio", "section.density", "section.omega_alpha",
                          "section.omega_h", "section.speed_index", "section.speed"})
    r.forbid(key, why);
  SectionProperties p;
  p.semichord = r.positive("section.semichord");
  p.elasticAxis = r.number("section.a");
  r.required("section.mass", why);
  p.mass = r.positive("section.mass");
  p.staticMoment = r.required("section.static_moment", why);
  r.required("section.inertia", why);
  p.inertia = r.positive("section.inertia");
  if (!(p.mass * p.inertia > p.staticMoment * p.staticMoment))
    r.fail("section.inertia", "m I_alpha must exceed S_alpha² (or the mass matrix is singular)");
  r.required("section.k_h", why);
  p.plungeStiffness = r.nonNegative("section.k_h");
  r.required("section.k_alpha", why);
  p.pitchStiffness = r.nonNegative("section.k_alpha");
  p.plungeDampingRatio = r.nonNegative("section.zeta_h");
  p.pitchDampingRatio = r.nonNegative("section.zeta_alpha");
  return p;
}

void readPrescribedSignal(const Reader& r, SectionSetup& s) {
  const InputFile& in = r.file();
  PrescribedSignal& p = s.prescribed;
  try {
    p.shape.signal = excitationSignal(in.text("forced.signal"));
  } catch (const std::invalid_argument& e) {
    r.fail("forced.signal", e.what());
  }
  if (!p.enabled()) {
    for (const char* key : {"forced.h_amplitude", "forced.alpha_amplitude", "forced.width"})
      if (r.given(key) && in.number(key) != 0)
        r.fail(key, "needs forced.signal = pulse or noise");
    return;
  }
  if (s.forcing.mode != ForcingMode::None)
    r.fail("forced.signal", "excludes forcing.mode = pitch/plunge (the forced start); set "
                            "forcing.mode = none");
  for (const char* key :
       {"initial.h", "initial.alpha", "initial.h_velocity", "initial.alpha_velocity"})
    if (in.number(key) != 0)
      r.fail(key, "must be 0 with forced.signal (the motion is prescribed from rest)");
  p.amplitudes << r.number("forced.h_amplitude"), r.number("forced.alpha_amplitude") * degree;
  for (int dof = 0; dof < 2; ++dof)
    if (p.amplitudes[dof] != 0)
      p.shape.modes.push_back(dof);
  if (p.shape.modes.empty())
    r.fail("forced.h_amplitude", "and forced.alpha_amplitude are both 0: nothing moves");
  if (p.shape.signal == ExcitationSignal::pulse && p.shape.modes.size() != 1)
    r.fail("forced.alpha_amplitude", "a pulse moves one DOF: set forced.h_amplitude or "
                                     "forced.alpha_amplitude to 0");
  if (!r.given("forced.width"))
    r.fail("forced.width", "is required with forced.signal = " + in.text("forced.signal"));
  p.shape.width = r.positive("forced.width");
  p.shape.start = r.nonNegative("forced.start");
  const int seed = in.integer("forced.seed");
  if (seed < 0)
    r.fail("forced.seed", "must not be negative");
  p.shape.seed = static_cast<unsigned>(seed);
  p.shape.amplitude = 1.0;      // scaled per DOF by p.amplitudes
  p.shape.modeNumbers = {1, 2}; // the noise of h uses seed + 1, that of alpha seed + 2
}

} // namespace

SectionSetup readSectionInput(const std::string& path) {
  const Reader r(path);
  const InputFile& in = r.file();
  SectionSetup s;
  const std::string kind = in.text("section.parameters");
  if (kind == "nondimensional")
    s.properties = readNondimensional(r);
  else if (kind == "dimensional")
    s.properties = readDimensional(r);
  else
    r.fail("section.parameters", "'" + kind + "' is neither nondimensional nor dimensional");
  const TypicalSection section(s.properties);

  s.integrator.name = in.text("time.integrator");
  if (s.integrator.name != "newmark3" && s.integrator.name != "generalized-alpha")
    r.fail("time.integrator", "'" + s.integrator.name + "'; valid: newmark3, generalized-alpha");
  s.integrator.rhoInfinity = r.nonNegative("time.rho_infinity");
  if (s.integrator.rhoInfinity > 1)
    r.fail("time.rho_infinity", "must lie in [0, 1]");
  if (r.given("time.dt")) {
    r.forbid("time.steps_per_period", "together with time.dt");
    s.integrator.dt = r.positive("time.dt");
  } else {
    const int perPeriod =
        r.given("time.steps_per_period") ? in.integer("time.steps_per_period") : 100;
    if (perPeriod <= 0)
      r.fail("time.steps_per_period", "must be positive");
    if (!(section.plungeFrequency() > 0))
      r.fail("time.steps_per_period", "needs a plunge stiffness; give time.dt instead");
    s.integrator.dt = 2.0 * std::numbers::pi / (section.plungeFrequency() * perPeriod);
  }
  s.steps = in.integer("time.steps");
  if (s.steps < 0)
    r.fail("time.steps", "must not be negative");

  s.initialDisplacement << r.number("initial.h"), r.number("initial.alpha") * degree;
  s.initialVelocity << r.number("initial.h_velocity"), r.number("initial.alpha_velocity") * degree;

  s.loads.lift = r.number("load.lift");
  s.loads.moment = r.number("load.moment");
  s.loads.liftAmplitude = r.number("load.lift_amplitude");
  s.loads.momentAmplitude = r.number("load.moment_amplitude");
  s.loads.frequency = r.nonNegative("load.frequency");

  const std::string mode = in.text("forcing.mode");
  if (mode == "none")
    s.forcing.mode = ForcingMode::None;
  else if (mode == "pitch")
    s.forcing.mode = ForcingMode::Pitch;
  else if (mode == "plunge")
    s.forcing.mode = ForcingMode::Plunge;
  else
    r.fail("forcing.mode", "'" + mode + "'; valid: none, pitch, plunge");
  if (s.forcing.mode != ForcingMode::None) {
    for (const char* key :
         {"initial.h", "initial.alpha", "initial.h_velocity", "initial.alpha_velocity"})
      if (in.number(key) != 0)
        r.fail(key, "must be 0 with forcing.mode = " + mode +
                        " (the forced motion sets the state at the release)");
    s.forcing.amplitude =
        r.number("forcing.amplitude") * (s.forcing.mode == ForcingMode::Pitch ? degree : 1.0);
    s.forcing.frequency =
        r.given("forcing.frequency") ? r.positive("forcing.frequency") : section.plungeFrequency();
    if (!(s.forcing.frequency > 0))
      r.fail("forcing.frequency", "is required when the section has no plunge stiffness");
    s.forcing.cycles = in.integer("forcing.cycles");
    if (s.forcing.cycles <= 0)
      r.fail("forcing.cycles", "must be positive");
  }

  readPrescribedSignal(r, s);

  s.csv = in.path("output.csv");
  s.printEvery = in.integer("output.print_every");
  if (s.printEvery < 0)
    r.fail("output.print_every", "must not be negative (0: no progress lines)");

  s.coupling = readCouplingKeys(in, sectionCouplingKeys);
  return s;
}

} // namespace tether::structure
