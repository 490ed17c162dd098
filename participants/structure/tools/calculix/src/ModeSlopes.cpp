#include "ModeSlopes.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <array>
#include <stdexcept>

namespace tether::calculix {

namespace {

// Natural coordinates of the S8R nodes: corners counter-clockwise, then the mid-sides 1-2, 2-3,
// 3-4, 4-1 (CalculiX's order, as Abaqus').
constexpr std::array<std::array<double, 2>, 8> natural{
    {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}}};

// d N_i / d(xi, eta) at (xi, eta), for 8 (serendipity) or 4 (bilinear) nodes.
Eigen::Matrix<double, 2, Eigen::Dynamic> shapeDerivatives(int nodes, double xi, double eta) {
  Eigen::Matrix<double, 2, Eigen::Dynamic> d(2, nodes);
  for (int i = 0; i < nodes; ++i) {
    const double a = natural[i][0], b = natural[i][1];
    if (nodes == 4) {
      d(0, i) = 0.25 * a * (1 + b * eta);
      d(1, i) = 0.25 * b * (1 + a * xi);
    } else if (i < 4) { // corner: N = (1 + a xi)(1 + b eta)(a xi + b eta - 1) / 4
      d(0, i) = 0.25 * a * (1 + b * eta) * (2 * a * xi + b * eta);
      d(1, i) = 0.25 * b * (1 + a * xi) * (a * xi + 2 * b * eta);
    } else if (a == 0) { // mid-side on eta = b: N = (1 - xi^2)(1 + b eta) / 2
      d(0, i) = -xi * (1 + b * eta);
      d(1, i) = 0.5 * b * (1 - xi * xi);
    } else { // mid-side on xi = a: N = (1 + a xi)(1 - eta^2) / 2
      d(0, i) = 0.5 * a * (1 - eta * eta);
      d(1, i) = -eta * (1 + a * xi);
    }
  }
  return d;
}

} // namespace

Eigen::VectorXd rotationsFromDisplacements(const CalculixMesh& mesh,
                                           const Eigen::VectorXd& displacement) {
  if (displacement.size() != 3 * static_cast<Eigen::Index>(mesh.nodes.size()))
    throw std::invalid_argument("rotationsFromDisplacements: a displacement per mesh node needed");
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(3 * mesh.cornerCount);
  Eigen::VectorXd count = Eigen::VectorXd::Zero(mesh.cornerCount);
  for (const auto& element : mesh.elements) {
    const int n = static_cast<int>(element.size());
    // Local frame: e1 along the first edge, e3 the normal, e2 = e3 x e1.
    const Eigen::Vector3d origin = mesh.nodes[element[0]];
    const Eigen::Vector3d e1 = (mesh.nodes[element[1]] - origin).normalized();
    const Eigen::Vector3d e3 = e1.cross(mesh.nodes[element[3]] - origin).normalized();
    const Eigen::Vector3d e2 = e3.cross(e1);
    Eigen::Matrix3d toLocal;
    toLocal << e1.transpose(), e2.transpose(), e3.transpose();
    Eigen::Matrix<double, Eigen::Dynamic, 2> xy(n, 2);
    Eigen::Matrix<double, Eigen::Dynamic, 3> uvw(n, 3);
    for (int k = 0; k < n; ++k) {
      xy.row(k) = (toLocal * (mesh.nodes[element[k]] - origin)).head<2>().transpose();
      uvw.row(k) = (toLocal * displacement.segment<3>(3 * element[k])).transpose();
    }
    for (int corner = 0; corner < 4; ++corner) {
      const auto dN = shapeDerivatives(n, natural[corner][0], natural[corner][1]);
      const Eigen::Matrix2d jacobian = dN * xy;                              // d(x, y) / d(xi, eta)
      const Eigen::Matrix<double, 2, 3> g = jacobian.inverse() * (dN * uvw); // d(u,v,w)/d(x,y)
      const Eigen::Vector3d local(g(1, 2), -g(0, 2), 0.5 * (g(0, 1) - g(1, 0)));
      const int node = element[corner];
      sum.segment<3>(3 * node) += toLocal.transpose() * local;
      count(node) += 1;
    }
  }
  for (int node = 0; node < mesh.cornerCount; ++node)
    if (count(node) > 0)
      sum.segment<3>(3 * node) /= count(node);
  return sum;
}

} // namespace tether::calculix
