#include "symskel/core/skeleton_choice.h"

#include "symskel/core/skeleton_graph.h"
#include "symskel/core/skeleton_levelset.h"
#include "symskel/testing/synthetic_shapes.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace symskel::core {
namespace {

/// A detection result holding only what pointMapAgreement reads: the samples and their partners.
DetectionResult mapped(std::vector<int> samples, std::vector<int> partners) {
  DetectionResult result;
  auto sampling = std::make_shared<SamplingStage>();
  sampling->samples = std::move(samples);
  auto pointMap = std::make_shared<PointMapResult>();
  pointMap->partnerPoint = std::move(partners);
  result.sampling = sampling;
  result.pointMap = pointMap;
  return result;
}

TEST(SkeletonChoice, AgreementIsTheShareOfMappedSamplesWithNearbyPartners) {
  // Points 0 … 9 on a line, 1 apart.
  std::vector<Vec3> points;
  for (int i = 0; i < 10; ++i) points.emplace_back(i, 0, 0);
  const DetectionResult a = mapped({0, 1, 2, 3}, {9, 8, 7, -1});
  const DetectionResult b = mapped({0, 1, 2, 3}, {9, 7, 5, 6});  // 1 off by 1, 2 off by 2
  const DetectionResult c = mapped({0, 1, 2, 3}, {-1, -1, -1, -1});
  const Eigen::MatrixXd agreement = pointMapAgreement(points, {&a, &b, &c}, 1.5);
  ASSERT_EQ(agreement.rows(), 3);
  EXPECT_DOUBLE_EQ(agreement(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(agreement(0, 1), 2.0 / 3.0);  // a maps 3 samples; b's partners of 0 and 1 are within 1.5
  EXPECT_DOUBLE_EQ(agreement(1, 0), 2.0 / 4.0);  // b maps 4; a leaves sample 3 unmapped: disagreeing
  EXPECT_DOUBLE_EQ(agreement(0, 2), 0.0);
  EXPECT_DOUBLE_EQ(agreement(2, 0), 0.0);  // c maps nothing
}

// With one candidate the choice is the plain extraction; with three, the kept one is the most agreeing, and the
// candidates are the extractions of consecutive seeds.
TEST(SkeletonChoice, KeepsTheCandidateWhoseDetectionAgreesMost) {
  testing::SyntheticOptions shapeOptions;
  shapeOptions.points = 4000;
  shapeOptions.seed = 2;
  shapeOptions.noise = 0.5;
  const testing::SyntheticShape shape = testing::makeHumanoid(shapeOptions);
  Params params;
  params.sampling.sampleCount = 800;
  params.extraction.seed = 3;
  params.extraction.candidates = 1;
  params.extraction.levelSet = false;
  params.extraction.choice = SkeletonChoiceRule::Agreement;
  const SkeletonChoice single = chooseSkeleton(shape.cloud, params);
  ASSERT_EQ(single.status, Status::Ok);
  ASSERT_EQ(single.candidates.size(), 1u);
  EXPECT_EQ(single.chosen, 0);
  EXPECT_EQ(single.extraction.skeleton.nodes, extractSkeleton(shape.cloud.points, params.extraction).skeleton.nodes);

  params.extraction.candidates = 3;
  const SkeletonChoice choice = chooseSkeleton(shape.cloud, params);
  ASSERT_EQ(choice.status, Status::Ok);
  ASSERT_EQ(choice.candidates.size(), 3u);
  const SkeletonCandidate& kept = choice.candidates[static_cast<std::size_t>(choice.chosen)];
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(choice.candidates[k].seed, 3 + k);
    EXPECT_TRUE(choice.candidates[k].error.empty()) << choice.candidates[k].error;
    EXPECT_GE(choice.candidates[k].agreement, 0.0);
    EXPECT_LE(choice.candidates[k].agreement, 1.0);
    EXPECT_GE(kept.agreement, choice.candidates[k].agreement);
    EXPECT_GT(choice.candidates[k].symmetricPairs, 0u);
  }
  SkeletonExtractionOptions keptOptions = params.extraction;
  keptOptions.seed = kept.seed;
  const SkeletonExtraction alone = extractSkeleton(shape.cloud.points, keptOptions);
  EXPECT_EQ(choice.extraction.skeleton.nodes, alone.skeleton.nodes);
  EXPECT_EQ(choice.extraction.pointToNode, alone.pointToNode);
  EXPECT_EQ(kept.nodes, alone.skeleton.nodeCount());
  EXPECT_EQ(kept.terminals, static_cast<int>(analyseTopology(alone.skeleton).terminals.size()));
}

// By default the level-set skeleton is a candidate too, and the kept candidate is the one whose map has the highest
// confidence; it is that candidate's extraction.
TEST(SkeletonChoice, KeepsTheCandidateOfHighestConfidence) {
  testing::SyntheticOptions shapeOptions;
  shapeOptions.points = 4000;
  shapeOptions.seed = 2;
  const testing::SyntheticShape shape = testing::makeQuadruped(shapeOptions);
  Params params;
  params.sampling.sampleCount = 800;
  params.extraction.candidates = 3;
  const SkeletonChoice choice = chooseSkeleton(shape.cloud, params);
  ASSERT_EQ(choice.status, Status::Ok);
  EXPECT_EQ(choice.rule, SkeletonChoiceRule::Confidence);
  ASSERT_EQ(choice.candidates.size(), 4u);
  EXPECT_EQ(choice.candidates[0].method, "contraction");
  EXPECT_EQ(choice.candidates[3].method, "level sets");
  const SkeletonCandidate& kept = choice.candidates[static_cast<std::size_t>(choice.chosen)];
  for (const SkeletonCandidate& candidate : choice.candidates) {
    ASSERT_TRUE(candidate.error.empty()) << candidate.error;
    EXPECT_GE(candidate.confidence, 0.0);
    EXPECT_LE(candidate.confidence, 1.0);
    EXPECT_GE(kept.confidence, candidate.confidence);
  }
  // The kept skeleton is that candidate's extraction, and its detection has that confidence.
  const SkeletonExtraction alone = kept.method == "level sets"
                                       ? extractLevelSetSkeleton(shape.cloud.points, params.extraction.levelSetOptions)
                                       : extractSkeleton(shape.cloud.points, [&] {
                                           SkeletonExtractionOptions options = params.extraction;
                                           options.seed = kept.seed;
                                           return options;
                                         }());
  EXPECT_EQ(choice.extraction.skeleton.nodes, alone.skeleton.nodes);
  PipelineInputs inputs;
  inputs.cloud = shape.cloud;
  inputs.skeleton = choice.extraction.skeleton;
  inputs.surfaceMap = choice.extraction.pointToNode;
  const DetectionResult detection = detectSymmetry(inputs, params);
  ASSERT_NE(detection.confidence, nullptr);
  EXPECT_DOUBLE_EQ(detection.confidence->score, kept.confidence);
}

// Above skeleton.max_points the candidates come from extractSkeleton's subset and only the kept one is extended to
// every point.
TEST(SkeletonChoice, ALargeCloudIsChosenOnTheExtractionsSubset) {
  testing::SyntheticOptions shapeOptions;
  shapeOptions.points = 5000;
  const testing::SyntheticShape shape = testing::makeQuadruped(shapeOptions);
  Params params;
  params.sampling.sampleCount = 600;
  params.extraction.maxPoints = 2500;
  params.extraction.candidates = 2;
  params.extraction.levelSet = false;
  const SkeletonChoice choice = chooseSkeleton(shape.cloud, params);
  ASSERT_EQ(choice.status, Status::Ok);
  ASSERT_EQ(choice.extraction.pointToNode.size(), 5000u);
  ASSERT_EQ(choice.extraction.contracted.size(), 5000u);
  ASSERT_FALSE(choice.extraction.notes.empty());
  EXPECT_EQ(choice.extraction.notes.front().rfind("skeletonised from 2500 of the 5000 points", 0), 0u);
  for (const int node : choice.extraction.pointToNode) ASSERT_LT(node, choice.extraction.skeleton.nodeCount());
  // The kept candidate is that extraction of the subset, extended; the first candidate is extractSkeleton's result.
  const std::vector<int> subset = extractionSubset(shape.cloud.points, params.extraction);
  ASSERT_EQ(subset.size(), 2500u);
  std::vector<Vec3> subsetPoints;
  for (const int i : subset) subsetPoints.push_back(shape.cloud.points[i]);
  SkeletonExtractionOptions all = params.extraction;
  all.maxPoints = 0;
  std::vector<SkeletonExtraction> candidates = extractSkeletons(subsetPoints, all, 2);
  const SkeletonExtraction first = extendToAllPoints(candidates[0], shape.cloud.points, subset);
  EXPECT_EQ(first.pointToNode, extractSkeleton(shape.cloud.points, params.extraction).pointToNode);
  const SkeletonExtraction kept =
      extendToAllPoints(std::move(candidates[static_cast<std::size_t>(choice.chosen)]), shape.cloud.points, subset);
  EXPECT_EQ(choice.extraction.skeleton.nodes, kept.skeleton.nodes);
  EXPECT_EQ(choice.extraction.pointToNode, kept.pointToNode);
  EXPECT_EQ(choice.candidates[static_cast<std::size_t>(choice.chosen)].nodes, choice.extraction.skeleton.nodeCount());
}

// The extraction does not depend on the detection: when no candidate can be detected with (here the SCM-argmax
// point map refuses the capped SCM), the first is kept, with a note, and every candidate says why.
TEST(SkeletonChoice, KeepsTheFirstCandidateWhenNoneCanBeDetected) {
  testing::SyntheticOptions shapeOptions;
  shapeOptions.points = 3000;
  const testing::SyntheticShape shape = testing::makeHumanoid(shapeOptions);
  Params params;
  params.sampling.sampleCount = 800;
  params.scm.maxSamples = 400;
  params.pointMap.method = PointMapMethod::ScmArgmax;
  params.extraction.candidates = 3;
  const SkeletonChoice choice = chooseSkeleton(shape.cloud, params);
  ASSERT_EQ(choice.status, Status::Ok);
  EXPECT_EQ(choice.chosen, 0);
  ASSERT_EQ(choice.candidates.size(), 4u);  // three contractions and the level sets
  EXPECT_EQ(choice.candidates.back().method, "level sets");
  for (const SkeletonCandidate& candidate : choice.candidates) {
    EXPECT_EQ(candidate.agreement, -1);
    EXPECT_EQ(candidate.confidence, -1);
    EXPECT_NE(candidate.error.find("scm.max_samples"), std::string::npos) << candidate.error;
  }
  EXPECT_EQ(choice.extraction.skeleton.nodes, extractSkeleton(shape.cloud.points, params.extraction).skeleton.nodes);
  ASSERT_FALSE(choice.extraction.notes.empty());
  EXPECT_EQ(choice.extraction.notes.back().rfind("no candidate skeleton could be detected with", 0), 0u);
}

// Cancels at the first report of the candidates' detections.
class CancelInTheChoice : public ProgressSink {
 public:
  void report(double /*fraction*/, std::string_view stage) override {
    if (stage == "skeleton choice") m_cancelled = true;
    if (m_cancelled) ++reportsAfter;
  }
  [[nodiscard]] bool cancelled() const override { return m_cancelled; }
  int reportsAfter = 0;

 private:
  bool m_cancelled = false;
};

TEST(SkeletonChoice, StopsWhenCancelledDuringTheDetections) {
  testing::SyntheticOptions shapeOptions;
  shapeOptions.points = 3000;
  const testing::SyntheticShape shape = testing::makeHumanoid(shapeOptions);
  Params params;
  params.sampling.sampleCount = 500;
  params.extraction.candidates = 3;
  CancelInTheChoice sink;
  const SkeletonChoice choice = chooseSkeleton(shape.cloud, params, &sink);
  ASSERT_GT(sink.reportsAfter, 0);  // it did reach the detections
  EXPECT_EQ(choice.status, Status::Cancelled);
  EXPECT_EQ(choice.extraction.status, Status::Cancelled);
  EXPECT_TRUE(choice.extraction.skeleton.nodes.empty());
}

}  // namespace
}  // namespace symskel::core
