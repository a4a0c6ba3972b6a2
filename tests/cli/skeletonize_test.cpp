// `symskel skeletonize`, and `symskel detect` without a skeleton, through the real binary.
#include "cli_runner.h"

#include "symskel/core/skeleton_graph.h"
#include "symskel/io/skeleton_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace symskel::cli::test {
namespace {

using ::testing::HasSubstr;

TEST(CliSkeletonize, TheElephantGetsOneConnectedSkeletonAndAMapOfEveryPoint) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"skeletonize", "--cloud", (samplesDir() / "elephant.obj").string(), "--out",
                                    (scratch / "elephant.cg").string(), "--map", (scratch / "elephant.map").string()},
                                   scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("skeleton "));
  const core::Skeleton skeleton = io::readSkeleton(scratch / "elephant.cg");
  EXPECT_NO_THROW(core::validateSkeleton(skeleton, "extracted"));
  std::vector<int> component;
  EXPECT_EQ(core::connectedComponents(skeleton, component), 1);
  const std::vector<int> map = io::readSurfaceMap(scratch / "elephant.map", 6034, skeleton.nodeCount());
  EXPECT_EQ(map.size(), 6034u);
}

TEST(CliSkeletonize, ATooSmallCloudIsAnInputError) {
  const ScratchDir scratch;
  writeText(scratch / "tiny.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  const RunResult run = runSymskel(
      {"skeletonize", "--cloud", (scratch / "tiny.xyz").string(), "--out", (scratch / "s.cg").string()}, scratch);
  EXPECT_EQ(run.exitCode, 3);
  EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
  EXPECT_THAT(run.err, HasSubstr("tiny.xyz"));
  EXPECT_FALSE(std::filesystem::exists(scratch / "s.cg"));
}

TEST(CliSkeletonize, DetectWithoutASkeletonExtractsOneFirst) {
  const ScratchDir scratch;
  const RunResult run = runSymskel(
      {"detect", "--cloud", (samplesDir() / "elephant.obj").string(), "--out", (scratch / "r.json").string()}, scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("extracted"));
  EXPECT_TRUE(std::filesystem::exists(scratch / "r.json"));
}

// The mean curvature candidate (CGAL's flow, which orders its collapses by the addresses of its mesh elements) is
// the same at every run: before, three runs on the elephant kept skeletons of 285-313 nodes, confidence 0.73-1.00.
TEST(CliSkeletonize, TheMeanCurvatureCandidateIsTheSameAtEveryRun) {
  const ScratchDir scratch;
  std::vector<std::string> summaries;
  for (int run = 0; run < 3; ++run) {
    const std::string out = (scratch / ("r" + std::to_string(run) + ".json")).string();
    const RunResult result =
        runSymskel({"detect", "--cloud", (samplesDir() / "elephant.obj").string(), "--set", "skeleton.candidates=1",
                    "--set", "skeleton.mean_curvature=true", "--out", out},
                   scratch);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (const std::string& line : lines(result.out)) {
      if (line.rfind("candidates", 0) == 0) summaries.push_back(line);
    }
  }
  ASSERT_EQ(summaries.size(), 3u);
  EXPECT_THAT(summaries[0], HasSubstr("mean curvature"));
  EXPECT_EQ(summaries[1], summaries[0]);
  EXPECT_EQ(summaries[2], summaries[0]);
}

TEST(CliSkeletonize, AMapWithoutItsSkeletonIsAUsageError) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"detect", "--cloud", (samplesDir() / "elephant.obj").string(), "--map", "m.txt",
                                    "--out", (scratch / "r.json").string()},
                                   scratch);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.err, HasSubstr("--map needs the --skeleton"));
}

}  // namespace
}  // namespace symskel::cli::test
