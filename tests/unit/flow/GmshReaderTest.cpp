// Tests of the Gmsh MSH reader on small hand-written files (spec: gmsh.info "MSH file format").
#include "mesh/GmshReader.hpp"
#include "mesh/GmshWriter.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

std::string writeFile(const std::string& name, const std::string& content) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("tether-gmsh-reader-test-" + std::to_string(::getpid())); // one per test process (ctest -j)
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// Appends native-endian binary values, as Gmsh's binary writer does.
struct Bytes {
  std::string data;
  template <class T> Bytes& put(T value) {
    data.append(reinterpret_cast<const char*>(&value), sizeof(T));
    return *this;
  }
  Bytes& text(const std::string& s) {
    data += s;
    return *this;
  }
};

// Unit square, nodes tagged 10, 20, 30, 40 (non-contiguous), two triangles, bottom edge in group
// 1 "wall", the other three edges in unnamed group 2.
const char* square22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
2
1 1 "wall"
2 3 "fluid"
$EndPhysicalNames
$Nodes
4
10 0 0 0
20 1 0 0
30 1 1 0
40 0 1 0
$EndNodes
$Elements
7
1 15 2 0 1 10
2 1 2 1 1 10 20
3 1 2 2 2 20 30
4 1 2 2 2 30 40
5 1 2 2 2 40 10
6 2 2 3 1 10 20 30
7 2 2 3 1 10 30 40
$EndElements
)";

void expectSquare(const flow::VolumeMesh& mesh) {
  EXPECT_EQ(mesh.dimension, 2);
  ASSERT_EQ(mesh.nodeCountTotal(), 4);
  EXPECT_DOUBLE_EQ(mesh.nodes[2][0], 1.0);
  EXPECT_DOUBLE_EQ(mesh.nodes[2][1], 1.0);
  ASSERT_EQ(mesh.cellCount(), 2);
  EXPECT_EQ(mesh.cellTypes[0], flow::CellType::Triangle);
  EXPECT_EQ(std::vector<int>(mesh.cellNodes.begin(), mesh.cellNodes.begin() + 3),
            (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(mesh.faceCount(), 4);
  const int wall = mesh.findMarker("wall"), other = mesh.findMarker("group-2");
  ASSERT_GE(wall, 0);
  ASSERT_GE(other, 0);
  EXPECT_EQ(mesh.faceMarkers[0], wall);
  EXPECT_EQ(mesh.faceMarkers[1], other);
  EXPECT_EQ(mesh.faceNodes[0], 0);
  EXPECT_EQ(mesh.faceNodes[1], 1);
}

TEST(GmshReader, Ascii22Square) {
  expectSquare(flow::readGmsh(writeFile("sq22.msh", square22)));
}

TEST(GmshReader, Ascii41Square) {
  // Entities: 4 points (no groups), curve 1 in group 1, curve 2 in group 2, surface 1 in group 3.
  const char* text = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
2
1 1 "wall"
2 3 "fluid"
$EndPhysicalNames
$Entities
1 2 1 0
1 0 0 0 0
1 0 0 0 1 0 0 1 1 2 1 -1
2 0 0 0 1 1 0 1 2 0
1 0 0 0 1 1 0 1 3 2 1 2
$EndEntities
$Nodes
2 4 10 40
0 1 0 1
10
0 0 0
2 1 1 3
20
30
40
1 0 0 0.5 0
1 1 0 0.5 0.5
0 1 0 0.5 1
$EndNodes
$Elements
3 6 1 7
1 1 1 1
2 10 20
1 2 1 3
3 20 30
4 30 40
5 40 10
2 1 2 2
6 10 20 30
7 10 30 40
$EndElements
)";
  expectSquare(flow::readGmsh(writeFile("sq41.msh", text)));
}

TEST(GmshReader, Binary41Square) {
  Bytes b;
  b.text("$MeshFormat\n4.1 1 8\n").put<std::int32_t>(1).text("\n$EndMeshFormat\n");
  b.text("$PhysicalNames\n1\n1 1 \"wall\"\n$EndPhysicalNames\n$Entities\n");
  b.put<std::uint64_t>(0).put<std::uint64_t>(2).put<std::uint64_t>(1).put<std::uint64_t>(0);
  for (int curve = 1; curve <= 2; ++curve) {
    b.put<std::int32_t>(curve);
    for (int k = 0; k < 6; ++k)
      b.put<double>(0.0);
    b.put<std::uint64_t>(1).put<std::int32_t>(curve).put<std::uint64_t>(0);
  }
  b.put<std::int32_t>(1);
  for (int k = 0; k < 6; ++k)
    b.put<double>(0.0);
  b.put<std::uint64_t>(0).put<std::uint64_t>(0).text("\n$EndEntities\n$Nodes\n");
  b.put<std::uint64_t>(1).put<std::uint64_t>(4).put<std::uint64_t>(10).put<std::uint64_t>(40);
  b.put<std::int32_t>(2).put<std::int32_t>(1).put<std::int32_t>(0).put<std::uint64_t>(4);
  for (std::uint64_t tag : {10, 20, 30, 40})
    b.put(tag);
  const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& p : xy)
    b.put(p[0]).put(p[1]).put(0.0);
  b.text("\n$EndNodes\n$Elements\n");
  b.put<std::uint64_t>(3).put<std::uint64_t>(6).put<std::uint64_t>(1).put<std::uint64_t>(6);
  b.put<std::int32_t>(1).put<std::int32_t>(1).put<std::int32_t>(1).put<std::uint64_t>(1);
  b.put<std::uint64_t>(1).put<std::uint64_t>(10).put<std::uint64_t>(20);
  b.put<std::int32_t>(1).put<std::int32_t>(2).put<std::int32_t>(1).put<std::uint64_t>(3);
  const std::uint64_t lines[3][2] = {{20, 30}, {30, 40}, {40, 10}};
  for (int k = 0; k < 3; ++k)
    b.put<std::uint64_t>(2 + k).put(lines[k][0]).put(lines[k][1]);
  b.put<std::int32_t>(2).put<std::int32_t>(1).put<std::int32_t>(2).put<std::uint64_t>(2);
  const std::uint64_t tris[2][3] = {{10, 20, 30}, {10, 30, 40}};
  for (int k = 0; k < 2; ++k)
    b.put<std::uint64_t>(5 + k).put(tris[k][0]).put(tris[k][1]).put(tris[k][2]);
  b.text("\n$EndElements\n");
  expectSquare(flow::readGmsh(writeFile("sq41b.msh", b.data)));

  // Cut inside the element data: the error gives a byte offset.
  const std::string truncated = b.data.substr(0, b.data.size() - 40);
  try {
    flow::readGmsh(writeFile("trunc41b.msh", truncated));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":byte "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(GmshReader, Binary22Square) {
  Bytes b;
  b.text("$MeshFormat\n2.2 1 8\n").put<std::int32_t>(1).text("\n$EndMeshFormat\n");
  b.text("$PhysicalNames\n1\n1 1 \"wall\"\n$EndPhysicalNames\n$Nodes\n4\n");
  const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int k = 0; k < 4; ++k)
    b.put<std::int32_t>(10 * (k + 1)).put(xy[k][0]).put(xy[k][1]).put(0.0);
  b.text("\n$EndNodes\n$Elements\n6\n");
  // Element groups: header (type, count, ntags), then number, tags, nodes for each.
  b.put<std::int32_t>(1).put<std::int32_t>(4).put<std::int32_t>(2);
  const int lines[4][3] = {{1, 10, 20}, {2, 20, 30}, {2, 30, 40}, {2, 40, 10}};
  for (int k = 0; k < 4; ++k)
    b.put<std::int32_t>(k + 1)
        .put<std::int32_t>(lines[k][0])
        .put<std::int32_t>(1)
        .put(lines[k][1])
        .put(lines[k][2]);
  b.put<std::int32_t>(2).put<std::int32_t>(2).put<std::int32_t>(2);
  b.put<std::int32_t>(5)
      .put<std::int32_t>(3)
      .put<std::int32_t>(1)
      .put<std::int32_t>(10)
      .put<std::int32_t>(20)
      .put<std::int32_t>(30);
  b.put<std::int32_t>(6)
      .put<std::int32_t>(3)
      .put<std::int32_t>(1)
      .put<std::int32_t>(10)
      .put<std::int32_t>(30)
      .put<std::int32_t>(40);
  b.text("\n$EndElements\n");
  expectSquare(flow::readGmsh(writeFile("sq22b.msh", b.data)));
}

TEST(GmshReader, Mixed3D) {
  // One tet, one prism, one pyramid, one hex (not a conforming mesh: the reader does not care),
  // node tags 101..113, a triangle and a quad face in group 7.
  const char* text = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
13
101 0 0 0
102 1 0 0
103 0 1 0
104 0 0 1
105 1 1 0
106 1 0 1
107 0 1 1
108 1 1 1
109 2 0 0
110 2 1 0
111 2 0 1
112 2 1 1
113 3 0 0
$EndNodes
$Elements
6
1 2 2 7 1 101 102 103
2 3 2 7 1 102 109 110 105
3 4 2 9 1 101 102 103 104
4 6 2 9 1 101 102 103 104 106 107
5 7 2 9 1 102 109 110 105 113
6 5 2 9 1 102 109 110 105 106 111 112 108
$EndElements
)";
  const flow::VolumeMesh mesh = flow::readGmsh(writeFile("mixed3d.msh", text));
  EXPECT_EQ(mesh.dimension, 3);
  EXPECT_EQ(mesh.nodeCountTotal(), 13);
  ASSERT_EQ(mesh.cellCount(), 4);
  EXPECT_EQ(mesh.cellTypes[0], flow::CellType::Tetrahedron);
  EXPECT_EQ(mesh.cellTypes[1], flow::CellType::Prism);
  EXPECT_EQ(mesh.cellTypes[2], flow::CellType::Pyramid);
  EXPECT_EQ(mesh.cellTypes[3], flow::CellType::Hexahedron);
  EXPECT_EQ(mesh.cellOffsets.back(), 4 + 6 + 5 + 8);
  EXPECT_EQ(mesh.cellNodes[mesh.cellOffsets[2] + 4], 12); // tag 113 -> index 12
  ASSERT_EQ(mesh.faceCount(), 2);
  EXPECT_EQ(mesh.faceOffsets[2] - mesh.faceOffsets[1], 4);
  EXPECT_EQ(mesh.markerNames[mesh.faceMarkers[0]], "group-7");
}

void expectError(const std::string& name, const std::string& text, const std::string& where,
                 const std::string& what) {
  try {
    flow::readGmsh(writeFile(name, text));
    FAIL() << "no error for " << name;
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(name + ":" + where + ":"), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(GmshReader, Errors) {
  expectError("v3.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "2", "unsupported MSH version");
  std::string text = square22;
  // Line 23 is element 6: make it a 6-node second-order triangle.
  const std::string bad = text.substr(0, text.find("6 2 2 3 1")) + "6 9 2 3 1 10 20 30 10 20 30\n" +
                          text.substr(text.find("7 2 2 3 1"));
  expectError("tri6.msh", bad, "23", "6-node second-order triangle");
  std::string missing = text;
  missing.replace(missing.find("2 1 2 1 1 10 20"), 15, "2 1 2 1 1 10 99");
  expectError("missing.msh", missing, "19", "refers to node 99");
  expectError("trunc.msh", text.substr(0, text.find("7 2 2 3")), "24", "truncated");
}

TEST(GmshReader, WriterRoundTrip) {
  const flow::VolumeMesh mesh = flow::readGmsh(writeFile("rt-in.msh", square22));
  const std::string out = writeFile("rt-out.msh", "");
  flow::writeGmsh22(mesh, out);
  expectSquare(flow::readGmsh(out));
}

} // namespace
