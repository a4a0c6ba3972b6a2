// The scores on hand-built detection results whose answer is known: the ground truth scores 1, known
// corruptions lower each score by the expected amount. Needs no core function.
#include "symskel/testing/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

namespace symskel::testing {
namespace {

using core::Vec3;

/// Bones split into equal segments of about `spacing`, nodes numbered like core::refineSkeleton's.
core::RefinedSkeleton refine(const core::Skeleton& input, double spacing) {
  core::RefinedSkeleton refined;
  refined.skeleton.nodes = input.nodes;
  refined.inputNode.resize(input.nodes.size());
  for (int v = 0; v < input.nodeCount(); ++v) refined.inputNode[v] = v;
  refined.inputEdge.assign(input.nodes.size(), -1);
  refined.spacing = spacing;
  for (std::size_t e = 0; e < input.edges.size(); ++e) {
    const auto [a, b] = input.edges[e];
    const int segments = std::max(1, static_cast<int>(std::lround((input.nodes[b] - input.nodes[a]).norm() / spacing)));
    int previous = a;
    for (int k = 1; k < segments; ++k) {
      const double t = static_cast<double>(k) / segments;
      refined.skeleton.nodes.emplace_back((1 - t) * input.nodes[a] + t * input.nodes[b]);
      refined.inputNode.push_back(-1);
      refined.inputEdge.push_back(static_cast<int>(e));
      const int node = refined.skeleton.nodeCount() - 1;
      refined.skeleton.edges.emplace_back(previous, node);
      previous = node;
    }
    refined.skeleton.edges.emplace_back(previous, b);
  }
  return refined;
}

Eigen::MatrixXd floydWarshall(const core::Skeleton& skeleton) {
  const int n = skeleton.nodeCount();
  Eigen::MatrixXd d = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i) d(i, i) = 0;
  for (const auto& [a, b] : skeleton.edges) d(a, b) = d(b, a) = (skeleton.nodes[a] - skeleton.nodes[b]).norm();
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) d(i, j) = std::min(d(i, j), d(i, k) + d(k, j));
    }
  }
  return d;
}

/// The refined node at the same position along the mirror bone (mirror bones have equal lengths, so equal
/// segment counts and aligned inserted nodes).
int mirrorNode(const core::RefinedSkeleton& refined, const SyntheticShape& shape, int n) {
  if (refined.inputNode[n] >= 0) return shape.trueSkeletonPartner[refined.inputNode[n]];
  const int e = refined.inputEdge[n];
  const int k = n - static_cast<int>(std::find(refined.inputEdge.begin(), refined.inputEdge.end(), e) -
                                     refined.inputEdge.begin());
  const int m = shape.trueBonePartner[e];
  return static_cast<int>(std::find(refined.inputEdge.begin(), refined.inputEdge.end(), m) -
                          refined.inputEdge.begin()) +
         k;
}

struct Fixture {
  SyntheticShape shape;
  core::DetectionResult result;
  std::shared_ptr<core::SkeletonStage> skeleton = std::make_shared<core::SkeletonStage>();
  std::shared_ptr<core::SamplingStage> sampling = std::make_shared<core::SamplingStage>();
  std::shared_ptr<core::VoteResult> votes = std::make_shared<core::VoteResult>();
  std::shared_ptr<core::PointMapResult> pointMap = std::make_shared<core::PointMapResult>();
  std::shared_ptr<core::SpectralResult> spectral = std::make_shared<core::SpectralResult>();
  std::shared_ptr<core::RegionResult> regions = std::make_shared<core::RegionResult>();

  /// A perfect detection on the rest-pose humanoid: every point a sample, every pair and partner the truth,
  /// one cluster per bone orbit.
  explicit Fixture(int views = 0) {
    SyntheticOptions options;
    options.asymmetricPose = false;
    options.points = 3000;
    options.views = views;
    shape = makeHumanoid(options);
    skeleton->refined = refine(shape.skeleton, 0.02);
    skeleton->geodesics = floydWarshall(skeleton->refined.skeleton);
    const int nodes = skeleton->refined.skeleton.nodeCount();
    for (int n = 0; n < nodes; ++n) {
      const int m = mirrorNode(skeleton->refined, shape, n);
      if (n <= m) votes->symmetricPairs.push_back({core::makePair(n, m), 1.0});
    }
    for (int i = 0; i < static_cast<int>(shape.cloud.size()); ++i) {
      sampling->samples.push_back(i);
      pointMap->partnerPoint.push_back(shape.truePartner[i]);
      const int bone = shape.pointBone[i];
      spectral->labels.push_back(std::min(bone, shape.trueBonePartner[bone]));
    }
    spectral->clusterCount = static_cast<int>(shape.skeleton.edges.size());
    regions->regions = {core::Region{0, core::RegionKind::Self}, core::Region{1, core::RegionKind::Pair, 2},
                        core::Region{2, core::RegionKind::Pair, 1}};
    publish();
  }

  void publish() {
    result.skeleton = skeleton;
    result.sampling = sampling;
    result.votes = votes;
    result.pointMap = pointMap;
    result.spectral = spectral;
    result.regions = regions;
  }
};

TEST(Metrics, TheTruthScoresOne) {
  const Fixture f;
  const DetectionScores scores = evaluate(f.result, f.shape);
  EXPECT_EQ(scores.nodePairPrecision, 1.0);
  EXPECT_EQ(scores.pointMapAccuracy, 1.0);
  EXPECT_EQ(scores.orbitConsistency, 1.0);
  EXPECT_LT(scores.largestClusterShare, 0.5);
  EXPECT_EQ(scores.selfRegions, 1U);
  EXPECT_EQ(scores.pairRegions, 2U);
  std::ostringstream line;
  line << scores;
  EXPECT_EQ(line.str().substr(0, 23), "np 1.000 pr 1.000 oc 1.") << line.str();
}

TEST(Metrics, NodePairsOffByMoreThanTwoSpacingsAreFalse) {
  Fixture f;
  const auto& refined = f.skeleton->refined;
  // Replace every pair {n, m(n)} of a left inserted node by {n, m(n) + 3}, three nodes further along the
  // mirror bone where that stays on it (3 h > 2 h); a {n, n} pair off the mid-plane is false too.
  int moved = 0;
  for (core::VotedPair& voted : f.votes->symmetricPairs) {
    auto& [a, b] = voted.pair;
    if (a == b || refined.inputNode[b] >= 0 || b + 3 >= refined.skeleton.nodeCount()) continue;
    if (refined.inputEdge[b + 3] != refined.inputEdge[b]) continue;
    b += 3;
    ++moved;
  }
  ASSERT_GT(moved, 20);
  const double total = static_cast<double>(f.votes->symmetricPairs.size());
  f.votes->symmetricPairs.push_back(
      {core::makePair(f.shape.skeleton.nodeCount() - 1, f.shape.skeleton.nodeCount() - 1), 1});
  EXPECT_NEAR(nodePairPrecision(f.result, f.shape), (total - moved) / (total + 1), 1e-12);
  // One spacing off is within tolerance.
  Fixture g;
  for (core::VotedPair& voted : g.votes->symmetricPairs) {
    auto& [a, b] = voted.pair;
    if (a != b && refined.inputNode[b] < 0 && b + 1 < refined.skeleton.nodeCount() &&
        refined.inputEdge[b + 1] == refined.inputEdge[b]) {
      b += 1;
    }
  }
  EXPECT_EQ(nodePairPrecision(g.result, g.shape), 1.0);
}

TEST(Metrics, PointMapCountsMissingAndFarPartnersAsWrong) {
  Fixture f;
  const int n = static_cast<int>(f.shape.cloud.size());
  for (int i = 0; i < n; i += 4) f.pointMap->partnerPoint[i] = -1;  // a quarter unmapped
  for (int i = 1; i < n; i += 4) f.pointMap->partnerPoint[i] = i;   // a quarter mapped to themselves
  double expected = 0.5;
  // Mapped to themselves is right only for points within 4% of the diagonal of their mirror.
  Vec3 lo = f.shape.cloud.points[0];
  Vec3 hi = lo;
  for (const Vec3& p : f.shape.cloud.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (int i = 1; i < n; i += 4) {
    if ((f.shape.cloud.points[i] - f.shape.cloud.points[f.shape.truePartner[i]]).norm() <= 0.04 * (hi - lo).norm()) {
      expected += 1.0 / n;
    }
  }
  EXPECT_NEAR(pointMapAccuracy(f.result, f.shape), expected, 1e-12);
  EXPECT_NEAR(pointMapAccuracy(f.result, f.shape, 10.0), 0.75, 1e-12);
}

TEST(Metrics, OrbitsSplitBySideAreInconsistentAndLargestClusterIsMeasured) {
  Fixture f;
  for (std::size_t i = 0; i < f.shape.cloud.size(); ++i)
    f.spectral->labels[i] = f.shape.cloud.points[i].x() < 0 ? 0 : 1;
  EXPECT_EQ(orbitConsistency(f.result, f.shape), 0.0);
  EXPECT_NEAR(largestClusterShare(f.result), 0.5, 1e-12);
  for (int& label : f.spectral->labels) label = 0;
  EXPECT_EQ(orbitConsistency(f.result, f.shape), 1.0);
  EXPECT_EQ(largestClusterShare(f.result), 1.0);
  for (int& label : f.spectral->labels) label = -1;
  EXPECT_EQ(orbitConsistency(f.result, f.shape), 0.0);
  EXPECT_EQ(largestClusterShare(f.result), 0.0);
}

TEST(Metrics, PartialScansLeaveOutSamplesWithoutPartner) {
  const Fixture f(2);
  int widowed = 0;
  for (const int p : f.shape.truePartner) widowed += p < 0 ? 1 : 0;
  ASSERT_GT(widowed, 0);
  // Their partners are -1 in the fake point map too, yet they are not counted as wrong.
  EXPECT_EQ(pointMapAccuracy(f.result, f.shape), 1.0);
  EXPECT_EQ(orbitConsistency(f.result, f.shape), 1.0);
}

TEST(Metrics, MissingStagesAreReported) {
  Fixture f;
  f.result.pointMap.reset();
  EXPECT_THROW((void)pointMapAccuracy(f.result, f.shape), std::invalid_argument);
  f.result.spectral.reset();
  EXPECT_THROW((void)orbitConsistency(f.result, f.shape), std::invalid_argument);
}

}  // namespace
}  // namespace symskel::testing
