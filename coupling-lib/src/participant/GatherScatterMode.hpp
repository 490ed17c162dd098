#pragma once
// Gather-scatter through the primary (m2n:sockets, enforce-gather-scatter, in-process, or one
// rank): see GatherScatterMode.cpp.
#include "participant/ExchangeMode.hpp"
#include "participant/ParticipantImpl.hpp"

#include <optional>

namespace tether::impl {

class GatherScatterMode final : public ExchangeMode {
public:
  using ExchangeMode::ExchangeMode;
  void initialize() override;
  void advance(double dt) override;

  const coupling::TimeWindows& windows() const override {
    return replica_ ? replica_->windows : p_.schemes_.windows();
  }
  bool isTimeWindowComplete() const override {
    return replica_ ? replica_->windowComplete : p_.schemes_.isTimeWindowComplete();
  }
  bool requiresWritingCheckpoint() const override {
    return replica_ ? replica_->writeCheckpoint : p_.schemes_.requiresWritingCheckpoint();
  }
  bool requiresReadingCheckpoint() const override {
    return replica_ ? replica_->readCheckpoint : p_.schemes_.requiresReadingCheckpoint();
  }

private:
  void gatherProvidedMeshes();
  void distributeReceivedMeshes();
  void gatherWrittenData(double dt);
  /// All ranks must advance by the same dt (checked on the primary, shared with all).
  void checkSameStep(double dt);
  void shareStatusAndReadData();

  std::optional<SchemeStatus> replica_; // non-primary ranks: the primary's last status
};

} // namespace tether::impl
