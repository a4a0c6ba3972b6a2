// The whole detection on seeded synthetic shapes posed asymmetrically (so the symmetry is intrinsic only),
// scored against their symmetry known by construction (docs/calibration.md's np, pr, oc, lc).
#include "symskel/core/pipeline.h"
#include "symskel/testing/metrics.h"
#include "symskel/testing/synthetic_shapes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>

namespace symskel::testing {
namespace {

using Maker = std::function<SyntheticShape(const SyntheticOptions&)>;

struct DetectionCase {
  std::string name;
  Maker make;
  double noise = 0;  ///< × mean spacing
  int views = 0;
  /// The regions as the parts a researcher expects (issue 22's measure): adjusted Rand index of the orbits against
  /// the limbs' orbits and of the regions against the limbs with their side, at least.
  double minClusterAri = 0;
  double minRegionAri = 0;
};

// Names the case in gtest messages instead of dumping its bytes; gtest looks the function up by this name.
void PrintTo(const DetectionCase& c, std::ostream* out) { *out << c.name; }  // NOLINT(readability-identifier-naming)

struct DetectionRun {
  SyntheticShape shape;
  core::DetectionResult result;
  DetectionScores scores;
  double milliseconds = 0;
};

DetectionRun detect(const DetectionCase& c, const core::Params& params, const std::string& label) {
  SyntheticOptions options;
  options.points = 6000;
  options.seed = 7;
  options.noise = c.noise;
  options.views = c.views;
  DetectionRun run;
  run.shape = c.make(options);
  core::PipelineInputs inputs;
  inputs.cloud = run.shape.cloud;
  inputs.skeleton = run.shape.skeleton;
  inputs.cloudName = c.name;
  const auto start = std::chrono::steady_clock::now();
  run.result = core::detectSymmetry(inputs, params);
  run.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  run.scores = evaluate(run.result, run.shape);
  std::cout << "[ scores   ] " << c.name << " (" << label << "): " << run.scores << ", " << run.result.stats.nodes
            << " nodes, " << run.result.stats.samples << " samples, " << static_cast<long>(run.milliseconds) << " ms\n";
  ::testing::Test::RecordProperty("np", std::to_string(run.scores.nodePairPrecision));
  ::testing::Test::RecordProperty("pr", std::to_string(run.scores.pointMapAccuracy));
  ::testing::Test::RecordProperty("oc", std::to_string(run.scores.orbitConsistency));
  ::testing::Test::RecordProperty("lc", std::to_string(run.scores.largestClusterShare));
  return run;
}

std::string caseName(const ::testing::TestParamInfo<DetectionCase>& info) { return info.param.name; }

class DefaultDetection : public ::testing::TestWithParam<DetectionCase> {};

TEST_P(DefaultDetection, FindsTheIntrinsicMirrorSymmetry) {
  const DetectionRun run = detect(GetParam(), core::Params{}, "default");
  ASSERT_EQ(run.result.status, core::Status::Ok);
  const DetectionScores& s = run.scores;
  EXPECT_GE(s.nodePairPrecision, 0.90) << "symmetric node pairs that are true mirror pairs";
  EXPECT_GE(s.pointMapAccuracy, 0.85) << "samples mapped within 4% of the diagonal of their true partner";
  EXPECT_GE(s.orbitConsistency, 0.85) << "samples in the same cluster as their true partner";
  EXPECT_LT(s.largestClusterShare, 0.7) << "a trivial clustering";
  EXPECT_GE(s.clusterCount, 3);
  EXPECT_GT(s.selfRegions, 0U) << "no self-symmetric region (torso, head, tail)";
  EXPECT_GT(s.pairRegions, 0U) << "no pair of mutually symmetric regions (limbs)";
  const auto& c = GetParam();
  EXPECT_GE(s.clusterAri, c.minClusterAri) << "orbits against the limbs' orbits (trunk, arms, legs, …)";
  EXPECT_GE(s.regionAri, c.minRegionAri) << "regions against the limbs with their side";
  EXPECT_LE(s.selfRegions + s.pairRegions, 8U) << "over-split regions";
  EXPECT_LT(s.clusterCount, core::Params{}.spectral.maxClusters) << "the count stopped at its safety bound";
}

INSTANTIATE_TEST_SUITE_P(Shapes, DefaultDetection,
                         ::testing::Values(DetectionCase{"HumanoidClean", makeHumanoid, 0, 0, 0.6, 0.6},
                                           DetectionCase{"HumanoidNoisy", makeHumanoid, 0.5, 0, 0.6, 0.6},
                                           DetectionCase{"QuadrupedClean", makeQuadruped, 0, 0, 0.45, 0.45},
                                           DetectionCase{"QuadrupedNoisy", makeQuadruped, 0.5, 0, 0.45, 0.45}),
                         caseName);

void expectFinite(const DetectionScores& s) {
  EXPECT_TRUE(std::isfinite(s.nodePairPrecision));
  EXPECT_TRUE(std::isfinite(s.pointMapAccuracy));
  EXPECT_TRUE(std::isfinite(s.orbitConsistency));
  EXPECT_TRUE(std::isfinite(s.largestClusterShare));
}

// The method as printed (no accuracy target: docs/calibration.md measured where it falls short); its
// figures are printed for comparison with the defaults.
class PaperDetection : public ::testing::TestWithParam<DetectionCase> {};

TEST_P(PaperDetection, RunsEndToEnd) {
  const DetectionRun run = detect(GetParam(), core::paperParams(), "paper");
  ASSERT_EQ(run.result.status, core::Status::Ok);
  expectFinite(run.scores);
}

INSTANTIATE_TEST_SUITE_P(Shapes, PaperDetection,
                         ::testing::Values(DetectionCase{"HumanoidClean", makeHumanoid},
                                           DetectionCase{"QuadrupedClean", makeQuadruped}),
                         caseName);

// Three-view partial scans: no target set in the brief, the figures are printed (docs/calibration.md
// measured pr 0.998 on them).
class PartialDetection : public ::testing::TestWithParam<DetectionCase> {};

TEST_P(PartialDetection, RunsEndToEnd) {
  const DetectionRun run = detect(GetParam(), core::Params{}, "default");
  ASSERT_EQ(run.result.status, core::Status::Ok);
  EXPECT_LT(run.shape.cloud.size(), 6000U);
  expectFinite(run.scores);
}

INSTANTIATE_TEST_SUITE_P(Shapes, PartialDetection,
                         ::testing::Values(DetectionCase{"HumanoidThreeViews", makeHumanoid, 0, 3},
                                           DetectionCase{"QuadrupedThreeViews", makeQuadruped, 0, 3}),
                         caseName);

}  // namespace
}  // namespace symskel::testing
