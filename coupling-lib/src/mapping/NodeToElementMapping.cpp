#include "mapping/NodeToElementMapping.hpp"

#include "mapping/ElementLocator.hpp"

#include <tether/Error.hpp>

#include <algorithm>

namespace tether::mapping {

NodeToElementMapping::NodeToElementMapping(config::MappingConstraint constraint,
                                           std::string companion, std::string label)
    : Mapping(constraint), companion_(std::move(companion)), label_(std::move(label)) {}

void NodeToElementMapping::computeMapping(const mesh::Mesh& from, const mesh::Mesh& to) {
  if (from.dimensions() != to.dimensions())
    throw Error(label_ + ": meshes '" + from.name() + "' and '" + to.name() +
                "' have different dimensions");
  const bool consistent = constraint() == config::MappingConstraint::Consistent;
  const mesh::Mesh& structure = consistent ? from : to;
  const mesh::Mesh& fluid = consistent ? to : from;
  dimensions_ = structure.dimensions();
  structureNodes_ = structure.vertexCount();
  const ElementLocator locator(structure, label_, /*bareVertices=*/true);
  links_.assign(fluid.vertexCount(), Link{});
  for (int v = 0; v < fluid.vertexCount(); ++v) {
    const double* X = fluid.vertex(v).data();
    const ElementLocator::Foot foot = locator.locate(X);
    Link& link = links_[v];
    link.count = foot.count;
    link.nodes = foot.vertices;
    link.weights = foot.weights;
    for (int k = 0; k < dimensions_; ++k) {
      double x = 0.0; // the foot point
      for (int j = 0; j < foot.count; ++j)
        x += foot.weights[j] * structure.vertex(foot.vertices[j])[k];
      link.offset[k] = X[k] - x;
    }
  }
}

void NodeToElementMapping::map(std::span<const double>, std::span<double>, int) const {
  throw Error(label_ + ": node-to-element maps displacements together with rotations, and loads "
                       "together with moments, never a field alone");
}

void NodeToElementMapping::map(std::span<const double> in, std::span<double> out, int,
                               const Companion& companion) const {
  if (constraint() == config::MappingConstraint::Consistent)
    mapWithRotations(in, companion.in, out);
  else
    mapWithMoments(in, out, companion.out);
}

void NodeToElementMapping::mapWithRotations(std::span<const double> u,
                                            std::span<const double> theta,
                                            std::span<double> out) const {
  const int d = dimensions_, rc = rotationComponents();
  if (u.size() != static_cast<std::size_t>(structureNodes_) * d ||
      theta.size() != static_cast<std::size_t>(structureNodes_) * rc ||
      out.size() != links_.size() * d)
    throw Error("internal: node-to-element called with buffers of the wrong size");
  for (std::size_t p = 0; p < links_.size(); ++p) {
    const Link& l = links_[p];
    double ux[3] = {0, 0, 0}, th[3] = {0, 0, 0};
    for (int j = 0; j < l.count; ++j) {
      for (int k = 0; k < d; ++k)
        ux[k] += l.weights[j] * u[l.nodes[j] * d + k];
      for (int k = 0; k < rc; ++k)
        th[k] += l.weights[j] * theta[l.nodes[j] * rc + k];
    }
    const auto& r = l.offset;
    double* o = out.data() + p * d;
    if (d == 3) {
      // u - r x theta
      o[0] = ux[0] - (r[1] * th[2] - r[2] * th[1]);
      o[1] = ux[1] - (r[2] * th[0] - r[0] * th[2]);
      o[2] = ux[2] - (r[0] * th[1] - r[1] * th[0]);
    } else {
      o[0] = ux[0] - th[0] * r[1];
      o[1] = ux[1] + th[0] * r[0];
    }
  }
}

void NodeToElementMapping::mapWithMoments(std::span<const double> F, std::span<double> f,
                                          std::span<double> m) const {
  const int d = dimensions_, rc = rotationComponents();
  if (F.size() != links_.size() * d || f.size() != static_cast<std::size_t>(structureNodes_) * d ||
      m.size() != static_cast<std::size_t>(structureNodes_) * rc)
    throw Error("internal: node-to-element called with buffers of the wrong size");
  std::fill(f.begin(), f.end(), 0.0);
  std::fill(m.begin(), m.end(), 0.0);
  for (std::size_t p = 0; p < links_.size(); ++p) {
    const Link& l = links_[p];
    const double* g = F.data() + p * d;
    const auto& r = l.offset;
    double moment[3];
    if (d == 3) {
      moment[0] = r[1] * g[2] - r[2] * g[1];
      moment[1] = r[2] * g[0] - r[0] * g[2];
      moment[2] = r[0] * g[1] - r[1] * g[0];
    } else {
      moment[0] = r[0] * g[1] - r[1] * g[0];
    }
    for (int j = 0; j < l.count; ++j) {
      for (int k = 0; k < d; ++k)
        f[l.nodes[j] * d + k] += l.weights[j] * g[k];
      for (int k = 0; k < rc; ++k)
        m[l.nodes[j] * rc + k] += l.weights[j] * moment[k];
    }
  }
}

} // namespace tether::mapping
