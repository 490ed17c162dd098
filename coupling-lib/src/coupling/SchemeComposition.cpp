#include "coupling/SchemeComposition.hpp"

#include <tether/Error.hpp>

#include <algorithm>

namespace tether::coupling {

void SchemeComposition::add(CouplingScheme& scheme) {
  if (scheme.isImplicit()) {
    if (implicit_)
      throw Error("internal: two implicit coupling schemes in one participant");
    implicit_ = &scheme;
  }
  members_.push_back({&scheme});
}

bool SchemeComposition::sendsInitialData() const {
  return std::any_of(members_.begin(), members_.end(),
                     [](const Member& m) { return m.scheme->sendsInitialData(); });
}

void SchemeComposition::initialize() {
  for (Member& m : members_)
    m.scheme->initialize();
}

void SchemeComposition::clearStepFlags() {
  for (Member& m : members_)
    m.scheme->clearStepFlags();
}

void SchemeComposition::addStep(double dt) {
  for (Member& m : members_)
    m.scheme->addStep(dt);
}

void SchemeComposition::completeWindow() {
  if (implicit_) {
    implicit_->completeWindow();
    if (implicit_->requiresReadingCheckpoint()) {
      for (Member& m : members_)
        if (m.scheme != implicit_)
          m.scheme->holdWindow();
      return;
    }
  }
  for (Member& m : members_)
    if (m.scheme != implicit_)
      m.scheme->completeWindow();
}

bool SchemeComposition::isTimeWindowComplete() const {
  return std::all_of(members_.begin(), members_.end(),
                     [](const Member& m) { return m.scheme->isTimeWindowComplete(); });
}

} // namespace tether::coupling
