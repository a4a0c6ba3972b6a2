#include "symskel/core/regions.h"

#include "fixtures.h"
#include "symskel/core/skeleton_graph.h"

#include <gtest/gtest.h>

namespace symskel::core {
namespace {

TEST(Regions, PairClustersSplitIntoTwoSidesAndSelfClustersStayWhole) {
  const Skeleton skeleton = testfix::stickFigure();
  const Eigen::MatrixXd geodesics = geodesicDistances(skeleton);
  // Samples: two on each hand (nodes 3, 4), mapped across; two on the head and chest, mapped onto themselves.
  const std::vector<int> labels = {0, 0, 0, 0, 1, 1};
  const std::vector<int> sampleNode = {3, 4, 3, 4, 2, 1};
  const std::vector<int> partnerNode = {4, 3, 4, 3, 2, 1};
  RegionInputs in{&labels, &sampleNode, &partnerNode, &skeleton, &geodesics, 0.1};
  const RegionResult result = extractRegions(in, RegionOptions{});
  ASSERT_EQ(result.regions.size(), 3u);
  const Region& left = result.regions[0];
  const Region& right = result.regions[1];
  EXPECT_EQ(left.kind, RegionKind::Pair);
  EXPECT_EQ(left.partner, 1);
  EXPECT_EQ(right.partner, 0);
  EXPECT_EQ(left.samples, std::vector<int>({0, 2}));
  EXPECT_EQ(right.samples, std::vector<int>({1, 3}));
  EXPECT_EQ(result.regions[2].kind, RegionKind::Self);
  EXPECT_EQ(result.regions[2].partner, -1);
  EXPECT_EQ(result.regionOfSample, std::vector<int>({0, 1, 0, 1, 2, 2}));
}

TEST(Regions, UnclusteredSamplesHaveNoRegion) {
  const Skeleton skeleton = testfix::stickFigure();
  const Eigen::MatrixXd geodesics = geodesicDistances(skeleton);
  const std::vector<int> labels = {-1, 0};
  const std::vector<int> sampleNode = {3, 2};
  const std::vector<int> partnerNode = {-1, 2};
  RegionInputs in{&labels, &sampleNode, &partnerNode, &skeleton, &geodesics, 0.1};
  const RegionResult result = extractRegions(in, RegionOptions{});
  EXPECT_EQ(result.regionOfSample[0], -1);
  EXPECT_EQ(result.regions.size(), 1u);
}

// Beyond the paper (scale, scm.max_samples): a sample after the core takes a core sample of its own limb even where
// another limb's is nearer, and the nearest one when its limb has none.
TEST(Regions, LaterSamplesTakeTheNearestCoreSampleOfTheirOwnLimb) {
  Skeleton skeleton;
  // Two parallel bones 0–1 and 2–3 0.3 apart, and a lone node 4.
  skeleton.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0.3, 0), Vec3(1, 0.3, 0), Vec3(3, 0, 0)};
  skeleton.edges = {{0, 1}, {2, 3}};
  const std::vector<Vec3> samples = {Vec3(0, 0, 0),     Vec3(0, 0.3, 0),    Vec3(1, 0, 0),
                                     Vec3(0.1, 0.2, 0), Vec3(0.9, 0.25, 0), Vec3(3, 0, 0)};
  const std::vector<int> sampleNode = {0, 2, 1, 0, 3, 4};
  const std::vector<int> core = nearestCoreSamples(3, samples, sampleNode, skeleton);
  ASSERT_EQ(core.size(), 6u);
  EXPECT_EQ(core[0], 0);
  EXPECT_EQ(core[1], 1);
  EXPECT_EQ(core[2], 2);
  EXPECT_EQ(core[3], 0);  // sample 1 (node 2, the other bone) is nearer
  EXPECT_EQ(core[4], 1);  // sample 2 (node 1) is nearer; node 2 is node 3's neighbour
  EXPECT_EQ(core[5], 2);  // no core sample on node 4 or a neighbour of it: the nearest
  // Without a core, or with every sample in it: each sample is its own.
  EXPECT_EQ(nearestCoreSamples(6, samples, sampleNode, skeleton), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(nearestCoreSamples(0, samples, sampleNode, skeleton), (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

}  // namespace
}  // namespace symskel::core
