#include "coupling/IterationLogs.hpp"

namespace tether::coupling {

IterationLogs::IterationLogs(const std::string& participant,
                             const std::vector<ConvergenceMeasure>* measures,
                             bool quasiNewtonColumns)
    : columns_(quasiNewtonColumns) {
  std::vector<std::string> names = {"TimeWindow", "TotalIterations", "Iterations", "Convergence"};
  if (columns_)
    names.insert(names.end(), {"QNColumns", "DeletedQNColumns", "DroppedQNColumns"});
  iterations_ = utils::TextTable("precice-" + participant + "-iterations.log", names);
  if (measures) {
    names = {"TimeWindow", "Iteration"};
    for (const ConvergenceMeasure& m : *measures)
      names.push_back(m.logHeader());
    convergence_ = utils::TextTable("precice-" + participant + "-convergence.log", names);
  }
}

void IterationLogs::iteration(int window, int iteration,
                              const std::vector<ConvergenceMeasure>& measures) {
  if (!convergence_.isOpen())
    return;
  convergence_.integer(window).integer(iteration);
  for (const ConvergenceMeasure& m : measures)
    convergence_.real(m.loggedResidual());
  convergence_.endRow();
}

void IterationLogs::windowCompleted(
    int window, int totalIterations, int iterations, bool converged,
    const std::optional<acceleration::Acceleration::Columns>& columns) {
  iterations_.integer(window).integer(totalIterations).integer(iterations).integer(converged);
  if (columns_) {
    const auto c = columns.value_or(acceleration::Acceleration::Columns{});
    iterations_.integer(c.used).integer(c.deleted).integer(c.dropped);
  }
  iterations_.endRow();
}

} // namespace tether::coupling
