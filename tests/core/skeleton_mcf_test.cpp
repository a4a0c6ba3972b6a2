#include "symskel/core/skeleton_mcf.h"

#include "symskel/core/error.h"
#include "symskel/core/skeleton_choice.h"
#include "symskel/core/skeleton_graph.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace symskel::core {
namespace {

struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// An ellipsoid with semi-axes 1, 0.2, 0.2 as a closed mesh: two poles on the x axis and rings between them.
/// `closed` false leaves out the fan around the second pole (a border).
Mesh ellipsoid(bool closed) {
  constexpr int kRings = 40;
  constexpr int kAround = 16;
  Mesh mesh;
  mesh.vertices.emplace_back(-1, 0, 0);
  for (int r = 1; r < kRings; ++r) {
    const double theta = std::numbers::pi * r / kRings;
    for (int a = 0; a < kAround; ++a) {
      const double phi = 2 * std::numbers::pi * a / kAround;
      mesh.vertices.emplace_back(-std::cos(theta), 0.2 * std::sin(theta) * std::cos(phi),
                                 0.2 * std::sin(theta) * std::sin(phi));
    }
  }
  const int last = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(1, 0, 0);
  const auto ring = [](int r, int a) { return 1 + (r - 1) * kAround + (a % kAround); };
  for (int a = 0; a < kAround; ++a) mesh.triangles.push_back({0, ring(1, a + 1), ring(1, a)});
  for (int r = 1; r + 1 < kRings; ++r) {
    for (int a = 0; a < kAround; ++a) {
      mesh.triangles.push_back({ring(r, a), ring(r, a + 1), ring(r + 1, a)});
      mesh.triangles.push_back({ring(r, a + 1), ring(r + 1, a + 1), ring(r + 1, a)});
    }
  }
  if (closed) {
    for (int a = 0; a < kAround; ++a) mesh.triangles.push_back({last, ring(kRings - 1, a), ring(kRings - 1, a + 1)});
  }
  return mesh;
}

// An elongated closed surface contracts to a curve along its long axis; every vertex goes to a node, and under a
// rigid motion the curve moves with the mesh (CGAL runs in the principal frame).
TEST(MeanCurvatureSkeleton, AnEllipsoidContractsToItsLongAxis) {
  const Mesh mesh = ellipsoid(true);
  const SkeletonExtraction result = extractMeanCurvatureSkeleton(mesh.vertices, mesh.triangles);
  ASSERT_EQ(result.status, Status::Ok);
  ASSERT_GE(result.skeleton.nodeCount(), 2);
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(result.skeleton, component), 1);
  EXPECT_TRUE(analyseTopology(result.skeleton).junctions.empty());
  for (const Vec3& node : result.skeleton.nodes) {
    EXPECT_LT(std::hypot(node.y(), node.z()), 0.05);  // on the long axis
    EXPECT_LE(std::abs(node.x()), 1.0);
  }
  ASSERT_EQ(result.pointToNode.size(), mesh.vertices.size());
  for (const int node : result.pointToNode) {
    EXPECT_GE(node, 0);
    EXPECT_LT(node, result.skeleton.nodeCount());
  }

  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.8, Vec3(1, 1, -2).normalized()).toRotationMatrix();
  Mesh moved = mesh;
  for (Vec3& p : moved.vertices) p = rotation * p + Vec3(3, -1, 2);
  const SkeletonExtraction turned = extractMeanCurvatureSkeleton(moved.vertices, moved.triangles);
  // CGAL's flow collapses edges by length thresholds, which rounding in the moved coordinates can flip: the node
  // count may change under the motion (docs/results.md), but the curve is the same.
  ASSERT_GE(turned.skeleton.nodeCount(), 2);
  EXPECT_TRUE(analyseTopology(turned.skeleton).junctions.empty());
  for (const Vec3& node : turned.skeleton.nodes) {
    const Vec3 back = rotation.transpose() * (node - Vec3(3, -1, 2));
    EXPECT_LT(std::hypot(back.y(), back.z()), 0.05);
  }
}

// chooseSkeleton adds the mean-curvature candidate only when asked and given a closed mesh; an open one costs the
// candidate (a note says why), not the choice.
TEST(MeanCurvatureSkeleton, IsACandidateForAClosedMeshWhenAsked) {
  const Mesh open = ellipsoid(false);
  PointCloud cloud;
  cloud.points = open.vertices;
  Params params;
  params.sampling.sampleCount = 300;
  params.extraction.candidates = 1;
  params.extraction.meanCurvature = true;
  const SkeletonChoice choice = chooseSkeleton(cloud, params, nullptr, 0, &open.triangles);
  ASSERT_EQ(choice.status, Status::Ok);
  for (const SkeletonCandidate& candidate : choice.candidates) EXPECT_NE(candidate.method, "mean curvature flow");
  bool noted = false;
  for (const std::string& note : choice.extraction.notes)
    noted = noted || note.find("no mean-curvature") != std::string::npos;
  EXPECT_TRUE(noted);
}

}  // namespace
}  // namespace symskel::core
