#include "symskel/core/point_map.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <random>

namespace symskel::core {
namespace {

TEST(PointMap, FitReflectionRecoversAMirror) {
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0, 1);
  const Vec3 normal = Vec3(0.3, -0.2, 0.9).normalized();
  const double offset = 0.4;
  const Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity() - 2 * normal * normal.transpose();
  std::vector<Vec3> from;
  std::vector<Vec3> to;
  for (int i = 0; i < 30; ++i) {
    const Vec3 p(g(rng), g(rng), g(rng));
    from.push_back(p);
    to.push_back(mirror * p + 2 * offset * normal);
  }
  Eigen::Matrix3d rotation;
  Vec3 translation;
  double ratio = 0;
  ASSERT_TRUE(fitReflection(from, to, std::vector<double>(30, 1.0), rotation, translation, &ratio));
  EXPECT_NEAR(rotation.determinant(), -1.0, 1e-9);
  EXPECT_TRUE(rotation.isApprox(mirror, 1e-9));
  EXPECT_TRUE(translation.isApprox(2 * offset * normal, 1e-9));
  EXPECT_GT(ratio, 0.1);
}

TEST(PointMap, PlanarCorrespondencesGiveTheInPlaneMirror) {
  // Left/right points of a flat figure in z = 0: the best reflection keeps z (front stays front).
  std::vector<Vec3> from = {Vec3(-1, 0, 0), Vec3(-2, 1, 0), Vec3(-1, 3, 0), Vec3(0, 2, 0)};
  std::vector<Vec3> to;
  for (const Vec3& p : from) to.emplace_back(-p.x(), p.y(), p.z());
  Eigen::Matrix3d rotation;
  Vec3 translation;
  ASSERT_TRUE(fitReflection(from, to, std::vector<double>(from.size(), 1.0), rotation, translation));
  EXPECT_TRUE(rotation.isApprox(Vec3(-1, 1, 1).asDiagonal().toDenseMatrix(), 1e-9)) << rotation;
}

TEST(PointMap, DegenerateInputIsRefused) {
  Eigen::Matrix3d rotation;
  Vec3 translation;
  EXPECT_FALSE(fitReflection({Vec3(1, 2, 3)}, {Vec3(1, 2, 3)}, {1.0}, rotation, translation));
}

}  // namespace
}  // namespace symskel::core
