// io::readSymmetryTruth (io/src/symmetry_truth.cpp): the TOSCA .vts pair and the plain partner list, and the
// one-line errors for malformed files.
#include "io_test_support.h"

#include "symskel/io/symmetry_truth.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace symskel::io {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::inputErrorOf;
using ::testing::IsEmpty;
using testing::TempDir;

TEST(SymmetryTruth, VertexListPairIsOneBasedSymmetricAndFindsItsPartnerFile) {
  TempDir dir;
  const auto vts = dir.write("shape.vts", "1\n2\n3\n1\n");
  dir.write("shape.sym.vts", "4\n2\n5\n3\n");
  const SymmetryTruth truth = readSymmetryTruth(vts, 6);
  ASSERT_EQ(truth.partners.size(), 6U);
  EXPECT_THAT(truth.partners[0], ElementsAre(3, 2));  // 1↔4 and 1↔3: both are true partners
  EXPECT_THAT(truth.partners[1], ElementsAre(1));     // 2↔2: on the symmetry plane
  EXPECT_THAT(truth.partners[2], ElementsAre(4, 0));
  EXPECT_THAT(truth.partners[3], ElementsAre(0));
  EXPECT_THAT(truth.partners[4], ElementsAre(2));
  EXPECT_THAT(truth.partners[5], IsEmpty());
  EXPECT_EQ(truth.pairCount, 4U);
  EXPECT_EQ(truth.files.size(), 2U);

  // Given the .sym.vts, the .vts is found; an explicit partner list overrides the name.
  EXPECT_EQ(readSymmetryTruth(dir / "shape.sym.vts", 6).partners, truth.partners);
  const auto other = dir.write("other.txt", "4\n2\n5\n3\n");
  EXPECT_EQ(readSymmetryTruth(vts, 6, other).partners, truth.partners);
}

TEST(SymmetryTruth, PartnerIndexListIsZeroBasedWithMinusOneForNone) {
  TempDir dir;
  const SymmetryTruth truth = readSymmetryTruth(dir.write("map.txt", "# partner per point\n2\n-1\n0\n"), 3);
  EXPECT_THAT(truth.partners[0], ElementsAre(2));
  EXPECT_THAT(truth.partners[1], IsEmpty());
  EXPECT_THAT(truth.partners[2], ElementsAre(0));
  EXPECT_EQ(truth.pairCount, 2U);
}

TEST(SymmetryTruthRejects, MalformedFilesWithFileAndLine) {
  TempDir dir;
  dir.write("a.sym.vts", "1\n2\n");
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("a.vts", "1\n7\n"), 6); }),
              HasSubstr("a.vts:2: vertex id 7 is out of range: expected 1 to 6"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("a.vts", "0\n1\n"), 6); }),
              HasSubstr("a.vts:1: vertex id 0 is out of range"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("a.vts", "1\n2.5\n"), 6); }),
              HasSubstr("a.vts:2: expected an integer"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("a.vts", "1 2\n"), 6); }),
              HasSubstr("a.vts:1: expected one 1-based vertex id per line, found 2 values"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("a.vts", "1\n2\n3\n"), 6); }),
              HasSubstr("a.sym.vts: has 2 vertex ids but"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("b.vts", "1\n"), 6); }),
              HasSubstr("b.vts: its partner list " + (dir / "b.sym.vts").string() + " does not exist"));

  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("m.txt", "1\n0\n"), 3); }),
              HasSubstr("m.txt: has 2 partner lines for 3 points"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("m.txt", "1\n0\n2\n2\n"), 3); }),
              HasSubstr("m.txt:4: more lines than the cloud's 3 points"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("m.txt", "1\n3\n-1\n"), 3); }),
              HasSubstr("m.txt:2: partner index 3 is out of range: expected -1 (none) or 0 to 2"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir.write("m.txt", "1\nx\n-1\n"), 3); }),
              HasSubstr("m.txt:2: expected an integer"));
  EXPECT_THAT(inputErrorOf([&] { (void)readSymmetryTruth(dir / "missing.txt", 3); }), HasSubstr("missing.txt"));
}

TEST(PartLabels, OneLabelPerLineWithMinusOneForNoneAndRoundTrip) {
  TempDir dir;
  EXPECT_THAT(readPartLabels(dir.write("p.txt", "# parts\n0\n3\n-1\n"), 3), ElementsAre(0, 3, -1));
  const std::vector<int> labels = {2, 0, -1, 1};
  EXPECT_EQ(parsePartLabels(formatPartLabels(labels), "written", labels.size()), labels);
}

TEST(PartLabelsRejects, MalformedFilesWithFileAndLine) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readPartLabels(dir.write("p.txt", "0\n1\n"), 3); }),
              HasSubstr("p.txt: has 2 part lines for 3 points"));
  EXPECT_THAT(inputErrorOf([&] { (void)readPartLabels(dir.write("p.txt", "0\n1\n2\n3\n"), 3); }),
              HasSubstr("p.txt:4: more lines than the cloud's 3 points"));
  EXPECT_THAT(inputErrorOf([&] { (void)readPartLabels(dir.write("p.txt", "0\n-2\n1\n"), 3); }),
              HasSubstr("p.txt:2: part label -2 is out of range: expected -1 (none) or 0 to 999999"));
  EXPECT_THAT(inputErrorOf([&] { (void)readPartLabels(dir.write("p.txt", "0\narm\n1\n"), 3); }),
              HasSubstr("p.txt:2: expected an integer"));
  EXPECT_THAT(inputErrorOf([&] { (void)readPartLabels(dir.write("p.txt", ""), 3); }),
              HasSubstr("p.txt: the file is empty"));
}

}  // namespace
}  // namespace symskel::io
