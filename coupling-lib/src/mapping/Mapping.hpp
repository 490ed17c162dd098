#pragma once
// Maps vertex data from one mesh to another. computeMapping() runs once after both meshes are
// known; map() runs per exchanged sample and must not allocate.
//  - consistent: values are reproduced (a constant field stays constant) — for displacements;
//  - conservative: sums are preserved (total force stays equal) — for loads.
#include "config/Configuration.hpp"
#include "mesh/Mesh.hpp"

#include <memory>
#include <span>
#include <string>

namespace tether::mapping {

class Mapping {
public:
  explicit Mapping(config::MappingConstraint constraint) : constraint_(constraint) {}
  virtual ~Mapping() = default;

  config::MappingConstraint constraint() const { return constraint_; }

  virtual void computeMapping(const mesh::Mesh& from, const mesh::Mesh& to) = 0;
  /// What the participant should log after computeMapping (e.g. vertices that took a
  /// fallback); empty when there is nothing to say.
  virtual std::string report() const { return {}; }
  /// `in` has from.vertexCount()*components values, `out` to.vertexCount()*components.
  virtual void map(std::span<const double> in, std::span<double> out, int components) const = 0;

  // Mappings that carry a companion field besides the mapped one (node-to-element's rotations
  // and moments). companionData() names it: the rotations of the input mesh (consistent) or the
  // moments the mapping produces on the output mesh (conservative); empty for other mappings.
  virtual const std::string& companionData() const {
    static const std::string none;
    return none;
  }
  /// The companion's values for one sample: `in` (consistent) or `out` (conservative).
  struct Companion {
    std::span<const double> in;
    std::span<double> out;
  };
  /// Maps one sample together with its companion; mappings without one ignore it.
  virtual void map(std::span<const double> in, std::span<double> out, int components,
                   const Companion& companion) const {
    (void)companion;
    map(in, out, components);
  }

private:
  config::MappingConstraint constraint_;
};

std::unique_ptr<Mapping> createMapping(const config::MappingConfig& config);

} // namespace tether::mapping
