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

}  // namespace
}  // namespace symskel::core
