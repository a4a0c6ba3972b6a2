// `symskel complete` through the real binary: a synthetic humanoid with a cut shin written to disk, the bundled
// sample, and bad command lines.
#include "cli_runner.h"

#include "symskel/core/point_index.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/completed_cloud.h"
#include "symskel/io/output.h"
#include "symskel/io/skeleton_io.h"
#include "symskel/testing/synthetic_shapes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace symskel::cli::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// The humanoid with a ball about the middle of its lowest limb bone removed, on disk as PLY + CG.
struct CutOnDisk {
  core::PointCloud holed;
  std::vector<core::Vec3> removed;
  core::Vec3 centre = core::Vec3::Zero();
  double radius = 0.1;
  double diagonal = 0;
  fs::path cloud;
  fs::path skeleton;
  [[nodiscard]] std::string hole() const {
    std::ostringstream text;
    text.precision(9);
    text << "sphere:" << centre.x() << ',' << centre.y() << ',' << centre.z() << ',' << radius;
    return text.str();
  }
};

CutOnDisk writeCutHumanoid(const ScratchDir& scratch) {
  testing::SyntheticOptions options;
  options.points = 4000;
  options.seed = 3;
  const testing::SyntheticShape shape = testing::makeHumanoid(options);
  std::vector<int> degree(shape.skeleton.nodes.size(), 0);
  for (const auto& [a, b] : shape.skeleton.edges) ++degree[a], ++degree[b];
  int foot = -1;
  for (int v = 0; v < shape.skeleton.nodeCount(); ++v) {
    if (degree[v] == 1 && (foot < 0 || shape.skeleton.nodes[v].y() < shape.skeleton.nodes[foot].y())) foot = v;
  }
  CutOnDisk cut;
  for (const auto& [a, b] : shape.skeleton.edges) {
    if (b == foot) cut.centre = 0.5 * (shape.skeleton.nodes[a] + shape.skeleton.nodes[b]);
  }
  for (std::size_t i = 0; i < shape.cloud.size(); ++i) {
    if ((shape.cloud.points[i] - cut.centre).norm() <= cut.radius) {
      cut.removed.push_back(shape.cloud.points[i]);
    } else {
      cut.holed.points.push_back(shape.cloud.points[i]);
      cut.holed.normals.push_back(shape.cloud.normals[i]);
    }
  }
  cut.diagonal = core::boundingBox(shape.cloud.points).diagonal();
  cut.cloud = scratch / "holed.ply";
  cut.skeleton = scratch / "humanoid.cg";
  io::writePointCloudPly(cut.cloud, cut.holed);
  io::writeSkeleton(cut.skeleton, shape.skeleton);
  return cut;
}

TEST(CliComplete, FillsACutShinAndReportsIt) {
  const ScratchDir scratch;
  const CutOnDisk cut = writeCutHumanoid(scratch);
  const RunResult run = runSymskel({"complete", "--cloud", cut.cloud.string(), "--skeleton", cut.skeleton.string(),
                                    "--hole", cut.hole(), "--out", (scratch / "completed.ply").string(), "--report",
                                    (scratch / "report.json").string(), "--set", "sampling.count=600"},
                                   scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("points added"));

  const core::PointCloud completed = io::readPointCloud(scratch / "completed.ply");
  const std::vector<std::uint8_t> flags = io::readSynthesizedFlags(scratch / "completed.ply");
  ASSERT_EQ(flags.size(), completed.size());
  ASSERT_GT(completed.size(), cut.holed.size());
  std::vector<core::Vec3> added;
  for (std::size_t i = 0; i < completed.size(); ++i) {
    if (i < cut.holed.size()) {
      ASSERT_EQ(flags[i], 0);
      ASSERT_EQ(completed.points[i].cast<float>(), cut.holed.points[i].cast<float>());  // never moved
    } else {
      ASSERT_EQ(flags[i], 1);
      added.push_back(completed.points[i]);
    }
  }
  const core::PointIndex removed(cut.removed);
  double sum = 0;
  for (const core::Vec3& p : added) sum += (cut.removed[removed.nearest(p)] - p).norm();
  EXPECT_LE(sum / static_cast<double>(added.size()), 0.01 * cut.diagonal);

  const nlohmann::json report = nlohmann::json::parse(readText(scratch / "report.json"));
  EXPECT_EQ(report["format"], "symskel-completion");
  ASSERT_EQ(report["holes"].size(), 1u);
  const nlohmann::json& hole = report["holes"][0];
  EXPECT_FALSE(hole["node_pairs"].empty());
  EXPECT_TRUE(hole["node_pairs"][0].contains("source"));
  EXPECT_GE(hole["icp_residual"].get<double>(), 0.0);
  EXPECT_EQ(hole["points_added"].get<std::size_t>(), added.size());
  EXPECT_EQ(report["points_added"].get<std::size_t>(), added.size());

  // Only the new points, as XYZ; and a second run refuses the existing output unless --force.
  const RunResult onlyNew =
      runSymskel({"complete", "--cloud", cut.cloud.string(), "--skeleton", cut.skeleton.string(), "--hole", cut.hole(),
                  "--out", (scratch / "new.xyz").string(), "--only-new", "--quiet", "--set", "sampling.count=600"},
                 scratch);
  ASSERT_EQ(onlyNew.exitCode, 0) << onlyNew.err;
  EXPECT_EQ(io::readPointCloud(scratch / "new.xyz").size(), added.size());
  EXPECT_EQ(io::readSynthesizedFlags(scratch / "new.xyz"), std::vector<std::uint8_t>(added.size(), 1));
  const std::vector<std::string> again = {"complete",
                                          "--cloud",
                                          cut.cloud.string(),
                                          "--skeleton",
                                          cut.skeleton.string(),
                                          "--hole",
                                          cut.hole(),
                                          "--out",
                                          (scratch / "new.xyz").string(),
                                          "--quiet",
                                          "--set",
                                          "sampling.count=600"};
  const RunResult refused = runSymskel(again, scratch);
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_THAT(refused.err, HasSubstr("--force"));
  std::vector<std::string> forced = again;
  forced.emplace_back("--force");
  EXPECT_EQ(runSymskel(forced, scratch).exitCode, 0);
}

TEST(CliComplete, UsesAStoredResultAndIndexHoles) {
  const ScratchDir scratch;
  const CutOnDisk cut = writeCutHumanoid(scratch);
  const RunResult detect =
      runSymskel({"detect", "--cloud", cut.cloud.string(), "--skeleton", cut.skeleton.string(), "--out",
                  (scratch / "result.json").string(), "--quiet", "--set", "sampling.count=600"},
                 scratch);
  ASSERT_EQ(detect.exitCode, 0) << detect.err;
  std::string indices = "# the rim of the cut\n";
  for (std::size_t i = 0; i < cut.holed.size(); ++i) {
    if ((cut.holed.points[i] - cut.centre).norm() <= 1.15 * cut.radius) indices += std::to_string(i) + "\n";
  }
  writeText(scratch / "rim.txt", indices);
  const RunResult run =
      runSymskel({"complete", "--cloud", cut.cloud.string(), "--result", (scratch / "result.json").string(), "--hole",
                  "indices:" + (scratch / "rim.txt").string(), "--out", (scratch / "completed.pcd").string()},
                 scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const core::PointCloud completed = io::readPointCloud(scratch / "completed.pcd");
  const std::vector<std::uint8_t> flags = io::readSynthesizedFlags(scratch / "completed.pcd");
  ASSERT_EQ(flags.size(), completed.size());
  const auto added = static_cast<std::size_t>(std::count(flags.begin(), flags.end(), 1));
  EXPECT_GT(added, cut.removed.size() / 2);
  EXPECT_EQ(completed.size(), cut.holed.size() + added);
}

TEST(CliComplete, RunsOnTheBundledSampleWithoutASkeleton) {
  // test_animation: a low-poly humanoid, no skeleton given; a ball on its chest, where nothing is missing. The
  // point is the whole path: extraction, detection, completion, output.
  const ScratchDir scratch;
  const RunResult run =
      runSymskel({"complete", "--cloud", (samplesDir() / "test_animation.off").string(), "--hole", "sphere:0,1,0,0.2",
                  "--out", (scratch / "c.ply").string(), "--report", (scratch / "r.json").string(), "--quiet", "--set",
                  "completion.blend=3", "--set", "completion.icp=off"},
                 scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  // The completion.* parameters of `symskel params` reach the completion and its report.
  const nlohmann::json report = nlohmann::json::parse(readText(scratch / "r.json"));
  EXPECT_EQ(report["options"]["completion.blend"], 3.0);
  EXPECT_EQ(report["options"]["completion.icp"], false);
  EXPECT_EQ(report["options"]["completion.keep"], 1.5);
  const core::PointCloud input = io::readPointCloud(samplesDir() / "test_animation.off");
  const core::PointCloud completed = io::readPointCloud(scratch / "c.ply");
  ASSERT_GE(completed.size(), input.size());
  for (std::size_t i = 0; i < input.size(); ++i)
    ASSERT_EQ(completed.points[i].cast<float>(), input.points[i].cast<float>());
  EXPECT_TRUE(fs::exists(scratch / "r.json"));
}

/// A real shape with a ball cut away, completed with the skeleton extracted from the complete shape (the
/// paper's setting: the skeleton spans the hole, e.g. a fitted Kinect skeleton); the figures of issue 6.
struct RealCut {
  std::string file;
  core::Vec3 centre;
  double radius = 0;
};

class CliCompleteRealShapes : public ::testing::TestWithParam<RealCut> {};

TEST_P(CliCompleteRealShapes, MeetTheFiguresOfTheSyntheticShapes) {
  const RealCut& shape = GetParam();
  const fs::path original = sharedData() / shape.file;
  if (!fs::exists(original)) GTEST_SKIP() << "no " << original << " here";
  const ScratchDir scratch;
  const core::PointCloud full = io::readPointCloud(original);
  core::PointCloud holed;
  std::vector<core::Vec3> removed;
  for (const core::Vec3& p : full.points)
    ((p - shape.centre).norm() <= shape.radius ? removed : holed.points).push_back(p);
  ASSERT_GT(removed.size(), 50u);
  io::writePointCloudPly(scratch / "holed.ply", holed);
  const RunResult skeleton = runSymskel(
      {"skeletonize", "--cloud", original.string(), "--out", (scratch / "full.cg").string(), "--quiet"}, scratch);
  ASSERT_EQ(skeleton.exitCode, 0) << skeleton.err;
  std::ostringstream hole;
  hole << "sphere:" << shape.centre.x() << ',' << shape.centre.y() << ',' << shape.centre.z() << ',' << shape.radius;
  const RunResult run =
      runSymskel({"complete", "--cloud", (scratch / "holed.ply").string(), "--skeleton", (scratch / "full.cg").string(),
                  "--hole", hole.str(), "--out", (scratch / "new.ply").string(), "--only-new", "--quiet"},
                 scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::vector<core::Vec3> added = io::readPointCloud(scratch / "new.ply").points;
  const double diagonal = core::boundingBox(full.points).diagonal();
  const core::PointIndex holedIndex(holed.points);
  double spacing = 0;
  for (std::size_t i = 0; i < holed.size(); ++i) {
    std::vector<double> d2;
    (void)holedIndex.nearestK(holed.points[i], 2, &d2);
    spacing += std::sqrt(d2[1]);
  }
  spacing /= static_cast<double>(holed.size());
  const core::PointIndex removedIndex(removed);
  const core::PointIndex fullIndex(full.points);
  const core::PointIndex addedIndex(added);
  double sum = 0;
  double worst = 0;
  for (const core::Vec3& p : added) {
    sum += (removed[removedIndex.nearest(p)] - p).norm();
    worst = std::max(worst, (full.points[fullIndex.nearest(p)] - p).norm());
  }
  int covered = 0;
  for (const core::Vec3& p : removed) covered += (added[addedIndex.nearest(p)] - p).norm() <= 2 * spacing ? 1 : 0;
  const double mean = sum / static_cast<double>(added.size()) / diagonal;
  const double share = static_cast<double>(covered) / static_cast<double>(removed.size());
  std::cout << shape.file << ": " << added.size() << " added for " << removed.size() << " removed, mean " << 100 * mean
            << "% of the diagonal, covered " << 100 * share << "%, worst " << 100 * worst / diagonal << "%\n";
  EXPECT_LE(mean, 0.01);
  EXPECT_GE(share, 0.9);
  EXPECT_LE(worst, 0.03 * diagonal);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, CliCompleteRealShapes,
    ::testing::Values(RealCut{"paper_models/horse_v11912.off", core::Vec3(-0.0205, -0.45, -0.3), 0.1},  // hind leg
                      RealCut{"tosca_sym/horse0.off", core::Vec3(15.5, -16.9, 48.7), 12},               // hind leg
                      RealCut{"tosca_sym/david0.off", core::Vec3(-51.5, 3.5, 129.6), 10}));             // forearm

// --holes list / auto (core/hole_finding.h): the cut humanoid's shin is found from its symmetry, the largest hole
// listed, as a --hole argument that holds the cut's centre (and at most one spurious one: measured one of 16 points
// at the shoulder), and filled; the uncut shape has none.
TEST(CliComplete, HolesAutoFindsTheCutShinAndFillsIt) {
  const ScratchDir scratch;
  const CutOnDisk cut = writeCutHumanoid(scratch);
  const RunResult listed = runSymskel(
      {"complete", "--cloud", cut.cloud.string(), "--skeleton", cut.skeleton.string(), "--holes", "list", "--quiet"},
      scratch);
  ASSERT_EQ(listed.exitCode, 0) << listed.err;
  std::vector<std::string> holes;
  for (const std::string& line : lines(listed.out)) {
    if (line.rfind("--hole sphere:", 0) == 0) holes.push_back(line.substr(7, line.find(' ', 7) - 7));
  }
  ASSERT_GE(holes.size(), 1u) << listed.out;
  EXPECT_LE(holes.size(), 2u) << listed.out;
  double x = 0, y = 0, z = 0, r = 0;
  ASSERT_EQ(std::sscanf(holes[0].c_str(), "sphere:%lf,%lf,%lf,%lf", &x, &y, &z, &r), 4) << holes[0];
  EXPECT_LE((core::Vec3(x, y, z) - cut.centre).norm(), r);
  EXPECT_FALSE(fs::exists(scratch / "completed.ply"));

  const RunResult filled = runSymskel({"complete", "--cloud", cut.cloud.string(), "--skeleton", cut.skeleton.string(),
                                       "--holes", "auto", "--out", (scratch / "completed.ply").string()},
                                      scratch);
  ASSERT_EQ(filled.exitCode, 0) << filled.err;
  EXPECT_THAT(filled.out, HasSubstr("auto sphere:"));
  const core::PointCloud completed = io::readPointCloud(scratch / "completed.ply");
  EXPECT_GT(completed.size(), cut.holed.size() + cut.removed.size() / 2);

  // The same shape uncut: at most the spurious one.
  testing::SyntheticOptions options;
  options.points = 4000;
  options.seed = 3;
  io::writePointCloudPly(scratch / "whole.ply", testing::makeHumanoid(options).cloud);
  const RunResult whole = runSymskel(
      {"complete", "--cloud", (scratch / "whole.ply").string(), "--skeleton", cut.skeleton.string(), "--holes", "list"},
      scratch);
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  const auto listedLines = lines(whole.out);
  EXPECT_LE(std::count_if(listedLines.begin(), listedLines.end(),
                          [](const std::string& line) { return line.rfind("--hole ", 0) == 0; }),
            1)
      << whole.out;

  // The bundled elephant, whole: nothing found, nothing written, exit 0.
  const RunResult elephant = runSymskel({"complete", "--cloud", (samplesDir() / "elephant.obj").string(), "--skeleton",
                                         (samplesDir() / "elephant.tgf").string(), "--holes", "auto", "--out",
                                         (scratch / "elephant_completed.ply").string()},
                                        scratch);
  ASSERT_EQ(elephant.exitCode, 0) << elephant.err;
  EXPECT_THAT(elephant.err, HasSubstr("no hole found"));
  EXPECT_FALSE(fs::exists(scratch / "elephant_completed.ply"));
}

TEST(CliComplete, HolesOptionMistakesAreUsageErrors) {
  const ScratchDir scratch;
  writeText(scratch / "c.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  writeText(scratch / "r.json", "{}\n");
  const std::string cloud = (scratch / "c.xyz").string();
  const std::string out = (scratch / "o.ply").string();
  for (const auto& [arguments, expected] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--holes", "maybe", "--out", out}, "--holes expects 'auto' or 'list'"},
           {{"--holes", "auto"}, "missing required option --out"},
           {{"--holes", "auto", "--result", (scratch / "r.json").string(), "--out", out}, "not --result"},
           {{"--out", out}, "missing --hole"}}) {
    std::vector<std::string> command = {"complete", "--cloud", cloud};
    command.insert(command.end(), arguments.begin(), arguments.end());
    const RunResult run = runSymskel(command, scratch);
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
    EXPECT_THAT(run.err, HasSubstr(expected));
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(CliComplete, BadHolesAreUsageErrorsOnOneLine) {
  const ScratchDir scratch;
  writeText(scratch / "c.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  for (const std::string hole : {"sphere:1,2,3", "sphere:1,2,3,-1", "sphere:a,b,c,d", "box:1,2,3,4",
                                 "indices:", "sphere:1,2,3,4,5", "sphere:1,2,3,inf"}) {
    const RunResult run = runSymskel(
        {"complete", "--cloud", (scratch / "c.xyz").string(), "--hole", hole, "--out", (scratch / "out.ply").string()},
        scratch);
    EXPECT_EQ(run.exitCode, 2) << hole << ": " << run.err;
    EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
    EXPECT_THAT(run.err, HasSubstr("--hole")) << hole;
    EXPECT_FALSE(fs::exists(scratch / "out.ply"));
  }
  const RunResult missing =
      runSymskel({"complete", "--cloud", (scratch / "c.xyz").string(), "--out", (scratch / "o.ply").string()}, scratch);
  EXPECT_EQ(missing.exitCode, 2);
  const RunResult badSetting =
      runSymskel({"complete", "--cloud", (scratch / "c.xyz").string(), "--hole", "sphere:0,0,0,1", "--out",
                  (scratch / "o.ply").string(), "--set", "completion.nonsense=1"},
                 scratch);
  EXPECT_EQ(badSetting.exitCode, 2);
  EXPECT_THAT(badSetting.err, HasSubstr("unknown parameter 'completion.nonsense'; did you mean: completion."));
}

TEST(CliComplete, NeverOverwritesTheInputAndChecksTheExtension) {
  const ScratchDir scratch;
  writeText(scratch / "c.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  const RunResult input = runSymskel({"complete", "--cloud", (scratch / "c.xyz").string(), "--hole", "sphere:0,0,0,1",
                                      "--out", (scratch / "c.xyz").string(), "--force"},
                                     scratch);
  EXPECT_EQ(input.exitCode, 1);
  EXPECT_THAT(input.err, HasSubstr("refusing to overwrite"));
  EXPECT_EQ(readText(scratch / "c.xyz"), "0 0 0\n1 0 0\n0 1 0\n");
  const RunResult extension = runSymskel(
      {"complete", "--cloud", (scratch / "c.xyz").string(), "--hole", "sphere:0,0,0,1", "--out", "out.obj"}, scratch);
  EXPECT_EQ(extension.exitCode, 2);
  EXPECT_THAT(extension.err, HasSubstr(".ply, .xyz or .pcd"));
}

}  // namespace
}  // namespace symskel::cli::test
