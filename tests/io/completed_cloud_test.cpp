#include "symskel/io/completed_cloud.h"

#include "io_test_support.h"
#include "symskel/core/error.h"
#include "symskel/io/cloud_io.h"

#include <gtest/gtest.h>

namespace symskel::io {
namespace {

using testing::TempDir;

core::PointCloud fourPoints(bool normals) {
  core::PointCloud cloud;
  cloud.points = {{0, 0, 0}, {1.25, 2, 3}, {-1.5, 0.25, 8}, {0.1f, 0.2f, 0.3f}};
  if (normals) cloud.normals = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  return cloud;
}

class FlaggedCloudRoundTrip : public ::testing::TestWithParam<std::tuple<std::string, bool>> {};

TEST_P(FlaggedCloudRoundTrip, PointsNormalsAndFlagsSurvive) {
  const auto& [extension, normals] = GetParam();
  TempDir dir;
  const core::PointCloud cloud = fourPoints(normals);
  const std::vector<std::uint8_t> flags = {0, 0, 1, 1};
  const auto path = dir / ("completed" + extension);
  writeFlaggedCloud(path, cloud, flags);

  const core::PointCloud back = readPointCloud(path);
  ASSERT_EQ(back.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(back.points[i].cast<float>(), cloud.points[i].cast<float>()) << extension << " point " << i;
  }
  EXPECT_EQ(back.hasNormals(), normals) << extension;
  if (normals) EXPECT_EQ(back.normals, cloud.normals) << extension;
  EXPECT_EQ(readSynthesizedFlags(path), flags) << extension;
}

INSTANTIATE_TEST_SUITE_P(Formats, FlaggedCloudRoundTrip,
                         ::testing::Combine(::testing::Values(".ply", ".xyz", ".pcd", ".PLY"), ::testing::Bool()));

TEST(WriteFlaggedCloud, RejectsMismatchedFlagsUnknownExtensionsAndInputs) {
  TempDir dir;
  const core::PointCloud cloud = fourPoints(false);
  EXPECT_THROW(writeFlaggedCloud(dir / "a.ply", cloud, {0, 1}), OutputError);
  EXPECT_THROW(writeFlaggedCloud(dir / "a.off", cloud, {0, 0, 0, 1}), OutputError);
  const auto input = dir.write("input.xyz", "0 0 0\n1 1 1\n");
  EXPECT_THROW(writeFlaggedCloud(input, cloud, {0, 0, 0, 1}, {input}), OutputError);
  EXPECT_EQ(readPointCloud(input).size(), 2u);  // untouched
}

TEST(ReadSynthesizedFlags, FilesWithoutTheColumnGiveNoFlagsAndBadValuesFail) {
  TempDir dir;
  EXPECT_TRUE(readSynthesizedFlags(dir.write("plain.xyz", "0 0 0\n1 1 1\n")).empty());
  EXPECT_TRUE(readSynthesizedFlags(dir.write("named.xyz", "x y z\n0 0 0\n")).empty());
  EXPECT_THROW((void)readSynthesizedFlags(dir.write("bad.xyz", "x y z synthesized\n0 0 0 2\n")), InputError);
  EXPECT_THROW((void)readSynthesizedFlags(dir.write("short.xyz", "x y z synthesized\n0 0 0\n")), InputError);
  EXPECT_THROW((void)readSynthesizedFlags(dir / "missing.ply"), InputError);
}

}  // namespace
}  // namespace symskel::io
