#include "symskel/core/point_map.h"

#include "symskel/core/skeleton_graph.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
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

// A spine along z (axis nodes) with two legs leaving it at a junction, the left swung 70° forward and the right
// 10° back (a stride: the pose an intrinsic symmetry must see through; the left foot ends higher). The mirror
// plane at the spine is x = 0.
struct Stride {
  Skeleton skeleton;
  std::vector<int> spine;
  VoteResult votes;
};

Stride stride() {
  Stride s;
  const Vec3 offset(0.3, 0.2, 0);  // off the origin, so that a wrong translation shows
  const auto add = [&](const Vec3& p) {
    s.skeleton.nodes.push_back(p + offset);
    return static_cast<int>(s.skeleton.nodes.size()) - 1;
  };
  for (int k = 0; k <= 40; ++k) s.spine.push_back(add(Vec3(0, 0, 0.05 * k)));
  for (int k = 0; k < 40; ++k) s.skeleton.edges.emplace_back(s.spine[k], s.spine[k + 1]);
  const int junction = s.spine[10];
  std::vector<int> legs[2];
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? -1.0 : 1.0;  // left at x < 0, swung forward (+z); right back
    const double angle = (side == 0 ? 70.0 : -10.0) * 3.14159265358979 / 180.0;
    int previous = junction;
    for (int k = 1; k <= 2; ++k) {  // the hip: straight out to the side
      const int node = add(Vec3(sign * 0.05 * k, 0, 0.5));
      s.skeleton.edges.emplace_back(previous, node);
      legs[side].push_back(previous = node);
    }
    for (int k = 1; k <= 10; ++k) {  // the leg, down and swung about the hip's axis (x)
      const int node = add(Vec3(sign * 0.1, -0.05 * k * std::cos(angle), 0.5 + 0.05 * k * std::sin(angle)));
      s.skeleton.edges.emplace_back(previous, node);
      legs[side].push_back(previous = node);
    }
  }
  for (std::size_t k = 0; k < legs[0].size(); ++k) s.votes.symmetricPairs.push_back({{legs[0][k], legs[1][k]}, 1.0});
  s.votes.axisNodes = s.spine;
  return s;
}

Vec3 mirrorNormal(const Eigen::Matrix3d& reflection) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(reflection);  // ascending: −1 first
  return solver.eigenvectors().col(0);
}

TEST(PointMap, AnArticulatedLimbDoesNotTurnTheAxisNodesMirrorPlane) {
  const Stride s = stride();
  const Eigen::MatrixXd geodesics = geodesicDistances(s.skeleton);
  std::vector<int> identity(s.skeleton.nodes.size());
  for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = static_cast<int>(i);
  PointMapInputs in;
  in.points = &s.skeleton.nodes;
  in.pointToNode = &identity;
  in.samples = &identity;
  in.skeleton = &s.skeleton;
  in.geodesics = &geodesics;
  in.spacing = 0.05;
  in.maxPathLength = geodesics.maxCoeff();
  in.votes = &s.votes;
  const auto tilt = [&](const PointMapOptions& options) {
    const PointMapResult map = computePointMap(in, options);
    double worst = 0;
    for (const int v : s.spine) {  // those whose window reaches the legs
      EXPECT_TRUE(map.nodeHasFit[v]);
      const Vec3& p = s.skeleton.nodes[v];
      if (options.axisPlane) EXPECT_LT((map.nodeRotation[v] * p + map.nodeTranslation[v] - p).norm(), 1e-9);
      if (std::abs(p.z() - 0.5) > 0.2) continue;
      worst = std::max(worst, std::acos(std::min(1.0, std::abs(mirrorNormal(map.nodeRotation[v]).x()))));
    }
    return worst * 180.0 / 3.14159265358979;
  };
  // Measured: 0.5° by default, 3.6° with the pairs unweighted by their distance from the axis, 7.5° with the
  // least-squares reflection of the pairs (the other nodes' fit), which weights the feet by their lever arm.
  PointMapOptions options;
  ASSERT_TRUE(options.axisPlane);
  EXPECT_LT(tilt(options), 1.0);
  options.axisRootScale = 0;
  const double unweighted = tilt(options);
  options.axisPlane = false;
  const double leastSquares = tilt(options);
  EXPECT_GT(leastSquares, 5.0);
  EXPECT_LT(unweighted, leastSquares);
}

}  // namespace
}  // namespace symskel::core
