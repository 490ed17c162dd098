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
  members_.push_back(&scheme);
}

void SchemeComposition::initialize() {
  for (CouplingScheme* m : members_)
    m->initialize();
}

void SchemeComposition::clearStepFlags() {
  for (CouplingScheme* m : members_)
    m->clearStepFlags();
}

void SchemeComposition::addStep(double dt) {
  for (CouplingScheme* m : members_)
    m->addStep(dt);
}

void SchemeComposition::completeWindow() {
  if (implicit_) {
    implicit_->completeWindow();
    if (implicit_->requiresReadingCheckpoint()) {
      for (CouplingScheme* m : members_)
        if (m != implicit_)
          m->holdWindow();
      return;
    }
  }
  for (CouplingScheme* m : members_)
    if (m != implicit_)
      m->completeWindow();
}

bool SchemeComposition::isTimeWindowComplete() const {
  return std::all_of(members_.begin(), members_.end(),
                     [](const CouplingScheme* m) { return m->isTimeWindowComplete(); });
}

} // namespace tether::coupling
