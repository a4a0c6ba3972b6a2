#include "symskel/core/skeleton_refine.h"

#include "fixtures.h"
#include "symskel/core/skeleton_graph.h"

#include <gtest/gtest.h>

namespace symskel::core {
namespace {

TEST(SkeletonRefine, SpacingIsOnePercentOfTheMaximalPathLength) {
  const Skeleton input = testfix::stickFigure();
  const RefinedSkeleton refined = refineSkeleton(input, RefineOptions{});
  const double longest = geodesicDistances(input).maxCoeff();
  EXPECT_NEAR(refined.maxPathLength, longest, 1e-12);
  EXPECT_NEAR(refined.spacing, 0.01 * longest, 1e-12);
  // Refinement keeps path lengths; every new bone is about h long.
  EXPECT_NEAR(geodesicDistances(refined.skeleton).maxCoeff(), longest, 1e-9);
  for (const auto& [a, b] : refined.skeleton.edges) {
    const double length = (refined.skeleton.nodes[a] - refined.skeleton.nodes[b]).norm();
    EXPECT_GT(length, 0.66 * refined.spacing);
    EXPECT_LT(length, 1.5 * refined.spacing);
  }
  // Each bone of length L gets round(L / h) segments.
  int expectedNodes = input.nodeCount();
  for (const auto& [a, b] : input.edges) {
    expectedNodes += static_cast<int>(std::lround((input.nodes[a] - input.nodes[b]).norm() / refined.spacing)) - 1;
  }
  EXPECT_EQ(refined.skeleton.nodeCount(), expectedNodes);
}

TEST(SkeletonRefine, InputNodesComeFirstAndInsertedNodesRememberTheirBone) {
  const Skeleton input = testfix::ySkeleton();
  const RefinedSkeleton refined = refineSkeleton(input, RefineOptions{0.1});
  for (int i = 0; i < input.nodeCount(); ++i) {
    EXPECT_EQ(refined.inputNode[i], i);
    EXPECT_EQ(refined.skeleton.nodes[i], input.nodes[i]);
  }
  for (int r = input.nodeCount(); r < refined.skeleton.nodeCount(); ++r) {
    EXPECT_EQ(refined.inputNode[r], -1);
    const int e = refined.inputEdge[r];
    ASSERT_GE(e, 0);
    const Vec3 a = input.nodes[input.edges[e].first];
    const Vec3 b = input.nodes[input.edges[e].second];
    // On the segment a–b.
    EXPECT_NEAR((refined.skeleton.nodes[r] - a).norm() + (refined.skeleton.nodes[r] - b).norm(), (b - a).norm(), 1e-9);
  }
  const SkeletonTopology topology = analyseTopology(refined.skeleton);
  EXPECT_EQ(topology.junctions, std::vector<int>({0}));
  EXPECT_EQ(topology.terminals, std::vector<int>({1, 2, 3}));
}

}  // namespace
}  // namespace symskel::core
