// The CalculiX adapter's pieces without CalculiX: the mesh it writes (mid-side nodes shared,
// triangles refused with the fix), the rotations it derives from displacement shapes (exact for a
// linear field, for S8R and S4), and the readers of CalculiX's .dat and .frd files on excerpts of
// real output. The whole chain against ccx: tests/check_modes.py beside it.
#include "CalculixDeck.hpp"
#include "CalculixResults.hpp"
#include "ModeSlopes.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace tether;
using ::testing::HasSubstr;

namespace {

// A flat plate of nx x ny quadrilaterals in the z = 0 plane (optionally skewed), one section.
structure::ShellModel plate(int nx, int ny, double skew = 0.0) {
  structure::ShellModel model;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      model.nodes.emplace_back(0.1 * i + skew * j, 0.05 * j, 0.0);
      model.nodeIds.push_back(static_cast<int>(model.nodes.size()));
      model.constrained.push_back({});
    }
  structure::ShellSection section;
  section.membrane = section.bending = structure::ShellMaterial{3e9, 1e9, 0.3, 0.4e9, 400};
  model.sections.push_back(section);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      structure::ShellElementSpec e;
      e.id = static_cast<int>(model.elements.size()) + 1;
      const int a = j * (nx + 1) + i;
      e.nodes = {a, a + 1, a + nx + 2, a + nx + 1};
      e.thickness = {0.01, 0.01, 0.01, 0.01};
      e.materialDirection = Eigen::Vector3d::UnitX();
      model.elements.push_back(e);
    }
  return model;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

} // namespace

TEST(CalculixModes, S8RMeshSharesMidsideNodesBetweenNeighbours) {
  const structure::ShellModel model = plate(2, 1);
  const calculix::CalculixMesh mesh = calculix::calculixMesh(model, calculix::ShellElement::S8R);
  EXPECT_EQ(mesh.cornerCount, 6);
  EXPECT_EQ(mesh.nodes.size(), 6u + 7u); // 7 distinct edges in a 2 x 1 grid
  ASSERT_EQ(mesh.elements.size(), 2u);
  EXPECT_EQ(mesh.elements[0][5], mesh.elements[1][7]); // the shared edge's mid-side node
  EXPECT_TRUE(mesh.nodes[mesh.elements[0][4]].isApprox(Eigen::Vector3d(0.05, 0, 0)));
  EXPECT_EQ(calculix::calculixMesh(model, calculix::ShellElement::S4).nodes.size(), 6u);
}

TEST(CalculixModes, TrianglesAreRefusedWithTheFix) {
  structure::ShellModel model = plate(1, 1);
  model.elements[0].nodes.pop_back();
  model.elements[0].thickness.pop_back();
  try {
    calculix::calculixMesh(model, calculix::ShellElement::S8R);
    FAIL() << "a triangle was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("element 1 is a triangle"));
    EXPECT_THAT(e.what(), HasSubstr("make-agard-plate --quads"));
  }
}

TEST(CalculixModes, RotationsOfALinearFieldAreExact) {
  // w = 0.3 x - 0.2 y, u = -0.1 y, v = 0.1 x (a rigid rotation about z of 0.1): theta =
  // (dw/dy, -dw/dx, (dv/dx - du/dy) / 2) = (-0.2, -0.3, 0.1) at every node, on a skewed mesh.
  for (auto kind : {calculix::ShellElement::S8R, calculix::ShellElement::S4}) {
    const calculix::CalculixMesh mesh = calculix::calculixMesh(plate(3, 2, 0.02), kind);
    Eigen::VectorXd u(3 * mesh.nodes.size());
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
      const Eigen::Vector3d& p = mesh.nodes[n];
      u.segment<3>(3 * n) << -0.1 * p.y(), 0.1 * p.x(), 0.3 * p.x() - 0.2 * p.y();
    }
    const Eigen::VectorXd theta = calculix::rotationsFromDisplacements(mesh, u);
    ASSERT_EQ(theta.size(), 3 * mesh.cornerCount);
    for (int n = 0; n < mesh.cornerCount; ++n)
      EXPECT_TRUE(theta.segment<3>(3 * n).isApprox(Eigen::Vector3d(-0.2, -0.3, 0.1), 1e-12))
          << "node " << n << ": " << theta.segment<3>(3 * n).transpose();
  }
}

TEST(CalculixModes, ReadsFrequenciesFromTheDatFile) {
  // The table as ccx 2.20 writes it (tests/calculix: from a cantilever plate run).
  const std::string dat = writeFile("tether-ccx-test.dat", R"(
     E I G E N V A L U E   O U T P U T

 MODE NO    EIGENVALUE                       FREQUENCY
                                     REAL PART            IMAGINARY PART
                           (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)

      1   0.1016348E+04   0.3188022E+02   0.5073894E+01   0.0000000E+00
      2   0.2187051E+05   0.1478868E+03   0.2353692E+02   0.0000000E+00

     P A R T I C I P A T I O N   F A C T O R S
)");
  EXPECT_THAT(calculix::readFrequencies(dat), ::testing::ElementsAre(5.073894, 23.53692));
  EXPECT_THROW(calculix::readFrequencies(writeFile("tether-ccx-empty.dat", "nothing\n")),
               std::runtime_error);
}

TEST(CalculixModes, ReadsModeShapesFromTheFrdFileSkippingExpandedNodes) {
  const std::string frd = writeFile("tether-ccx-test.frd",
                                    R"(    1PSTEP                         1           1           1
  100CL  101 5.073894252         203                     2    1MODAL      1
 -4  DISP        4    1
 -5  D1          1    2    1    0
 -1         1 0.00000E+00 0.00000E+00 0.00000E+00
 -1         2 3.24217E-03 7.42755E-04-2.97505E-02
 -1        99 1.00000E+00 1.00000E+00 1.00000E+00
 -3
    1PSTEP                         2           1           1
 -4  DISP        4    1
 -1         2 1.00000E-01 2.00000E-01 3.00000E-01
 -3
)");
  const auto modes = calculix::readModeShapes(frd, 2);
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_DOUBLE_EQ(modes[0](3), 3.24217e-3);
  EXPECT_DOUBLE_EQ(modes[0](5), -2.97505e-2);
  EXPECT_DOUBLE_EQ(modes[1](4), 0.2);
  EXPECT_DOUBLE_EQ(modes[1](0), 0.0);
}

TEST(CalculixModes, ACurvedShellIsRefused) {
  structure::ShellModel model = plate(2, 1);
  model.nodes.back().z() = 0.01; // one grid out of the plane
  EXPECT_THROW(
      {
        try {
          calculix::calculixMesh(model, calculix::ShellElement::S8R);
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr("grid 6 is out of the plane"));
          throw;
        }
      },
      std::invalid_argument);
}
