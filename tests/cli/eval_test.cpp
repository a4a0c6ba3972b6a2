// `symskel eval` (cli/commands/eval.cpp): `detect` then `eval` on the bundled elephant against the ground truth of
// its mirror symmetry in x, the outputs, and broken inputs (exit codes, one-line messages, nothing overwritten).
#include "cli_runner.h"

#include "symskel/core/point_index.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/output.h"
#include "symskel/io/skeleton_io.h"
#include "symskel/io/symmetry_truth.h"
#include "symskel/testing/synthetic_shapes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace symskel::cli::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const fs::path kElephant = samplesDir() / "elephant.obj";

/// One detection of the elephant (with its bundled skeleton, so that the test measures the evaluation, not the
/// extraction) shared by the tests, and its mirror truth: the elephant is mirror-symmetric in x (shared data
/// README), so each vertex's true partner is the vertex nearest to its mirror image (-x, y, z). The mirror
/// residual is at most 2% of the diagonal.
class CliEval : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_scratch = std::make_unique<ScratchDir>();
    const RunResult run = runSymskel({"detect", "--cloud", kElephant.string(), "--skeleton",
                                      (samplesDir() / "elephant.tgf").string(), "--out", result().string(), "--quiet"},
                                     *s_scratch);
    ASSERT_EQ(run.exitCode, 0) << run.err;

    const core::PointCloud cloud = io::readPointCloud(kElephant);
    const core::PointIndex index(cloud.points);
    std::string partners;
    std::string vts;
    std::string symVts;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const core::Vec3& p = cloud.points[i];
      const int partner = index.nearest({-p.x(), p.y(), p.z()});
      partners += std::to_string(partner) + "\n";
      vts += std::to_string(i + 1) + "\n";
      symVts += std::to_string(partner + 1) + "\n";
    }
    writeText(truth(), partners);
    writeText(*s_scratch / "elephant.vts", vts);
    writeText(*s_scratch / "elephant.sym.vts", symVts);
  }
  static void TearDownTestSuite() { s_scratch.reset(); }

  static fs::path result() { return *s_scratch / "elephant.result.json"; }
  static fs::path truth() { return *s_scratch / "elephant.truth.txt"; }

  [[nodiscard]] RunResult eval(const std::vector<std::string>& extra) const {
    std::vector<std::string> arguments = {"eval", "--cloud", kElephant.string(), "--result", result().string()};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return runSymskel(arguments, m_scratch);
  }

  [[nodiscard]] static nlohmann::json readJson(const fs::path& path) {
    nlohmann::json json = nlohmann::json::parse(readText(path), nullptr, false);
    EXPECT_FALSE(json.is_discarded()) << path << " is not JSON";
    return json;
  }

  static std::unique_ptr<ScratchDir> s_scratch;
  ScratchDir m_scratch;
};

std::unique_ptr<ScratchDir> CliEval::s_scratch;

TEST_F(CliEval, ElephantMirrorSymmetryIsRecovered) {
  const RunResult run = eval({"--truth", truth().string(), "--out", (m_scratch / "report.json").string(), "--plot",
                              (m_scratch / "curve.png").string(), "--csv", (m_scratch / "curve.csv").string()});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  for (const char* topic : {"rate @ 5%", "rate @ 10%", "coverage", "orbit consistency", "evaluated", "wrote"}) {
    EXPECT_THAT(run.out, HasSubstr(topic));
  }

  const nlohmann::json report = readJson(m_scratch / "report.json");
  EXPECT_EQ(report["format"], "symskel-evaluation");
  EXPECT_EQ(report["points"], 6034);
  EXPECT_EQ(report["triangles"], 12064);
  EXPECT_EQ(report["evaluated"], report["samples"]);  // every vertex has a mirror partner
  // Measured 1.000 at 5% and coverage 1.000 (2000 samples): the reflective point map on the hand-made skeleton
  // reproduces the mirror, whose own residual (≤ 2% of the diagonal) stays below the threshold. 0.95 leaves room
  // for parameter changes and still fails for a broken map or an off-by-one in the indices (rate ≈ 0).
  EXPECT_GE(report["diagonal"]["rate_at_5pct"].get<double>(), 0.95);
  EXPECT_GE(report["sqrt_area"]["rate_at_5pct"].get<double>(), 0.9);
  EXPECT_GE(report["coverage"].get<double>(), 0.95);
  // Measured 0.971: the clusters follow the limbs and their mirror images.
  EXPECT_GE(report["orbit_consistency"].get<double>(), 0.8);

  const std::vector<double> rate = report["curve"]["rate_diagonal"].get<std::vector<double>>();
  ASSERT_EQ(rate.size(), 101U);
  for (std::size_t k = 1; k < rate.size(); ++k) EXPECT_GE(rate[k], rate[k - 1]);
  EXPECT_EQ(report["curve"]["rate_sqrt_area"].size(), 101U);

  EXPECT_THAT(readText(m_scratch / "curve.png"), StartsWith("\x89PNG"));
  EXPECT_THAT(readText(m_scratch / "curve.svg"), HasSubstr("</svg>"));
  const std::vector<std::string> csv = lines(readText(m_scratch / "curve.csv"));
  ASSERT_EQ(csv.size(), 102U);
  EXPECT_EQ(csv.front(), "epsilon,rate_diagonal,rate_sqrt_area");

  // The same truth as a TOSCA-style pair of 1-based vertex lists gives the same figures; so does the geodesic
  // distance, up to the few samples whose partner is across a gap of the mesh.
  const RunResult pair =
      eval({"--truth", (*s_scratch / "elephant.vts").string(), "--out", (m_scratch / "pair.json").string(), "--quiet"});
  ASSERT_EQ(pair.exitCode, 0) << pair.err;
  EXPECT_TRUE(pair.out.empty());
  EXPECT_EQ(readJson(m_scratch / "pair.json")["diagonal"], report["diagonal"]);
  const RunResult geodesic =
      eval({"--truth", truth().string(), "--distance", "geodesic", "--out", (m_scratch / "geodesic.json").string()});
  ASSERT_EQ(geodesic.exitCode, 0) << geodesic.err;
  EXPECT_GE(readJson(m_scratch / "geodesic.json")["diagonal"]["rate_at_5pct"].get<double>(), 0.9);
}

// --parts: a synthetic human written to disk with its limbs (trunk, head, left/right arm, left/right leg) as
// part labels; the orbits should be its trunk, arms and legs.
TEST(CliEvalParts, TheOrbitsAndRegionsAreScoredAgainstTheLimbs) {
  const ScratchDir scratch;
  testing::SyntheticOptions options;
  options.points = 4000;
  options.seed = 5;
  const testing::SyntheticShape shape = testing::makeHumanoid(options);
  io::writePointCloudPly(scratch / "human.ply", shape.cloud);
  io::writeSkeleton(scratch / "human.cg", shape.skeleton);
  std::string partners;
  for (const int partner : shape.truePartner) partners += std::to_string(partner) + "\n";
  writeText(scratch / "truth.txt", partners);
  writeText(scratch / "parts.txt", io::formatPartLabels(shape.pointPart));
  const RunResult detect =
      runSymskel({"detect", "--cloud", (scratch / "human.ply").string(), "--skeleton", (scratch / "human.cg").string(),
                  "--out", (scratch / "result.json").string(), "--quiet"},
                 scratch);
  ASSERT_EQ(detect.exitCode, 0) << detect.err;
  const std::vector<std::string> base = {"eval",
                                         "--cloud",
                                         (scratch / "human.ply").string(),
                                         "--result",
                                         (scratch / "result.json").string(),
                                         "--truth",
                                         (scratch / "truth.txt").string()};
  std::vector<std::string> arguments = base;
  for (const char* extra : {"--parts", "", "--out", ""}) arguments.emplace_back(extra);
  arguments[base.size() + 1] = (scratch / "parts.txt").string();
  arguments[base.size() + 3] = (scratch / "report.json").string();
  const RunResult run = runSymskel(arguments, scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("6 parts in 4 orbits; adjusted Rand index"));
  const nlohmann::json report = nlohmann::json::parse(readText(scratch / "report.json"));
  EXPECT_EQ(report["parts"]["parts"], 6);
  EXPECT_EQ(report["parts"]["orbits"], 4);
  // Measured 0.71 / 0.68 on the generator's humans: trunk (with the head), arms and legs come out as orbits, the
  // boundary strip where the trunk meets a limb costs the rest. Clusters by chance would score about 0.
  EXPECT_GE(report["parts"]["cluster_ari"].get<double>(), 0.6);
  EXPECT_GE(report["parts"]["region_ari"].get<double>(), 0.6);
  EXPECT_EQ(report["source"]["parts"], (scratch / "parts.txt").string());

  writeText(scratch / "short.txt", "0\n1\n");
  arguments = base;
  arguments.emplace_back("--parts");
  arguments.push_back((scratch / "short.txt").string());
  expectOneLineError(runSymskel(arguments, scratch), 3, "short.txt: has 2 part lines for 4000 points");
}

TEST_F(CliEval, BadTruthFilesGiveOneLineErrors) {
  writeText(m_scratch / "short.txt", "1\n2\n");
  expectOneLineError(eval({"--truth", (m_scratch / "short.txt").string()}), 3,
                     "short.txt: has 2 partner lines for 6034 points");
  writeText(m_scratch / "range.txt", "0\n7000\n");
  expectOneLineError(eval({"--truth", (m_scratch / "range.txt").string()}), 3, "range.txt:2: partner index 7000");
  writeText(m_scratch / "lonely.vts", "1\n");
  expectOneLineError(eval({"--truth", (m_scratch / "lonely.vts").string()}), 3, "lonely.sym.vts does not exist");
  writeText(m_scratch / "a.vts", "1\n2\n");
  writeText(m_scratch / "b.vts", "2\n");
  expectOneLineError(eval({"--truth", (m_scratch / "a.vts").string(), "--truth-sym", (m_scratch / "b.vts").string()}),
                     3, "b.vts: has 1 vertex ids but");
}

TEST_F(CliEval, MismatchedInputsAndBadOptionsAreRefused) {
  // A result of another cloud.
  expectOneLineError(runSymskel({"eval", "--cloud", (samplesDir() / "test_animation.off").string(), "--result",
                                 result().string(), "--truth", truth().string()},
                                m_scratch),
                     3, "the detection ran on 6034 points, but");
  expectOneLineError(eval({"--truth", truth().string(), "--plot", (m_scratch / "curve.jpg").string()}), 2,
                     "--plot expects a file name ending in .png");
  expectOneLineError(eval({"--truth", truth().string(), "--distance", "manhattan"}), 2, "--distance expects");
  expectOneLineError(eval({}), 2, "--truth");
  expectOneLineError(eval({"--truth", truth().string(), "--out", (m_scratch / "x.csv").string(), "--csv",
                           (m_scratch / "x.csv").string()}),
                     2, "name the same file");

  // Never overwrites an input; writes nothing when it refuses.
  const std::string before = readText(result());
  expectOneLineError(eval({"--truth", truth().string(), "--out", result().string()}), 1,
                     "refusing to overwrite the input");
  EXPECT_EQ(readText(result()), before);
  expectOneLineError(eval({"--truth", truth().string(), "--csv", truth().string()}), 1,
                     "refusing to overwrite the input");
  EXPECT_FALSE(fs::exists(m_scratch / "x.csv"));
}

TEST_F(CliEval, HelpDescribesTheProtocol) {
  const RunResult run = runSymskel({"eval", "--help"}, m_scratch);
  ASSERT_EQ(run.exitCode, 0);
  for (const char* topic : {"--truth", "X.sym.vts", "-1 for none", "bounding-box diagonal", "square root", "--plot",
                            "CURVE.svg", "misses"}) {
    EXPECT_THAT(run.out, HasSubstr(topic));
  }
  EXPECT_THAT(runSymskel({"--help"}, m_scratch).out, HasSubstr("eval"));
}

// Issue 4's measure of the extraction: the TOSCA shapes (no skeleton given, so `detect` extracts one) scored
// against their ground-truth symmetric maps. Measured: cat0 0.829, horse0 0.998, david0 1.000, michael0 1.000;
// the aim is 0.80 at 5% of the diagonal.
class CliEvalTosca : public ::testing::TestWithParam<const char*> {};

TEST_P(CliEvalTosca, ExtractedSkeletonGivesEightyPercentAtFivePercent) {
  const std::string shape = GetParam();
  const fs::path cloud = sharedData() / "tosca_sym" / (shape + ".off");
  const fs::path truth = sharedData() / "tosca_sym" / "corres" / (shape + ".vts");
  if (!fs::exists(cloud) || !fs::exists(truth)) GTEST_SKIP() << "no " << cloud << " here";
  const ScratchDir scratch;
  const std::string result = (scratch / "r.json").string();
  const RunResult detect = runSymskel({"detect", "--cloud", cloud.string(), "--out", result, "--quiet"}, scratch);
  ASSERT_EQ(detect.exitCode, 0) << detect.err;
  const RunResult eval = runSymskel({"eval", "--cloud", cloud.string(), "--result", result, "--truth", truth.string(),
                                     "--out", (scratch / "e.json").string()},
                                    scratch);
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  const nlohmann::json report = nlohmann::json::parse(readText(scratch / "e.json"));
  EXPECT_GE(report["diagonal"]["rate_at_5pct"].get<double>(), 0.80) << shape;
  EXPECT_GE(report["coverage"].get<double>(), 0.95) << shape;
}

INSTANTIATE_TEST_SUITE_P(SharedData, CliEvalTosca, ::testing::Values("cat0", "horse0", "david0", "michael0"));

}  // namespace
}  // namespace symskel::cli::test
