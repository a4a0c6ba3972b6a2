#include "symskel/core/surface_map.h"

#include "fixtures.h"
#include "symskel/core/error.h"

#include <gtest/gtest.h>

namespace symskel::core {
namespace {

TEST(SurfaceMap, NearestNodeAndTransferredMaps) {
  const Skeleton y = testfix::ySkeleton();
  const RefinedSkeleton refined = refineSkeleton(y, RefineOptions{0.1});
  const std::vector<Vec3> points = {Vec3(-0.5, 0.55, 0.05), Vec3(0.02, -1.4, 0)};
  const auto nearest = nearestNodeMap(points, refined.skeleton.nodes);
  EXPECT_LT((refined.skeleton.nodes[nearest[0]] - points[0]).norm(), 0.15);
  // A given mapping to input node 3 keeps the point on node 3's bone even if another bone were closer.
  const auto transferred = transferSurfaceMap(points, refined, {1, 3});
  EXPECT_TRUE(refined.inputNode[transferred[1]] == 3 || refined.inputEdge[transferred[1]] == 2);
  EXPECT_THROW((void)transferSurfaceMap(points, refined, {1}), InputError);
  EXPECT_THROW((void)transferSurfaceMap(points, refined, {1, 7}), InputError);
}

}  // namespace
}  // namespace symskel::core
