#include "mapping/InfinitePlateSplineMapping.hpp"
#include "mapping/LinearCellInterpolationMapping.hpp"
#include "mapping/Mapping.hpp"
#include "mapping/NearestNeighborMapping.hpp"
#include "mapping/NearestProjectionMapping.hpp"
#include "mapping/NodeToElementMapping.hpp"
#include "mapping/RbfIterativeMapping.hpp"
#include "mapping/RbfMapping.hpp"
#include "mapping/RbfPumMapping.hpp"
#include "mapping/VirtualSurfaceMapping.hpp"

#include <tether/Error.hpp>

namespace tether::mapping {

std::unique_ptr<Mapping> createMapping(const config::MappingConfig& config) {
  if (config.method == "nearest-neighbor") {
    if (config.constraint != config::MappingConstraint::Consistent &&
        config.constraint != config::MappingConstraint::Conservative)
      throw NotSupportedError("a scaled-consistent nearest-neighbor mapping (" + config.where.file +
                              ":" + std::to_string(config.where.line) + ")");
    return std::make_unique<NearestNeighborMapping>(config.constraint);
  }
  const std::string label = "mapping:" + config.method + " from '" + config.from + "' to '" +
                            config.to + "' (" + config.where.file + ":" +
                            std::to_string(config.where.line) + ")";
  if (config.method == "nearest-projection")
    return std::make_unique<NearestProjectionMapping>(config.constraint, label);
  if (config.method == "linear-cell-interpolation")
    return std::make_unique<LinearCellInterpolationMapping>(config.constraint, label);
  if (config.method == "rbf-global-direct")
    return std::make_unique<RbfMapping>(
        config.constraint, BasisFunction(config.basis, label), config.polynomial,
        std::vector<bool>(config.deadAxes, config.deadAxes + 3), label);
  if (config.method == "node-to-element")
    return std::make_unique<NodeToElementMapping>(
        config.constraint,
        config.constraint == config::MappingConstraint::Consistent ? config.rotationData
                                                                   : config.momentData,
        label);
  if (config.method == "rbf-global-iterative")
    return std::make_unique<RbfIterativeMapping>(
        config.constraint, BasisFunction(config.basis, label), config.polynomial,
        std::vector<bool>(config.deadAxes, config.deadAxes + 3), config.solverRtol, label);
  if (config.method == "rbf-pum-direct")
    return std::make_unique<RbfPumMapping>(
        config.constraint, config.basis, config.polynomial,
        std::vector<bool>(config.deadAxes, config.deadAxes + 3),
        PumSettings{config.verticesPerCluster, config.relativeOverlap, config.projectToInput},
        label);
  if (config.method == "virtual-surface")
    return std::make_unique<VirtualSurfaceMapping>(config.constraint, config.normal, config.cells,
                                                   config.smoothing, label);
  if (config.method == "infinite-plate-spline")
    return std::make_unique<InfinitePlateSplineMapping>(config.constraint, config.normal, label);
  throw NotSupportedError("mapping '" + config.method + "' (" + config.where.file + ":" +
                          std::to_string(config.where.line) + ")");
}

} // namespace tether::mapping
