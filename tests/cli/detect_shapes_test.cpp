// `symskel detect` on real shapes from ../shared/data (third-party data, see its README): each must either
// succeed or, where the shape cannot carry the method, fail with a clear one-line bad-input message.
#include "cli_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <ostream>
#include <string>

namespace symskel::cli::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct RealShape {
  std::string name;
  std::string cloud;     ///< relative to ../shared/data
  std::string skeleton;  ///< relative to ../shared/data
  friend std::ostream& operator<<(std::ostream& out, const RealShape& shape) { return out << shape.name; }
};

class CliDetectRealShape : public ::testing::TestWithParam<RealShape> {};

TEST_P(CliDetectRealShape, DetectsSymmetricNodePairsAndRegions) {
  const RealShape& shape = GetParam();
  const fs::path cloud = sharedData() / shape.cloud;
  const fs::path skeleton = sharedData() / shape.skeleton;
  if (!fs::exists(cloud) || !fs::exists(skeleton)) GTEST_SKIP() << "no " << cloud << " here";

  const ScratchDir scratch;
  const RunResult run = runSymskel({"detect", "--cloud", cloud.string(), "--skeleton", skeleton.string(), "--out",
                                    (scratch / "result.json").string(), "--labels", (scratch / "labels.ply").string()},
                                   scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("symmetric node pairs"));
  const nlohmann::json result = nlohmann::json::parse(readText(scratch / "result.json"), nullptr, false);
  ASSERT_FALSE(result.is_discarded());
  EXPECT_EQ(result.value("format", ""), "symskel-result");
  EXPECT_FALSE(result["symmetric_node_pairs"].empty()) << "each of these shapes has symmetric limbs";
  EXPECT_FALSE(result["regions"].empty());
  EXPECT_TRUE(fs::exists(scratch / "labels.ply"));
}

INSTANTIATE_TEST_SUITE_P(SharedData, CliDetectRealShape,
                         ::testing::Values(RealShape{"Humanoid", "paper_models/test_animation.off",
                                                     "paper_models/test_animation.skeleton"},
                                           RealShape{"Elephant", "meshes/elephant.obj", "meshes/elephant.tgf"},
                                           RealShape{"SimpleJoint", "paper_models/simplejoint_v4770.off",
                                                     "paper_models/simplejoint_v4770_skeleton.cg"}),
                         [](const ::testing::TestParamInfo<RealShape>& info) { return info.param.name; });

}  // namespace
}  // namespace symskel::cli::test
