#pragma once
// The coupling schemes of one participant acting as one (preCICE's compositional coupling): any
// number of explicit schemes and at most one implicit scheme, all with the same time windows
// (config/CompositionChecks). At a window end the implicit scheme runs first; while it repeats
// the window, the explicit schemes hold it (their samples of the repeated window are dropped);
// once it has moved on, the explicit schemes exchange, in configuration order. Partners of a
// participant are served one after another, which is free of circular waits because the schemes
// form a forest (no cycles, checked).
#include "coupling/CouplingScheme.hpp"

#include <vector>

namespace tether::coupling {

class SchemeComposition {
public:
  /// Adds a scheme (configuration order), its channels set; it outlives the composition's use.
  void add(CouplingScheme& scheme);

  /// Each scheme's initialize, in configuration order.
  void initialize();
  void clearStepFlags();
  void addStep(double dt);
  bool windowEndReached() const { return lead().windowEndReached(); }
  void completeWindow();

  /// The implicit scheme's windows (the one that repeats), else the first scheme's.
  const TimeWindows& windows() const { return lead().windows(); }
  int iteration() const { return lead().iteration(); }
  bool isTimeWindowComplete() const;
  bool requiresWritingCheckpoint() const {
    return implicit_ && implicit_->requiresWritingCheckpoint();
  }
  bool requiresReadingCheckpoint() const {
    return implicit_ && implicit_->requiresReadingCheckpoint();
  }

private:
  const CouplingScheme& lead() const { return implicit_ ? *implicit_ : *members_.front(); }

  std::vector<CouplingScheme*> members_;
  CouplingScheme* implicit_ = nullptr;
};

} // namespace tether::coupling
