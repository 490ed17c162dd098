#include "mapping/LinearCellInterpolationMapping.hpp"

#include "mapping/ElementLocator.hpp"
#include "mesh/VertexTree.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

namespace tether::mapping {

namespace {

// The cells of a mesh with a k-d tree over their centroids: a cell can contain a point only if
// its centroid lies within the largest cell radius of it.
class CellIndex {
public:
  explicit CellIndex(const mesh::Mesh& m)
      : mesh_(m), corners_(m.dimensions() + 1),
        cells_(m.dimensions() == 2 ? m.triangles() : m.tetrahedra()) {
    const int d = m.dimensions();
    const int count = static_cast<int>(cells_.size()) / corners_;
    if (count == 0)
      return;
    std::vector<double> centroids(static_cast<std::size_t>(count) * d, 0.0);
    for (int c = 0; c < count; ++c) {
      for (int j = 0; j < corners_; ++j)
        for (int k = 0; k < d; ++k)
          centroids[c * d + k] += corner(c, j)[k] / corners_;
      for (int j = 0; j < corners_; ++j) {
        double r2 = 0.0;
        for (int k = 0; k < d; ++k)
          r2 += std::pow(corner(c, j)[k] - centroids[c * d + k], 2);
        largestRadius_ = std::max(largestRadius_, std::sqrt(r2));
      }
    }
    centroids_ = std::make_unique<mesh::Mesh>("cell centroids of " + m.name(), d);
    centroids_->addVertices(centroids);
    tree_ = std::make_unique<mesh::VertexTree>(*centroids_);
  }

  bool empty() const { return tree_ == nullptr; }

  /// The cell holding p and p's barycentric coordinates in it; false if none holds it.
  bool locate(const double* p, int& cell, std::array<double, 4>& lambda) const {
    thread_local std::vector<int> candidates;
    tree_->within(p, largestRadius_ * (1.0 + 1e-12), candidates);
    std::sort(candidates.begin(), candidates.end()); // the same cell on a shared face, always
    for (int c : candidates)
      if (barycentric(c, p, lambda)) {
        cell = c;
        return true;
      }
    return false;
  }

  int vertex(int cell, int j) const {
    return cells_[static_cast<std::size_t>(cell) * corners_ + j];
  }
  int corners() const { return corners_; }

private:
  const double* corner(int cell, int j) const {
    return mesh_.coordinates().data() +
           static_cast<std::size_t>(vertex(cell, j)) * mesh_.dimensions();
  }

  // Solves p = x0 + sum_j lambda_j (x_j - x0) by Cramer's rule (2x2 or 3x3); true if p is in the
  // closed cell, to round-off relative to the cell's size.
  bool barycentric(int cell, const double* p, std::array<double, 4>& lambda) const {
    const int d = mesh_.dimensions();
    const double* x0 = corner(cell, 0);
    double a[3][3] = {}, b[3] = {};
    for (int k = 0; k < d; ++k) {
      for (int j = 1; j <= d; ++j)
        a[k][j - 1] = corner(cell, j)[k] - x0[k];
      b[k] = p[k] - x0[k];
    }
    if (d == 2) {
      a[2][2] = 1.0;
    }
    const auto det = [](const double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
             m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double volume = det(a);
    if (volume == 0.0)
      return false; // a degenerate cell holds nothing; its neighbours or the fallback do
    double sum = 0.0;
    for (int j = 0; j < d; ++j) {
      double m[3][3];
      std::copy(&a[0][0], &a[0][0] + 9, &m[0][0]);
      for (int k = 0; k < 3; ++k)
        m[k][j] = k < d ? b[k] : 0.0;
      lambda[j + 1] = det(m) / volume;
      sum += lambda[j + 1];
    }
    lambda[0] = 1.0 - sum;
    constexpr double roundOff = 1e-12;
    return std::all_of(lambda.begin(), lambda.begin() + d + 1,
                       [](double l) { return l >= -roundOff; });
  }

  const mesh::Mesh& mesh_;
  int corners_;
  const std::vector<int>& cells_;
  double largestRadius_ = 0.0;
  std::unique_ptr<mesh::Mesh> centroids_;
  std::unique_ptr<mesh::VertexTree> tree_;
};

} // namespace

void LinearCellInterpolationMapping::computeMapping(const mesh::Mesh& from, const mesh::Mesh& to) {
  if (from.dimensions() != to.dimensions())
    throw Error(label_ + ": mesh '" + from.name() + "' is " + std::to_string(from.dimensions()) +
                "D but mesh '" + to.name() + "' is " + std::to_string(to.dimensions()) + "D");
  const bool consistent = constraint() == config::MappingConstraint::Consistent;
  const mesh::Mesh& searched = consistent ? from : to;
  const mesh::Mesh& queried = consistent ? to : from;
  if (constraint() != config::MappingConstraint::Consistent &&
      constraint() != config::MappingConstraint::Conservative)
    throw Error(label_ + ": only consistent and conservative constraints are supported");
  const CellIndex cells(searched);
  std::unique_ptr<ElementLocator> fallback; // built at the first vertex outside every cell
  std::vector<int> rowStart{0}, columns;
  std::vector<double> weights;
  rowStart.reserve(queried.vertexCount() + 1);
  fallbackCount_ = 0;
  largestFallbackDistance_ = 0.0;
  std::array<double, 4> lambda{};
  for (int q = 0; q < queried.vertexCount(); ++q) {
    const double* p = queried.vertex(q).data();
    int cell = 0;
    if (!cells.empty() && cells.locate(p, cell, lambda)) {
      for (int j = 0; j < cells.corners(); ++j) {
        columns.push_back(cells.vertex(cell, j));
        weights.push_back(lambda[j]);
      }
    } else {
      ++fallbackCount_;
      if (!fallback)
        fallback = std::make_unique<ElementLocator>(searched, label_, true);
      const ElementLocator::Foot foot = fallback->locate(p);
      largestFallbackDistance_ = std::max(largestFallbackDistance_, foot.distance);
      foot.appendTo(columns, weights);
    }
    rowStart.push_back(static_cast<int>(columns.size()));
  }
  setWeights(std::move(rowStart), std::move(columns), std::move(weights), from.vertexCount(),
             to.vertexCount());
}

std::string LinearCellInterpolationMapping::report() const {
  if (fallbackCount_ == 0)
    return {};
  return label_ + ": " + std::to_string(fallbackCount_) +
         " vertices lie in no cell and took the nearest point of the mesh instead (largest "
         "distance " +
         std::to_string(largestFallbackDistance_) + ")";
}

} // namespace tether::mapping
