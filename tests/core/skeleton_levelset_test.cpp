#include "symskel/core/skeleton_levelset.h"

#include "symskel/core/error.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/testing/synthetic_shapes.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace symskel::core {
namespace {

void expectValid(const SkeletonExtraction& result, std::size_t points, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(result.status, Status::Ok);
  ASSERT_GE(result.skeleton.nodeCount(), 2);
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(result.skeleton, component), 1);
  ASSERT_EQ(result.pointToNode.size(), points);
  ASSERT_EQ(result.contracted.size(), points);
  for (const int node : result.pointToNode) {
    EXPECT_GE(node, 0);
    EXPECT_LT(node, result.skeleton.nodeCount());
  }
}

// The generator's humanoids and quadrupeds, in the rest pose and re-posed: every humanoid has its five terminals
// (head, hands, feet), and the quadrupeds their six (nose, tail, feet) but for one of eight. Measured (2026-12-24):
// humanoids 8 of 8, quadrupeds 7 of 8 (seed 3 in the rest pose has a seventh, a twig of the torso); the
// contraction (skeleton_extraction_test) 6 of 8 humanoids and 7 of 8 quadrupeds of the re-posed half.
TEST(LevelSetSkeleton, FindsTheLimbsOfTheGeneratorsShapes) {
  int rightQuadrupeds = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (const bool posed : {false, true}) {
      const testing::SyntheticOptions options{.points = 4000, .seed = seed, .asymmetricPose = posed};
      const std::string what = "seed " + std::to_string(seed) + (posed ? ", posed" : ", rest pose");
      const testing::SyntheticShape humanoid = testing::makeHumanoid(options);
      const SkeletonExtraction human = extractLevelSetSkeleton(humanoid.cloud.points);
      expectValid(human, humanoid.cloud.size(), "humanoid " + what);
      EXPECT_EQ(analyseTopology(human.skeleton).terminals.size(), 5u) << "humanoid " << what;
      const testing::SyntheticShape quadruped = testing::makeQuadruped(options);
      const SkeletonExtraction animal = extractLevelSetSkeleton(quadruped.cloud.points);
      expectValid(animal, quadruped.cloud.size(), "quadruped " + what);
      rightQuadrupeds += analyseTopology(animal.skeleton).terminals.size() == 6 ? 1 : 0;
    }
  }
  EXPECT_GE(rightQuadrupeds, 7);
}

// Only geodesic distances and principal-box lengths enter: a rigid motion moves the skeleton with the cloud.
TEST(LevelSetSkeleton, MovesWithTheCloud) {
  const testing::SyntheticShape shape = testing::makeHumanoid({.points = 3000, .seed = 2});
  const SkeletonExtraction reference = extractLevelSetSkeleton(shape.cloud.points);
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.9, Vec3(2, -1, 1).normalized()).toRotationMatrix();
  const Vec3 shift(4, -3, 12);
  std::vector<Vec3> moved;
  for (const Vec3& p : shape.cloud.points) moved.push_back(rotation * p + shift);
  const SkeletonExtraction turned = extractLevelSetSkeleton(moved);
  ASSERT_EQ(turned.skeleton.nodeCount(), reference.skeleton.nodeCount());
  EXPECT_EQ(turned.skeleton.edges, reference.skeleton.edges);
  EXPECT_EQ(turned.pointToNode, reference.pointToNode);
  for (int n = 0; n < reference.skeleton.nodeCount(); ++n)
    EXPECT_NEAR((turned.skeleton.nodes[n] - (rotation * reference.skeleton.nodes[n] + shift)).norm(), 0.0, 1e-9);
}

/// A tube of radius 0.1 as a mesh of rings around a path in the xy-plane.
struct Tube {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};
Tube tubeAlong(const std::vector<Vec3>& path) {
  constexpr int kAround = 16;
  Tube tube;
  const int rings = static_cast<int>(path.size());
  for (int r = 0; r < rings; ++r) {
    const Vec3 tangent = (path[std::min(r + 1, rings - 1)] - path[std::max(r - 1, 0)]).normalized();
    const Vec3 side = Vec3::UnitZ().cross(tangent).normalized();
    for (int a = 0; a < kAround; ++a) {
      const double phi = 2 * std::numbers::pi * a / kAround;
      tube.vertices.push_back(path[r] + 0.1 * (std::cos(phi) * side + std::sin(phi) * Vec3::UnitZ()));
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int a = 0; a < kAround; ++a) {
      const int p = r * kAround + a;
      const int q = r * kAround + (a + 1) % kAround;
      tube.triangles.push_back({p, q, p + kAround});
      tube.triangles.push_back({q, q + kAround, p + kAround});
    }
  }
  return tube;
}

/// A hand on the hip: one tube up a body from (0, −2) to (0, 2), over an arch and down an arm to (1.2, 0), then in
/// to (0.11, 0), where its open end (the last ring) lies 0.01 from the body's side. Rings 0.04 apart.
std::vector<Vec3> handOnHip() {
  std::vector<Vec3> path;
  const auto line = [&path](const Vec3& from, const Vec3& to) {
    const int steps = static_cast<int>(std::ceil((to - from).norm() / 0.04));
    for (int k = path.empty() ? 0 : 1; k <= steps; ++k) path.push_back(from + (to - from) * (double(k) / steps));
  };
  line({0, -2, 0}, {0, 2, 0});
  for (int k = 1; k <= 47; ++k) {  // the arch: a half circle of radius 0.6 over (0.6, 2)
    const double angle = std::numbers::pi * (1 - k / 47.0);
    path.emplace_back(0.6 + 0.6 * std::cos(angle), 2 + 0.6 * std::sin(angle), 0);
  }
  line(path.back(), {1.2, 0, 0});
  line(path.back(), {0.11, 0, 0});
  return path;
}

// Where parts touch, the kNN graph bridges them and the level sets close a cycle, which is cut at its weakest link
// (a note says so); a mesh's edges know the parts apart: no cycle, and the tube is one curve with two ends.
TEST(LevelSetSkeleton, AMeshKeepsTouchingPartsApart) {
  const Tube tube = tubeAlong(handOnHip());
  const SkeletonExtraction mesh = extractLevelSetSkeleton(tube.vertices, {}, nullptr, &tube.triangles);
  expectValid(mesh, tube.vertices.size(), "mesh");
  const SkeletonTopology topology = analyseTopology(mesh.skeleton);
  EXPECT_EQ(topology.terminals.size(), 2u);
  EXPECT_TRUE(topology.junctions.empty());
  for (const std::string& note : mesh.notes) EXPECT_EQ(note.find("cycle"), std::string::npos) << note;

  const SkeletonExtraction cloud = extractLevelSetSkeleton(tube.vertices);
  expectValid(cloud, tube.vertices.size(), "cloud");
  bool cut = false;
  for (const std::string& note : cloud.notes) cut = cut || note.find("closing a cycle cut") != std::string::npos;
  EXPECT_TRUE(cut) << "the kNN graph bridges the hand and the hip; " << cloud.skeleton.nodeCount() << " nodes, "
                   << analyseTopology(cloud.skeleton).terminals.size() << " terminals";
}

TEST(LevelSetSkeleton, RefusesBadInputAndOptions) {
  EXPECT_THROW((void)extractLevelSetSkeleton(std::vector<Vec3>(10, Vec3::Zero())), InputError);
  const testing::SyntheticShape shape = testing::makeHumanoid({.points = 1000});
  std::vector<Vec3> points = shape.cloud.points;
  points[5].x() = std::nan("");
  EXPECT_THROW((void)extractLevelSetSkeleton(points), InputError);
  LevelSetOptions options;
  options.levelWidth = 0;
  EXPECT_THROW((void)extractLevelSetSkeleton(shape.cloud.points, options), ParameterError);
  options = {};
  options.neighbours = 1;
  EXPECT_THROW((void)extractLevelSetSkeleton(shape.cloud.points, options), ParameterError);
}

}  // namespace
}  // namespace symskel::core
