#include "symskel/core/skeleton_graph.h"

#include "fixtures.h"
#include "symskel/core/error.h"

#include <gtest/gtest.h>

namespace symskel::core {
namespace {

TEST(SkeletonGraph, ASkeletonFitsItsCloudButNotAnotherScaleOrPlace) {
  Skeleton skeleton;
  skeleton.nodes = {Vec3(0, 0, 0), Vec3(0, 8, 0), Vec3(-3, 4, 0), Vec3(3, 4, 0)};
  skeleton.edges = {{0, 1}, {1, 2}, {1, 3}};
  std::vector<Vec3> cloud;
  for (int i = 0; i <= 10; ++i) {
    for (const double x : {-4.0, 4.0}) cloud.emplace_back(x, i, 1.0);
  }
  EXPECT_TRUE(skeletonFitsCloud(skeleton, cloud));
  Skeleton unitBox = skeleton;
  for (Vec3& node : unitBox.nodes) node /= 50.0;  // normalised: far too small
  EXPECT_FALSE(skeletonFitsCloud(unitBox, cloud));
  Skeleton elsewhere = skeleton;
  for (Vec3& node : elsewhere.nodes) node += Vec3(100, 0, 0);
  EXPECT_FALSE(skeletonFitsCloud(elsewhere, cloud));
  EXPECT_TRUE(skeletonFitsCloud(Skeleton{}, cloud));
  // Foreign (what the studio and `symskel detect` refuse): elsewhere, or far larger; not merely short.
  EXPECT_FALSE(skeletonForeignToCloud(skeleton, cloud));
  EXPECT_FALSE(skeletonForeignToCloud(unitBox, cloud));  // 0.02 ×: a compact shape's skeleton may be that short
  EXPECT_TRUE(skeletonForeignToCloud(elsewhere, cloud));
  Skeleton huge = skeleton;
  for (Vec3& node : huge.nodes) node *= 5.0;
  EXPECT_TRUE(skeletonForeignToCloud(huge, cloud));
  Skeleton tiny = skeleton;
  for (Vec3& node : tiny.nodes) node = node / 1000.0 + Vec3(0, 4, 0);
  EXPECT_TRUE(skeletonForeignToCloud(tiny, cloud));
  EXPECT_FALSE(skeletonForeignToCloud(Skeleton{}, cloud));
  // The same at any scale: a cloud and its skeleton shrunk by 1e-18 fit as well (an absolute floor refused them).
  for (const double scale : {1e-18, 1e-99, 1e18}) {
    Skeleton scaled = skeleton;
    for (Vec3& node : scaled.nodes) node *= scale;
    std::vector<Vec3> scaledCloud = cloud;
    for (Vec3& p : scaledCloud) p *= scale;
    EXPECT_TRUE(skeletonFitsCloud(scaled, scaledCloud)) << scale;
    EXPECT_FALSE(skeletonForeignToCloud(scaled, scaledCloud)) << scale;
  }
}

TEST(SkeletonGraph, GeodesicsFollowTheBones) {
  const Eigen::MatrixXd d = geodesicDistances(testfix::ySkeleton());
  EXPECT_NEAR(d(1, 2), 2 * std::sqrt(2.0), 1e-12);  // arm to arm through the junction
  EXPECT_NEAR(d(1, 3), std::sqrt(2.0) + 1.5, 1e-12);
  EXPECT_NEAR(d(0, 0), 0.0, 0.0);
  EXPECT_TRUE(d.isApprox(d.transpose()));
}

TEST(SkeletonGraph, TopologyOfAY) {
  const SkeletonTopology t = analyseTopology(testfix::ySkeleton());
  EXPECT_EQ(t.junctions, std::vector<int>({0}));
  EXPECT_EQ(t.terminals, std::vector<int>({1, 2, 3}));
  ASSERT_EQ(t.branches.size(), 3u);
  EXPECT_EQ(t.branchesOfNode[0].size(), 3u);  // the junction lies on every branch
  EXPECT_FALSE(shareBranch(t, 1, 2));
  EXPECT_TRUE(shareBranch(t, 0, 2));
}

TEST(SkeletonGraph, ChainsBetweenJunctionsAreOneBranch) {
  Skeleton s = testfix::stickFigure();
  // Insert a node in the middle of the spine 0–1: the spine stays a single branch.
  s.nodes.emplace_back(0, 0.5, 0);
  s.edges[0] = {0, 7};
  s.edges.emplace_back(7, 1);
  const SkeletonTopology t = analyseTopology(s);
  EXPECT_EQ(t.junctions, std::vector<int>({0, 1}));
  EXPECT_EQ(t.terminals.size(), 5u);
  EXPECT_EQ(t.branches.size(), 6u);
  EXPECT_TRUE(shareBranch(t, 0, 7));
  EXPECT_TRUE(shareBranch(t, 7, 1));
  EXPECT_FALSE(shareBranch(t, 3, 4));
}

TEST(SkeletonGraph, CycleWithoutJunctionIsOneBranch) {
  Skeleton s;
  s.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  s.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  const SkeletonTopology t = analyseTopology(s);
  ASSERT_EQ(t.branches.size(), 1u);
  EXPECT_EQ(t.branches[0].size(), 4u);
}

TEST(SkeletonGraph, ValidationRejectsUnusableSkeletons) {
  Skeleton single;
  single.nodes = {Vec3(0, 0, 0)};
  EXPECT_THROW(validateSkeleton(single, "s.cg"), InputError);

  Skeleton loop = testfix::ySkeleton();
  loop.edges.emplace_back(2, 2);
  EXPECT_THROW(validateSkeleton(loop, "s.cg"), InputError);

  Skeleton outOfRange = testfix::ySkeleton();
  outOfRange.edges.emplace_back(0, 9);
  EXPECT_THROW(validateSkeleton(outOfRange, "s.cg"), InputError);

  Skeleton disconnected = testfix::ySkeleton();
  disconnected.nodes.emplace_back(5, 5, 5);
  disconnected.nodes.emplace_back(6, 5, 5);
  disconnected.edges.emplace_back(4, 5);
  try {
    validateSkeleton(disconnected, "s.cg");
    FAIL() << "disconnected skeleton accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("--largest-component"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("s.cg"), std::string::npos);
  }
  Skeleton nan = testfix::ySkeleton();
  nan.nodes[1].x() = std::nan("");
  EXPECT_THROW(validateSkeleton(nan, "s.cg"), InputError);
  EXPECT_NO_THROW(validateSkeleton(testfix::ySkeleton(), "s.cg"));
}

TEST(SkeletonGraph, LargestComponentKeepsTheBiggestPiece) {
  Skeleton s = testfix::ySkeleton();
  s.nodes.emplace_back(5, 5, 5);
  s.nodes.emplace_back(6, 5, 5);
  s.edges.emplace_back(4, 5);
  std::vector<int> kept;
  const Skeleton largest = largestComponent(s, &kept);
  EXPECT_EQ(largest.nodeCount(), 4);
  EXPECT_EQ(largest.edges.size(), 3u);
  EXPECT_EQ(kept, std::vector<int>({0, 1, 2, 3}));
}

TEST(SkeletonGraph, DuplicateEdgesAreMerged) {
  Skeleton s = testfix::ySkeleton();
  s.edges.emplace_back(1, 0);
  EXPECT_EQ(withUniqueEdges(s).edges.size(), 3u);
}

}  // namespace
}  // namespace symskel::core
