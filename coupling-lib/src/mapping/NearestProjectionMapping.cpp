#include "mapping/NearestProjectionMapping.hpp"

#include "mapping/ElementLocator.hpp"

#include <tether/Error.hpp>

namespace tether::mapping {

void NearestProjectionMapping::computeMapping(const mesh::Mesh& from, const mesh::Mesh& to) {
  if (from.dimensions() != to.dimensions())
    throw Error(label_ + ": mesh '" + from.name() + "' is " + std::to_string(from.dimensions()) +
                "D but mesh '" + to.name() + "' is " + std::to_string(to.dimensions()) + "D");
  const bool consistent = constraint() == config::MappingConstraint::Consistent;
  const mesh::Mesh& searched = consistent ? from : to;
  const mesh::Mesh& queried = consistent ? to : from;
  const ElementLocator locator(searched, label_);
  std::vector<int> rowStart{0}, columns;
  std::vector<double> weights;
  rowStart.reserve(queried.vertexCount() + 1);
  for (int q = 0; q < queried.vertexCount(); ++q) {
    locator.locate(queried.vertex(q).data()).appendTo(columns, weights);
    rowStart.push_back(static_cast<int>(columns.size()));
  }
  setWeights(std::move(rowStart), std::move(columns), std::move(weights), from.vertexCount(),
             to.vertexCount());
}

} // namespace tether::mapping
