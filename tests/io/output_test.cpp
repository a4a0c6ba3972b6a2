#include "symskel/io/output.h"

#include "io_test_support.h"
#include "symskel/core/error.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/parsing.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <new>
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

// Issue 25: the rename of the temporary file replaced whatever `path` was (a FIFO, a device, a symlink) by a regular
// file, and an existing file's mode became the umask's default.
TEST(WriteFileAtomically, RefusesFifosAndSocketsAndLeavesThemInPlace) {
  TempDir dir;
  const auto fifo = dir / "out.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    writeFileAtomically(fifo, [](std::ostream& out) { out << "x"; });
    ADD_FAILURE() << "no OutputError for a FIFO";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is a FIFO (named pipe), expected a regular file"));
  }
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_EQ(dir.entries(), 1u);  // no temporary left
  // A link to the FIFO is refused the same way; the link stays.
  std::filesystem::create_symlink(fifo, dir / "link.json");
  EXPECT_THROW(writeFileAtomically(dir / "link.json", [](std::ostream& out) { out << "x"; }), OutputError);
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.json"));
  EXPECT_EQ(outputTarget(dir / "link.json").problem,
            "is a FIFO (named pipe), expected a regular file (SymSkel replaces only regular files)");
  EXPECT_FALSE(outputTarget("/dev/zero").problem.empty());  // a character device other than the null device
}

TEST(WriteFileAtomically, WritesThroughTheNullDeviceWithoutReplacingIt) {
  const OutputTarget target = outputTarget("/dev/null");
  EXPECT_TRUE(target.nullDevice);
  EXPECT_TRUE(target.problem.empty());
  writeFileAtomically("/dev/null", [](std::ostream& out) { out << "discarded"; });
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  EXPECT_THROW(writeFileAtomically("/dev/null", [](std::ostream&) { throw std::bad_alloc(); }), OutputError);
}

TEST(WriteFileAtomically, FollowsASymlinkAndReplacesItsTarget) {
  TempDir dir;
  std::filesystem::create_directory(dir / "real");
  const auto file = dir.write("real/result.json", "old");
  std::filesystem::create_symlink("real/result.json", dir / "link.json");  // relative, as `ln -s` makes them
  writeFileAtomically(dir / "link.json", [](std::ostream& out) { out << "new"; });
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.json"));
  EXPECT_EQ(readText(file), "new");
  EXPECT_EQ(dir.entries(), 2u);  // real/, link.json: no temporary beside the link
  // A dangling link is refused: no file is created where it points (a planted link could point anywhere).
  std::filesystem::create_symlink("real/fresh.json", dir / "dangling.json");
  try {
    writeFileAtomically(dir / "dangling.json", [](std::ostream& out) { out << "fresh"; });
    ADD_FAILURE() << "no OutputError for a dangling symlink";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("which does not exist"));
  }
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "dangling.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "real" / "fresh.json"));
  // PreviousFile keeps and puts back the target, not the link.
  {
    PreviousFile previous(dir / "link.json");
    writeFileAtomically(dir / "link.json", [](std::ostream& out) { out << "newer"; });
    previous.restore();
  }
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.json"));
  EXPECT_EQ(readText(file), "new");
  // A loop is named as one.
  std::filesystem::create_symlink("loop.json", dir / "loop.json");
  try {
    writeFileAtomically(dir / "loop.json", [](std::ostream& out) { out << "x"; });
    ADD_FAILURE() << "no OutputError for a symlink loop";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("too many levels of symbolic links"));
  }
}

TEST(WriteFileAtomically, KeepsTheExistingPermissionBits) {
  TempDir dir;
  const auto file = dir.write("private.json", "old");
  std::filesystem::permissions(file, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  writeFileAtomically(file, [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(readText(file), "new");
  EXPECT_EQ(std::filesystem::status(file).permissions() & std::filesystem::perms::mask,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
}

TEST(WriteFileAtomically, OutOfMemoryIsNotAWritingFailure) {
  TempDir dir;
  try {
    writeFileAtomically(dir / "r.json", [](std::ostream&) { throw std::bad_alloc(); });
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("out of memory while writing"));
  }
  EXPECT_EQ(dir.entries(), 0u);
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
