#include "symskel/core/node_features.h"

#include "fixtures.h"

#include <gtest/gtest.h>

namespace symskel::core {
namespace {

TEST(NodeFeatures, SdfIsTheMeanDistanceToAssociatedPoints) {
  const Skeleton y = testfix::ySkeleton();
  // Four points at distance 0.2 around node 1, two at 0.5 around node 2, none near node 3.
  std::vector<Vec3> points = {y.nodes[1] + Vec3(0.2, 0, 0), y.nodes[1] + Vec3(-0.2, 0, 0),
                              y.nodes[1] + Vec3(0, 0, 0.2), y.nodes[1] + Vec3(0, 0, -0.2),
                              y.nodes[2] + Vec3(0, 0, 0.5), y.nodes[2] + Vec3(0, 0, -0.5)};
  const std::vector<int> map = {1, 1, 1, 1, 2, 2};
  const Eigen::MatrixXd d = geodesicDistances(y);
  const NodeFeatures f = computeNodeFeatures(points, map, y, d, analyseTopology(y));
  EXPECT_NEAR(f.sdf[1], 0.2, 1e-12);
  EXPECT_NEAR(f.sdf[2], 0.5, 1e-12);
  EXPECT_EQ(f.pointCount[3], 0);
  EXPECT_EQ(f.pointCount[1], 4);
  EXPECT_NEAR(f.sdfMax, 0.5, 1e-12);
  // Node 0 has no points: it takes the value of the nearest node with points (1 and 2 tie at √2; 1 first).
  EXPECT_NEAR(f.sdf[0], 0.2, 1e-12);
}

TEST(NodeFeatures, DistanceProfilesAreSortedTerminalDistances) {
  const Skeleton y = testfix::ySkeleton();
  const Eigen::MatrixXd d = geodesicDistances(y);
  const std::vector<Vec3> points = {y.nodes[1]};
  const NodeFeatures f = computeNodeFeatures(points, {1}, y, d, analyseTopology(y));
  ASSERT_EQ(f.profiles.cols(), 3);
  // Node 1: (0, 2√2, √2 + 1.5) sorted.
  EXPECT_NEAR(f.profiles(1, 0), 0.0, 1e-12);
  EXPECT_NEAR(f.profiles(1, 1), 2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.profiles(1, 2), std::sqrt(2.0) + 1.5, 1e-12);
  // Mirror nodes have identical profiles.
  EXPECT_NEAR((f.profiles.row(1) - f.profiles.row(2)).norm(), 0.0, 1e-12);
  EXPECT_GT(f.maxProfileDifference, 0.0);
}

}  // namespace
}  // namespace symskel::core
