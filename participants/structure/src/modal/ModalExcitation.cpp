#include "modal/ModalExcitation.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace tether::structure {
namespace {

constexpr double pi = 3.14159265358979323846;

// Knot k of mode `number`'s noise, uniform in [-1, 1]. mt19937's output is fixed by the C++
// standard (unlike the distributions), so a case gives the same signal on every platform.
double knot(unsigned seed, int number, long k) {
  std::mt19937 generator(seed + static_cast<unsigned>(number));
  generator.discard(static_cast<unsigned long long>(k));
  return 2.0 * (static_cast<double>(generator()) / 4294967295.0) - 1.0;
}

// 0 at 0, 1 at 1, zero slope at both ends.
double smoothStep(double s) {
  return 0.5 * (1.0 - std::cos(pi * s));
}

} // namespace

ExcitationSignal excitationSignal(const std::string& name) {
  if (name == "none")
    return ExcitationSignal::none;
  if (name == "pulse")
    return ExcitationSignal::pulse;
  if (name == "noise")
    return ExcitationSignal::noise;
  throw std::invalid_argument("'" + name + "'; valid: none, pulse, noise");
}

Vector ModalExcitation::at(double time, int count) const {
  Vector q = Vector::Zero(count);
  const double s = (time - start) / width;
  if (signal == ExcitationSignal::none || s <= 0)
    return q;
  for (int j : modes) {
    if (signal == ExcitationSignal::pulse) {
      // a "1 - cos" pulse of the displacement: smooth, and back at rest after `width`
      q(j) = s < 1 ? amplitude * 0.5 * (1.0 - std::cos(2.0 * pi * s)) : 0.0;
    } else {
      // knots every `width` seconds (band-limited to about 1/(2 width)), the first at zero so the
      // motion starts from rest; cosine interpolation keeps the velocity continuous
      const long k = static_cast<long>(std::floor(s));
      const double a = k == 0 ? 0.0 : knot(seed, modeNumbers[static_cast<std::size_t>(j)], k);
      const double b = knot(seed, modeNumbers[static_cast<std::size_t>(j)], k + 1);
      q(j) = amplitude * (a + (b - a) * smoothStep(s - static_cast<double>(k)));
    }
  }
  return q;
}

PrescribedModalMotion::PrescribedModalMotion(ModalExcitation excitation, int modes, double dt)
    : TimeIntegrator(dt), excitation_(std::move(excitation)), modes_(modes) {}

void PrescribedModalMotion::initialize(const Vector&, const Vector&, const Vector& load0) {
  state_ = IntegratorState{};
  state_.displacement = excitation_.at(0.0, modes_);
  state_.previousDisplacement = state_.displacement;
  state_.velocity = state_.acceleration = Vector::Zero(modes_);
  state_.load = state_.previousLoad = load0;
}

void PrescribedModalMotion::advance(const Vector& loadNext) {
  state_.previousDisplacement = state_.displacement;
  state_.previousLoad = loadNext; // the flow's answer to the displacement just left
  ++state_.step;
  const Vector next = excitation_.at(time(), modes_);
  state_.velocity = (next - state_.displacement) / dt_;
  state_.displacement = next;
  state_.load = loadNext;
}

} // namespace tether::structure
