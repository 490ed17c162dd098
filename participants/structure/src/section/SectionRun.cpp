#include "section/SectionRun.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace tether::structure {

int ForcedMotion::releaseStep(double dt) const {
  if (mode == ForcingMode::None || cycles <= 0)
    return 0;
  return static_cast<int>(std::lround(cycles * 2.0 * std::numbers::pi / frequency / dt));
}

Vector ForcedMotion::displacement(double t) const {
  Vector q = Vector::Zero(2);
  q[mode == ForcingMode::Plunge ? 0 : 1] = amplitude * std::sin(frequency * t);
  return q;
}

Vector ForcedMotion::velocity(double t) const {
  Vector v = Vector::Zero(2);
  v[mode == ForcingMode::Plunge ? 0 : 1] = amplitude * frequency * std::cos(frequency * t);
  return v;
}

Vector PrescribedSignal::displacement(double t) const {
  return shape.at(t, 2).cwiseProduct(amplitudes);
}

double PrescribedLoads::liftAt(double t) const {
  return lift + liftAmplitude * std::sin(frequency * t);
}

double PrescribedLoads::momentAt(double t) const {
  return moment + momentAmplitude * std::sin(frequency * t);
}

SectionRun::SectionRun(const TypicalSection& section, const IntegratorSettings& settings,
                       const ForcedMotion& forcing, const Vector& q0, const Vector& v0,
                       const PrescribedSignal& prescribed)
    : section_(section), forcing_(forcing), prescribed_(prescribed), dt_(settings.dt), q0_(q0),
      v0_(v0), integrator_(makeTimeIntegrator(settings.name, section.system(), settings.dt,
                                              settings.rhoInfinity)) {
  if (q0.size() != 2 || v0.size() != 2)
    throw std::invalid_argument("typical section: the initial conditions need 2 components");
  if (forcing.mode != ForcingMode::None && !(forcing.frequency > 0 && forcing.cycles > 0))
    throw std::invalid_argument("typical section: forced motion needs a positive frequency and "
                                "number of cycles");
  if (prescribed.enabled() && forcing.mode != ForcingMode::None)
    throw std::invalid_argument("typical section: a prescribed signal and a forced start exclude "
                                "each other");
  releaseStep_ = prescribed.enabled() ? std::numeric_limits<int>::max() : forcing.releaseStep(dt_);
}

void SectionRun::setForcedState() {
  if (prescribed_.enabled()) {
    // the velocity only reports the motion (the flow moves its mesh from the displacements)
    forcedDisplacement_ = prescribed_.displacement(time());
    forcedVelocity_ = (forcedDisplacement_ - prescribed_.displacement(time() - dt_)) / dt_;
    return;
  }
  forcedDisplacement_ = forcing_.displacement(time());
  forcedVelocity_ = forcing_.velocity(time());
}

void SectionRun::initialize(double lift, double moment) {
  step_ = 0;
  lift_ = lift;
  moment_ = moment;
  if (releaseStep_ == 0)
    integrator_->initialize(q0_, v0_, section_.load(lift, moment));
  else
    setForcedState();
}

void SectionRun::advance(double lift, double moment) {
  ++step_;
  lift_ = lift;
  moment_ = moment;
  if (step_ < releaseStep_) {
    setForcedState();
  } else if (step_ == releaseStep_) {
    // Release (thesis §4.4.3): the free response starts from the prescribed state now, with the
    // load acting now giving the initial acceleration.
    setForcedState();
    integrator_->initialize(forcedDisplacement_, forcedVelocity_, section_.load(lift, moment));
  } else {
    integrator_->advance(section_.load(lift, moment));
  }
}

const Vector& SectionRun::displacement() const {
  return step_ < releaseStep_ ? forcedDisplacement_ : integrator_->displacement();
}

const Vector& SectionRun::velocity() const {
  return step_ < releaseStep_ ? forcedVelocity_ : integrator_->velocity();
}

SectionRun::Checkpoint SectionRun::checkpoint() const {
  return Checkpoint{
      step_, lift_, moment_, forcedDisplacement_, forcedVelocity_, integrator_->state()};
}

void SectionRun::restore(const Checkpoint& saved) {
  step_ = saved.step;
  lift_ = saved.lift;
  moment_ = saved.moment;
  forcedDisplacement_ = saved.forcedDisplacement;
  forcedVelocity_ = saved.forcedVelocity;
  integrator_->restore(saved.integrator);
}

} // namespace tether::structure
