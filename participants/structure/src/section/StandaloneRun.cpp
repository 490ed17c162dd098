#include "section/StandaloneRun.hpp"

#include "section/SectionOutput.hpp"

namespace tether::structure {

SectionRun makeSectionRun(const SectionSetup& setup) {
  return SectionRun(TypicalSection(setup.properties), setup.integrator, setup.forcing,
                    setup.initialDisplacement, setup.initialVelocity, setup.prescribed);
}

void runStandalone(const SectionSetup& setup, std::ostream& log) {
  SectionRun run = makeSectionRun(setup);
  printSummary(log, run);
  SectionCsv csv(setup.csv);
  run.initialize(setup.loads.liftAt(0.0), setup.loads.momentAt(0.0));
  csv.write(run);
  for (int n = 1; n <= setup.steps; ++n) {
    const double t = n * run.dt();
    run.advance(setup.loads.liftAt(t), setup.loads.momentAt(t));
    csv.write(run);
    if (setup.printEvery > 0 && (n % setup.printEvery == 0 || n == setup.steps))
      printProgress(log, run, setup.steps);
  }
  log << "wrote " << setup.csv << '\n';
}

} // namespace tether::structure
