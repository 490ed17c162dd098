// Every mapping is selectable from XML: a fluid point cloud on both sides of a structural plate
// (triangles) reads the plate's displacement (read mapping, consistent) and writes forces onto
// it (write mapping, conservative). A linear displacement must arrive exactly (at the points'
// projections) and the plate must receive the fluid's total force.
#include "CoupledRun.hpp"

#include <tether/tether.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

namespace {

const char* configTemplate = R"(<?xml version="1.0"?>
<precice-configuration>
  <log enabled="false"/>
  <data:vector name="Force"/>
  <data:vector name="Displacement"/>
  <mesh name="Fluid-Mesh" dimensions="3"><use-data name="Force"/><use-data name="Displacement"/></mesh>
  <mesh name="Plate-Mesh" dimensions="3"><use-data name="Force"/><use-data name="Displacement"/></mesh>
  <participant name="Fluid">
    <provide-mesh name="Fluid-Mesh"/>
    <receive-mesh name="Plate-Mesh" from="Structure"/>
    <write-data name="Force" mesh="Fluid-Mesh"/>
    <read-data name="Displacement" mesh="Fluid-Mesh"/>
    READ_MAPPING
    WRITE_MAPPING
  </participant>
  <participant name="Structure">
    <provide-mesh name="Plate-Mesh"/>
    <write-data name="Displacement" mesh="Plate-Mesh"/>
    <read-data name="Force" mesh="Plate-Mesh"/>
  </participant>
  <m2n:sockets acceptor="Fluid" connector="Structure"/>
  <coupling-scheme:serial-explicit>
    <participants first="Structure" second="Fluid"/>
    <max-time-windows value="1"/>
    <time-window-size value="1"/>
    <exchange data="Displacement" mesh="Plate-Mesh" from="Structure" to="Fluid"/>
    <exchange data="Force" mesh="Plate-Mesh" from="Fluid" to="Structure"/>
  </coupling-scheme:serial-explicit>
</precice-configuration>
)";

std::string mapping(const std::string& tag, const std::string& direction, const std::string& from,
                    const std::string& to, const std::string& constraint,
                    const std::string& extra = "", const std::string& child = "") {
  return "<mapping:" + tag + " direction=\"" + direction + "\" from=\"" + from + "\" to=\"" + to +
         "\" constraint=\"" + constraint + "\"" + extra +
         (child.empty() ? "/>" : ">" + child + "</mapping:" + tag + ">");
}

// The structural plate z = 0 over [0,1]x[0,2]: 6 x 11 nodes, 100 triangles.
std::pair<std::vector<double>, std::vector<int>> plate() {
  std::vector<double> x;
  std::vector<int> triangles;
  for (int j = 0; j < 11; ++j)
    for (int i = 0; i < 6; ++i)
      x.insert(x.end(), {i / 5.0, j / 5.0, 0.0});
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 5; ++i) {
      const int a = j * 6 + i;
      triangles.insert(triangles.end(), {a, a + 1, a + 7, a, a + 7, a + 6});
    }
  return {x, triangles};
}

struct Result {
  double worstDisplacementError = 0;
  double fluidForce[3] = {0, 0, 0}, plateForce[3] = {0, 0, 0};
};

// Plate z = 0 over [0,1]x[0,2], 6 x 11 nodes; fluid points at z = +-0.02 above it.
Result run(const std::string& name, const std::string& tag, const std::string& extra = "",
           const std::string& child = "") {
  std::string xml = configTemplate;
  xml = std::regex_replace(
      xml, std::regex("READ_MAPPING"),
      mapping(tag, "read", "Plate-Mesh", "Fluid-Mesh", "consistent", extra, child));
  xml = std::regex_replace(
      xml, std::regex("WRITE_MAPPING"),
      mapping(tag, "write", "Fluid-Mesh", "Plate-Mesh", "conservative", extra, child));
  const std::string config = tether::testing::writeConfig("mapping-" + name, xml);
  Result result;
  auto displacement = [](double x, double y) {
    return std::array<double, 3>{0.1 * x, -0.05 * y, 0.3 + 0.2 * x - 0.1 * y};
  };
  // Fluid first: its mapping errors are the cause, the structure's "partner ended" the effect.
  tether::testing::runCoupled(
      [&] {
        tether::Participant p("Fluid", config, 0, 1);
        std::vector<double> x;
        for (int i = 0; i < 400; ++i) {
          const double a = std::fmod(i * 0.618034, 1.0), b = 2.0 * std::fmod(i * 0.414214, 1.0);
          x.insert(x.end(), {a, b, i % 2 ? 0.02 : -0.02});
        }
        std::vector<int> ids(400);
        p.setMeshVertices("Fluid-Mesh", x, ids);
        std::vector<double> f(3 * 400), u(3 * 400);
        for (int v = 0; v < 400; ++v)
          for (int k = 0; k < 3; ++k) {
            f[3 * v + k] = std::sin(v + k) + (k == 2 ? 1.0 : 0.0);
            result.fluidForce[k] += f[3 * v + k];
          }
        p.initialize();
        // The structure's window-1 displacement is the window's end (its start is zero: no
        // initial data).
        p.readData("Fluid-Mesh", "Displacement", ids, p.getMaxTimeStepSize(), u);
        for (int v = 0; v < 400; ++v) {
          const auto d = displacement(x[3 * v], x[3 * v + 1]);
          for (int k = 0; k < 3; ++k)
            result.worstDisplacementError =
                std::max(result.worstDisplacementError, std::abs(u[3 * v + k] - d[k]));
        }
        p.writeData("Fluid-Mesh", "Force", ids, f);
        p.advance(p.getMaxTimeStepSize());
        p.finalize();
      },
      [&] {
        tether::Participant p("Structure", config, 0, 1);
        EXPECT_EQ(p.requiresMeshConnectivityFor("Plate-Mesh"), tag == "nearest-projection");
        const auto [x, triangles] = plate();
        std::vector<int> ids(66);
        p.setMeshVertices("Plate-Mesh", x, ids);
        p.setMeshTriangles("Plate-Mesh", triangles);
        p.initialize();
        std::vector<double> u(3 * 66), f(3 * 66);
        for (int v = 0; v < 66; ++v) {
          const auto d = displacement(x[3 * v], x[3 * v + 1]);
          std::copy(d.begin(), d.end(), u.begin() + 3 * v);
        }
        p.writeData("Plate-Mesh", "Displacement", ids, u);
        p.advance(p.getMaxTimeStepSize());
        p.readData("Plate-Mesh", "Force", ids, 0.0, f);
        for (int v = 0; v < 66; ++v)
          for (int k = 0; k < 3; ++k)
            result.plateForce[k] += f[3 * v + k];
        p.finalize();
      });
  return result;
}

void expectExactTransfer(const Result& r, const std::string& what) {
  EXPECT_LT(r.worstDisplacementError, 1e-12) << what;
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(r.plateForce[k], r.fluidForce[k], 1e-10) << what << " component " << k;
}

} // namespace

TEST(MappingSelection, NearestProjectionFromXml) {
  expectExactTransfer(run("np", "nearest-projection"), "nearest-projection");
}

TEST(MappingSelection, RbfGlobalDirectFromXmlWithADeadAxis) {
  expectExactTransfer(run("rbf", "rbf-global-direct", " z-dead=\"true\" polynomial=\"separate\"",
                          "<basis-function:thin-plate-splines/>"),
                      "rbf-global-direct");
  expectExactTransfer(run("rbf-c2", "rbf-global-direct", " z-dead=\"true\" polynomial=\"on\"",
                          "<basis-function:compact-polynomial-c2 support-radius=\"0.6\"/>"),
                      "rbf-global-direct c2");
}

TEST(MappingSelection, RbfGlobalIterativeFromXml) {
  const Result r =
      run("rbf-iterative", "rbf-global-iterative", " z-dead=\"true\" solver-rtol=\"1e-13\"",
          "<basis-function:compact-polynomial-c4 support-radius=\"0.7\"/>");
  EXPECT_LT(r.worstDisplacementError, 1e-10); // to the solver tolerance
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(r.plateForce[k], r.fluidForce[k], 1e-9) << k;
}

TEST(MappingSelection, RbfPumDirectAndTheRbfShorthandFromXml) {
  expectExactTransfer(run("pum", "rbf-pum-direct", " z-dead=\"true\" vertices-per-cluster=\"20\"",
                          "<basis-function:compact-polynomial-c6 support-radius=\"0.6\"/>"),
                      "rbf-pum-direct");
  expectExactTransfer(run("rbf-alias", "rbf", " z-dead=\"true\""),
                      "rbf (resolved to rbf-pum-direct)");
}

TEST(MappingSelection, VirtualSurfaceFromXml) {
  expectExactTransfer(run("vs", "virtual-surface"), "virtual-surface");
  expectExactTransfer(run("vs-smooth", "virtual-surface", " cells=\"30\" smoothing=\"0.001\""),
                      "virtual-surface with smoothing");
}

TEST(MappingSelection, InfinitePlateSplineFromXml) {
  expectExactTransfer(run("ips", "infinite-plate-spline"), "infinite-plate-spline");
  expectExactTransfer(run("ips-normal", "infinite-plate-spline", " normal=\"0;0;1\""),
                      "infinite-plate-spline with a normal");
}

TEST(MappingSelection, RbfWithoutDeadAxisOnAFlatPlateSaysWhichAxisToKill) {
  try {
    run("rbf-flat", "rbf-global-direct", "", "<basis-function:thin-plate-splines/>");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("z-dead=\"true\""));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("mapping-rbf-flat.xml:"));
  }
}

namespace {
const char* nodeToElementConfig = R"(<?xml version="1.0"?>
<precice-configuration>
  <log enabled="false"/>
  <data:vector name="Force"/>
  <data:vector name="Moment"/>
  <data:vector name="Displacement"/>
  <data:vector name="Rotation"/>
  <mesh name="Fluid-Mesh" dimensions="3"><use-data name="Force"/><use-data name="Displacement"/></mesh>
  <mesh name="Plate-Mesh" dimensions="3">
    <use-data name="Force"/><use-data name="Moment"/><use-data name="Displacement"/><use-data name="Rotation"/>
  </mesh>
  <participant name="Fluid">
    <provide-mesh name="Fluid-Mesh"/>
    <receive-mesh name="Plate-Mesh" from="Structure"/>
    <write-data name="Force" mesh="Fluid-Mesh"/>
    <read-data name="Displacement" mesh="Fluid-Mesh"/>
    <mapping:node-to-element direction="read" from="Plate-Mesh" to="Fluid-Mesh" constraint="consistent" rotation-data="Rotation"/>
    <mapping:node-to-element direction="write" from="Fluid-Mesh" to="Plate-Mesh" constraint="conservative" moment-data="Moment"/>
  </participant>
  <participant name="Structure">
    <provide-mesh name="Plate-Mesh"/>
    <write-data name="Displacement" mesh="Plate-Mesh"/>
    <write-data name="Rotation" mesh="Plate-Mesh"/>
    <read-data name="Force" mesh="Plate-Mesh"/>
    <read-data name="Moment" mesh="Plate-Mesh"/>
  </participant>
  <m2n:sockets acceptor="Fluid" connector="Structure"/>
  <coupling-scheme:serial-explicit>
    <participants first="Structure" second="Fluid"/>
    <max-time-windows value="1"/>
    <time-window-size value="1"/>
    <exchange data="Displacement" mesh="Plate-Mesh" from="Structure" to="Fluid"/>
    <exchange data="Rotation" mesh="Plate-Mesh" from="Structure" to="Fluid"/>
    <exchange data="Force" mesh="Plate-Mesh" from="Fluid" to="Structure"/>
    <exchange data="Moment" mesh="Plate-Mesh" from="Fluid" to="Structure"/>
  </coupling-scheme:serial-explicit>
</precice-configuration>
)";
} // namespace

TEST(MappingSelection, NodeToElementFromXmlMovesRigidlyAndKeepsForceAndMoment) {
  const std::string config = tether::testing::writeConfig("mapping-nte", nodeToElementConfig);
  // Rigid motion a + w x X; loads: total force and moment about the origin.
  const double a[3] = {0.01, 0.0, -0.02}, w[3] = {0.001, -0.003, 0.002};
  auto rigid = [&](const double* x, int k) {
    const double c[3] = {w[1] * x[2] - w[2] * x[1], w[2] * x[0] - w[0] * x[2],
                         w[0] * x[1] - w[1] * x[0]};
    return a[k] + c[k];
  };
  double worst = 0, fluidTotals[6] = {0}, plateTotals[6] = {0};
  auto accumulate = [](double* t, const double* x, const double* f, const double* m) {
    for (int k = 0; k < 3; ++k)
      t[k] += f[k];
    t[3] += x[1] * f[2] - x[2] * f[1] + (m ? m[0] : 0);
    t[4] += x[2] * f[0] - x[0] * f[2] + (m ? m[1] : 0);
    t[5] += x[0] * f[1] - x[1] * f[0] + (m ? m[2] : 0);
  };
  tether::testing::runCoupled(
      [&] {
        tether::Participant p("Fluid", config, 0, 1);
        std::vector<double> x;
        for (int i = 0; i < 500; ++i) {
          const double s = std::fmod(i * 0.618034, 1.2) - 0.1,
                       t = 2.1 * std::fmod(i * 0.414214, 1.0);
          x.insert(x.end(), {s, t, i % 2 ? 0.03 : -0.03});
        }
        std::vector<int> ids(500);
        p.setMeshVertices("Fluid-Mesh", x, ids);
        p.initialize();
        std::vector<double> u(1500), f(1500);
        p.readData("Fluid-Mesh", "Displacement", ids, p.getMaxTimeStepSize(), u);
        for (int v = 0; v < 500; ++v)
          for (int k = 0; k < 3; ++k) {
            worst = std::max(worst, std::abs(u[3 * v + k] - rigid(&x[3 * v], k)));
            f[3 * v + k] = std::cos(v * (k + 1.0));
          }
        for (int v = 0; v < 500; ++v)
          accumulate(fluidTotals, &x[3 * v], &f[3 * v], nullptr);
        p.writeData("Fluid-Mesh", "Force", ids, f);
        p.advance(p.getMaxTimeStepSize());
        p.finalize();
      },
      [&] {
        tether::Participant p("Structure", config, 0, 1);
        EXPECT_TRUE(p.requiresMeshConnectivityFor("Plate-Mesh"));
        const auto [x, triangles] = plate();
        std::vector<int> ids(66);
        p.setMeshVertices("Plate-Mesh", x, ids);
        p.setMeshTriangles("Plate-Mesh", triangles);
        p.initialize();
        std::vector<double> u(198), theta(198), f(198), m(198);
        for (int v = 0; v < 66; ++v)
          for (int k = 0; k < 3; ++k) {
            u[3 * v + k] = rigid(&x[3 * v], k);
            theta[3 * v + k] = w[k];
          }
        p.writeData("Plate-Mesh", "Displacement", ids, u);
        p.writeData("Plate-Mesh", "Rotation", ids, theta);
        p.advance(p.getMaxTimeStepSize());
        p.readData("Plate-Mesh", "Force", ids, 0.0, f);
        p.readData("Plate-Mesh", "Moment", ids, 0.0, m);
        for (int v = 0; v < 66; ++v)
          accumulate(plateTotals, &x[3 * v], &f[3 * v], &m[3 * v]);
        p.finalize();
      });
  EXPECT_LT(worst, 1e-15);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(plateTotals[k], fluidTotals[k], 1e-12) << "total " << k;
}
