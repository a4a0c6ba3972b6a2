#include "symskel/io/output.h"

#include "io_test_support.h"
#include "symskel/core/error.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/parsing.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

namespace symskel::io {
namespace {

using ::testing::HasSubstr;
using testing::readText;
using testing::TempDir;

core::PointCloud threePoints() {
  core::PointCloud cloud;
  cloud.points = {{0, 0, 0}, {1, 2, 3}, {-1.5, 0.25, 8}};
  cloud.normals = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  cloud.colors = {{{1, 2, 3}}, {{4, 5, 6}}, {{7, 8, 9}}};
  return cloud;
}

TEST(WritePointCloudPly, RoundTripWithAttributes) {
  TempDir dir;
  const core::PointCloud cloud = threePoints();
  const PointAttributes attributes{.label = {0, 1, -1},
                                   .region = {2, -1, 3},
                                   .partner = {1, 0, -1},
                                   .synthesized = {0, 0, 1},
                                   .colors = {labelColor(0), labelColor(1), labelColor(-1)}};
  writePointCloudPly(dir / "out.ply", cloud, attributes);

  const core::PointCloud back = readPointCloud(dir / "out.ply");
  EXPECT_EQ(back.points, cloud.points);
  EXPECT_EQ(back.normals, cloud.normals);
  EXPECT_EQ(back.colors, attributes.colors);

  const parsing::PlyData ply = parsing::parsePly(readText(dir / "out.ply"), "out.ply");
  EXPECT_TRUE(ply.binary);
  const parsing::PlyElement& vertex = *ply.element("vertex");
  EXPECT_EQ(vertex.scalars[vertex.property("label")], (std::vector<double>{0, 1, -1}));
  EXPECT_EQ(vertex.scalars[vertex.property("region")], (std::vector<double>{2, -1, 3}));
  EXPECT_EQ(vertex.scalars[vertex.property("partner")], (std::vector<double>{1, 0, -1}));
  EXPECT_EQ(vertex.scalars[vertex.property("synthesized")], (std::vector<double>{0, 0, 1}));
}

TEST(WritePointCloudPly, PlainCloudAndMismatchedAttributes) {
  TempDir dir;
  core::PointCloud cloud;
  cloud.points = {{1, 2, 3}, {4, 5, 6}};
  writePointCloudPly(dir / "plain.ply", cloud);
  const core::PointCloud back = readPointCloud(dir / "plain.ply");
  EXPECT_EQ(back.points, cloud.points);
  EXPECT_FALSE(back.hasNormals() || back.hasColors());
  EXPECT_THROW(writePointCloudPly(dir / "bad.ply", cloud, {.label = {1}}), OutputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.ply"));
}

TEST(WriteFileAtomically, RefusesToOverwriteAProtectedInput) {
  TempDir dir;
  const auto input = dir.write("input.xyz", "1 2 3\n");
  std::filesystem::create_directory(dir / "sub");
  for (const auto& target : {input, dir.path() / "sub" / ".." / "input.xyz"}) {
    try {
      writeFileAtomically(target, [](std::ostream& out) { out << "overwritten"; }, {dir / "other.xyz", input});
      ADD_FAILURE() << "no OutputError for " << target;
    } catch (const OutputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("refusing to overwrite an input file"));
    }
  }
  EXPECT_EQ(readText(input), "1 2 3\n");
  // Not existing yet: compared by normalised path.
  EXPECT_THROW(writeFileAtomically(dir / "new.ply", [](std::ostream&) {}, {dir.path() / "sub" / ".." / "new.ply"}),
               OutputError);
  EXPECT_EQ(dir.entries(), 2u);
}

TEST(WriteFileAtomically, FailingWriterLeavesThePreviousFileAndNoTemporary) {
  TempDir dir;
  const auto file = dir.write("result.json", "previous");
  try {
    writeFileAtomically(file, [](std::ostream& out) {
      out << "partial";
      throw std::runtime_error("simulated failure");
    });
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("result.json: writing failed: simulated failure"));
  }
  EXPECT_EQ(readText(file), "previous");
  EXPECT_EQ(dir.entries(), 1u);
}

// `symskel detect --out R --labels L`: when L fails after R was replaced, R comes back as it was.
TEST(PreviousFile, PutsTheFileBackOrRemovesWhatWasWritten) {
  TempDir dir;
  const auto file = dir.write("result.json", "previous");
  {
    PreviousFile previous(file);
    writeFileAtomically(file, [](std::ostream& out) { out << "new"; });
    EXPECT_EQ(readText(file), "new");
    previous.restore();
  }
  EXPECT_EQ(readText(file), "previous");
  EXPECT_EQ(dir.entries(), 1u);  // nothing kept behind
  {
    PreviousFile previous(file);
    writeFileAtomically(file, [](std::ostream& out) { out << "kept"; });
  }
  EXPECT_EQ(readText(file), "kept");  // no restore: the new file stays
  EXPECT_EQ(dir.entries(), 1u);
  const auto fresh = dir.path() / "fresh.json";
  {
    PreviousFile previous(fresh);
    writeFileAtomically(fresh, [](std::ostream& out) { out << "new"; });
    previous.restore();
  }
  EXPECT_FALSE(std::filesystem::exists(fresh));
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(WriteFileAtomically, ReplacesAndReportsMissingFolder) {
  TempDir dir;
  const auto file = dir.write("a.txt", "old");
  writeFileAtomically(file, [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(readText(file), "new");
  EXPECT_EQ(dir.entries(), 1u);
  EXPECT_THROW(writeFileAtomically(dir / "missing" / "a.txt", [](std::ostream&) {}), OutputError);
  EXPECT_THROW(writeFileAtomically(dir.path(), [](std::ostream&) {}), OutputError);
}

TEST(LabelColor, DistinctCyclingAndGreyForNone) {
  EXPECT_EQ(labelColor(-1), (std::array<std::uint8_t, 3>{160, 160, 160}));
  std::set<std::array<std::uint8_t, 3>> seen;
  int period = 0;
  while (seen.insert(labelColor(period)).second) ++period;
  EXPECT_GE(period, 16);
  EXPECT_EQ(seen.count(labelColor(-1)), 0u);
  EXPECT_EQ(labelColor(period), labelColor(0));
}

}  // namespace
}  // namespace symskel::io
