// The received-mesh partition of point-to-point mode as pure numerics: what each receiving rank
// keeps (its boxes plus whole elements), who owns each vertex, the overlap between the ranks and
// the communication maps with the provider's ranks, and the messages that ship them.
#include <gtest/gtest.h>

#include <tether/Error.hpp>

#include "partition/ReceivedMeshPartition.hpp"

namespace tether::partition {
namespace {

using Ids = std::vector<int>;

// Six vertices on a line, x = 0..5, joined by edges: the provider's two ranks hold 0-2 and 3-5.
mesh::Mesh line() {
  mesh::Mesh m("Line", 2);
  for (int i = 0; i < 6; ++i) {
    const double x[2] = {double(i), 0.0};
    m.addVertices(x);
  }
  const int edges[] = {0, 1, 1, 2, 2, 3, 3, 4, 4, 5};
  m.addEdges(edges);
  return m;
}

Needs box(double low, double high) {
  const Box b{low, high, -1.0, 1.0};
  return Needs{{b}, {b}};
}

TEST(ReceivedMeshPartition, BoxesAndWholeElementsDecideWhatEachRankKeeps) {
  const int counts[] = {3, 3};
  const Partition p = partitionReceivedMesh(line(), {box(0.0, 2.2), box(2.8, 5.0)}, counts);
  ASSERT_EQ(p.ranks.size(), 2u);
  // the edge 2-3 reaches into both boxes: both ranks keep both of its vertices
  EXPECT_EQ(p.ranks[0].kept, (Ids{0, 1, 2, 3}));
  EXPECT_EQ(p.ranks[1].kept, (Ids{2, 3, 4, 5}));
  EXPECT_EQ(p.ranks[0].owned, (Ids{1, 1, 1, 0}));
  EXPECT_EQ(p.ranks[1].owned, (Ids{0, 1, 1, 1}));
  EXPECT_EQ(p.ranks[0].elements[0], (Ids{0, 1, 1, 2, 2, 3})); // local ids
  EXPECT_EQ(p.ranks[1].elements[0], (Ids{0, 1, 1, 2, 2, 3}));
}

TEST(ReceivedMeshPartition, OverlapSendsEachCopyToItsOwner) {
  const int counts[] = {3, 3};
  const Partition p = partitionReceivedMesh(line(), {box(0.0, 2.2), box(2.8, 5.0)}, counts);
  // rank 0's copy of vertex 3 (its local 3) goes to rank 1, where vertex 3 is local 1
  EXPECT_EQ(p.ranks[0].toOwner[1], (Ids{3}));
  EXPECT_EQ(p.ranks[1].fromHolders[0], (Ids{1}));
  EXPECT_EQ(p.ranks[1].toOwner[0], (Ids{0})); // vertex 2
  EXPECT_EQ(p.ranks[0].fromHolders[1], (Ids{2}));
  EXPECT_TRUE(p.ranks[0].toOwner[0].empty());
}

TEST(ReceivedMeshPartition, MapsWithTheProvidersRanksInBothNumberings) {
  const int counts[] = {3, 3};
  const Partition p = partitionReceivedMesh(line(), {box(0.0, 2.2), box(2.8, 5.0)}, counts);
  // receiving side, local ids: everything kept comes from its provider rank ...
  EXPECT_EQ(p.ranks[0].fromProvider[0], (Ids{0, 1, 2}));
  EXPECT_EQ(p.ranks[0].fromProvider[1], (Ids{3}));
  EXPECT_EQ(p.ranks[1].fromProvider[0], (Ids{0}));
  EXPECT_EQ(p.ranks[1].fromProvider[1], (Ids{1, 2, 3}));
  // ... and only what a rank owns goes back (written data)
  EXPECT_EQ(p.ranks[0].toProvider[0], (Ids{0, 1, 2}));
  EXPECT_TRUE(p.ranks[0].toProvider[1].empty());
  EXPECT_EQ(p.ranks[1].toProvider[1], (Ids{1, 2, 3}));
  // provider side, in each provider rank's own numbering
  EXPECT_EQ(p.provider.sends[1][0], (Ids{0})); // vertex 3 to receiving rank 0
  EXPECT_EQ(p.provider.sends[0][1], (Ids{2})); // vertex 2 to receiving rank 1
  EXPECT_EQ(p.provider.receives[0][0], (Ids{0, 1, 2}));
  EXPECT_TRUE(p.provider.receives[1][0].empty());
  EXPECT_EQ(p.provider.receives[1][1], (Ids{0, 1, 2}));
}

TEST(ReceivedMeshPartition, WithoutCoreBoxesTheLowestKeepingRankOwns) {
  // a mesh mapped between two received meshes: every rank keeps all, none has a core box
  const Needs all{{everything(2)}, {}};
  const int counts[] = {6};
  const Partition p = partitionReceivedMesh(line(), {all, all}, counts);
  EXPECT_EQ(p.ranks[0].owned, (Ids{1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(p.ranks[1].owned, (Ids{0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(p.ranks[1].toOwner[0], (Ids{0, 1, 2, 3, 4, 5}));
}

TEST(ReceivedMeshPartition, MessagesRoundTrip) {
  const int counts[] = {3, 3};
  const Partition p = partitionReceivedMesh(line(), {box(0.0, 2.2), box(2.8, 5.0)}, counts);
  for (const RankPart& part : p.ranks) {
    const RankPart back = decodeRankPart(encodeRankPart(part), 2);
    EXPECT_EQ(back.kept, part.kept);
    EXPECT_EQ(back.owned, part.owned);
    for (int l = 0; l < 4; ++l)
      EXPECT_EQ(back.elements[l], part.elements[l]);
    EXPECT_EQ(back.toOwner, part.toOwner);
    EXPECT_EQ(back.fromHolders, part.fromHolders);
    EXPECT_EQ(back.fromProvider, part.fromProvider);
    EXPECT_EQ(back.toProvider, part.toProvider);
  }
  const std::vector<int> message = encodeProviderMaps(p.provider);
  for (int y = 0; y < 2; ++y) {
    const RankMaps mine = decodeProviderMaps(message, 2, y);
    ASSERT_EQ(mine.sends.size(), 2u);
    for (int x = 0; x < 2; ++x) {
      EXPECT_EQ(mine.sends[x], p.provider.sends[y][x]);
      EXPECT_EQ(mine.receives[x], p.provider.receives[y][x]);
    }
  }
  const Needs needs = box(0.5, 1.5);
  const Needs decoded = Needs::decode(needs.encode(), 2, 0);
  EXPECT_EQ(decoded.wanted, needs.wanted);
  EXPECT_EQ(decoded.core, needs.core);
}

TEST(ReceivedMeshPartition, BadInputIsAnError) {
  const int wrong[] = {3, 2};
  EXPECT_THROW(partitionReceivedMesh(line(), {box(0, 5)}, wrong), Error);
  std::vector<double> malformed = box(0, 1).encode();
  malformed.pop_back();
  try {
    Needs::decode(malformed, 2, 3);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rank 3"), std::string::npos) << e.what();
  }
  std::vector<int> truncated =
      encodeRankPart(partitionReceivedMesh(line(), {box(0, 5)}, std::vector<int>{6}).ranks[0]);
  truncated.resize(truncated.size() / 2);
  EXPECT_THROW(decodeRankPart(truncated, 1), Error);
}

TEST(ReceivedMeshPartition, EnlargedByTheLongestSide) {
  const Box b = enlarged(Box{0.0, 1.0, 0.0, 2.0}, 0.1);
  EXPECT_EQ(b, (Box{-0.2, 1.2, -0.2, 2.2}));
  const double x[2] = {1.1, 2.15};
  EXPECT_TRUE(inside(b.data(), x));
  EXPECT_EQ(boundingBox(line()), (Box{0.0, 5.0, 0.0, 0.0}));
}

} // namespace
} // namespace tether::partition
