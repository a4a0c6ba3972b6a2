#include "symskel/core/skeleton_junctions.h"

#include "symskel/core/error.h"
#include "symskel/core/point_index.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/testing/synthetic_shapes.h"

#include "medial_axis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace symskel::core {
namespace {

using testing::SyntheticOptions;
using testing::SyntheticShape;

using testfix::medialAxisSamples;
using testfix::worstMedialDistance;
using testing::SyntheticOptions;
using testing::SyntheticShape;

struct Capsule {
  Vec3 a;
  Vec3 b;
  double radius;
};

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// The boundary of a union of capsules, sampled uniformly: points at distance r from a capsule's axis that lie
// inside no other capsule.
std::vector<Vec3> capsuleUnion(const std::vector<Capsule>& capsules, int perCapsule, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<Vec3> points;
  for (std::size_t c = 0; c < capsules.size(); ++c) {
    const Capsule& capsule = capsules[c];
    for (int i = 0; i < perCapsule; ++i) {
      const Vec3 onAxis = capsule.a + uniform(random) * (capsule.b - capsule.a);
      Vec3 direction(gaussian(random), gaussian(random), gaussian(random));
      const Vec3 axis = (capsule.b - capsule.a).normalized();
      // Lateral points perpendicular to the axis; the ends get whole spheres (their caps).
      const bool cap = i % 5 == 0;
      if (!cap) direction -= direction.dot(axis) * axis;
      const Vec3 centre = cap ? (i % 10 == 0 ? capsule.a : capsule.b) : onAxis;
      const Vec3 p = centre + capsule.radius * direction.normalized();
      bool hidden = false;
      for (std::size_t o = 0; o < capsules.size() && !hidden; ++o)
        hidden = distanceToSegment(p, capsules[o].a, capsules[o].b) < capsules[o].radius * (1 - 1e-6);
      if (!hidden) points.push_back(p);
    }
  }
  return points;
}

std::vector<int> nearestNodeMap(const std::vector<Vec3>& points, const Skeleton& skeleton) {
  const PointIndex index(skeleton.nodes);
  std::vector<int> map;
  for (const Vec3& p : points) map.push_back(index.nearest(p));
  return map;
}

// Adds a chain of nodes from `from` (an existing node) along `a`→`b`, excluding `a`, every `step`.
int addChain(Skeleton& skeleton, int from, const Vec3& a, const Vec3& b, double step) {
  const int count = static_cast<int>(std::round((b - a).norm() / step));
  int previous = from;
  for (int k = 1; k <= count; ++k) {
    skeleton.nodes.push_back(a + (b - a) * (static_cast<double>(k) / count));
    skeleton.edges.emplace_back(previous, skeleton.nodeCount() - 1);
    previous = skeleton.nodeCount() - 1;
  }
  return previous;
}

void expectValidRepair(const JunctionRepair& repair, std::size_t points) {
  EXPECT_NO_THROW(validateSkeleton(repair.skeleton, "repaired"));
  ASSERT_EQ(repair.pointToNode.size(), points);
  for (const int node : repair.pointToNode) {
    EXPECT_GE(node, 0);
    EXPECT_LT(node, repair.skeleton.nodeCount());
  }
}

// Three tubes of radius 0.15 meet at the origin; the skeleton's junction sits 0.3 (two radii) down the left leg,
// and the other two tubes reach it by bones through the joint, as Laplacian contraction leaves them.
TEST(SkeletonJunctions, MovesADisplacedJunctionToWhereTheTubesMeet) {
  const double radius = 0.15;
  const Vec3 up(0, 1, 0);
  const Vec3 left = Vec3(-1, -1, 0).normalized();
  const Vec3 right = Vec3(1, -1, 0).normalized();
  const std::vector<Vec3> points =
      capsuleUnion({{Vec3::Zero(), up, radius}, {Vec3::Zero(), left, radius}, {Vec3::Zero(), right, radius}}, 6000, 7);
  Skeleton skeleton;
  skeleton.nodes.push_back(0.3 * left);  // the displaced junction
  (void)addChain(skeleton, 0, 0.3 * left, left, 0.1);
  skeleton.nodes.push_back(0.1 * up);
  skeleton.edges.emplace_back(0, skeleton.nodeCount() - 1);
  (void)addChain(skeleton, skeleton.nodeCount() - 1, 0.1 * up, up, 0.1);
  skeleton.nodes.push_back(0.1 * right);
  skeleton.edges.emplace_back(0, skeleton.nodeCount() - 1);
  (void)addChain(skeleton, skeleton.nodeCount() - 1, 0.1 * right, right, 0.1);

  const JunctionRepair repair = repairJunctions(points, skeleton, nearestNodeMap(points, skeleton));
  expectValidRepair(repair, points.size());
  const SkeletonTopology topology = analyseTopology(repair.skeleton);
  ASSERT_EQ(topology.junctions.size(), 1U);
  EXPECT_EQ(topology.terminals.size(), 3U);
  const double offset = repair.skeleton.nodes[topology.junctions[0]].norm();
  std::printf("[ figures  ] Y junction: %.3f from the true one (was 0.300), tube radius %.2f\n", offset, radius);
  // Within one tube radius of the true junction (the displaced one was two radii away). The balance of the
  // attachments leans towards the tube the junction was displaced along (measured: 0.115), see balanceSteps.
  EXPECT_LT(offset, radius);
}

// Two legs joined at the hip; a bone between the knees crosses the gap between them.
TEST(SkeletonJunctions, RemovesABoneThatCrossesAGap) {
  const double radius = 0.1;
  const Vec3 hipLeft(-0.3, 1, 0);
  const Vec3 hipRight(0.3, 1, 0);
  const Vec3 footLeft(-0.3, 0, 0);
  const Vec3 footRight(0.3, 0, 0);
  const Vec3 neck(0, 1.6, 0);
  const std::vector<Vec3> points = capsuleUnion({{footLeft, hipLeft, radius},
                                                 {footRight, hipRight, radius},
                                                 {hipLeft, hipRight, radius},
                                                 {Vec3(0, 1, 0), neck, 0.15}},
                                                5000, 11);
  Skeleton skeleton;
  skeleton.nodes.push_back(Vec3(0, 1, 0));  // pelvis
  const int top = addChain(skeleton, 0, Vec3(0, 1, 0), neck, 0.1);
  const int leftHip = addChain(skeleton, 0, Vec3(0, 1, 0), hipLeft, 0.1);
  const int rightHip = addChain(skeleton, 0, Vec3(0, 1, 0), hipRight, 0.1);
  const int leftKnee = addChain(skeleton, leftHip, hipLeft, Vec3(-0.3, 0.5, 0), 0.1);
  (void)addChain(skeleton, leftKnee, Vec3(-0.3, 0.5, 0), footLeft, 0.1);
  const int rightKnee = addChain(skeleton, rightHip, hipRight, Vec3(0.3, 0.5, 0), 0.1);
  (void)addChain(skeleton, rightKnee, Vec3(0.3, 0.5, 0), footRight, 0.1);
  skeleton.edges.emplace_back(leftKnee, rightKnee);  // through the gap
  ASSERT_GT(top, 0);

  // Where a bone meets the surface, the nearest sample lies up to about one spacing s away (here 0.53–0.9 s); the
  // default touch (0.5 s) is kept low because on TOSCA a larger one also cuts bones that only graze the surface
  // (JunctionOptions::crossing), so this test asks for the touch that finds every crossing.
  JunctionOptions options;
  options.crossing = 1.0;
  const JunctionRepair repair = repairJunctions(points, skeleton, nearestNodeMap(points, skeleton), options);
  expectValidRepair(repair, points.size());
  EXPECT_GE(repair.cutBones, 1);
  for (const auto& [a, b] : repair.skeleton.edges) {
    for (int k = 0; k <= 20; ++k) {
      const Vec3 p = repair.skeleton.nodes[a] + (repair.skeleton.nodes[b] - repair.skeleton.nodes[a]) * (k / 20.0);
      EXPECT_FALSE(std::abs(p.x()) < 0.15 && p.y() < 0.8) << "a bone still crosses the gap at y = " << p.y();
    }
  }
  const SkeletonTopology topology = analyseTopology(repair.skeleton);
  EXPECT_EQ(topology.terminals.size(), 3U);  // the feet and the neck
}

// Issue 4's targets hold after the repair as they do before it: the exact terminal count, one component, every
// node within 2% of the diagonal of the medial axis, and never further from it than the extraction was.
void expectRepairKeepsSkeletonFaithful(SyntheticShape (*make)(const SyntheticOptions&), std::size_t terminals,
                                       const std::string& what) {
  SCOPED_TRACE(what);
  const SyntheticOptions options{.points = 4000, .seed = 1, .noise = 0, .asymmetricPose = true, .views = 0};
  const SyntheticShape shape = make(options);
  SyntheticOptions cleanOptions = options;
  cleanOptions.points = 30000;
  const std::vector<Vec3> medial = medialAxisSamples(make(cleanOptions));
  const std::vector<Vec3>& points = shape.cloud.points;
  const SkeletonExtraction extraction = extractSkeleton(points);
  ASSERT_EQ(extraction.status, Status::Ok);
  const JunctionRepair repair = repairJunctions(points, extraction.skeleton, extraction.pointToNode);
  expectValidRepair(repair, points.size());
  const double diagonal = boundingBox(points).diagonal();
  const double before = worstMedialDistance(extraction.skeleton, medial) / diagonal;
  const double after = worstMedialDistance(repair.skeleton, medial) / diagonal;
  const std::size_t found = analyseTopology(repair.skeleton).terminals.size();
  std::printf(
      "[ figures  ] %s: %zu terminals (true %zu), worst node %.4f of the diagonal from the medial axis (%.4f "
      "before the repair), %d junctions moved\n",
      what.c_str(), found, terminals, after, before, repair.movedJunctions);
  EXPECT_EQ(found, terminals);
  EXPECT_LE(after, std::max(0.02, before));
}

TEST(SkeletonJunctions, KeepsTheSyntheticHumanoidFaithful) {
  expectRepairKeepsSkeletonFaithful(testing::makeHumanoid, 5, "humanoid");
}

TEST(SkeletonJunctions, KeepsTheSyntheticQuadrupedFaithful) {
  expectRepairKeepsSkeletonFaithful(testing::makeQuadruped, 6, "quadruped");
}

TEST(SkeletonJunctions, RejectsAMapOfTheWrongSize) {
  const Skeleton skeleton{{Vec3::Zero(), Vec3::UnitX()}, {{0, 1}}};
  const std::vector<Vec3> points{Vec3::Zero(), Vec3::UnitY()};
  EXPECT_THROW((void)repairJunctions(points, skeleton, {0}), InputError);
  EXPECT_THROW((void)repairJunctions(points, skeleton, {0, 2}), InputError);
  JunctionOptions bad;
  bad.zone = -1;
  EXPECT_THROW((void)repairJunctions(points, skeleton, {0, 1}, bad), ParameterError);
}

}  // namespace
}  // namespace symskel::core
