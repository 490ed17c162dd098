#pragma once
// One exchanged field as the coupling scheme sees it: the waveform on the exchange mesh plus
// the iteration state that convergence measures and accelerations need.
#include "coupling/Waveform.hpp"

#include <string>
#include <vector>

namespace tether::coupling {

struct CouplingData {
  std::string data;
  std::string mesh;
  int components = 1;
  bool substeps = true; // send every sample of the window, not only its end
  bool initialize = false;
  Waveform* waveform = nullptr; // owned by the participant's field store
  /// False for a field this participant sends in several schemes, in all but the scheme that
  /// completes its window last: the waveform moves on once, after every scheme has sent it.
  bool movesWaveform = true;
  /// Window-end values that the solvers were given in the previous iteration (x_k); kept only
  /// when `tracked` (a measured or accelerated field of an implicit scheme's second participant).
  std::vector<double> previousIteration;
  bool tracked = false;
  /// Participant on several ranks with point-to-point exchange: per value, 1 if this rank
  /// owns its vertex, 0 if another rank does (overlap of a received mesh). Empty: all owned.
  std::vector<double> weights;

  std::string label() const { return data + "' on mesh '" + mesh; }
  int valueCount() const { return waveform->valueCount(); }
};

} // namespace tether::coupling
