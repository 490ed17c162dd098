#pragma once
// One data field on one mesh as this participant uses it: the values the solver wrote, the
// waveform that is exchanged or read, and the mappings that feed it. A written field pushes each
// step's values into its own waveform (when it is sent from its mesh) and through its write
// mappings straight into the sample slots of the fields on the partner's meshes; a read field
// pulls every sample of the received waveform through its read mapping into its own slots. A
// companion field (node-to-element's rotations in, moments out) travels with the mapped field
// through the mapping interface, never around it.
#include "config/Configuration.hpp"
#include "coupling/Waveform.hpp"
#include "mapping/Mapping.hpp"
#include "participant/OverlapExchange.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace tether::impl {

struct DataContext;

/// One mapping as one field uses it: from `source` to `target` on the other mesh, with the
/// companion fields it reads (rotations, on the source's mesh) or produces (moments, on the
/// target's mesh).
struct MappedField {
  const mapping::Mapping* mapping = nullptr; // nullptr: this rank holds no vertex of one side
  const DataContext* source = nullptr;
  DataContext* target = nullptr;
  const DataContext* rotations = nullptr;
  DataContext* moments = nullptr;
  bool conservative = false; // partial sums on a shared vertex are added, not overwritten
  // Read mappings: the source samples (Waveform::id) last mapped into the target's start and end,
  // so a start that is the previous window's end (or this window's, repeated) is not mapped again.
  std::uint64_t startFrom = 0, lastFrom = 0;
};

struct DataContext {
  const config::DataConfig* config = nullptr;
  int components = 1;
  std::vector<double> written; // what writeData() stored (write-data fields)
  coupling::Waveform waveform; // exchanged, mapped or read samples of the current window
  bool isWritten = false;
  bool isRead = false;
  bool isSent = false; // exchanged from this participant on this mesh
  /// Point-to-point on several ranks, fields on a received mesh: makes the copies of the
  /// vertices several ranks keep equal (nullptr: nothing to reconcile).
  OverlapExchange* overlap = nullptr;
  std::vector<MappedField> writeMappings; // written fields: into the partner's meshes
  std::vector<MappedField> readMappings;  // read fields: from the received meshes

  /// The written values as the sample at window time s (nullopt: the window-start value,
  /// initial data), into the own waveform if it is sent and through every write mapping.
  void pushWritten(std::optional<double> s);
  /// The read waveform mapped anew from its sources' samples.
  void pullRead();

private:
  std::vector<double> rotationScratch_; // a source's rotations at one sample's instant
};

} // namespace tether::impl
