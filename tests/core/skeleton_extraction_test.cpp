#include "symskel/core/skeleton_extraction.h"

#include "symskel/core/error.h"
#include "symskel/core/point_index.h"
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

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

/// Largest distance from an extracted node to the shape's bones (the curve skeleton the shape was built on).
double worstBoneDistance(const Skeleton& extracted, const Skeleton& truth) {
  double worst = 0;
  for (const Vec3& node : extracted.nodes) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : truth.edges)
      best = std::min(best, distanceToSegment(node, truth.nodes[a], truth.nodes[b]));
    worst = std::max(worst, best);
  }
  return worst;
}

/// How faithful one extraction is. "Near the medial axis" is measured against the medial axis of the clean shape
/// (same seed, same pose, no noise, no views, densely sampled), not against its bones: the torsos are tubes of
/// elliptic cross-section and end in squashed caps, whose medial axis is a sheet, not the bone segment, so a node on
/// the torso's medial sheet (e.g. at a hip junction, 0.07 off the spine bone) is on the medial axis though far from
/// the bone. The samples are discrete, so the distance to the nearest one overstates the distance to the axis.
struct Faithfulness {
  bool terminalsRight = false;
  double medialShare = 0;  ///< worst node's distance from the medial axis, × the diagonal
};

/// Extracts a skeleton of `make(shapeOptions)`, checks what must always hold (one component, a valid map) and
/// returns how faithful it is, with a figures line.
Faithfulness measureSkeleton(SyntheticShape (*make)(const SyntheticOptions&), const SyntheticOptions& shapeOptions,
                             std::size_t terminals, const std::string& what,
                             const SkeletonExtractionOptions& options = {}) {
  SCOPED_TRACE(what);
  const SyntheticShape shape = make(shapeOptions);
  SyntheticOptions cleanOptions = shapeOptions;
  cleanOptions.points = 30000;
  cleanOptions.noise = 0;
  cleanOptions.views = 0;
  const SyntheticShape clean = make(cleanOptions);
  EXPECT_EQ(clean.skeleton.nodes, shape.skeleton.nodes);  // the same pose: the streams are independent
  const std::vector<Vec3> medial = medialAxisSamples(clean);
  const std::vector<Vec3>& points = shape.cloud.points;
  const SkeletonExtraction result = extractSkeleton(points, options);
  Faithfulness figures;
  EXPECT_EQ(result.status, Status::Ok);
  if (result.skeleton.nodeCount() < 2) {
    ADD_FAILURE() << "fewer than two nodes";
    return figures;
  }
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(result.skeleton, component), 1);
  const std::size_t found = analyseTopology(result.skeleton).terminals.size();
  const double diagonal = boundingBox(points).diagonal();
  figures.terminalsRight = found == terminals;
  figures.medialShare = worstMedialDistance(result.skeleton, medial) / diagonal;
  const double boneShare = worstBoneDistance(result.skeleton, shape.skeleton) / diagonal;
  std::printf(
      "[ figures  ] %s: %zu terminals (true %zu), worst node %.4f of the diagonal from the medial axis, %.4f from "
      "the bones\n",
      what.c_str(), found, terminals, figures.medialShare, boneShare);
  EXPECT_EQ(result.pointToNode.size(), points.size());
  EXPECT_EQ(result.contracted.size(), points.size());
  for (const int node : result.pointToNode) {
    EXPECT_GE(node, 0);
    EXPECT_LT(node, result.skeleton.nodeCount());
  }
  return figures;
}

/// Issue 4's targets for one shape: the exact terminal count, every node within 2% of the diagonal of the medial
/// axis.
void expectFaithfulSkeleton(SyntheticShape (*make)(const SyntheticOptions&), const SyntheticOptions& shapeOptions,
                            std::size_t terminals, const std::string& what,
                            const SkeletonExtractionOptions& options = {}) {
  const Faithfulness figures = measureSkeleton(make, shapeOptions, terminals, what, options);
  EXPECT_TRUE(figures.terminalsRight) << what;
  EXPECT_LE(figures.medialShare, 0.02) << what << ": worst node from the medial axis";
}

/// The same targets over a population of shapes: the extraction flips on small changes of its input (one percent
/// of scale moved a quadruped's hip junction by 0.07 of the diagonal), so single seeds say little. Over the seeds,
/// at least `leastRight` of them get the exact terminal count, and of those the median worst node lies within
/// `medianShare` and every one within `worstShare` of the diagonal from the medial axis.
void expectFaithfulPopulation(SyntheticShape (*make)(const SyntheticOptions&), std::vector<SyntheticOptions> shapes,
                              std::size_t terminals, const std::string& what, std::size_t leastRight,
                              double medianShare, double worstShare) {
  std::vector<double> shares;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const std::string label = what + " seed " + std::to_string(shapes[k].seed);
    const Faithfulness figures = measureSkeleton(make, shapes[k], terminals, label);
    if (figures.terminalsRight) shares.push_back(figures.medialShare);
  }
  EXPECT_GE(shares.size(), leastRight) << what << ": shapes with the exact terminal count";
  if (shares.empty()) return;
  std::sort(shares.begin(), shares.end());
  EXPECT_LE(shares[shares.size() / 2], medianShare) << what << ": median worst node from the medial axis";
  EXPECT_LE(shares.back(), worstShare) << what << ": worst node from the medial axis";
}

SyntheticOptions shapeOptions(std::uint64_t seed, double noise = 0, int views = 0) {
  return SyntheticOptions{.points = 4000, .seed = seed, .noise = noise, .asymmetricPose = true, .views = views};
}

TEST(SkeletonExtraction, HumanoidHasFiveTerminals) {
  for (const std::uint64_t seed : {1, 2}) {
    expectFaithfulSkeleton(testing::makeHumanoid, shapeOptions(seed), 5, "humanoid seed " + std::to_string(seed));
  }
}

/// Measured (2026-12-24, the principal frame): seeds 1–8 of the quadruped, 7 with six terminals, worst nodes
/// 0.010–0.024 (median 0.013); the humanoid's loop above, 6 of 8 with five terminals, 0.011–0.022 (median 0.019).
/// With the axis-aligned frame before it: quadruped 7 of 8 (0.009–0.017), humanoid 4 of 8 (0.008–0.022).
TEST(SkeletonExtraction, QuadrupedHasSixTerminals) {
  std::vector<SyntheticOptions> shapes;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) shapes.push_back(shapeOptions(seed));
  expectFaithfulPopulation(testing::makeQuadruped, shapes, 6, "quadruped", 6, 0.02, 0.03);
}

TEST(SkeletonExtraction, HumanoidsAcrossSeedsHaveFiveTerminals) {
  std::vector<SyntheticOptions> shapes;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) shapes.push_back(shapeOptions(seed));
  expectFaithfulPopulation(testing::makeHumanoid, shapes, 5, "humanoid", 6, 0.02, 0.03);
}

// A cloud larger than skeleton.max_points is skeletonised from a random subset, and every point is mapped: the
// 20,000-point quadruped from 4,000 of its points (the density of the tests above) keeps its six terminals and
// stays within 2% of the medial axis. Measured on the same cloud: all 20,000 points give six terminals but a node
// 4.1% off the axis, 5,000 of them 4.1%, 10,000 1.7%; the humanoid finds 4–6 terminals depending on the sample,
// with or without a subset (6 from all 20,000). Both are issue 5's open extraction robustness, not the subset's.
TEST(SkeletonExtraction, ALargeCloudIsSkeletonisedFromASubset) {
  SyntheticOptions large = shapeOptions(1);
  large.points = 20000;
  SkeletonExtractionOptions options;
  options.maxPoints = 4000;
  expectFaithfulSkeleton(testing::makeQuadruped, large, 6, "quadruped, 4,000 of 20,000 points", options);
  const SkeletonExtraction result = extractSkeleton(testing::makeQuadruped(large).cloud.points, options);
  ASSERT_FALSE(result.notes.empty());
  EXPECT_EQ(result.notes.front().rfind("skeletonised from 4000 of the 20000 points", 0), 0u) << result.notes.front();
  options.maxPoints = -1;
  EXPECT_THROW((void)extractSkeleton(testing::makeQuadruped(large).cloud.points, options), ParameterError);
}

// Noise and scans over four seeds each. Measured (2026-12-24, the principal frame; the axis-aligned frame before it
// in brackets): noise 0.5 — humanoid 4 of 4 with five terminals, worst nodes 0.009–0.017 (2 of 4, 0.019–0.022),
// quadruped 4 of 4, 0.010–0.031, median 0.024 (3 of 4, 0.010–0.017); three views — humanoid 2 of 4, 0.014–0.016
// (2 of 4, 0.010–0.013), quadruped 2 of 4, 0.018–0.025 (2 of 4, 0.018–0.030). The bounds guard that level.
TEST(SkeletonExtraction, KeepsTopologyUnderNoise) {
  std::vector<SyntheticOptions> shapes;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) shapes.push_back(shapeOptions(seed, 0.5));
  expectFaithfulPopulation(testing::makeHumanoid, shapes, 5, "noisy humanoid", 3, 0.02, 0.03);
  expectFaithfulPopulation(testing::makeQuadruped, shapes, 6, "noisy quadruped", 3, 0.025, 0.035);
}

TEST(SkeletonExtraction, KeepsTopologyOnAThreeViewScan) {
  std::vector<SyntheticOptions> shapes;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) shapes.push_back(shapeOptions(seed, 0, 3));
  expectFaithfulPopulation(testing::makeHumanoid, shapes, 5, "scanned humanoid", 2, 0.02, 0.03);
  expectFaithfulPopulation(testing::makeQuadruped, shapes, 6, "scanned quadruped", 2, 0.03, 0.03);
}

TEST(SkeletonExtraction, IsDeterministicForASeed) {
  const SyntheticShape shape = testing::makeHumanoid(shapeOptions(3));
  const SkeletonExtraction first = extractSkeleton(shape.cloud.points);
  const SkeletonExtraction second = extractSkeleton(shape.cloud.points);
  EXPECT_EQ(first.skeleton.nodes, second.skeleton.nodes);
  EXPECT_EQ(first.skeleton.edges, second.skeleton.edges);
  EXPECT_EQ(first.pointToNode, second.pointToNode);
}

// The candidates of chooseSkeleton share the contraction: the k-th is the extraction with seed + k. Above max_points
// every candidate comes from the subset of the first seed, so only the first equals extractSkeleton there.
TEST(SkeletonExtraction, CandidatesAreTheExtractionsOfConsecutiveSeeds) {
  const SyntheticShape shape = testing::makeHumanoid(shapeOptions(3));
  SkeletonExtractionOptions options;
  options.seed = 4;
  const std::vector<SkeletonExtraction> candidates = extractSkeletons(shape.cloud.points, options, 3);
  ASSERT_EQ(candidates.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    SkeletonExtractionOptions single = options;
    single.seed = options.seed + static_cast<std::uint64_t>(k);
    const SkeletonExtraction alone = extractSkeleton(shape.cloud.points, single);
    ASSERT_EQ(candidates[k].status, Status::Ok);
    EXPECT_EQ(candidates[k].skeleton.nodes, alone.skeleton.nodes);
    EXPECT_EQ(candidates[k].skeleton.edges, alone.skeleton.edges);
    EXPECT_EQ(candidates[k].pointToNode, alone.pointToNode);
    EXPECT_EQ(candidates[k].iterations, alone.iterations);
  }
  // Another seed of the ball sampling gives another skeleton (else there would be nothing to choose from).
  EXPECT_NE(candidates[0].skeleton.nodes, candidates[1].skeleton.nodes);
  options.maxPoints = 2000;
  const std::vector<SkeletonExtraction> subset = extractSkeletons(shape.cloud.points, options, 2);
  const SkeletonExtraction first = extractSkeleton(shape.cloud.points, options);
  EXPECT_EQ(subset[0].skeleton.nodes, first.skeleton.nodes);
  EXPECT_EQ(subset[0].pointToNode, first.pointToNode);
  EXPECT_EQ(subset[1].pointToNode.size(), shape.cloud.points.size());
  EXPECT_THROW((void)extractSkeletons(shape.cloud.points, options, 0), ParameterError);
}

TEST(SkeletonExtraction, DoesNotDependOnUnits) {
  const SyntheticShape shape = testing::makeHumanoid(shapeOptions(1));
  std::vector<Vec3> scaled = shape.cloud.points;
  for (Vec3& p : scaled) p = 250.0 * p + Vec3(10, -4, 3);
  const SkeletonExtraction original = extractSkeleton(shape.cloud.points);
  const SkeletonExtraction inMillimetres = extractSkeleton(scaled);
  EXPECT_EQ(original.skeleton.edges, inMillimetres.skeleton.edges);
  EXPECT_EQ(original.pointToNode, inMillimetres.pointToNode);
}

class RecordingSink : public ProgressSink {
 public:
  explicit RecordingSink(int cancelAfter) : m_cancelAfter(cancelAfter) {}
  void report(double fraction, std::string_view stage) override {
    fractions.push_back(fraction);
    stages.emplace_back(stage);
  }
  [[nodiscard]] bool cancelled() const override { return static_cast<int>(fractions.size()) > m_cancelAfter; }
  std::vector<double> fractions;
  std::vector<std::string> stages;

 private:
  int m_cancelAfter;
};

TEST(SkeletonExtraction, ReportsProgressByStage) {
  RecordingSink sink(std::numeric_limits<int>::max());
  const SkeletonExtraction result = extractSkeleton(testing::makeHumanoid(shapeOptions(1)).cloud.points, {}, &sink);
  ASSERT_EQ(result.status, Status::Ok);
  EXPECT_TRUE(std::is_sorted(sink.fractions.begin(), sink.fractions.end()));
  EXPECT_EQ(sink.fractions.back(), 1.0);
  EXPECT_EQ(sink.stages.front(), "contraction");
  EXPECT_EQ(sink.stages.back(), "thinning");
}

TEST(SkeletonExtraction, StopsWhenCancelled) {
  const std::vector<Vec3> points = testing::makeHumanoid(shapeOptions(1)).cloud.points;
  for (const int after : {0, 3}) {
    RecordingSink sink(after);
    const SkeletonExtraction result = extractSkeleton(points, {}, &sink);
    EXPECT_EQ(result.status, Status::Cancelled);
    EXPECT_TRUE(result.skeleton.nodes.empty());
    EXPECT_TRUE(result.pointToNode.empty());
  }
}

TEST(SkeletonExtraction, RejectsTooFewPoints) {
  const std::vector<Vec3> points(static_cast<std::size_t>(minimumPoints({}) - 1), Vec3(1, 2, 3));
  EXPECT_THROW((void)extractSkeleton(points), InputError);
  EXPECT_THROW((void)extractSkeleton({}), InputError);
}

TEST(SkeletonExtraction, RejectsNonFinitePoints) {
  std::vector<Vec3> points = testing::makeHumanoid(shapeOptions(1)).cloud.points;
  points[17].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)extractSkeleton(points), InputError);
  points[17].y() = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)extractSkeleton(points), InputError);
}

TEST(SkeletonExtraction, RejectsFlatAndCoincidentClouds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec3> plane;
  for (int i = 0; i < 2000; ++i) plane.emplace_back(unit(rng), unit(rng), 0.5);
  EXPECT_THROW((void)extractSkeleton(plane), InputError);
  std::vector<Vec3> line;
  for (int i = 0; i < 2000; ++i) line.emplace_back(unit(rng), 0, 0);
  EXPECT_THROW((void)extractSkeleton(line), InputError);
  const std::vector<Vec3> coincident(2000, Vec3(1, 1, 1));
  EXPECT_THROW((void)extractSkeleton(coincident), InputError);
}

TEST(SkeletonExtraction, RejectsOutOfRangeOptions) {
  const std::vector<Vec3> points = testing::makeHumanoid(shapeOptions(1)).cloud.points;
  SkeletonExtractionOptions options;
  options.contraction.neighbours = 2;
  EXPECT_THROW((void)extractSkeleton(points, options), ParameterError);
  options = {};
  options.thinning.sampleRadius = 0;
  EXPECT_THROW((void)extractSkeleton(points, options), ParameterError);
  options = {};
  options.contraction.contractionGrowth = 0.5;
  EXPECT_THROW((void)extractSkeleton(points, options), ParameterError);
}

// A filled volume is not a surface: its contraction's factor fills in (about as the square of its points) and
// the factorisation would take many seconds; the symbolic analysis foresees it and the cloud is refused at once.
TEST(SkeletonExtraction, RefusesAFilledVolumeBeforeFactorisingIt) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec3> cube;
  for (int i = 0; i < 10000; ++i) cube.emplace_back(unit(rng), unit(rng), unit(rng));
  try {
    (void)extractSkeleton(cube);
    ADD_FAILURE() << "no InputError for a filled cube";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("filled volume"), std::string::npos) << error.what();
  }
  // Surface samples of the same count contract as before.
  EXPECT_EQ(extractSkeleton(testing::makeHumanoid(shapeOptions(1)).cloud.points).status, Status::Ok);
  // A sphere's surface of 30,000 points is beyond the bound too, but it is a surface: said so, with a point count
  // that fits (it used to be called a filled volume).
  std::normal_distribution<double> gauss;
  std::vector<Vec3> sphere;
  for (int i = 0; i < 30000; ++i) sphere.push_back(Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized());
  try {
    (void)extractSkeleton(sphere);
    ADD_FAILURE() << "no InputError for the sphere";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.find("filled volume"), std::string::npos) << message;
    EXPECT_NE(message.find("a closed, rounded surface"), std::string::npos) << message;
    EXPECT_NE(message.find("skeleton.max_points="), std::string::npos) << message;
  }
}

TEST(SkeletonExtraction, KeepsTheLargestPieceOfASplitCloud) {
  // The humanoid and, far away, a small sphere: the sphere's points are left unmapped and a note says so.
  const SyntheticShape shape = testing::makeHumanoid(shapeOptions(1));
  std::vector<Vec3> points = shape.cloud.points;
  const std::size_t body = points.size();
  std::mt19937 rng(9);
  std::normal_distribution<double> gauss(0, 1);
  for (int i = 0; i < 400; ++i) {
    const Vec3 direction = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    points.push_back(Vec3(5, 1, 0) + 0.1 * direction);
  }
  const SkeletonExtraction result = extractSkeleton(points);
  ASSERT_EQ(result.status, Status::Ok);
  std::vector<int> component;
  EXPECT_EQ(connectedComponents(result.skeleton, component), 1);
  EXPECT_FALSE(result.notes.empty());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i < body) {
      EXPECT_GE(result.pointToNode[i], 0);
    } else {
      EXPECT_EQ(result.pointToNode[i], -1);
    }
  }
  for (const Vec3& node : result.skeleton.nodes) EXPECT_LT(node.x(), 2.0);
}

TEST(SkeletonExtraction, ContractsDuplicatesTogether) {
  std::vector<Vec3> points = testing::makeHumanoid(shapeOptions(1)).cloud.points;
  const std::size_t original = points.size();
  for (std::size_t i = 0; i < original; i += 10) points.push_back(points[i]);
  const SkeletonExtraction result = extractSkeleton(points);
  ASSERT_EQ(result.status, Status::Ok);
  EXPECT_FALSE(result.notes.empty());
  for (std::size_t i = original, j = 0; i < points.size(); ++i, j += 10) {
    EXPECT_EQ(result.pointToNode[i], result.pointToNode[j]);
  }
}

}  // namespace
}  // namespace symskel::core
