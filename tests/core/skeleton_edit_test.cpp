#include "symskel/core/skeleton_edit.h"

#include "symskel/core/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace symskel::core {
namespace {

// A Y: 0 - 1, 1 - 2, 1 - 3; points 0..3 map to nodes 0..3, point 4 is unmapped.
Skeleton yShape() {
  Skeleton skeleton;
  skeleton.nodes = {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(-1, 2, 0), Vec3(1, 2, 0)};
  skeleton.edges = {{0, 1}, {1, 2}, {1, 3}};
  return skeleton;
}
const std::vector<int> kMap = {0, 1, 2, 3, -1};

TEST(SkeletonEdit, DeletingANodeRemovesItsEdgesAndRenumbersTheRest) {
  const EditedSkeleton out = deleteNode(yShape(), kMap, 2);
  EXPECT_EQ(out.skeleton.nodeCount(), 3);
  EXPECT_EQ(out.skeleton.edges, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
  EXPECT_EQ(out.skeleton.nodes[2], Vec3(1, 2, 0));
  EXPECT_EQ(out.surfaceMap, (std::vector<int>{0, 1, -1, 2, -1}));
}

TEST(SkeletonEdit, MergingMovesTheNodeToTheMidpointAndKeepsOneEdgePerPair) {
  const EditedSkeleton out = mergeNodes(yShape(), kMap, 2, 3);
  EXPECT_EQ(out.skeleton.nodeCount(), 3);
  EXPECT_EQ(out.skeleton.nodes[2], Vec3(0, 2, 0));
  EXPECT_EQ(out.skeleton.edges, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
  EXPECT_EQ(out.surfaceMap, (std::vector<int>{0, 1, 2, 2, -1}));
}

TEST(SkeletonEdit, EdgesAreAddedAndDeleted) {
  const EditedSkeleton added = addEdge(yShape(), kMap, 2, 3);
  EXPECT_EQ(added.skeleton.edges.size(), 4u);
  const EditedSkeleton removed = deleteEdge(added.skeleton, added.surfaceMap, 3, 2);
  EXPECT_EQ(removed.skeleton.edges, yShape().edges);
  EXPECT_EQ(removed.surfaceMap, kMap);
}

TEST(SkeletonEdit, MovingANodeKeepsTheGraph) {
  const EditedSkeleton out = moveNode(yShape(), kMap, 0, Vec3(0, -1, 0));
  EXPECT_EQ(out.skeleton.nodes[0], Vec3(0, -1, 0));
  EXPECT_EQ(out.skeleton.edges, yShape().edges);
}

TEST(SkeletonEdit, AnEditThatDoesNotApplyIsAParameterError) {
  EXPECT_THROW((void)deleteNode(yShape(), kMap, 7), ParameterError);
  EXPECT_THROW((void)deleteEdge(yShape(), kMap, 0, 2), ParameterError);
  EXPECT_THROW((void)addEdge(yShape(), kMap, 0, 1), ParameterError);
  EXPECT_THROW((void)addEdge(yShape(), kMap, 1, 1), ParameterError);
  EXPECT_THROW((void)mergeNodes(yShape(), kMap, 1, 1), ParameterError);
  EXPECT_THROW((void)moveNode(yShape(), kMap, 0, Vec3(std::nan(""), 0, 0)), ParameterError);
}

}  // namespace
}  // namespace symskel::core
