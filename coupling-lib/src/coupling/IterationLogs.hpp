#pragma once
// The two tables preCICE writes for an implicit coupling scheme, with its file names, columns and
// number formats (so users' scripts that read them keep working):
//   precice-<participant>-iterations.log   every participant, one row per time window:
//     TimeWindow TotalIterations Iterations Convergence [QNColumns DeletedQNColumns
//     DroppedQNColumns]
//   precice-<participant>-convergence.log  the measuring participant, one row per iteration:
//     TimeWindow Iteration Res<measure>(<mesh>:<data>)...
// The column entries appear where preCICE writes them: on the participant that accelerates with
// a quasi-Newton method. Convergence is 1 unless the window stopped at max-iterations (preCICE's
// rule: iterations >= min-iterations and, with a limit, iterations < max-iterations). The layout
// is preCICE's (utils::TextTable).
#include "acceleration/Acceleration.hpp"
#include "coupling/ConvergenceMeasure.hpp"
#include "utils/TextTable.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tether::coupling {

class IterationLogs {
public:
  /// Opens the files in the working directory; `measures` non-null for the measuring participant.
  IterationLogs(const std::string& participant, const std::vector<ConvergenceMeasure>* measures,
                bool quasiNewtonColumns);

  /// One measured iteration (the measuring participant).
  void iteration(int window, int iteration, const std::vector<ConvergenceMeasure>& measures);
  /// A completed window.
  void windowCompleted(int window, int totalIterations, int iterations, bool converged,
                       const std::optional<acceleration::Acceleration::Columns>& columns);

private:
  utils::TextTable iterations_, convergence_;
  bool columns_;
};

} // namespace tether::coupling
