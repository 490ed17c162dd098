#pragma once
// Checks that need the whole configuration: names that must be defined, meshes a participant
// must use, the flow of data from write-data through mappings and exchanges to read-data, and
// coupling set-ups that would deadlock. Each problem is reported at the offending element.
#include "config/Diagnostics.hpp"

#include <string>
#include <vector>

namespace tether::config {

void checkSemantics(const Configuration& config, Diagnostics& diagnostics);

// ---- shared by SemanticChecks.cpp and CouplingChecks.cpp ----
struct CheckContext {
  const Configuration& config;
  Diagnostics& diagnostics;

  std::vector<std::string> dataNames() const;
  std::vector<std::string> meshNames() const;
  std::vector<std::string> participantNames() const;
  static bool provides(const ParticipantConfig& p, const std::string& mesh);
  static bool receives(const ParticipantConfig& p, const std::string& mesh);
  static bool uses(const ParticipantConfig& p, const std::string& mesh) {
    return provides(p, mesh) || receives(p, mesh);
  }
  static bool meshUsesData(const MeshConfig& mesh, const std::string& data);
  const ParticipantConfig* providerOf(const std::string& mesh) const;
  /// Meshes `p` provides or receives, for hints.
  static std::vector<std::string> meshesOf(const ParticipantConfig& p);
};

void checkDefinitions(CheckContext& context);     // data, meshes, participants, m2n
void checkCouplingSchemes(CheckContext& context); // schemes, exchanges, acceleration
void checkCompositions(CheckContext& context);    // participants in several schemes
void checkDataFlow(CheckContext& context);        // write -> map -> exchange -> map -> read

} // namespace tether::config
