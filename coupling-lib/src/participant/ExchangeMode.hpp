#pragma once
// How a participant on its ranks takes part in the coupling — gather-scatter through the primary
// (GatherScatterMode) or every rank exchanging its own part (PointToPointMode). A mode runs
// initialize() and each advance() over the participant's rooms (meshes, data contexts, links,
// schemes) and answers the scheme-state queries as this rank knows them; ParticipantImpl picks
// one at initialize() and otherwise only sequences.
#include "coupling/TimeWindows.hpp"

namespace tether::impl {

class ParticipantImpl;

class ExchangeMode {
public:
  explicit ExchangeMode(ParticipantImpl& participant) : p_(participant) {}
  virtual ~ExchangeMode() = default;
  ExchangeMode(const ExchangeMode&) = delete;
  ExchangeMode& operator=(const ExchangeMode&) = delete;

  /// Connects, exchanges and places the meshes, sets up mappings and runs the schemes'
  /// initialize.
  virtual void initialize() = 0;
  /// One solver step of dt (already checked); at a window end the schemes run.
  virtual void advance(double dt) = 0;

  virtual const coupling::TimeWindows& windows() const = 0;
  virtual bool isTimeWindowComplete() const = 0;
  virtual bool requiresWritingCheckpoint() const = 0;
  virtual bool requiresReadingCheckpoint() const = 0;

protected:
  ParticipantImpl& p_;
};

} // namespace tether::impl
