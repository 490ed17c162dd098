#include "adapter.hpp"

#include "LinearStructureAdapter.hpp"

namespace tether::structure {

void couplePlate(const participant::InputFile& input, TimeIntegrator& integrator,
                 const StructuralInterface& interface,
                 const std::function<void(double, const TimeIntegrator&, const Vector&)>& onWindow,
                 const std::function<Vector(double)>& extraLoad) {
  runCoupledStructure(integrator, interface, readCouplingKeys(input, plateCouplingKeys), onWindow,
                      extraLoad);
}

} // namespace tether::structure
