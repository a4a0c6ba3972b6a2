#include "symskel/core/skeleton_refine.h"

#include "fixtures.h"
#include "symskel/core/error.h"
#include "symskel/core/skeleton_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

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

void expectValidSkeleton(const Skeleton& skeleton) {
  std::set<std::pair<int, int>> seen;
  for (const auto& [a, b] : skeleton.edges) {
    EXPECT_NE(a, b) << "a bone from a node to itself";
    EXPECT_TRUE(seen.insert({std::min(a, b), std::max(a, b)}).second) << "bone " << a << "-" << b << " twice";
  }
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(skeleton, component), 1);
}

// §3.1 asks adjacent nodes about h apart: an over-dense skeleton (every bone of the stick figure in 300 pieces,
// 1,800 nodes) is decimated to what refining the coarse one gives.
TEST(SkeletonRefine, AnOverDenseSkeletonIsDecimatedToTheSpacing) {
  const Skeleton coarse = testfix::stickFigure();
  const Skeleton dense = testfix::densified(coarse, 300);
  const RefinedSkeleton fromCoarse = refineSkeleton(coarse, RefineOptions{});
  const RefinedSkeleton fromDense = refineSkeleton(dense, RefineOptions{});
  EXPECT_NEAR(fromDense.maxPathLength, fromCoarse.maxPathLength, 1e-9);  // straight bones: the chords are exact
  const double h = fromDense.spacing;
  EXPECT_GT(fromDense.droppedNodes, dense.nodeCount() - 2 * fromCoarse.skeleton.nodeCount());
  EXPECT_NEAR(fromDense.skeleton.nodeCount(), fromCoarse.skeleton.nodeCount(), 0.1 * fromCoarse.skeleton.nodeCount());
  for (const auto& [a, b] : fromDense.skeleton.edges) {
    const double length = (fromDense.skeleton.nodes[a] - fromDense.skeleton.nodes[b]).norm();
    EXPECT_GT(length, 0.5 * h);
    EXPECT_LT(length, 1.5 * h);
  }
  expectValidSkeleton(fromDense.skeleton);
  const SkeletonTopology topology = analyseTopology(fromDense.skeleton);
  EXPECT_EQ(topology.terminals.size(), 5u);
  EXPECT_EQ(topology.junctions.size(), 2u);
  // The kept input nodes come first (every node of degree ≠ 2 among them); every input node has a refined node
  // within about h/2 of it.
  const int kept = dense.nodeCount() - fromDense.droppedNodes;
  for (int r = 0; r < kept; ++r) {
    ASSERT_GE(fromDense.inputNode[r], 0);
    EXPECT_EQ(fromDense.skeleton.nodes[r], dense.nodes[fromDense.inputNode[r]]);
    EXPECT_EQ(fromDense.nodeOfInput[fromDense.inputNode[r]], r);
  }
  for (int v = 0; v < coarse.nodeCount(); ++v)
    EXPECT_EQ(fromDense.skeleton.nodes[fromDense.nodeOfInput[v]], dense.nodes[v]);
  ASSERT_EQ(fromDense.nodeOfInput.size(), dense.nodes.size());
  for (int v = 0; v < dense.nodeCount(); ++v) {
    EXPECT_LT((fromDense.skeleton.nodes[fromDense.nodeOfInput[v]] - dense.nodes[v]).norm(), 0.6 * h) << v;
  }
  // Inserted nodes name a bone between two kept input nodes.
  for (int r = kept; r < fromDense.skeleton.nodeCount(); ++r) {
    EXPECT_EQ(fromDense.inputNode[r], -1);
    ASSERT_GE(fromDense.inputEdge[r], 0);
    const auto [a, b] = fromDense.inputEdges[fromDense.inputEdge[r]];
    EXPECT_GE(fromDense.nodeOfInput[a], 0);
    EXPECT_LT(fromDense.nodeOfInput[a], kept);
    EXPECT_LT(fromDense.nodeOfInput[b], kept);
  }
  // Without decimation (the paper's literal step) every input node stays.
  const RefinedSkeleton literal = refineSkeleton(dense, RefineOptions{.decimate = false});
  EXPECT_EQ(literal.droppedNodes, 0);
  EXPECT_EQ(literal.skeleton.nodeCount(), dense.nodeCount());
}

// A skeleton whose bones are all at least h/2 long (every skeleton the paper shows) is refined as before.
TEST(SkeletonRefine, DecimationLeavesACoarseSkeletonAlone) {
  for (const Skeleton& input : {testfix::stickFigure(), testfix::ySkeleton()}) {
    const RefinedSkeleton decimated = refineSkeleton(input, RefineOptions{});
    const RefinedSkeleton literal = refineSkeleton(input, RefineOptions{.decimate = false});
    EXPECT_EQ(decimated.droppedNodes, 0);
    EXPECT_EQ(decimated.skeleton.nodes, literal.skeleton.nodes);
    EXPECT_EQ(decimated.skeleton.edges, literal.skeleton.edges);
    EXPECT_EQ(decimated.inputEdges, input.edges);
  }
}

// Cycles: a dense ring (no node of degree ≠ 2) and a "theta" (two junctions joined by three dense chains, two
// of them the same length) keep a node on each loop, so that no bone is doubled or joins a node to itself.
TEST(SkeletonRefine, DecimationKeepsEveryLoop) {
  Skeleton ring;
  const int count = 2000;
  for (int k = 0; k < count; ++k) {
    const double angle = 2 * M_PI * k / count;
    ring.nodes.emplace_back(std::cos(angle), std::sin(angle), 0);
    ring.edges.emplace_back(k, (k + 1) % count);
  }
  const RefinedSkeleton refinedRing = refineSkeleton(ring, RefineOptions{});
  expectValidSkeleton(refinedRing.skeleton);
  EXPECT_NEAR(refinedRing.maxPathLength, M_PI, 1e-3);
  EXPECT_NEAR(refinedRing.skeleton.nodeCount(), 200, 10);  // circumference 2π, h = 0.01 π

  Skeleton theta;
  theta.nodes = {Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(-2, 0, 0)};
  theta.edges = {{0, 2}, {2, 1}, {0, 3}, {3, 1}, {0, 1}, {4, 0}};
  const Skeleton denseTheta = testfix::densified(theta, 400);
  const RefinedSkeleton refinedTheta = refineSkeleton(denseTheta, RefineOptions{});
  expectValidSkeleton(refinedTheta.skeleton);
  EXPECT_GT(refinedTheta.droppedNodes, 0);
  // The chords cut the corners of the bent chains (at (0, ±1)): shorter by less than h.
  const double longest = geodesicDistances(denseTheta).maxCoeff();
  EXPECT_LE(refinedTheta.maxPathLength, longest);
  EXPECT_GT(refinedTheta.maxPathLength, 0.99 * longest);
}

TEST(SkeletonRefine, MaximalPathLengthIsTheLargestGeodesicDistance) {
  Skeleton theta;
  theta.nodes = {Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1.5, 0), Vec3(-2, 0.3, 0)};
  theta.edges = {{0, 2}, {2, 1}, {0, 3}, {3, 1}, {4, 0}};
  for (const Skeleton& skeleton : {testfix::stickFigure(), testfix::densified(testfix::stickFigure(), 20), theta}) {
    EXPECT_NEAR(maximalPathLength(skeleton), geodesicDistances(skeleton).maxCoeff(), 1e-9);
  }
}

// Issue 25: a complete graph on 30 nodes (a 5 kB file) refined to 29,499 nodes and every N×N stage after it took
// minutes and 6.8 GB. The count is known before anything is inserted: refused with the bound named.
TEST(RefineSkeleton, RefusesARefinementBeyondTheNodeBound) {
  Skeleton complete;
  const int n = 30;
  for (int k = 0; k < n; ++k) {
    const double z = 1 - 2 * (k + 0.5) / n;
    const double r = std::sqrt(1 - z * z);
    const double phi = k * 2.399963229728653;  // the golden angle: points spread over the sphere
    complete.nodes.emplace_back(40 * r * std::cos(phi), 40 * r * std::sin(phi), 40 * z);
  }
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) complete.edges.emplace_back(a, b);
  }
  try {
    static_cast<void>(refineSkeleton(complete, RefineOptions{}));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("more than the 5000 the detection is bounded to"), std::string::npos)
        << error.what();
  }
  // Fewer bones of the same length stay below it.
  complete.edges.resize(40);
  EXPECT_LE(refineSkeleton(complete, RefineOptions{}).skeleton.nodes.size(), kMaxRefinedNodes);
}

}  // namespace
}  // namespace symskel::core
