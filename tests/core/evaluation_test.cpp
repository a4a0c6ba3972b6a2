// core::evaluateCorrespondence (core/src/evaluation.cpp) on hand-made maps whose figures are known exactly.
#include "symskel/core/evaluation.h"
#include "symskel/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace symskel::core {
namespace {

/// Eleven points on the x axis at 0, 1, …, 10 (bounding-box diagonal 10), mirror-symmetric about x = 5.
std::vector<Vec3> linePoints() {
  std::vector<Vec3> points;
  for (int i = 0; i <= 10; ++i) points.emplace_back(i, 0, 0);
  return points;
}

/// The mirror map i ↔ 10 − i.
std::vector<std::vector<int>> mirrorTruth() {
  std::vector<std::vector<int>> truth(11);
  for (int i = 0; i <= 10; ++i) truth[i] = {10 - i};
  return truth;
}

EvaluatedDetection allSamples(std::vector<int> partner) {
  EvaluatedDetection detection;
  for (int i = 0; i < static_cast<int>(partner.size()); ++i) detection.samples.push_back(i);
  detection.detectedPartner = std::move(partner);
  return detection;
}

/// Left half (x < 5) region 0 and right half region 1, a pair of cluster 0; x = 5 a self-symmetric region 2
/// (cluster 1).
void addMirrorRegions(EvaluatedDetection& detection) {
  for (const int point : detection.samples) {
    const int region = point < 5 ? 0 : point > 5 ? 1 : 2;
    detection.sampleRegion.push_back(region);
    detection.sampleOrbit.push_back(region == 2 ? 1 : 0);
  }
  detection.regionCounterpart = {1, 0, 2};
}

TEST(EvaluateCorrespondence, PerfectMapScoresOneFromEpsilonZero) {
  EvaluatedDetection detection = allSamples({10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0});
  addMirrorRegions(detection);
  const CorrespondenceEvaluation e = evaluateCorrespondence(linePoints(), detection, mirrorTruth(), {});
  EXPECT_EQ(e.sampleCount, 11U);
  EXPECT_EQ(e.evaluatedCount, 11U);
  EXPECT_EQ(e.mappedCount, 11U);
  EXPECT_DOUBLE_EQ(e.coverage, 1.0);
  ASSERT_EQ(e.thresholds.size(), 101U);  // 0, 0.0025, …, 0.25
  EXPECT_DOUBLE_EQ(e.thresholds.back(), 0.25);
  EXPECT_DOUBLE_EQ(e.diagonal.normaliser, 10.0);
  EXPECT_DOUBLE_EQ(e.diagonal.rate.front(), 1.0);
  EXPECT_DOUBLE_EQ(e.diagonal.atReport, 1.0);
  EXPECT_FALSE(e.hasArea);
  EXPECT_TRUE(e.hasRegions);
  EXPECT_DOUBLE_EQ(e.orbitConsistency, 1.0);
  EXPECT_DOUBLE_EQ(e.regionConsistency, 1.0);
  EXPECT_EQ(e.sampleError, std::vector<double>(11, 0.0));
}

TEST(EvaluateCorrespondence, ShiftedPartnersStepUpExactlyAtTheirError) {
  // Points 0…5 are mapped exactly; 6…10 one unit off (error 1 / diagonal 10 = 0.1).
  const EvaluatedDetection detection = allSamples({10, 9, 8, 7, 6, 5, 5, 4, 3, 2, 1});
  const CorrespondenceEvaluation e = evaluateCorrespondence(linePoints(), detection, mirrorTruth(), {});
  ASSERT_EQ(e.thresholds.size(), 101U);
  EXPECT_DOUBLE_EQ(e.diagonal.rate[0], 6.0 / 11);
  EXPECT_DOUBLE_EQ(e.diagonal.rate[39], 6.0 / 11);  // ε = 0.0975
  EXPECT_DOUBLE_EQ(e.diagonal.rate[40], 1.0);       // ε = 0.1
  EXPECT_DOUBLE_EQ(e.diagonal.atReport, 6.0 / 11);
  EXPECT_DOUBLE_EQ(e.diagonal.atSecond, 1.0);
  EXPECT_NEAR(e.sampleError[7], 0.1, 1e-12);
  EXPECT_FALSE(e.hasRegions);
}

TEST(EvaluateCorrespondence, UnmappedSamplesAreMissesAndSamplesWithoutTruthAreLeftOut) {
  std::vector<std::vector<int>> truth = mirrorTruth();
  truth[0].clear();  // point 0 has no true partner: not evaluated
  EvaluatedDetection detection = allSamples({-1, 9, 8, -1, 6, 5, 4, 3, 2, 1, 0});
  addMirrorRegions(detection);
  const CorrespondenceEvaluation e = evaluateCorrespondence(linePoints(), detection, truth, {});
  EXPECT_EQ(e.evaluatedCount, 10U);
  EXPECT_EQ(e.mappedCount, 9U);
  EXPECT_DOUBLE_EQ(e.coverage, 0.9);
  EXPECT_DOUBLE_EQ(e.diagonal.rate.back(), 0.9);  // the unmapped sample never counts
  EXPECT_EQ(e.sampleError[0], -1.0);
  EXPECT_EQ(e.sampleError[3], std::numeric_limits<double>::infinity());
}

TEST(EvaluateCorrespondence, OrbitAndRegionConsistency) {
  EvaluatedDetection detection = allSamples({10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0});
  addMirrorRegions(detection);
  // Point 0 moved to the self-symmetric region: its true partner 10 (region 1, cluster 0) is in neither its orbit
  // nor its region counterpart, and point 10's partner is now in neither of point 10's.
  detection.sampleRegion[0] = 2;
  detection.sampleOrbit[0] = 1;
  CorrespondenceEvaluation e = evaluateCorrespondence(linePoints(), detection, mirrorTruth(), {});
  EXPECT_DOUBLE_EQ(e.orbitConsistency, 9.0 / 11);
  EXPECT_DOUBLE_EQ(e.regionConsistency, 9.0 / 11);

  // Both halves typed self-symmetric in one orbit: the orbit is right, the regions are not.
  detection = allSamples({10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0});
  addMirrorRegions(detection);
  detection.regionCounterpart = {0, 1, 2};
  e = evaluateCorrespondence(linePoints(), detection, mirrorTruth(), {});
  EXPECT_DOUBLE_EQ(e.orbitConsistency, 1.0);
  EXPECT_DOUBLE_EQ(e.regionConsistency, 1.0 / 11);  // only the self-symmetric middle point

  // A sample in no region counts as inconsistent.
  detection = allSamples({10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0});
  addMirrorRegions(detection);
  detection.sampleRegion[4] = -1;
  detection.sampleOrbit[4] = -1;
  e = evaluateCorrespondence(linePoints(), detection, mirrorTruth(), {});
  EXPECT_EQ(e.unassignedCount, 1U);
  EXPECT_DOUBLE_EQ(e.orbitConsistency, 9.0 / 11);  // point 4 itself and point 6, whose partner is 4
}

TEST(EvaluateCorrespondence, SeveralTruePartnersAndPartnersThatAreNotSamples) {
  // Only points 0, 5 and 10 are samples. Point 0's true partners are 9 and 10; its detected partner 8 is 1 from 9.
  std::vector<std::vector<int>> truth(11);
  truth[0] = {9, 10};
  truth[10] = {0};
  truth[5] = {5};
  EvaluatedDetection detection;
  detection.samples = {0, 5, 10};
  detection.detectedPartner = {8, 5, 0};
  detection.sampleRegion = {0, 2, 1};
  detection.sampleOrbit = {0, 1, 0};
  detection.regionCounterpart = {1, 0, 2};
  const CorrespondenceEvaluation e = evaluateCorrespondence(linePoints(), detection, truth, {});
  EXPECT_NEAR(e.sampleError[0], 0.1, 1e-12);
  // Point 9 is no sample: it takes the region of its nearest sample, 10 (region 1), as expected.
  EXPECT_DOUBLE_EQ(e.regionConsistency, 1.0);
  // Point 9 a sample of orbit 1: point 0 (orbit 0) has one of its two true partners in its orbit.
  detection.samples = {0, 5, 9, 10};
  detection.detectedPartner = {9, 5, 0, 0};
  detection.sampleRegion = {0, 2, 2, 1};
  detection.sampleOrbit = {0, 1, 1, 0};
  truth[9] = {0};
  const CorrespondenceEvaluation split = evaluateCorrespondence(linePoints(), detection, truth, {});
  // Point 0: partner 9 (orbit 1) no, 10 (orbit 0) yes → ½; point 5: yes; point 9: partner 0 in orbit 0 ≠ 1 → 0;
  // point 10: yes.
  EXPECT_DOUBLE_EQ(split.orbitConsistency, (0.5 + 1 + 0 + 1) / 4);
}

TEST(EvaluateCorrespondence, SquareRootOfAreaNormalisation) {
  // The unit square as two triangles: diagonal √2, area 1.
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<std::array<int, 3>> triangles = {{0, 1, 2}, {0, 2, 3}};
  const std::vector<std::vector<int>> truth = {{1}, {0}, {3}, {2}};
  EvaluatedDetection detection;
  detection.samples = {0, 1, 2, 3};
  detection.detectedPartner = {1, 0, 3, 3};  // point 3 maps onto itself: 1 from its true partner 2
  const CorrespondenceEvaluation e = evaluateCorrespondence(points, detection, truth, triangles);
  ASSERT_TRUE(e.hasArea);
  EXPECT_DOUBLE_EQ(e.sqrtArea.normaliser, 1.0);
  EXPECT_DOUBLE_EQ(e.diagonal.normaliser, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(e.diagonal.rate.back(), 0.75);  // error 1/√2 = 0.71 > 0.25
  EXPECT_DOUBLE_EQ(e.sqrtArea.rate.back(), 0.75);
  EXPECT_DOUBLE_EQ(e.sqrtArea.atReport, 0.75);
}

TEST(EvaluateCorrespondence, MeshGeodesicFollowsTheSurface) {
  // A narrow U-shaped strip: its two feet are 1 apart in space but 21 apart along the surface.
  const std::vector<Vec3> path = {{0, 0, 0}, {0, 10, 0}, {1, 10, 0}, {1, 0, 0}};
  std::vector<Vec3> points;
  for (const Vec3& p : path) {
    points.push_back(p);
    points.push_back(p + Vec3(0, 0, 0.1));
  }
  std::vector<std::array<int, 3>> triangles;
  for (int k = 0; k + 1 < 4; ++k) {
    triangles.push_back({2 * k, 2 * k + 2, 2 * k + 1});
    triangles.push_back({2 * k + 1, 2 * k + 2, 2 * k + 3});
  }
  std::vector<std::vector<int>> truth(points.size());
  truth[0] = {6};  // the other foot
  truth[1] = {1};
  EvaluatedDetection detection;
  detection.samples = {0, 1};
  detection.detectedPartner = {0, 0};  // both mapped onto point 0: 1 (Euclidean) resp. 21 away, and 0.1 away
  const double diagonal = std::sqrt(1 + 100 + 0.01);

  const CorrespondenceEvaluation euclidean = evaluateCorrespondence(points, detection, truth, triangles);
  EXPECT_NEAR(euclidean.sampleError[0], 1 / diagonal, 1e-12);
  EXPECT_DOUBLE_EQ(euclidean.diagonal.atSecond, 1.0);

  EvaluationOptions options;
  options.distance = EvaluationDistance::MeshGeodesic;
  const CorrespondenceEvaluation geodesic = evaluateCorrespondence(points, detection, truth, triangles, options);
  EXPECT_EQ(geodesic.sampleError[0], std::numeric_limits<double>::infinity());  // beyond the curve
  EXPECT_NEAR(geodesic.sampleError[1], 0.1 / diagonal, 1e-12);
  EXPECT_DOUBLE_EQ(geodesic.diagonal.atSecond, 0.5);

  EXPECT_THROW((void)evaluateCorrespondence(points, detection, truth, {}, options), InputError);
}

TEST(EvaluateCorrespondence, RejectsInconsistentInputs) {
  const std::vector<Vec3> points = linePoints();
  EXPECT_THROW((void)evaluateCorrespondence(points, allSamples({10, 9}), std::vector<std::vector<int>>(3), {}),
               InputError);  // truth of the wrong length
  EXPECT_THROW((void)evaluateCorrespondence(points, allSamples({11}), mirrorTruth(), {}), InputError);
  EvaluatedDetection detection = allSamples({10});
  detection.detectedPartner.push_back(3);  // two partners for one sample
  EXPECT_THROW((void)evaluateCorrespondence(points, detection, mirrorTruth(), {}), InputError);
  EXPECT_THROW((void)evaluateCorrespondence(points, allSamples({10}), std::vector<std::vector<int>>(11), {}),
               InputError);  // no sample has a true partner
  EXPECT_THROW((void)evaluateCorrespondence(points, allSamples({10}), mirrorTruth(), {{0, 1, 11}}), InputError);
}

TEST(AdjustedRandIndex, IsOneForTheSamePartitionUnderAnyNamingAndKnownOtherwise) {
  EXPECT_DOUBLE_EQ(adjustedRandIndex({0, 0, 1, 1, 2}, {5, 5, 3, 3, 9}), 1.0);
  // Hubert & Arabie's index of {0,0,1,1} against {0,0,1,2}: 4/7 (the value scikit-learn's documentation gives).
  EXPECT_NEAR(adjustedRandIndex({0, 0, 1, 2}, {0, 0, 1, 1}), 4.0 / 7.0, 1e-12);
  // Every item in one cluster says nothing: 0.
  EXPECT_NEAR(adjustedRandIndex({0, 0, 0, 0}, {0, 0, 1, 1}), 0.0, 1e-12);
  // Items without a true label are skipped; a detected -1 is a label of its own.
  EXPECT_DOUBLE_EQ(adjustedRandIndex({0, 0, 7, 1, 1}, {0, 0, -1, 1, 1}), 1.0);
  EXPECT_LT(adjustedRandIndex({0, -1, 1, 1}, {0, 0, 1, 1}), 1.0);
  EXPECT_THROW((void)adjustedRandIndex({0}, {0, 1}), InputError);
}

TEST(EvaluateParts, OrbitsComeFromTheTruePartnersAndBothIndicesAreScored) {
  // Six points: a self-symmetric trunk {0, 1} (each the other's partner), a left arm {2, 3} and a right arm {4, 5}.
  const std::vector<int> parts = {0, 0, 1, 1, 2, 2};
  const std::vector<std::vector<int>> truth = {{1}, {0}, {4}, {5}, {2}, {3}};
  EvaluatedDetection detection;
  detection.samples = {0, 1, 2, 3, 4, 5};
  detection.detectedPartner = {1, 0, 4, 5, 2, 3};
  detection.sampleOrbit = {0, 0, 1, 1, 1, 1};
  detection.sampleRegion = {0, 0, 1, 1, 2, 2};
  detection.regionCounterpart = {0, 2, 1};
  const PartEvaluation right = evaluateParts(detection, parts, truth);
  EXPECT_EQ(right.partOrbit[1], right.partOrbit[2]) << "the arms are one orbit";
  EXPECT_NE(right.partOrbit[0], right.partOrbit[1]);
  EXPECT_EQ(right.orbitCount, 2U);
  EXPECT_EQ(right.partCount, 3U);
  EXPECT_DOUBLE_EQ(right.clusterAri, 1.0);
  EXPECT_DOUBLE_EQ(right.regionAri, 1.0);
  // One region per arm side missed: the arms split across the orbit boundary.
  detection.sampleOrbit = {0, 0, 0, 1, 1, 1};
  detection.sampleRegion = {0, 0, 0, 1, 2, 2};
  const PartEvaluation wrong = evaluateParts(detection, parts, truth);
  EXPECT_LT(wrong.clusterAri, 1.0);
  EXPECT_LT(wrong.regionAri, 1.0);
  EXPECT_THROW((void)evaluateParts(detection, {0, 0, 1}, truth), InputError);
  EXPECT_THROW((void)evaluateParts(detection, {-1, -1, -1, -1, -1, -1}, truth), InputError);
}

}  // namespace
}  // namespace symskel::core
