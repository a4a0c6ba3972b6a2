// The synthetic shapes' ground truth holds by construction: these tests check the construction.
#include "symskel/testing/synthetic_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <ostream>
#include <set>
#include <string>

namespace symskel::testing {
namespace {

using core::Vec3;
using Maker = std::function<SyntheticShape(const SyntheticOptions&)>;

struct ShapeCase {
  std::string name;
  Maker make;
  int terminals;
};

// Names the case in gtest messages; gtest looks the function up by this name.
void PrintTo(const ShapeCase& c, std::ostream* out) { *out << c.name; }  // NOLINT(readability-identifier-naming)

class SyntheticShapeTest : public ::testing::TestWithParam<ShapeCase> {};

Vec3 mirror(const Vec3& p) { return {-p.x(), p.y(), p.z()}; }

std::vector<int> degrees(const core::Skeleton& skeleton) {
  std::vector<int> degree(skeleton.nodes.size(), 0);
  for (const auto& [a, b] : skeleton.edges) {
    ++degree[a];
    ++degree[b];
  }
  return degree;
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double boneLength(const core::Skeleton& skeleton, int bone) {
  const auto [a, b] = skeleton.edges[bone];
  return (skeleton.nodes[b] - skeleton.nodes[a]).norm();
}

void expectConsistentSizes(const SyntheticShape& shape) {
  const std::size_t n = shape.cloud.size();
  EXPECT_EQ(shape.cloud.normals.size(), n);
  EXPECT_EQ(shape.truePartner.size(), n);
  EXPECT_EQ(shape.pointBone.size(), n);
  EXPECT_EQ(shape.surfaceMap.size(), n);
  EXPECT_EQ(shape.trueSkeletonPartner.size(), shape.skeleton.nodes.size());
  EXPECT_EQ(shape.trueBonePartner.size(), shape.skeleton.edges.size());
}

void expectInvolution(const SyntheticShape& shape) {
  const int n = static_cast<int>(shape.cloud.size());
  for (int i = 0; i < n; ++i) {
    const int p = shape.truePartner[i];
    if (p < 0) continue;
    ASSERT_LT(p, n);
    ASSERT_EQ(shape.truePartner[p], i) << "point " << i;
    EXPECT_EQ(shape.pointBone[p], shape.trueBonePartner[shape.pointBone[i]]) << "point " << i;
    EXPECT_EQ(shape.surfaceMap[p], shape.trueSkeletonPartner[shape.surfaceMap[i]]) << "point " << i;
  }
  const int nodes = shape.skeleton.nodeCount();
  for (int v = 0; v < nodes; ++v) ASSERT_EQ(shape.trueSkeletonPartner[shape.trueSkeletonPartner[v]], v);
  const int bones = static_cast<int>(shape.skeleton.edges.size());
  for (int b = 0; b < bones; ++b) {
    const int m = shape.trueBonePartner[b];
    ASSERT_EQ(shape.trueBonePartner[m], b);
    const auto [from, to] = shape.skeleton.edges[b];
    EXPECT_EQ(shape.skeleton.edges[m].first, shape.trueSkeletonPartner[from]);
    EXPECT_EQ(shape.skeleton.edges[m].second, shape.trueSkeletonPartner[to]);
  }
}

TEST_P(SyntheticShapeTest, SkeletonIsACoarseTreeWithTheRightTerminals) {
  const SyntheticShape shape = GetParam().make({});
  const auto& skeleton = shape.skeleton;
  EXPECT_GE(skeleton.nodeCount(), 15);
  EXPECT_LE(skeleton.nodeCount(), 25);
  EXPECT_EQ(skeleton.edges.size() + 1, skeleton.nodes.size());  // with connectivity below: a tree
  std::vector<int> component(skeleton.nodes.size());
  std::iota(component.begin(), component.end(), 0);
  for (int pass = 0; pass < skeleton.nodeCount(); ++pass) {
    for (const auto& [a, b] : skeleton.edges) component[a] = component[b] = std::min(component[a], component[b]);
  }
  EXPECT_EQ(std::set<int>(component.begin(), component.end()).size(), 1U);
  const auto degree = degrees(skeleton);
  EXPECT_EQ(std::count(degree.begin(), degree.end(), 1), GetParam().terminals);
  // Terminals come in mirror pairs apart from the one or two on the mid-plane.
  for (int v = 0; v < skeleton.nodeCount(); ++v) EXPECT_EQ(degree[shape.trueSkeletonPartner[v]], degree[v]);
}

TEST_P(SyntheticShapeTest, PartnerIsAnInvolution) {
  for (const bool posed : {false, true}) {
    SyntheticOptions options;
    options.asymmetricPose = posed;
    options.noise = 0.5;
    const SyntheticShape shape = GetParam().make(options);
    ASSERT_EQ(shape.cloud.size(), 6000U);
    expectConsistentSizes(shape);
    expectInvolution(shape);
    for (std::size_t i = 0; i < shape.cloud.size(); ++i) ASSERT_NE(shape.truePartner[i], static_cast<int>(i));
  }
}

TEST_P(SyntheticShapeTest, OddCountPutsOnePointOnTheMirrorPlane) {
  SyntheticOptions options;
  options.points = 1001;
  options.asymmetricPose = false;
  const SyntheticShape shape = GetParam().make(options);
  ASSERT_EQ(shape.cloud.size(), 1001U);
  expectInvolution(shape);
  int own = 0;
  for (std::size_t i = 0; i < shape.cloud.size(); ++i) {
    if (shape.truePartner[i] == static_cast<int>(i)) {
      ++own;
      EXPECT_EQ(shape.cloud.points[i].x(), 0.0);
      EXPECT_EQ(shape.trueBonePartner[shape.pointBone[i]], shape.pointBone[i]);
    }
  }
  EXPECT_EQ(own, 1);
}

TEST_P(SyntheticShapeTest, RestPoseIsAnExactMirror) {
  SyntheticOptions options;
  options.asymmetricPose = false;
  const SyntheticShape shape = GetParam().make(options);
  const auto& points = shape.cloud.points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int p = shape.truePartner[i];
    ASSERT_EQ(points[p], mirror(points[i])) << "point " << i;
    ASSERT_EQ(shape.cloud.normals[p], mirror(shape.cloud.normals[i])) << "point " << i;
  }
  for (int v = 0; v < shape.skeleton.nodeCount(); ++v) {
    const int m = shape.trueSkeletonPartner[v];
    EXPECT_EQ(shape.skeleton.nodes[m], mirror(shape.skeleton.nodes[v]));
    if (m == v) EXPECT_EQ(shape.skeleton.nodes[v].x(), 0.0);
  }
}

TEST_P(SyntheticShapeTest, PointsLieOnTheirBonesTubeWithOutwardNormals) {
  SyntheticOptions options;
  options.asymmetricPose = false;
  const SyntheticShape shape = GetParam().make(options);
  const auto& skeleton = shape.skeleton;
  int outward = 0;
  for (std::size_t i = 0; i < shape.cloud.size(); ++i) {
    EXPECT_NEAR(shape.cloud.normals[i].norm(), 1.0, 1e-9);
    const auto [a, b] = skeleton.edges[shape.pointBone[i]];
    const Vec3& p = shape.cloud.points[i];
    const Vec3 ab = skeleton.nodes[b] - skeleton.nodes[a];
    const double t = std::clamp((p - skeleton.nodes[a]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    if (shape.cloud.normals[i].dot(p - (skeleton.nodes[a] + t * ab)) > 0) ++outward;
    // The surface map is the bone's nearer end along its axis.
    EXPECT_EQ(shape.surfaceMap[i], t < 0.5 ? a : b);
  }
  EXPECT_GT(outward, 0.99 * static_cast<double>(shape.cloud.size()));
}

TEST_P(SyntheticShapeTest, PosingIsIntrinsicButNotExtrinsic) {
  SyntheticOptions rest;
  rest.asymmetricPose = false;
  const SyntheticShape unposed = GetParam().make(rest);
  const SyntheticShape posed = GetParam().make({});
  const auto& skeleton = posed.skeleton;
  // Rigid bones: every bone keeps its length, so geodesic distances on the skeleton are those of the
  // symmetric rest pose and equal left / right.
  for (std::size_t b = 0; b < skeleton.edges.size(); ++b) {
    const int bone = static_cast<int>(b);
    EXPECT_NEAR(boneLength(skeleton, bone), boneLength(unposed.skeleton, bone), 1e-12);
    EXPECT_NEAR(boneLength(skeleton, bone), boneLength(skeleton, posed.trueBonePartner[bone]), 1e-12);
  }
  // The pose is not a mirror: some node is far from the reflection of its partner.
  double worst = 0;
  for (int v = 0; v < skeleton.nodeCount(); ++v) {
    worst = std::max(worst, (skeleton.nodes[posed.trueSkeletonPartner[v]] - mirror(skeleton.nodes[v])).norm());
  }
  const double height = 1.5;  // both shapes are about this size
  EXPECT_GT(worst, 0.1 * height);
  // Away from the joints (middle 40% of a bone) the skinning is rigid: distances between points of one bone
  // equal those between their partners.
  std::map<int, std::vector<int>> middle;
  for (std::size_t i = 0; i < posed.cloud.size(); ++i) {
    const int bone = posed.pointBone[i];
    const auto [a, b] = skeleton.edges[bone];
    const Vec3 ab = skeleton.nodes[b] - skeleton.nodes[a];
    const double t = (posed.cloud.points[i] - skeleton.nodes[a]).dot(ab) / ab.squaredNorm();
    if (t > 0.3 && t < 0.7) middle[bone].push_back(static_cast<int>(i));
  }
  int checked = 0;
  for (const auto& [bone, ids] : middle) {
    for (std::size_t k = 1; k < ids.size(); k += 7) {
      const int i = ids[k - 1];
      const int j = ids[k];
      const auto& p = posed.cloud.points;
      EXPECT_NEAR((p[i] - p[j]).norm(), (p[posed.truePartner[i]] - p[posed.truePartner[j]]).norm(), 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  // Points stay attached to their bones: within the largest tube radius of the bone segment.
  for (std::size_t i = 0; i < posed.cloud.size(); ++i) {
    const auto [a, b] = skeleton.edges[posed.pointBone[i]];
    ASSERT_LT(distanceToSegment(posed.cloud.points[i], skeleton.nodes[a], skeleton.nodes[b]), 0.2) << "point " << i;
  }
}

TEST_P(SyntheticShapeTest, ProportionsSeparateLimbsAndTorso) {
  const SyntheticShape shape = GetParam().make({});
  const auto& skeleton = shape.skeleton;
  // Mean distance of each bone's points to the bone (an SDF per bone), equal for mirror bones.
  std::vector<double> sum(skeleton.edges.size(), 0);
  std::vector<int> count(skeleton.edges.size(), 0);
  for (std::size_t i = 0; i < shape.cloud.size(); ++i) {
    const int bone = shape.pointBone[i];
    const auto [a, b] = skeleton.edges[bone];
    sum[bone] += distanceToSegment(shape.cloud.points[i], skeleton.nodes[a], skeleton.nodes[b]);
    ++count[bone];
  }
  double torso = 0;
  double limbs = 0;
  for (std::size_t b = 0; b < skeleton.edges.size(); ++b) {
    if (count[b] == 0) continue;
    const double radius = sum[b] / count[b];
    const int m = shape.trueBonePartner[b];
    if (count[m] > 0) EXPECT_NEAR(radius, sum[m] / count[m], 0.1 * radius) << "bone " << b;
    if (m == static_cast<int>(b)) {
      torso = std::max(torso, radius);
    } else {
      limbs = std::max(limbs, radius);
    }
  }
  EXPECT_LT(limbs, 0.7 * torso);
  // Distinct limb lengths: the two longest terminal chains differ by more than 10%.
  const auto degree = degrees(skeleton);
  std::vector<double> chains;
  for (int v = 0; v < skeleton.nodeCount(); ++v) {
    if (degree[v] != 1 || shape.trueSkeletonPartner[v] == v || skeleton.nodes[v].x() > 0) continue;
    double length = 0;
    int node = v;
    for (;;) {
      int bone = -1;
      for (std::size_t b = 0; b < skeleton.edges.size(); ++b) {
        if (skeleton.edges[b].second == node) bone = static_cast<int>(b);
      }
      if (bone < 0 || degree[node] > 2 || shape.trueBonePartner[bone] == bone) break;
      length += boneLength(skeleton, bone);
      node = skeleton.edges[bone].first;
    }
    chains.push_back(length);
  }
  ASSERT_EQ(chains.size(), 2U);  // arm and leg, or front and hind leg
  EXPECT_GT(std::max(chains[0], chains[1]), 1.1 * std::min(chains[0], chains[1]));
}

TEST_P(SyntheticShapeTest, SameSeedSameShape) {
  SyntheticOptions options;
  options.noise = 0.3;
  options.views = 2;
  const SyntheticShape a = GetParam().make(options);
  const SyntheticShape b = GetParam().make(options);
  EXPECT_EQ(a.cloud.points, b.cloud.points);
  EXPECT_EQ(a.cloud.normals, b.cloud.normals);
  EXPECT_EQ(a.truePartner, b.truePartner);
  EXPECT_EQ(a.skeleton.nodes, b.skeleton.nodes);
  options.seed = 2;
  const SyntheticShape c = GetParam().make(options);
  EXPECT_NE(a.cloud.points, c.cloud.points);
  EXPECT_NE(a.skeleton.nodes, c.skeleton.nodes);  // another pose
}

TEST_P(SyntheticShapeTest, NoiseHasTheRequestedScale) {
  const SyntheticShape clean = GetParam().make({});
  SyntheticOptions options;
  options.noise = 0.5;
  const SyntheticShape noisy = GetParam().make(options);
  ASSERT_EQ(clean.cloud.size(), noisy.cloud.size());
  EXPECT_EQ(clean.skeleton.nodes, noisy.skeleton.nodes);
  const double sigma = 0.5 * meanSpacing(clean.cloud.points);
  double sum = 0;
  double sumSquares = 0;
  for (std::size_t i = 0; i < clean.cloud.size(); ++i) {
    const Vec3 d = noisy.cloud.points[i] - clean.cloud.points[i];
    sum += d.sum();
    sumSquares += d.squaredNorm();
  }
  const double n = 3.0 * static_cast<double>(clean.cloud.size());
  EXPECT_NEAR(sum / n, 0.0, 0.05 * sigma);
  EXPECT_NEAR(std::sqrt(sumSquares / n), sigma, 0.03 * sigma);
}

TEST_P(SyntheticShapeTest, ViewsRemovePointsAndKeepPartnersConsistent) {
  SyntheticOptions options;
  options.asymmetricPose = false;
  const SyntheticShape complete = GetParam().make(options);
  options.views = 3;
  const SyntheticShape three = GetParam().make(options);
  options.views = 1;
  const SyntheticShape one = GetParam().make(options);
  expectConsistentSizes(three);
  expectInvolution(three);
  expectInvolution(one);
  EXPECT_LT(three.cloud.size(), complete.cloud.size());
  EXPECT_GT(three.cloud.size(), complete.cloud.size() / 2);
  EXPECT_LT(one.cloud.size(), three.cloud.size());
  EXPECT_GT(one.cloud.size(), complete.cloud.size() / 5);
  // A scan is a subset of the complete shape, its pairs are the complete shape's (exact mirrors at rest), and
  // some pairs lost a partner.
  std::set<std::array<double, 3>> all;
  for (const Vec3& p : complete.cloud.points) all.insert({p.x(), p.y(), p.z()});
  int widowed = 0;
  for (std::size_t i = 0; i < three.cloud.size(); ++i) {
    const Vec3& p = three.cloud.points[i];
    EXPECT_TRUE(all.contains({p.x(), p.y(), p.z()}));
    const int partner = three.truePartner[i];
    if (partner < 0) {
      ++widowed;
    } else {
      EXPECT_EQ(three.cloud.points[partner], mirror(p));
    }
  }
  EXPECT_GT(widowed, 0);
  EXPECT_EQ(three.skeleton.nodes, complete.skeleton.nodes);
}

INSTANTIATE_TEST_SUITE_P(Shapes, SyntheticShapeTest,
                         ::testing::Values(ShapeCase{"Humanoid", makeHumanoid, 5},
                                           ShapeCase{"Quadruped", makeQuadruped, 6}),
                         [](const ::testing::TestParamInfo<ShapeCase>& info) { return info.param.name; });

TEST(MeanSpacing, OfAGridIsItsStep) {
  std::vector<Vec3> grid;
  for (int x = 0; x < 10; ++x) {
    for (int y = 0; y < 10; ++y) grid.emplace_back(0.25 * x, 0.25 * y, 0);
  }
  EXPECT_NEAR(meanSpacing(grid), 0.25, 1e-12);
  EXPECT_EQ(meanSpacing({Vec3::Zero()}), 0.0);
}

}  // namespace
}  // namespace symskel::testing
