#include "symskel/io/skeleton_io.h"

#include "io_test_support.h"
#include "symskel/core/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace symskel::io {
namespace {

using ::testing::HasSubstr;
using testing::inputErrorOf;
using testing::sharedData;
using testing::TempDir;

using Edges = std::vector<std::pair<int, int>>;

/// A Y-shaped skeleton with coordinates that need all 17 digits.
core::Skeleton ySkeleton() {
  core::Skeleton s;
  s.nodes = {{0.1, 0.2, 0.3}, {1.0 / 3.0, -2e-7, 12345.678901234567}, {-1, 0, 0}, {0, -1, 1e300}};
  s.edges = {{0, 1}, {0, 2}, {0, 3}};
  return s;
}

TEST(ReadSkeleton, RealSimplejointCg) {
  SKIP_WITHOUT_SHARED_DATA();
  const core::Skeleton s = readSkeleton(sharedData("paper_models/simplejoint_v4770_skeleton.cg"));
  EXPECT_EQ(s.nodeCount(), 16);
  ASSERT_EQ(s.edges.size(), 15u);
  EXPECT_EQ(s.edges[1], std::make_pair(0, 14));
  EXPECT_EQ(s.nodes[0], core::Vec3(0.210397, 0.330643, -0.002183));
}

TEST(ReadSkeleton, RealTestAnimationParentList) {
  SKIP_WITHOUT_SHARED_DATA();
  const core::Skeleton s = readSkeleton(sharedData("paper_models/test_animation.skeleton"));
  EXPECT_EQ(s.nodeCount(), 18);
  EXPECT_EQ(s.edges.size(), 17u);
  EXPECT_EQ(s.edges[0], std::make_pair(1, 0));
}

TEST(ReadSkeleton, RealElephantTgf) {
  SKIP_WITHOUT_SHARED_DATA();
  const core::Skeleton s = readSkeleton(sharedData("meshes/elephant.tgf"));
  EXPECT_EQ(s.nodeCount(), 25);
  EXPECT_EQ(s.edges.size(), 24u);
  EXPECT_EQ(s.edges[6], std::make_pair(3, 7));
}

TEST(WriteSkeleton, CgAndPlyRoundTripExactly) {
  TempDir dir;
  for (const char* name : {"y.cg", "y.ply"}) {
    writeSkeleton(dir / name, ySkeleton());
    const core::Skeleton back = readSkeleton(dir / name);
    EXPECT_EQ(back.nodes, ySkeleton().nodes) << name;
    EXPECT_EQ(back.edges, ySkeleton().edges) << name;
  }
  EXPECT_THROW(writeSkeleton(dir / "y.swc", ySkeleton()), OutputError);
}

TEST(ReadSkeleton, ObjPolylinesWithRelativeIndices) {
  TempDir dir;
  const core::Skeleton s = readSkeleton(dir.write("s.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nl 1 2 3\nv 0 1 0\nl -1 1\n"));
  EXPECT_EQ(s.nodeCount(), 4);
  EXPECT_EQ(s.edges, (Edges{{0, 1}, {1, 2}, {3, 0}}));
}

TEST(ReadSkeleton, Utf8ByteOrderMarkIsSkipped) {
  TempDir dir;
  const core::Skeleton s = readSkeleton(dir.write("s.obj", "\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nl 1 2\n"));
  EXPECT_EQ(s.nodeCount(), 2);
  EXPECT_EQ(s.nodes[0], core::Vec3(0, 0, 0));
}

TEST(ReadSkeleton, BinaryPlyWithEdgeElement) {
  TempDir dir;
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for (float c : {0.0f, 0.0f, 0.0f, 1.0f, 2.0f, 3.0f}) testing::appendBytes(bytes, c, true);
  for (std::int32_t i : {1, 0}) testing::appendBytes(bytes, i, true);
  const core::Skeleton s = readSkeleton(dir.write("b.ply", bytes));
  EXPECT_EQ(s.nodes[1], core::Vec3(1, 2, 3));
  EXPECT_EQ(s.edges, (Edges{{1, 0}}));
}

TEST(ReadSkeleton, CgalPolylinesMergeSharedEndPoints) {
  TempDir dir;
  // Two bones meeting at (1, 0, 0), the second one's copy off by 1e-12 (< 1e-9 × diagonal), and a zero-length
  // segment that is dropped.
  const core::Skeleton s = readSkeleton(
      dir.write("s.polylines.txt", "3 0 0 0 0.5 0 0 1 0 0\n3 1.000000000001 0 0 1 1 0 1 1 0\n2 1 0 0 1 0 -1\n"));
  EXPECT_EQ(s.nodeCount(), 5);
  EXPECT_EQ(s.edges, (Edges{{0, 1}, {1, 2}, {2, 3}, {2, 4}}));
}

TEST(ReadSkeleton, SwcWithArbitraryIds) {
  TempDir dir;
  const core::Skeleton s = readSkeleton(dir.write("n.swc",
                                                  "# neuron\n10 1 0 0 0 1 -1\n7 3 1 0 0 1 10\n"
                                                  "42 3 2 0 0 1 7\n"));
  EXPECT_EQ(s.nodeCount(), 3);
  EXPECT_EQ(s.edges, (Edges{{1, 0}, {2, 1}}));
}

TEST(SurfaceMap, RoundTripAndChecks) {
  TempDir dir;
  const std::vector<int> map{0, 3, -1, 2};
  writeSurfaceMap(dir / "m.txt", map);
  EXPECT_EQ(readSurfaceMap(dir / "m.txt", 4, 4), map);
  EXPECT_THAT(inputErrorOf([&] { (void)readSurfaceMap(dir / "m.txt", 5, 4); }),
              HasSubstr("m.txt:4: expected 5 lines (one per point), found 4"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSurfaceMap(dir / "m.txt", 3, 4); }),
              HasSubstr("m.txt:4: expected 3 lines (one per point), found more"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSurfaceMap(dir / "m.txt", 4, 3); }),
              HasSubstr("m.txt:2: node 3 is out of range"));
}

// ---- one test per class of bad input -----------------------------------------------------------------------

TEST(ReadSkeletonRejects, MissingFile) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir / "none.cg"); }), HasSubstr("none.cg: no such file"));
}

TEST(ReadSkeletonRejects, EmptyFile) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("e.tgf", "")); }), HasSubstr("e.tgf: the file is empty"));
}

TEST(ReadSkeletonRejects, UnknownExtensionListsSupported) {
  TempDir dir;
  const std::string message = inputErrorOf([&] { (void)readSkeleton(dir.write("s.bvh", "x")); });
  EXPECT_THAT(message, HasSubstr("s.bvh: unknown skeleton extension '.bvh'"));
  EXPECT_THAT(message, HasSubstr(".polylines.txt"));
}

TEST(ReadSkeletonRejects, ZeroBasedIndicesInCg) {
  TempDir dir;
  EXPECT_THAT(
      inputErrorOf([&] { (void)readSkeleton(dir.write("z.cg", "# D:3 NV:2 NE:1\nv 0 0 0\nv 1 0 0\ne 0 1\n")); }),
      HasSubstr("z.cg:4: found node index 0, but indices are 1-based"));
}

TEST(ReadSkeletonRejects, EdgeOutOfRange) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("r.cg", "v 0 0 0\nv 1 0 0\ne 1 3\n")); }),
              HasSubstr("r.cg:3: node 3 is out of range"));
  EXPECT_THAT(inputErrorOf([&] {
                (void)readSkeleton(dir.write("r.ply",
                                             "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                             "property float y\nproperty float z\nelement edge 1\n"
                                             "property int vertex1\nproperty int vertex2\nend_header\n"
                                             "0 0 0\n1 0 0\n0 2\n"));
              }),
              HasSubstr("r.ply:13: edge 0: node 2 is out of range"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("r.swc", "1 0 0 0 0 1 -1\n2 0 1 0 0 1 5\n")); }),
              HasSubstr("r.swc:2: node 5 is out of range: no node has that id"));
}

TEST(ReadSkeletonRejects, SelfLoop) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("l.tgf", "1 0 0 0\n2 1 0 0\n#\n1 2\n2 2\n")); }),
              HasSubstr("l.tgf:5: self-loop"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("l.obj", "v 0 0 0\nv 1 0 0\nl 1 2 2\n")); }),
              HasSubstr("l.obj:3: self-loop"));
}

TEST(ReadSkeletonRejects, FewerThanTwoNodes) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("one.skeleton", "0 1 2 3 -1\n")); }),
              HasSubstr("one.skeleton: expected a skeleton of at least 2 nodes, found 1"));
}

TEST(ReadSkeletonRejects, HeaderCountThatLies) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] {
                (void)readSkeleton(dir.write("h.cg",
                                             "# D:3 NV:1000000 NE:1\nv 0 0 0\nv 1 0 0\n"
                                             "e 1 2\n"));
              }),
              HasSubstr("h.cg:1: the header declares NV:1000000, but the file has 2 'v' lines"));
}

TEST(ReadSkeletonRejects, NonNumericAndNonFinite) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("t.skeleton", "0 0 0 0 -1\n1 0 zero 0 0\n")); }),
              HasSubstr("t.skeleton:2: expected a number for the node y, found 'zero'"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("i.cg", "v 0 0 inf\nv 1 0 0\ne 1 2\n")); }),
              HasSubstr("i.cg:1: expected a finite number for the node z, found 'inf'"));
}

TEST(ReadSkeletonRejects, MalformedLines) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("m.cg", "v 0 0 0\nv 1 0 0\nedge 1 2\n")); }),
              HasSubstr("m.cg:3: expected 'v x y z' or 'e i j'"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("m.polylines.txt", "2 0 0 0 1 0\n")); }),
              HasSubstr("m.polylines.txt:1: expected 1 + 3 * 2 = 7 numbers"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSkeleton(dir.write("d.swc", "1 0 0 0 0 1 -1\n1 0 1 0 0 1 -1\n")); }),
              HasSubstr("d.swc:2: node id 1 is defined twice (first on line 1)"));
}

}  // namespace
}  // namespace symskel::io
