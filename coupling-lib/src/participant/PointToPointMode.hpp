#pragma once
// Point-to-point exchange between the ranks that share vertices (m2n:mpi,
// m2n:mpi-multiple-ports, single-job MPMD): see PointToPointMode.cpp.
#include "participant/ExchangeMode.hpp"
#include "participant/ParticipantImpl.hpp"

#include <string>
#include <utility>
#include <vector>

namespace tether::impl {

class PointToPointMode final : public ExchangeMode {
public:
  using ExchangeMode::ExchangeMode;
  void initialize() override;
  void advance(double dt) override;

  // Every rank runs the schemes itself.
  const coupling::TimeWindows& windows() const override { return p_.schemes_.windows(); }
  bool isTimeWindowComplete() const override { return p_.schemes_.isTimeWindowComplete(); }
  bool requiresWritingCheckpoint() const override {
    return p_.schemes_.requiresWritingCheckpoint();
  }
  bool requiresReadingCheckpoint() const override {
    return p_.schemes_.requiresReadingCheckpoint();
  }

private:
  /// Runs f on every rank; the first failure reaches all ranks.
  template <class F> void onEveryRank(F&& f);
  /// (receiver, mesh) of one scheme's pair, in an order both participants derive.
  std::vector<std::pair<std::string, std::string>> exchangedMeshes(const SchemeLink& link) const;
  std::vector<double> receivedMeshNeeds(const MeshState& state) const;
  void partitionReceivedMesh(MeshState& state, const std::vector<int>& providerCounts,
                             m2n::Channel& provider);
  void adoptCommunicationMap(MeshState& state, const std::vector<int>& message,
                             m2n::Channel& receiver);
  /// All ranks must advance by the same dt (a reduction that watches the partner).
  void checkSameStep(double dt);
};

} // namespace tether::impl
