#include "adapter.hpp"

#include "LinearStructureAdapter.hpp"
#include "modal/ModalExcitation.hpp"
#include "modal/ModalHistory.hpp"

namespace tether::structure {

void runModalCoupled(const ModalSetup& setup, std::ostream& log) {
  const SecondOrderSystem system = modalSystem(setup.modes);
  const bool forced = setup.excitation.enabled();
  std::unique_ptr<TimeIntegrator> integrator =
      forced ? std::make_unique<PrescribedModalMotion>(setup.excitation, setup.modes.modeCount(),
                                                       setup.dt)
             : makeTimeIntegrator(setup.integrator, system, setup.dt, setup.rhoInfinity);
  // The fluid's load at t = 0 is not known before the coupling starts; only the structure's own
  // load.* force (if any) acts then. It is added to the fluid's load at every step.
  integrator->initialize(setup.initialDisplacement, setup.initialVelocity,
                         standaloneModalLoad(setup, 0.0));

  const StructuralInterface interface {
    setup.modes.points, setup.modes.triangles, displacementOperator(setup.modes),
        rotationOperator(setup.modes)
  };

  ModalHistory history(setup, log);
  history.record(*integrator);
  std::unique_ptr<GeneralizedForceHistory> forces;
  if (forced)
    forces = std::make_unique<GeneralizedForceHistory>(setup);
  runCoupledStructure(
      *integrator, interface, setup.coupling,
      [&](double time, const TimeIntegrator& state, const Vector& load) {
        history.record(state);
        // the load read at the window's start answers the motion of the window's start
        // (serial-explicit, structure first)
        if (forces)
          forces->record(time - state.dt(), state.state().previousDisplacement, load);
      },
      [&](double time) { return standaloneModalLoad(setup, time); });
  log << "structure-modal: history in " << history.path() << '\n';
  if (forces)
    log << "structure-modal: prescribed motion; generalized forces in " << forces->path() << '\n';
}

} // namespace tether::structure
