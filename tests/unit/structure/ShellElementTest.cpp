// Plate element verification: membrane and bending patch tests (exact), rigid-body modes,
// NAFEMS FV16 free vibration and square plates under pressure (reference values in
// participants/structure/README.md, from docs/reference/plates.md).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "PlateMeshes.hpp"
#include "plate/ModalAnalysis.hpp"
#include "plate/ShellAssembly.hpp"

namespace tether::structure {
namespace {

using testing::CellShape;
using testing::rectangularPlate;

const ShellMaterial kSteel = ShellMaterial::isotropic(200e9, 0.3, 8000);

// Solves K u = f with the DOFs in `prescribed` held at the values of `field` and returns u.
Vector solveWithPrescribed(const AssembledShell& assembled, const std::vector<bool>& prescribed,
                           const Vector& field, const Vector& load) {
  const int n = static_cast<int>(field.size());
  std::vector<int> freeIndex(n, -1);
  int free = 0;
  for (int dof = 0; dof < n; ++dof)
    if (!prescribed[dof])
      freeIndex[dof] = free++;
  std::vector<Eigen::Triplet<double>> entries;
  Vector rhs = Vector::Zero(free);
  for (int column = 0; column < n; ++column)
    for (SparseMatrix::InnerIterator it(assembled.stiffness, column); it; ++it) {
      const int r = freeIndex[it.row()];
      if (r < 0)
        continue;
      if (freeIndex[column] >= 0)
        entries.emplace_back(r, freeIndex[column], it.value());
      else
        rhs(r) -= it.value() * field(column);
    }
  for (int dof = 0; dof < n; ++dof)
    if (freeIndex[dof] >= 0)
      rhs(freeIndex[dof]) += load(dof);
  SparseMatrix k(free, free);
  k.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<SparseMatrix> solver(k);
  const Vector solved = solver.solve(rhs);
  Vector result = field;
  for (int dof = 0; dof < n; ++dof)
    if (freeIndex[dof] >= 0)
      result(dof) = solved(freeIndex[dof]);
  return result;
}

// A distorted 4 x 4 patch: interior nodes moved randomly, so no element is regular.
ShellModel distortedPatch(CellShape shape, const ShellMaterial& material) {
  ShellModel model = rectangularPlate(1.0, 1.0, 4, 4, 0.01, material, shape);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> shift(-0.08, 0.08);
  for (auto& p : model.nodes)
    if (p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 1)
      p += Eigen::Vector3d(shift(random), shift(random), 0);
  return model;
}

bool onBoundary(const Eigen::Vector3d& p) {
  return p.x() == 0 || p.x() == 1 || p.y() == 0 || p.y() == 1;
}

void runPatchTest(CellShape shape,
                  const std::function<void(const Eigen::Vector3d&, double*)>& exact) {
  // An orthotropic material at 30 degrees: the patch test must hold for any constitutive matrix.
  ShellMaterial material{70e9, 20e9, 0.28, 8e9, 1600};
  ShellModel model = distortedPatch(shape, material);
  // One global material direction (a THETA per element would differ between elements).
  for (auto& element : model.elements)
    element.materialDirection = Eigen::Vector3d(std::cos(0.5), std::sin(0.5), 0);
  const AssembledShell assembled = assembleShell(model);
  const int n = model.dofCount();
  Vector field = Vector::Zero(n);
  std::vector<bool> prescribed(n, false);
  for (std::size_t node = 0; node < model.nodes.size(); ++node) {
    exact(model.nodes[node], field.data() + 6 * node);
    for (int d = 0; d < 6; ++d)
      prescribed[6 * node + d] = onBoundary(model.nodes[node]) || d == 5;
  }
  const Vector solved = solveWithPrescribed(assembled, prescribed, field, Vector::Zero(n));
  const double error = (solved - field).cwiseAbs().maxCoeff() / field.cwiseAbs().maxCoeff();
  std::printf("patch test (%s): max relative error %.2e\n",
              shape == CellShape::triangles ? "triangles" : "quads", error);
  EXPECT_LT(error, 1e-9);
}

TEST(ShellElement, MembranePatchTestIsExact) {
  auto linear = [](const Eigen::Vector3d& p, double* dof) {
    dof[0] = 1e-3 * p.x() + 4e-4 * p.y() + 2e-4;
    dof[1] = -3e-4 * p.x() + 6e-4 * p.y() - 1e-4;
  };
  runPatchTest(CellShape::triangles, linear);
  runPatchTest(CellShape::quadrilaterals, linear);
}

TEST(ShellElement, BendingPatchTestIsExact) {
  // w = a x^2/2 + b x y + c y^2/2 + linear: constant curvature; rx = w,y, ry = -w,x.
  auto quadratic = [](const Eigen::Vector3d& p, double* dof) {
    const double a = 2e-3, b = -7e-4, c = 1.2e-3;
    dof[2] =
        0.5 * a * p.x() * p.x() + b * p.x() * p.y() + 0.5 * c * p.y() * p.y() + 1e-4 * p.x() + 3e-4;
    dof[3] = b * p.x() + c * p.y();
    dof[4] = -(a * p.x() + b * p.y() + 1e-4);
  };
  runPatchTest(CellShape::triangles, quadratic);
  runPatchTest(CellShape::quadrilaterals, quadratic);
}

TEST(ShellElement, RigidBodyMotionsAreStressFreeInAnyOrientation) {
  // One triangle tilted in space: the six rigid motions give zero force (drilling spring aside,
  // which by design resists a rotation about the normal; check it only there).
  ShellTriangleInput input;
  input.nodes = {Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1.3, 0.4, -0.2),
                 Eigen::Vector3d(0.4, 1.1, 0.6)};
  input.thickness = {0.02, 0.03, 0.025};
  input.section.membrane = input.section.bending = kSteel;
  input.drillingFactor = 0;
  const ShellElementMatrices m = shellTriangle(input);
  for (int motion = 0; motion < 6; ++motion) {
    Eigen::Matrix<double, 18, 1> u = Eigen::Matrix<double, 18, 1>::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    axis(motion % 3) = 1;
    for (int node = 0; node < 3; ++node) {
      if (motion < 3) {
        u.segment<3>(6 * node) = axis;
      } else {
        u.segment<3>(6 * node) = axis.cross(input.nodes[node]);
        u.segment<3>(6 * node + 3) = axis;
      }
    }
    EXPECT_LT((m.stiffness * u).norm(), 1e-6 * m.stiffness.norm() * u.norm())
        << "rigid motion " << motion;
  }
  // The mass matrix carries the whole mass once per translation direction.
  Eigen::Matrix<double, 18, 1> ux = Eigen::Matrix<double, 18, 1>::Zero();
  for (int node = 0; node < 3; ++node)
    ux(6 * node) = 1;
  const Eigen::Vector3d e1 = input.nodes[1] - input.nodes[0], e2 = input.nodes[2] - input.nodes[0];
  const double area = 0.5 * e1.cross(e2).norm();
  EXPECT_NEAR(ux.dot(m.mass * ux), 8000 * area * 0.025, 1e-9);
}

// Lowest `count` frequencies of a cantilevered steel plate (NAFEMS FV16).
Vector fv16Frequencies(int divisions, CellShape shape, MassMatrix mass) {
  ShellModel model = rectangularPlate(10, 10, divisions, divisions, 0.05, kSteel, shape);
  model.massMatrix = mass;
  for (std::size_t node = 0; node < model.nodes.size(); ++node)
    if (model.nodes[node].x() == 0)
      model.constrained[node] = {true, true, true, true, true, true};
  const AssembledShell assembled = assembleShell(model);
  // In-plane (membrane) modes of a 5 cm plate are far above the six bending modes wanted here.
  return computeModes(assembled.reducedSystem(), 6).frequencies;
}

TEST(ShellElement, NafemsFv16CantileverPlateFrequencies) {
  const double nafems[6] = {0.421, 1.029, 2.582, 3.306, 3.753, 6.555};
  const double kirchhoff[6] = {0.4179, 1.0242, 2.5627, 3.2749, 3.7271, 6.5241};
  for (auto shape : {CellShape::triangles, CellShape::quadrilaterals}) {
    const Vector f = fv16Frequencies(16, shape, MassMatrix::consistent);
    for (int mode = 0; mode < 6; ++mode) {
      std::printf("FV16 %s mode %d: %.4f Hz (NAFEMS %.3f, %+.2f %%; Kirchhoff %.4f, %+.2f %%)\n",
                  shape == CellShape::triangles ? "tria" : "quad", mode + 1, f(mode), nafems[mode],
                  100 * (f(mode) / nafems[mode] - 1), kirchhoff[mode],
                  100 * (f(mode) / kirchhoff[mode] - 1));
      EXPECT_NEAR(f(mode), nafems[mode], 0.02 * nafems[mode]) << "mode " << mode + 1;
    }
  }
}

double centreDeflectionUnderPressure(bool clamped, int divisions, CellShape shape) {
  const double a = 1.0, t = 0.01, p = 1000.0;
  ShellModel model = rectangularPlate(a, a, divisions, divisions, t, kSteel, shape);
  Vector load = Vector::Zero(model.dofCount());
  const AssembledShell assembled = assembleShell(model);
  // Consistent pressure load: the same integral as the translational mass with density p.
  ShellModel loadModel = model;
  loadModel.sections[0].membrane.density = p / t;
  const AssembledShell loadAssembly = assembleShell(loadModel);
  Vector ones = Vector::Zero(model.dofCount());
  for (std::size_t node = 0; node < model.nodes.size(); ++node)
    ones(6 * node + 2) = 1;
  load = loadAssembly.mass * ones;
  for (int dof = 0; dof < model.dofCount(); ++dof)
    if (dof % 6 != 2)
      load(dof) = 0;
  std::vector<bool> held(model.dofCount(), false);
  for (std::size_t node = 0; node < model.nodes.size(); ++node) {
    const auto& q = model.nodes[node];
    const bool edge = q.x() == 0 || q.x() == a || q.y() == 0 || q.y() == a;
    held[6 * node] = held[6 * node + 1] = held[6 * node + 5] =
        true; // membrane and drilling unloaded
    if (edge) {
      held[6 * node + 2] = true;
      if (clamped)
        held[6 * node + 3] = held[6 * node + 4] = true;
    }
  }
  const Vector u = solveWithPrescribed(assembled, held, Vector::Zero(model.dofCount()), load);
  const int centre = (divisions / 2) * (divisions + 1) + divisions / 2;
  const double d = 200e9 * t * t * t / (12 * (1 - 0.09));
  return u(6 * centre + 2) * d / (p * std::pow(a, 4));
}

TEST(ShellElement, SquarePlatesUnderPressureMatchThePlateTheory) {
  const double simplySupported = 0.0040624, clamped = 0.00126;
  for (auto shape : {CellShape::triangles, CellShape::quadrilaterals}) {
    const double ss = centreDeflectionUnderPressure(false, 32, shape);
    const double cl = centreDeflectionUnderPressure(true, 32, shape);
    std::printf(
        "%s 32x32: simply supported w D/(p a^4) = %.7f (%+.3f %%), clamped %.7f (%+.3f %%)\n",
        shape == CellShape::triangles ? "tria" : "quad", ss, 100 * (ss / simplySupported - 1), cl,
        100 * (cl / clamped - 1));
    EXPECT_NEAR(ss, simplySupported, 0.01 * simplySupported);
    EXPECT_NEAR(cl, clamped, 0.01 * clamped);
  }
}

} // namespace
} // namespace tether::structure
