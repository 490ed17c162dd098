#pragma once
// The coupling adapter shared by the linear structural participants (FE plate, modal model):
// the only code of those programs that calls tether::Participant.
// It exchanges through the interface operators of dynamics/StructuralInterface.hpp.
#include <functional>
#include <string>

#include "coupling-keys/CouplingSettings.hpp"
#include "dynamics/StructuralInterface.hpp"
#include "dynamics/TimeIntegrator.hpp"

namespace tether::structure {

// Called after every completed time window with the time, the integrator and the load applied.
using WindowObserver = std::function<void(double time, const TimeIntegrator&, const Vector& load)>;

// A load of the structure's own (in system DOFs) added to the coupled one at time t — e.g. the
// thesis' impulse "dead force" at the wing tip that starts the AGARD response (§5.3).
using ExtraLoad = std::function<Vector(double time)>;

// Couples `integrator` (already initialized) until the coupling ends. The integrator's step must
// equal the coupling time-window size; implicit windows are repeated from a checkpoint.
void runCoupledStructure(TimeIntegrator& integrator, const StructuralInterface& interface,
                         const CouplingSettings& settings, const WindowObserver& observer,
                         const ExtraLoad& extraLoad = {});

} // namespace tether::structure
