// <export:*> and <watch-point> in a coupled run: the files appear with the data of each window.
#include "CoupledRun.hpp"

#include <tether/tether.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using ::testing::HasSubstr;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST(Export, VtuCsvAndWatchPointFilesHoldTheWindowData) {
  const auto dir = std::filesystem::temp_directory_path() / "tether-export-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = tether::testing::writeConfig("export", R"(<?xml version="1.0"?>
<precice-configuration>
  <log enabled="false"/>
  <data:vector name="Force"/>
  <data:scalar name="Pressure"/>
  <mesh name="A-Mesh" dimensions="2"><use-data name="Force"/><use-data name="Pressure"/></mesh>
  <participant name="A">
    <provide-mesh name="A-Mesh"/>
    <write-data name="Force" mesh="A-Mesh"/>
    <read-data name="Pressure" mesh="A-Mesh"/>
    <export:vtu directory=")" + (dir / "vtu").string() + R"("/>
    <export:csv directory=")" + (dir / "csv").string() + R"(" every-n-time-windows="2"/>
    <export:vtk directory=")" + (dir / "vtk").string() + R"("/>
    <export:vtp directory=")" + (dir / "vtp").string() + R"("/>
    <watch-point name="tip" mesh="A-Mesh" coordinate="0.9;0.1"/>
  </participant>
  <participant name="B">
    <receive-mesh name="A-Mesh" from="A" api-access="true"/>
    <read-data name="Force" mesh="A-Mesh"/>
    <write-data name="Pressure" mesh="A-Mesh"/>
  </participant>
  <m2n:sockets acceptor="A" connector="B"/>
  <coupling-scheme:parallel-explicit>
    <participants first="A" second="B"/>
    <max-time-windows value="2"/>
    <time-window-size value="0.5"/>
    <exchange data="Force" mesh="A-Mesh" from="A" to="B"/>
    <exchange data="Pressure" mesh="A-Mesh" from="B" to="A"/>
  </coupling-scheme:parallel-explicit>
</precice-configuration>
)");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir); // watch-point logs go to the working directory
  tether::testing::runCoupled(
      [&] {
        tether::Participant p("A", path, 0, 1);
        const double x[] = {0, 0, 1, 0, 0, 1};
        tether::VertexID ids[3];
        p.setMeshVertices("A-Mesh", x, ids);
        p.setMeshTriangle("A-Mesh", ids[0], ids[1], ids[2]);
        EXPECT_TRUE(p.requiresMeshConnectivityFor("A-Mesh"));
        p.initialize();
        for (int window = 1; p.isCouplingOngoing(); ++window) {
          const double f[] = {1.0 * window, 0, 2.0 * window, 0, 3.0 * window, 0};
          p.writeData("A-Mesh", "Force", ids, f);
          p.advance(p.getMaxTimeStepSize());
        }
        p.finalize();
      },
      [&] {
        tether::Participant p("B", path, 0, 1);
        p.initialize();
        const int n = p.getMeshVertexSize("A-Mesh");
        std::vector<int> ids(n);
        std::vector<double> x(2 * n);
        p.getMeshVertexIDsAndCoordinates("A-Mesh", ids, x);
        while (p.isCouplingOngoing()) {
          const std::vector<double> pressure(n, 7.0);
          p.writeData("A-Mesh", "Pressure", ids, pressure);
          p.advance(p.getMaxTimeStepSize());
        }
        p.finalize();
      });
  std::filesystem::current_path(cwd);

  // preCICE's names: MESH-PARTICIPANT.init/.dtN, and the ParaView series of the VTK formats.
  EXPECT_TRUE(std::filesystem::exists(dir / "vtu" / "A-Mesh-A.init.vtu"));
  EXPECT_EQ(slurp(dir / "vtu" / "A-Mesh-A.vtu.series"),
            "{ \"file-series-version\" : \"1.0\", \"files\" : [ { \"name\" : "
            "\"A-Mesh-A.init.vtu\", \"time\" : 0 }, { \"name\" : \"A-Mesh-A.dt1.vtu\", "
            "\"time\" : 0.5 }, { \"name\" : \"A-Mesh-A.dt2.vtu\", \"time\" : 1 } ] }\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "csv" / "A-Mesh-A.csv.series"));
  const std::string vtu = slurp(dir / "vtu" / "A-Mesh-A.dt2.vtu");
  EXPECT_THAT(vtu, HasSubstr("NumberOfPoints=\"3\" NumberOfCells=\"1\""));
  EXPECT_THAT(vtu, HasSubstr("Name=\"Force\" NumberOfComponents=\"3\""));
  EXPECT_THAT(vtu, HasSubstr("6 0 0")); // vertex 2's force in window 2, padded to 3D
  EXPECT_TRUE(std::filesystem::exists(dir / "vtu" / "A-Mesh-A.dt1.vtu"));
  EXPECT_FALSE(std::filesystem::exists(dir / "csv" / "A-Mesh-A.dt1.csv")); // every 2nd window
  const std::string csv = slurp(dir / "csv" / "A-Mesh-A.dt2.csv");
  EXPECT_THAT(csv, HasSubstr("x;y;Force:0;Force:1;Pressure"));
  EXPECT_THAT(csv, HasSubstr("1;0;4;0;7")); // vertex 1: force 2*2, pressure 7 (lagged)
  EXPECT_THAT(slurp(dir / "vtk" / "A-Mesh-A.dt1.vtk"), HasSubstr("CELL_TYPES 1\n5"));
  const std::string vtp = slurp(dir / "vtp" / "A-Mesh-A.dt2.vtp");
  EXPECT_THAT(vtp, HasSubstr("<VTKFile type=\"PolyData\""));
  EXPECT_THAT(vtp, HasSubstr("NumberOfPoints=\"3\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
                             "NumberOfStrips=\"0\" NumberOfPolys=\"1\""));
  EXPECT_THAT(vtp, HasSubstr("<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" "
                             "format=\"ascii\">\n0 1 2 \n"));
  EXPECT_THAT(vtp, HasSubstr("6 0 0")); // vertex 2's force in window 2, padded to 3D
  // preCICE's layout: header, a row at initialize, one per window (nearest vertex (1, 0)).
  const std::string watch = slurp(dir / "precice-A-watchpoint-tip.log");
  EXPECT_THAT(watch, HasSubstr("  Time  Coordinate0  Coordinate1  Force0  Force1  Pressure\n"
                               " 0.00000000e+00   1.00000000e+00   0.00000000e+00"));
  EXPECT_THAT(watch, HasSubstr("\n 5.00000000e-01   1.00000000e+00   0.00000000e+00   "
                               "2.00000000e+00   0.00000000e+00   7.00000000e+00"));
  EXPECT_THAT(watch, HasSubstr("\n 1.00000000e+00   1.00000000e+00   0.00000000e+00   "
                               "4.00000000e+00   0.00000000e+00   7.00000000e+00"));
}
