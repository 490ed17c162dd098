#pragma once
// The FE plate program's coupling entry point (adapter.cpp: the only file of this program that
// reaches the coupling library).
#include <functional>

#include "InputFile.hpp"
#include "dynamics/StructuralInterface.hpp"
#include "dynamics/TimeIntegrator.hpp"
#include "plate/PlateInput.hpp"

namespace tether::structure {

// Reads the coupling.* keys of `input` and couples until the coupling ends; `onWindow` is
// called after each completed time window; `extraLoad(t)` (system DOFs) is added to the
// coupled load — the load.* keys, e.g. an impulse to start the response.
void couplePlate(const participant::InputFile& input, TimeIntegrator& integrator,
                 const StructuralInterface& interface,
                 const std::function<void(double, const TimeIntegrator&, const Vector&)>& onWindow,
                 const std::function<Vector(double)>& extraLoad);

} // namespace tether::structure
