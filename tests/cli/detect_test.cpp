// `symskel detect` (cli/commands/detect.cpp) on the bundled humanoid and on broken inputs: outputs, parameters,
// exit codes, one-line messages, and no output left behind by a failed run.
#include "cli_runner.h"

#include "symskel/core/types.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/skeleton_io.h"
#include "symskel/testing/scoped_environment.h"
#include "symskel/testing/skeletons.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace symskel::cli::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kCloud = samplesDir() / "test_animation.off";
const fs::path kSkeleton = samplesDir() / "test_animation.skeleton";
constexpr std::size_t kCloudPoints = 919;

/// A parameter of the result's "params" by its dotted name (flat, or nested by section).
nlohmann::json paramValue(const nlohmann::json& params, const std::string& name) {
  if (params.contains(name)) return params.at(name);
  nlohmann::json node = params;
  std::istringstream parts(name);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!node.is_object() || !node.contains(part)) return nullptr;
    node = node.at(part);
  }
  return node;
}

class CliDetect : public ::testing::Test {
 protected:
  [[nodiscard]] fs::path out() const { return m_scratch / "result.json"; }
  [[nodiscard]] fs::path labels() const { return m_scratch / "labels.ply"; }

  /// `detect` on `cloud` and `skeleton` writing out() and labels(), plus `extra` options.
  [[nodiscard]] RunResult detect(const fs::path& cloud, const fs::path& skeleton,
                                 const std::vector<std::string>& extra = {}) const {
    std::vector<std::string> arguments = {"detect", "--cloud",      cloud.string(), "--skeleton",     skeleton.string(),
                                          "--out",  out().string(), "--labels",     labels().string()};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return runSymskel(arguments, m_scratch);
  }

  void expectNoOutputs() const {
    EXPECT_FALSE(fs::exists(out()));
    EXPECT_FALSE(fs::exists(labels()));
    for (const auto& entry : fs::directory_iterator(m_scratch.path())) {
      const std::string name = entry.path().filename().string();
      EXPECT_TRUE(name.rfind("result.json", 0) != 0 && name.rfind("labels.ply", 0) != 0) << "left behind: " << name;
    }
  }

  [[nodiscard]] nlohmann::json readResult() const {
    nlohmann::json result = nlohmann::json::parse(readText(out()), nullptr, false);
    EXPECT_FALSE(result.is_discarded()) << "result is not JSON";
    return result;
  }

  /// The bundled skeleton plus a separate two-node piece far away, written as .cg.
  [[nodiscard]] fs::path disconnectedSkeleton() const {
    core::Skeleton skeleton = io::readSkeleton(kSkeleton);
    const int first = skeleton.nodeCount();
    skeleton.nodes.emplace_back(10.0, 10.0, 10.0);
    skeleton.nodes.emplace_back(11.0, 10.0, 10.0);
    skeleton.edges.emplace_back(first, first + 1);
    fs::path path = m_scratch / "disconnected.cg";
    io::writeSkeleton(path, skeleton);
    return path;
  }

  /// The bundled skeleton with every bone split into `parts` pieces (as voxel thinning gives), written as .cg.
  [[nodiscard]] fs::path denseSkeleton(int parts) const {
    const core::Skeleton dense = symskel::testing::densified(io::readSkeleton(kSkeleton), parts);
    fs::path path = m_scratch / ("dense" + std::to_string(dense.nodeCount()) + ".cg");
    io::writeSkeleton(path, dense);
    return path;
  }

  ScratchDir m_scratch;
};

using symskel::testing::ScopedEnvironment;

// A full disk while writing (simulated by a file size limit): a one-line message, no partial file, and a result
// file that was there before is left as it was.
TEST_F(CliDetect, AFullDiskLeavesNoPartialFileAndThePreviousResultIntact) {
  writeText(out(), "{\"the previous result\": true}\n");
  const std::vector<std::string> arguments = {"detect",       "--cloud",          kCloud.string(),
                                              "--skeleton",   kSkeleton.string(), "--out",
                                              out().string(), "--labels",         labels().string()};
  const RunResult run = runSymskelWithFileSizeLimit(arguments, m_scratch, 16);  // the labelled PLY is larger
  expectOneLineError(run, 1, "(disk full?)");
  EXPECT_EQ(readText(out()), "{\"the previous result\": true}\n");
  EXPECT_FALSE(fs::exists(labels()));
  for (const auto& entry : fs::directory_iterator(m_scratch.path())) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "result.json" || name.rfind(".std", 0) == 0) << "left behind: " << name;
  }
}

// Issue 8's limits: a 100,000-node skeleton (every bone of the bundled one in 5,882 pieces) is decimated to the
// paper's spacing and detected like the coarse one, in well under a second.
TEST_F(CliDetect, AHundredThousandNodeSkeletonIsDecimatedAndDetected) {
  const RunResult coarse = detect(kCloud, kSkeleton);
  ASSERT_EQ(coarse.exitCode, 0) << coarse.err;
  const fs::path skeleton = denseSkeleton(5882);
  const RunResult run = detect(kCloud, skeleton);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("input nodes closer than that dropped"));
  EXPECT_THAT(coarse.out, Not(HasSubstr("dropped")));
  const nlohmann::json result = readResult();
  EXPECT_GT(result["stats"]["symmetric_pairs"].get<int>(), 5);
  EXPECT_LT(result["stats"]["nodes"].get<int>(), 400);
}

// Beyond the memory: a one-line message naming the file and what to change, exit 3, nothing written. The limit
// is lowered through SYMSKEL_MEMORY_LIMIT so that the test does not depend on this machine's memory.
TEST_F(CliDetect, InputsBeyondTheMemoryLimitAreRefusedWithAMessage) {
  const fs::path skeleton = denseSkeleton(300);  // about 5,000 nodes
  {
    const ScopedEnvironment limit("SYMSKEL_MEMORY_LIMIT", "64M");
    const RunResult run = detect(kCloud, skeleton, {"--set", "refine.decimate=false"});
    expectOneLineError(run, 3, skeleton.filename().string() + ": the skeleton has ");
    EXPECT_THAT(run.err, HasSubstr("64 MB available"));
    EXPECT_THAT(run.err, HasSubstr("refine.decimate=true"));
    expectNoOutputs();
  }
  {
    const ScopedEnvironment limit("SYMSKEL_MEMORY_LIMIT", "4k");
    const RunResult run = detect(kCloud, kSkeleton);
    expectOneLineError(run, 3, kCloud.string() + ": loading this ");
    expectNoOutputs();
  }
  {
    const ScopedEnvironment limit("SYMSKEL_MEMORY_LIMIT", "plenty");
    const RunResult run = detect(kCloud, kSkeleton);
    expectOneLineError(run, 2, "SYMSKEL_MEMORY_LIMIT: expected a memory size");
    expectNoOutputs();
  }
}

TEST_F(CliDetect, BundledSampleWritesResultLabelsAndSummary) {
  const RunResult run = detect(kCloud, kSkeleton);
  ASSERT_EQ(run.exitCode, 0) << run.err;

  const nlohmann::json result = readResult();
  EXPECT_EQ(result.value("format", ""), "symskel-result");
  EXPECT_EQ(result.value("version", 0), 1);
  for (const char* key : {"format", "version", "source", "params", "skeleton", "symmetric_node_pairs", "axis_nodes",
                          "samples", "sample_nodes", "clusters", "regions", "point_pairs", "stats", "timings_ms"}) {
    EXPECT_TRUE(result.contains(key)) << "missing key " << key;
  }
  ASSERT_TRUE(result.contains("skeleton") && result["skeleton"].contains("nodes"));
  EXPECT_TRUE(result["skeleton"].contains("edges"));
  // The map's confidence (core/confidence.h): the whole map's and each region's estimated rate.
  ASSERT_TRUE(result.contains("confidence") && result["confidence"].is_object());
  for (const char* key : {"estimated_rate", "poor", "warn_below", "distortion", "involution", "mapped_share"})
    EXPECT_TRUE(result["confidence"].contains(key)) << "missing confidence." << key;
  const double estimated = result["confidence"]["estimated_rate"].get<double>();
  EXPECT_GE(estimated, 0.0);
  EXPECT_LE(estimated, 1.0);
  EXPECT_EQ(result["confidence"]["poor"].get<bool>(), estimated < result["confidence"]["warn_below"].get<double>());
  for (const auto& region : result["regions"]) {
    ASSERT_TRUE(region.contains("confidence"));
    EXPECT_GE(region["confidence"].get<double>(), 0.0);
    EXPECT_LE(region["confidence"].get<double>(), 1.0);
  }
  ASSERT_TRUE(result["samples"].is_array());
  EXPECT_EQ(result["samples"].size(), result["sample_nodes"].size());
  EXPECT_FALSE(result["symmetric_node_pairs"].empty()) << "a humanoid has symmetric limbs";
  for (const auto& pair : result["point_pairs"]) {
    ASSERT_EQ(pair.size(), 2U);
    EXPECT_LT(pair[0].get<long long>(), static_cast<long long>(kCloudPoints));
    EXPECT_LT(pair[1].get<long long>(), static_cast<long long>(kCloudPoints));
  }
  for (const char* key : {"preprocess", "electors", "vote", "scm", "point_map", "spectral", "regions", "total"}) {
    EXPECT_TRUE(result["timings_ms"].contains(key)) << "missing timing " << key;
  }

  const core::PointCloud labelled = io::readPointCloud(labels());
  EXPECT_EQ(labelled.size(), kCloudPoints);
  EXPECT_TRUE(labelled.hasColors());

  const std::vector<std::string> summary = lines(run.out);
  EXPECT_LE(summary.size(), 24U) << "the summary fits one screen";
  for (const char* topic : {"points", "refined", "terminals", "junctions", "branches", "candidates", "similarity",
                            "branch", "profile", "support", "electors", "symmetric node pairs", "axis nodes",
                            "non-zeros", "clusters", "regions", "mapped", "confidence", "time (ms)"}) {
    EXPECT_THAT(run.out, HasSubstr(topic));
  }
}

// Without --skeleton the skeleton is extracted: the result JSON lists the candidates and which one was kept (the
// one of highest confidence), and the summary says the extraction had the mesh's faces (the sample is an .off
// mesh); with a given skeleton skeleton_choice is null.
TEST_F(CliDetect, AnExtractedSkeletonsCandidatesAreInTheResult) {
  const RunResult run = runSymskel({"detect", "--cloud", kCloud.string(), "--out", out().string()}, m_scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("extracted (with the mesh's"));
  const nlohmann::json result = readResult();
  ASSERT_TRUE(result.contains("skeleton_choice") && result["skeleton_choice"].is_object());
  const nlohmann::json& choice = result["skeleton_choice"];
  EXPECT_EQ(choice["rule"], "confidence");
  const auto& candidates = choice["candidates"];
  ASSERT_EQ(candidates.size(), 10U);  // nine contraction seeds and the level sets
  EXPECT_EQ(candidates.back()["method"], "level sets");
  const int kept = choice["kept"].get<int>();
  ASSERT_GE(kept, 0);
  ASSERT_LT(kept, 10);
  for (const auto& candidate : candidates) {
    if (!candidate["error"].is_null()) continue;
    EXPECT_GE(candidates[kept]["confidence"].get<double>(), candidate["confidence"].get<double>());
  }
  EXPECT_GT(candidates[kept]["nodes"].get<int>(), 1);

  fs::remove(out());
  ASSERT_EQ(detect(kCloud, kSkeleton).exitCode, 0);
  EXPECT_TRUE(readResult()["skeleton_choice"].is_null());
}

TEST_F(CliDetect, QuietPrintsNothingAndStillWrites) {
  const RunResult run = detect(kCloud, kSkeleton, {"--quiet"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.out.empty());
  EXPECT_TRUE(run.err.empty());
  EXPECT_TRUE(fs::exists(out()));
  EXPECT_TRUE(fs::exists(labels()));
}

TEST_F(CliDetect, SetIsReflectedInTheResultParams) {
  const RunResult run = detect(kCloud, kSkeleton, {"--quiet", "--set", "similarity.threshold=0.1"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json value = paramValue(readResult().at("params"), "similarity.threshold");
  ASSERT_TRUE(value.is_number()) << value;
  EXPECT_DOUBLE_EQ(value.get<double>(), 0.1);
}

TEST_F(CliDetect, SetAppliesAfterTheParameterFile) {
  const fs::path params = m_scratch / "params.json";
  writeText(params, R"({"similarity": {"threshold": 0.07}, "profile.threshold": 0.2})");
  const RunResult run =
      detect(kCloud, kSkeleton, {"--quiet", "--params", params.string(), "--set", "profile.threshold=0.15"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json used = readResult().at("params");
  EXPECT_DOUBLE_EQ(paramValue(used, "similarity.threshold").get<double>(), 0.07);
  EXPECT_DOUBLE_EQ(paramValue(used, "profile.threshold").get<double>(), 0.15);
}

TEST_F(CliDetect, BadSetSyntaxIsAUsageError) {
  expectOneLineError(detect(kCloud, kSkeleton, {"--set", "similarity.threshold"}), 2, "NAME=VALUE");
  expectNoOutputs();
}

TEST_F(CliDetect, UnknownParameterNameIsAUsageError) {
  expectOneLineError(detect(kCloud, kSkeleton, {"--set", "similarity.treshold=0.1"}), 2, "similarity.treshold");
  expectNoOutputs();
}

TEST_F(CliDetect, ParameterValueOutOfRangeIsAUsageError) {
  expectOneLineError(detect(kCloud, kSkeleton, {"--set", "similarity.threshold=banana"}), 2, "similarity.threshold");
  expectNoOutputs();
}

TEST_F(CliDetect, BadMeshModeIsAUsageError) {
  expectOneLineError(detect(kCloud, kSkeleton, {"--mesh-mode", "faces"}), 2, "--mesh-mode");
  expectNoOutputs();
}

TEST_F(CliDetect, MissingCloudFileIsBadInput) {
  const fs::path missing = m_scratch / "no-such-cloud.ply";
  expectOneLineError(detect(missing, kSkeleton), 3, "no-such-cloud.ply");
  expectNoOutputs();
}

TEST_F(CliDetect, MalformedCloudIsBadInput) {
  const fs::path cloud = m_scratch / "malformed.xyz";
  writeText(cloud, "0 0 0\n1 0 0\n0 1 zero\n");
  expectOneLineError(detect(cloud, kSkeleton), 3, "malformed.xyz");
  expectNoOutputs();
}

TEST_F(CliDetect, SkeletonEdgeOutOfRangeIsBadInput) {
  const fs::path skeleton = m_scratch / "out-of-range.cg";
  writeText(skeleton, "# D:3 NV:3 NE:2\nv 0 0 0\nv 0 1 0\nv 0 2 0\ne 1 2\ne 2 7\n");
  expectOneLineError(detect(kCloud, skeleton), 3, "out-of-range.cg");
  expectNoOutputs();
}

TEST_F(CliDetect, ASkeletonOfAnotherCloudIsRefusedUnlessAsked) {
  // The sample's skeleton moved far away and scaled: another shape's, as far as this cloud can tell.
  core::Skeleton skeleton = io::readSkeleton(kSkeleton);
  for (core::Vec3& node : skeleton.nodes) node = node * 30.0 + core::Vec3(5000, 0, 0);
  const fs::path foreign = m_scratch / "foreign.cg";
  io::writeSkeleton(foreign, skeleton);
  const RunResult run = detect(kCloud, foreign);
  expectOneLineError(run, 3, "foreign.cg");
  EXPECT_THAT(run.err, HasSubstr("does not fit the cloud"));
  EXPECT_THAT(run.err, HasSubstr("--any-skeleton"));
  expectNoOutputs();
  const RunResult anyway = detect(kCloud, foreign, {"--any-skeleton"});
  EXPECT_EQ(anyway.exitCode, 0) << anyway.err;
}

TEST_F(CliDetect, DisconnectedSkeletonIsBadInputAndNamesTheFlag) {
  const fs::path skeleton = disconnectedSkeleton();
  const RunResult run = detect(kCloud, skeleton);
  expectOneLineError(run, 3, "disconnected.cg");
  EXPECT_THAT(run.err, HasSubstr("--largest-component"));
  expectNoOutputs();
}

TEST_F(CliDetect, LargestComponentRepairsADisconnectedSkeleton) {
  const RunResult run = detect(kCloud, disconnectedSkeleton(), {"--largest-component"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("largest component: 18 nodes"));
  EXPECT_TRUE(fs::exists(out()));
}

TEST_F(CliDetect, PathSkeletonWithoutBranchingIsBadInput) {
  // A tube around the y axis and a straight skeleton along it: no junction, so no symmetric node pair can
  // survive the Branch filter.
  std::ostringstream cloud;
  for (int ring = 0; ring < 40; ++ring) {
    for (int k = 0; k < 12; ++k) {
      const double angle = 2 * std::numbers::pi * k / 12;
      cloud << 0.3 * std::cos(angle) << ' ' << 0.1 * ring << ' ' << 0.3 * std::sin(angle) << '\n';
    }
  }
  const fs::path cloudPath = m_scratch / "tube.xyz";
  writeText(cloudPath, cloud.str());
  const fs::path skeleton = m_scratch / "path.cg";
  writeText(skeleton, "# D:3 NV:5 NE:4\nv 0 0 0\nv 0 1 0\nv 0 2 0\nv 0 3 0\nv 0 3.9 0\ne 1 2\ne 2 3\ne 3 4\ne 4 5\n");
  expectOneLineError(detect(cloudPath, skeleton), 3, "path.cg");
  expectNoOutputs();
}

TEST_F(CliDetect, RefusesToOverwriteAnInput) {
  const fs::path cloud = m_scratch / "cloud.off";
  const fs::path skeleton = m_scratch / "skeleton.skeleton";
  fs::copy_file(kCloud, cloud);
  fs::copy_file(kSkeleton, skeleton);
  const std::string cloudBefore = readText(cloud);
  const std::string skeletonBefore = readText(skeleton);

  const RunResult outOverCloud = runSymskel(
      {"detect", "--cloud", cloud.string(), "--skeleton", skeleton.string(), "--out", cloud.string()}, m_scratch);
  expectOneLineError(outOverCloud, 1, "cloud.off");
  EXPECT_EQ(readText(cloud), cloudBefore);

  const RunResult labelsOverSkeleton =
      runSymskel({"detect", "--cloud", cloud.string(), "--skeleton", skeleton.string(), "--out", out().string(),
                  "--labels", (m_scratch.path() / "." / "skeleton.skeleton").string()},
                 m_scratch);
  expectOneLineError(labelsOverSkeleton, 1, "skeleton.skeleton");
  EXPECT_EQ(readText(skeleton), skeletonBefore);
  expectNoOutputs();
}

TEST_F(CliDetect, OutAndLabelsMustDiffer) {
  const RunResult run = runSymskel({"detect", "--cloud", kCloud.string(), "--skeleton", kSkeleton.string(), "--out",
                                    out().string(), "--labels", out().string()},
                                   m_scratch);
  expectOneLineError(run, 2, "--labels");
  expectNoOutputs();
}

TEST_F(CliDetect, MissingOutputFolderFailsBeforeAnyWork) {
  const fs::path nowhere = m_scratch / "no-such-folder" / "result.json";
  const RunResult run = runSymskel(
      {"detect", "--cloud", kCloud.string(), "--skeleton", kSkeleton.string(), "--out", nowhere.string()}, m_scratch);
  expectOneLineError(run, 1, "no-such-folder");
  EXPECT_FALSE(fs::exists(nowhere));
}

TEST_F(CliDetect, OutputThatIsAFolderFailsBeforeAnyWork) {
  const RunResult run = runSymskel(
      {"detect", "--cloud", kCloud.string(), "--skeleton", kSkeleton.string(), "--out", m_scratch.path().string()},
      m_scratch);
  expectOneLineError(run, 2, "expected a file, found a folder");
  EXPECT_THAT(run.err, Not(HasSubstr("electors"))) << "no stage ran";
}

TEST_F(CliDetect, GarbageAndTruncatedInputsAreBadInputNotCrashes) {
  std::mt19937 random(7);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(random() & 0xFF);
  const std::string cloudText = readText(kCloud);
  const std::string skeletonText = readText(kSkeleton);
  for (const char* extension : {".ply", ".off", ".obj", ".xyz", ".pcd", ".stl"}) {
    const fs::path noise = m_scratch / (std::string("noise") + extension);
    writeText(noise, garbage);
    expectOneLineError(detect(noise, kSkeleton), 3, noise.filename().string());
  }
  for (const char* extension : {".cg", ".tgf", ".skeleton", ".swc", ".ply", ".obj"}) {
    const fs::path noise = m_scratch / (std::string("noise-skeleton") + extension);
    writeText(noise, garbage);
    expectOneLineError(detect(kCloud, noise), 3, noise.filename().string());
  }
  const fs::path truncatedCloud = m_scratch / "truncated.off";
  writeText(truncatedCloud, cloudText.substr(0, cloudText.size() / 3));
  expectOneLineError(detect(truncatedCloud, kSkeleton), 3, "truncated.off");
  const fs::path emptyCloud = m_scratch / "empty.xyz";
  writeText(emptyCloud, "");
  expectOneLineError(detect(emptyCloud, kSkeleton), 3, "empty.xyz");
  const fs::path truncatedSkeleton = m_scratch / "truncated.skeleton";
  writeText(truncatedSkeleton, skeletonText.substr(0, skeletonText.size() / 2 + 3));
  const RunResult run = detect(kCloud, truncatedSkeleton);
  EXPECT_TRUE(run.exitCode == 3 || run.exitCode == 0) << run.err;  // a cut may still leave a usable tree
  if (run.exitCode != 0) expectNoOutputs();
}

TEST_F(CliDetect, LabelsPlyCarriesLabelRegionAndPartner) {
  ASSERT_EQ(detect(kCloud, kSkeleton, {"--quiet"}).exitCode, 0);
  const std::string ply = readText(labels());
  const std::string header = ply.substr(0, ply.find("end_header"));
  for (const char* property : {" label\n", " region\n", " partner\n", " red\n"}) {
    EXPECT_THAT(header, HasSubstr(property));
  }
}

// A file name holding a line break stays on its summary line: it cannot print a "wrote" line of its own.
TEST(CliDetectNames, AFileNameWithALineBreakStaysOnItsSummaryLine) {
  const ScratchDir scratch;
  const fs::path cloud = scratch / "a\nwrote        forged.json\tb.off";
  fs::copy_file(kCloud, cloud);
  const fs::path result = scratch / "r\r\n.json";
  const RunResult run = runSymskel(
      {"detect", "--cloud", cloud.string(), "--skeleton", kSkeleton.string(), "--out", result.string()}, scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(fs::exists(result));
  EXPECT_THAT(run.out,
              HasSubstr("cloud        " + scratch.path().string() + "/a\\x0awrote        forged.json\\x09b.off: 919"));
  EXPECT_THAT(run.out, HasSubstr("/r\\x0d\\x0a.json"));
  for (const std::string& line : lines(run.out)) EXPECT_EQ(line.rfind("wrote        forged", 0), std::string::npos);
  // In an error line too: the name as it is, not with a space for its line break.
  const RunResult missing = runSymskel(
      {"detect", "--cloud", (scratch / "nl\nfake.obj").string(), "--out", (scratch / "m.json").string()}, scratch);
  expectOneLineError(missing, 3, "nl\\x0afake.obj: no such file");
}

}  // namespace
}  // namespace symskel::cli::test
