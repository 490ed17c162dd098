#include "modal/ModalInput.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "InputFile.hpp"
#include "modal/ModeTableCsv.hpp"
#include "modal/YatesModeTable.hpp"

namespace tether::structure {
using participant::InputFile;

const std::map<std::string, std::string>& modalInputKeys() {
  static const std::map<std::string, std::string> keys = [] {
    std::map<std::string, std::string> k = {
        {"modes.file", ""},
        {"modes.format", "yates"},       // yates or csv
        {"modes.select", "-"},           // e.g. "1 2 3 4" or "1-4"; yates: 1-4, csv: all
        {"modes.frequencies", "-"},      // Hz, one per selected mode
        {"modes.generalized_mass", "-"}, // kg, yates only: one value or one per mode
        {"modes.damping", "-"},          // zeta: one value or one per mode
        {"time.step", ""},               // s
        {"time.steps", "1000"},          // standalone
        {"integrator", "newmark3"},      // newmark3 or generalized-alpha
        {"integrator.rho_infinity", "0.8"},
        {"initial.displacement", "-"}, // modal coordinates, one per mode
        {"initial.velocity", "-"},     // 1/s, one per mode
        {"load.type", "none"},         // none, impulse or constant (standalone)
        {"load.position", "-"},        // m: the force acts at the nearest point
        {"load.force", "-"},           // N, global components
        {"load.duration", "-"},        // s, impulse
        {"output.directory", "output/modal"},
        {"output.monitor", "-"}, // m: the point whose displacement is written
        {"output.every", "1"},
        {"output.print_every", "100"},
        {"forced.signal", "none"}, // none, pulse or noise: prescribed motion (coupled)
        {"forced.modes", "-"},     // mode numbers that move; pulse: one, noise: default all
        {"forced.amplitude", "-"}, // modal coordinate
        {"forced.width", "-"},     // s: pulse length or noise knot spacing
        {"forced.start", "0"},     // s
        {"forced.seed", "1"},      // noise
    };
    addCouplingKeys(k, modalCouplingKeys);
    return k;
  }();
  return keys;
}

namespace {

class Reader {
public:
  explicit Reader(const std::string& path) : in_(path, modalInputKeys()) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    in_.fail(key, problem);
  }
  bool given(const std::string& key) const { return in_.text(key) != "-"; }
  const InputFile& file() const { return in_; }

  double positive(const std::string& key) const {
    const double x = in_.number(key);
    if (!(x > 0))
      fail(key, "must be positive, not " + in_.text(key));
    return x;
  }
  int count(const std::string& key, int minimum) const {
    const int n = in_.integer(key);
    if (n < minimum)
      fail(key, "must be at least " + std::to_string(minimum));
    return n;
  }
  // Numbers separated by blanks or commas.
  std::vector<double> numbers(const std::string& key) const {
    std::string text = in_.text(key);
    for (char& c : text)
      if (c == ',')
        c = ' ';
    std::istringstream words(text);
    std::vector<double> values;
    for (std::string word; words >> word;) {
      std::size_t used = 0;
      try {
        values.push_back(std::stod(word, &used));
      } catch (...) {
        used = 0;
      }
      if (used != word.size())
        fail(key, "'" + word + "' is not a number");
    }
    return values;
  }
  // One value per mode, or one value for all of them.
  std::vector<double> perMode(const std::string& key, std::size_t modes, bool allowOne) const {
    std::vector<double> values = numbers(key);
    if (allowOne && values.size() == 1)
      values.assign(modes, values.front());
    if (values.size() != modes)
      fail(key, "needs " + std::string(allowOne ? "one value or " : "") + std::to_string(modes) +
                    " values (one per selected mode), got " + std::to_string(values.size()));
    return values;
  }
  // Mode numbers "1 2 4", "1,2,4" or ranges "1-4".
  std::vector<int> modeNumbers(const std::string& key) const {
    std::string text = in_.text(key);
    for (char& c : text)
      if (c == ',')
        c = ' ';
    std::istringstream words(text);
    std::vector<int> numbers;
    for (std::string word; words >> word;) {
      const auto dash = word.find('-');
      int first = 0, last = 0;
      std::size_t usedFirst = 0, usedLast = 0;
      try {
        first = std::stoi(word.substr(0, dash), &usedFirst);
        last = dash == std::string::npos ? first : std::stoi(word.substr(dash + 1), &usedLast);
      } catch (...) {
        fail(key, "'" + word + "' is not a mode number or range like 1-4");
      }
      const bool whole = usedFirst == word.substr(0, dash).size() &&
                         (dash == std::string::npos || usedLast == word.size() - dash - 1);
      if (!whole || first < 1 || last < first)
        fail(key, "'" + word + "' is not a mode number or range like 1-4");
      for (int n = first; n <= last; ++n)
        numbers.push_back(n);
    }
    if (numbers.empty())
      fail(key, "selects no modes");
    return numbers;
  }
  Eigen::Vector3d point(const std::string& key) const {
    const auto v = in_.vector3(key);
    return {v[0], v[1], v[2]};
  }

private:
  InputFile in_;
};

// Reads the mode file and keeps the selected modes with the frequencies, masses and damping of
// the input file applied.
void readModes(const Reader& r, ModalSetup& s) {
  const InputFile& in = r.file();
  const std::string format = in.text("modes.format");
  const std::string file = in.path("modes.file");
  if (format == "yates") {
    s.modeNumbers =
        r.given("modes.select") ? r.modeNumbers("modes.select") : std::vector<int>{1, 2, 3, 4};
    YatesOptions options;
    options.modes = s.modeNumbers;
    if (r.given("modes.frequencies")) {
      const auto f = r.perMode("modes.frequencies", s.modeNumbers.size(), false);
      for (std::size_t i = 0; i < f.size(); ++i) {
        const auto number = static_cast<std::size_t>(s.modeNumbers[i]);
        if (options.frequencies.size() < number)
          options.frequencies.resize(number, 0.0);
        options.frequencies[number - 1] = f[i];
      }
    }
    try {
      s.modes = readYatesModeTable(file, options);
    } catch (const std::runtime_error& e) {
      r.fail("modes.file", e.what());
    }
    if (r.given("modes.generalized_mass")) {
      const auto m = r.perMode("modes.generalized_mass", s.modeNumbers.size(), true);
      for (std::size_t i = 0; i < m.size(); ++i)
        s.modes.modes[i].generalizedMass = m[i];
    }
  } else if (format == "csv") {
    if (r.given("modes.generalized_mass"))
      r.fail("modes.generalized_mass",
             "does not apply to modes.format = csv (the file gives the masses)");
    ModeSet all;
    try {
      all = readModeTableCsv(file);
    } catch (const std::runtime_error& e) {
      r.fail("modes.file", e.what());
    }
    if (r.given("modes.select")) {
      s.modeNumbers = r.modeNumbers("modes.select");
    } else {
      for (int i = 1; i <= all.modeCount(); ++i)
        s.modeNumbers.push_back(i);
    }
    std::vector<int> indices;
    for (int n : s.modeNumbers) {
      if (n > all.modeCount())
        r.fail("modes.select", "mode " + std::to_string(n) + " selected, the file has " +
                                   std::to_string(all.modeCount()));
      indices.push_back(n - 1);
    }
    s.modes = selectModes(all, indices);
    if (r.given("modes.frequencies")) {
      const auto f = r.perMode("modes.frequencies", s.modeNumbers.size(), false);
      for (std::size_t i = 0; i < f.size(); ++i)
        s.modes.modes[i].frequency = f[i];
    }
  } else {
    r.fail("modes.format", "'" + format + "'; valid: yates, csv");
  }
  if (r.given("modes.damping")) {
    const auto zeta = r.perMode("modes.damping", s.modeNumbers.size(), true);
    for (std::size_t i = 0; i < zeta.size(); ++i) {
      if (!(zeta[i] >= 0))
        r.fail("modes.damping", "must not be negative");
      s.modes.modes[i].dampingRatio = zeta[i];
    }
  }
  for (std::size_t i = 0; i < s.modeNumbers.size(); ++i)
    if (!(s.modes.modes[i].frequency > 0))
      r.fail(r.given("modes.frequencies") ? "modes.frequencies" : "modes.select",
             "mode " + std::to_string(s.modeNumbers[i]) + " needs a positive frequency");
  s.modes.validate();
}

void readLoad(const Reader& r, ModalSetup& s) {
  const std::string kind = r.file().text("load.type");
  if (kind == "none") {
    for (const char* key : {"load.position", "load.force", "load.duration"})
      if (r.given(key))
        r.fail(key, "does not apply with load.type = none");
    return;
  }
  if (kind == "impulse")
    s.load.kind = ModalLoadKind::impulse;
  else if (kind == "constant")
    s.load.kind = ModalLoadKind::constant;
  else
    r.fail("load.type", "'" + kind + "'; valid: none, impulse, constant");
  for (const char* key : {"load.position", "load.force"})
    if (!r.given(key))
      r.fail(key, "is required with load.type = " + kind);
  s.load.point = nearestPoint(s.modes, r.point("load.position"));
  s.load.force = r.point("load.force");
  if (s.load.kind == ModalLoadKind::impulse) {
    if (!r.given("load.duration"))
      r.fail("load.duration", "is required with load.type = impulse");
    s.load.duration = r.positive("load.duration");
  } else if (r.given("load.duration")) {
    r.fail("load.duration", "applies to load.type = impulse only");
  }
}

void readExcitation(const Reader& r, ModalSetup& s) {
  const InputFile& in = r.file();
  ModalExcitation& e = s.excitation;
  try {
    e.signal = excitationSignal(in.text("forced.signal"));
  } catch (const std::invalid_argument& error) {
    r.fail("forced.signal", error.what());
  }
  if (!e.enabled()) {
    for (const char* key : {"forced.modes", "forced.amplitude", "forced.width"})
      if (r.given(key))
        r.fail(key, "does not apply with forced.signal = none");
    return;
  }
  if (!s.coupling.enabled())
    r.fail("forced.signal", "prescribed motion needs a flow to answer it: give coupling.config");
  if (s.load.kind != ModalLoadKind::none)
    r.fail("load.type", "does not apply to prescribed motion (forced.signal): the motion is given");
  for (const char* key : {"forced.amplitude", "forced.width"})
    if (!r.given(key))
      r.fail(key, "is required with forced.signal = " + in.text("forced.signal"));
  e.amplitude = r.positive("forced.amplitude");
  e.width = r.positive("forced.width");
  e.start = in.number("forced.start");
  if (!(e.start >= 0))
    r.fail("forced.start", "must not be negative");
  e.seed = static_cast<unsigned>(r.count("forced.seed", 0));
  e.modeNumbers = s.modeNumbers;
  const std::vector<int> moving =
      r.given("forced.modes") ? r.modeNumbers("forced.modes") : s.modeNumbers;
  for (int number : moving) {
    const auto found = std::find(s.modeNumbers.begin(), s.modeNumbers.end(), number);
    if (found == s.modeNumbers.end())
      r.fail("forced.modes", "mode " + std::to_string(number) + " is not among modes.select");
    e.modes.push_back(static_cast<int>(found - s.modeNumbers.begin()));
  }
  if (e.signal == ExcitationSignal::pulse && e.modes.size() != 1)
    r.fail("forced.modes", "a pulse moves one mode (one run per mode); forced.signal = noise "
                           "moves several at once");
}

} // namespace

ModalSetup readModalInput(const std::string& path) {
  const Reader r(path);
  const InputFile& in = r.file();
  ModalSetup s;
  readModes(r, s);
  const std::size_t modes = s.modeNumbers.size();

  s.integrator = in.text("integrator");
  if (s.integrator != "newmark3" && s.integrator != "generalized-alpha")
    r.fail("integrator", "'" + s.integrator + "'; valid: newmark3, generalized-alpha");
  s.rhoInfinity = in.number("integrator.rho_infinity");
  if (!(s.rhoInfinity >= 0 && s.rhoInfinity <= 1))
    r.fail("integrator.rho_infinity", "must lie in [0, 1]");
  s.dt = r.positive("time.step");
  s.steps = r.count("time.steps", 0);

  s.initialDisplacement = Vector::Zero(static_cast<Eigen::Index>(modes));
  s.initialVelocity = Vector::Zero(static_cast<Eigen::Index>(modes));
  if (r.given("initial.displacement"))
    s.initialDisplacement = Eigen::Map<const Vector>(
        r.perMode("initial.displacement", modes, false).data(), static_cast<Eigen::Index>(modes));
  if (r.given("initial.velocity"))
    s.initialVelocity = Eigen::Map<const Vector>(r.perMode("initial.velocity", modes, false).data(),
                                                 static_cast<Eigen::Index>(modes));
  readLoad(r, s);

  s.outputDirectory = in.path("output.directory");
  s.outputEvery = r.count("output.every", 1);
  s.printEvery = r.count("output.print_every", 0);
  if (r.given("output.monitor")) {
    s.monitorPoint = nearestPoint(s.modes, r.point("output.monitor"));
  } else if (s.load.kind != ModalLoadKind::none) {
    s.monitorPoint = s.load.point;
  } else { // the point that moves most in the first selected mode (a wing tip for a cantilever)
    const Vector& shape = s.modes.modes.front().displacement;
    for (int p = 1; p < s.modes.pointCount(); ++p)
      if (shape.segment<3>(3 * p).norm() > shape.segment<3>(3 * s.monitorPoint).norm())
        s.monitorPoint = p;
  }

  // Coupled, the load.* force is added to the fluid's (the thesis' impulse start, §5.3).
  s.coupling = readCouplingKeys(in, modalCouplingKeys);
  readExcitation(r, s);
  return s;
}

Vector standaloneModalLoad(const ModalSetup& s, double time) {
  Vector load = Vector::Zero(s.modes.modeCount());
  const bool acting = s.load.kind == ModalLoadKind::constant ||
                      (s.load.kind == ModalLoadKind::impulse &&
                       time < s.load.duration - 1e-6 * s.dt); // robust to t = n dt round-off
  if (!acting)
    return load;
  // Virtual work of the point force: P_i = phi_i(point) . F.
  for (int i = 0; i < s.modes.modeCount(); ++i)
    load(i) = s.modes.modes[i].displacement.segment<3>(3 * s.load.point).dot(s.load.force);
  return load;
}

} // namespace tether::structure
