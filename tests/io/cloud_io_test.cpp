#include "symskel/io/cloud_io.h"

#include "io_test_support.h"
#include "symskel/core/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <limits>

namespace symskel::io {
namespace {

using testing::appendBytes;
using ::testing::HasSubstr;
using testing::inputErrorOf;
using testing::sharedData;
using testing::TempDir;

// A unit square in z = 0 as two triangles.
constexpr std::string_view kSquarePly =
    "ply\nformat ascii 1.0\ncomment a square\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
    "property uchar green\nproperty uchar blue\nproperty float quality\nelement face 2\n"
    "property list uchar int vertex_indices\nend_header\n"
    "0 0 0 0 0 1 255 0 0 0.5\n1 0 0 0 0 1 0 255 0 0.5\n1 1 0 0 0 1 0 0 255 0.5\n0 1 0 0 0 1 10 20 30 0.5\n"
    "3 0 1 2\n3 0 2 3\n";

std::string binaryPly(bool bigEndian) {
  std::string bytes = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                      " 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
                      "property list uchar int extra\nproperty float red\nproperty float green\nproperty float blue\n"
                      "element material 1\nproperty list int float values\nend_header\n";
  for (int i = 0; i < 2; ++i) {
    for (double c : {1.0 + i, 2.0, 3.0}) appendBytes(bytes, c, bigEndian);
    appendBytes<std::uint8_t>(bytes, 2);
    appendBytes<std::int32_t>(bytes, 7, bigEndian);
    appendBytes<std::int32_t>(bytes, 8, bigEndian);
    for (float c : {1.0f, 0.0f, 0.5f}) appendBytes(bytes, c, bigEndian);
  }
  appendBytes<std::int32_t>(bytes, 1, bigEndian);
  appendBytes<float>(bytes, 4.0f, bigEndian);
  return bytes;
}

TEST(ReadPointCloud, AsciiPlyKeepsNormalsAndColoursAndSkipsExtraProperties) {
  TempDir dir;
  const core::PointCloud cloud = readPointCloud(dir.write("square.ply", kSquarePly));
  ASSERT_EQ(cloud.size(), 4u);
  ASSERT_TRUE(cloud.hasNormals());
  ASSERT_TRUE(cloud.hasColors());
  EXPECT_EQ(cloud.points[2], core::Vec3(1, 1, 0));
  EXPECT_EQ(cloud.normals[3], core::Vec3(0, 0, 1));
  EXPECT_EQ(cloud.colors[3], (std::array<std::uint8_t, 3>{10, 20, 30}));
}

TEST(ReadPointCloud, BinaryPlyBothEndiansWithListsAndFloatColours) {
  TempDir dir;
  for (const bool bigEndian : {false, true}) {
    const core::PointCloud cloud = readPointCloud(dir.write("b.ply", binaryPly(bigEndian)));
    ASSERT_EQ(cloud.size(), 2u) << bigEndian;
    EXPECT_EQ(cloud.points[1], core::Vec3(2, 2, 3));
    EXPECT_EQ(cloud.colors[0], (std::array<std::uint8_t, 3>{255, 0, 128}));
    EXPECT_FALSE(cloud.hasNormals());
  }
}

// Fixed-size records (no list property) of every scalar type, in both byte orders: read as the ASCII file says.
TEST(ReadPointCloud, BinaryPlyOfFixedRecordsEveryTypeBothEndians) {
  TempDir dir;
  for (const bool bigEndian : {false, true}) {
    std::string bytes = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                        " 1.0\nelement vertex 3\nproperty char a\nproperty double x\nproperty float y\n"
                        "property short z\nproperty ushort b\nproperty int c\nproperty uint d\n"
                        "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    for (int i = 0; i < 3; ++i) {
      appendBytes<std::int8_t>(bytes, static_cast<std::int8_t>(-i));
      appendBytes<double>(bytes, 0.25 * i - 1, bigEndian);
      appendBytes<float>(bytes, 1.5f + static_cast<float>(i), bigEndian);
      appendBytes<std::int16_t>(bytes, static_cast<std::int16_t>(-300 * i), bigEndian);
      appendBytes<std::uint16_t>(bytes, 65535, bigEndian);
      appendBytes<std::int32_t>(bytes, -70000, bigEndian);
      appendBytes<std::uint32_t>(bytes, 4000000000u, bigEndian);
      for (const std::uint8_t c : {std::uint8_t(10 * i), std::uint8_t(200), std::uint8_t(255 - i)})
        appendBytes<std::uint8_t>(bytes, c);
    }
    const core::PointCloud cloud = readPointCloud(dir.write("f.ply", bytes));
    ASSERT_EQ(cloud.size(), 3u) << bigEndian;
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(cloud.points[i], core::Vec3(0.25 * i - 1, 1.5 + i, -300.0 * i)) << bigEndian << " point " << i;
      EXPECT_EQ(cloud.colors[i], (std::array<std::uint8_t, 3>{std::uint8_t(10 * i), 200, std::uint8_t(255 - i)}));
    }
  }
}

// Float coordinates and normals in the machine's byte order are read straight from the records (PlyDeferral),
// with other properties between them; a point that is not finite is refused at its record's byte.
TEST(ReadPointCloud, BinaryPlyOfFloatRecordsReadStraightFromTheBytes) {
  TempDir dir;
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty uchar tag\n"
      "property float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
      "element face 0\nproperty list uchar int vertex_indices\nend_header\n";
  std::string bytes = header;
  for (int i = 0; i < 3; ++i) {
    appendBytes<float>(bytes, 0.5f * static_cast<float>(i), false);
    appendBytes<std::uint8_t>(bytes, 7);
    for (const float c : {-1.0f, 2.0f + static_cast<float>(i), 0.0f, 0.0f, 1.0f}) appendBytes<float>(bytes, c, false);
  }
  const core::PointCloud cloud = readPointCloud(dir.write("floats.ply", bytes));
  ASSERT_EQ(cloud.size(), 3u);
  ASSERT_TRUE(cloud.hasNormals());
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(cloud.points[i], core::Vec3(0.5 * i, -1, 2 + i)) << i;
    EXPECT_EQ(cloud.normals[i], core::Vec3(0, 0, 1)) << i;
  }
  std::string bad = bytes;
  const std::size_t record = 25;  // bytes of a record: six floats and a uchar
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bad.data() + header.size() + 2 * record + 5, &nan, sizeof nan);  // vertex 2's y
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("nan.ply", bad)); }),
              HasSubstr("nan.ply: byte " + std::to_string(header.size() + 2 * record) +
                        ": vertex 2: expected finite coordinates"));
}

TEST(ReadPointCloud, MeshSampledAreaWeightedAndSeeded) {
  TempDir dir;
  const auto file = dir.write("square.ply", kSquarePly);
  const CloudReadOptions options{.meshMode = MeshMode::Sample, .meshSamples = 500, .seed = 7};
  const core::PointCloud cloud = readPointCloud(file, options);
  ASSERT_EQ(cloud.size(), 500u);
  ASSERT_TRUE(cloud.hasNormals());
  int below = 0;  // points under the diagonal y = x, in triangle (0, 1, 2): half the area
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const core::Vec3& p = cloud.points[i];
    EXPECT_NEAR(p.z(), 0, 1e-12);
    EXPECT_TRUE(p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1);
    EXPECT_NEAR(cloud.normals[i].z(), 1, 1e-9);
    below += p.y() < p.x() ? 1 : 0;
  }
  EXPECT_NEAR(below, 250, 50);
  EXPECT_EQ(readPointCloud(file, options).points, cloud.points);
  EXPECT_NE(readPointCloud(file, {.meshMode = MeshMode::Sample, .meshSamples = 500, .seed = 8}).points, cloud.points);
}

TEST(ReadPointCloud, XyzFamilyTakesUnitNormalsOnly) {
  TempDir dir;
  const core::PointCloud withNormals = readPointCloud(dir.write("a.xyz", "0 0 0 0 0 1\n1 2 3 1 0 0\n"));
  EXPECT_TRUE(withNormals.hasNormals());
  EXPECT_EQ(withNormals.normals[1], core::Vec3(1, 0, 0));
  // Columns 4-6 that are colours, not unit vectors.
  const core::PointCloud colours = readPointCloud(dir.write("b.txt", "0 0 0 255 0 10\n1 2 3 4 5 6\n"));
  EXPECT_EQ(colours.size(), 2u);
  EXPECT_FALSE(colours.hasNormals());
  const core::PointCloud csv = readPointCloud(dir.write("c.csv", "x,y,z,intensity\n1,2,3,9\n4,5,6,9\n"));
  ASSERT_EQ(csv.size(), 2u);
  EXPECT_EQ(csv.points[1], core::Vec3(4, 5, 6));
  const core::PointCloud pts = readPointCloud(dir.write("d.pts", "2\n1 2 3 10 200 30 40\n4 5 6 1 2 3 4\n"));
  EXPECT_EQ(pts.size(), 2u);
}

TEST(ReadPointCloud, PcdAsciiAndBinary) {
  TempDir dir;
  const std::string header =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z normal_x normal_y normal_z rgb fpfh\nSIZE 4 4 4 4 4 4 4 4\n"
      "TYPE F F F F F F U F\nCOUNT 1 1 1 1 1 1 1 3\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n";
  const core::PointCloud ascii =
      readPointCloud(dir.write("a.pcd", header + "DATA ascii\n1 2 3 0 0 1 16711680 9 9 9\n4 5 6 0 1 0 65280 9 9 9\n"));
  ASSERT_EQ(ascii.size(), 2u);
  EXPECT_EQ(ascii.points[1], core::Vec3(4, 5, 6));
  EXPECT_EQ(ascii.normals[1], core::Vec3(0, 1, 0));
  EXPECT_EQ(ascii.colors[0], (std::array<std::uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(ascii.colors[1], (std::array<std::uint8_t, 3>{0, 255, 0}));

  std::string binary = header + "DATA binary\n";
  for (int i = 0; i < 2; ++i) {
    for (float c : {1.0f + i, 2.0f, 3.0f, 0.0f, 0.0f, 1.0f}) appendBytes(binary, c);
    appendBytes<std::uint32_t>(binary, 0x0000ff);
    for (int k = 0; k < 3; ++k) appendBytes(binary, 9.0f);
  }
  const core::PointCloud bin = readPointCloud(dir.write("b.pcd", binary));
  ASSERT_EQ(bin.size(), 2u);
  EXPECT_EQ(bin.points[1], core::Vec3(2, 2, 3));
  EXPECT_EQ(bin.colors[1], (std::array<std::uint8_t, 3>{0, 0, 255}));

  // A packed colour no 32-bit integer holds (found by fuzzing: its conversion was undefined) is refused at its line.
  const std::string tooLarge = inputErrorOf([&] {
    (void)readPointCloud(
        dir.write("e.pcd", header + "DATA ascii\n1 2 3 0 0 1 16711711680 9 9 9\n4 5 6 0 1 0 65280 9 9 9\n"));
  });
  EXPECT_THAT(tooLarge, HasSubstr("e.pcd:12:"));
  EXPECT_THAT(tooLarge, HasSubstr("expected a packed colour for field 'rgb'"));
  EXPECT_THAT(tooLarge, HasSubstr("16711711680"));
  const std::string floatHuge = inputErrorOf([&] {
    (void)readPointCloud(dir.write(
        "f.pcd", "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nPOINTS 1\nDATA ascii\n1 2 3 1e300\n"));
  });
  EXPECT_THAT(floatHuge, HasSubstr("f.pcd:7: expected a packed colour"));
  const core::PointCloud negative = readPointCloud(dir.write(
      "g.pcd", "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F I\nCOUNT 1 1 1 1\nPOINTS 1\nDATA ascii\n1 2 3 -1\n"));
  EXPECT_EQ(negative.colors[0], (std::array<std::uint8_t, 3>{255, 255, 255}));

  const std::string message =
      inputErrorOf([&] { (void)readPointCloud(dir.write("c.pcd", header + "DATA binary_compressed\n")); });
  EXPECT_THAT(message, HasSubstr("c.pcd:11:"));
  EXPECT_THAT(message, HasSubstr("not supported"));
}

TEST(ReadPointCloud, OffVariantsAndMeshes) {
  TempDir dir;
  const core::PointCloud coff = readPointCloud(dir.write("a.off",
                                                         "COFF\n# comment\n3 1 0\n0 0 0 255 0 0 255\n"
                                                         "1 0 0 0 255 0 255\n0 1 0 0 0 1.0 1.0\n3 0 1 2\n"));
  ASSERT_EQ(coff.size(), 3u);
  EXPECT_EQ(coff.colors[2], (std::array<std::uint8_t, 3>{0, 0, 255}));
  const core::PointCloud sampled = readPointCloud(dir.write("b.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                                                  {.meshMode = MeshMode::Sample, .meshSamples = 10, .seed = 1});
  EXPECT_EQ(sampled.size(), 10u);
}

TEST(ReadPointCloud, ObjVerticesWithNormals) {
  TempDir dir;
  const core::PointCloud cloud =
      readPointCloud(dir.write("a.obj", "# cloud\nv 0 0 0\nvn 0 0 1\nv 1 0 0\nvn 0 1 0\nvt 0 0\ng x\n"));
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.normals[1], core::Vec3(0, 1, 0));
  const core::PointCloud mesh = readPointCloud(dir.write("b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1 2/2/2 -1\n"),
                                               {.meshMode = MeshMode::Sample, .meshSamples = 5, .seed = 1});
  EXPECT_EQ(mesh.size(), 5u);
}

// Issue 25 item 8: editors on Windows start text files with a UTF-8 byte-order mark; it used to swallow the first
// point (XYZ, OBJ) or fail the header (PLY).
TEST(ReadPointCloud, Utf8ByteOrderMarkIsSkippedInEveryTextFormat) {
  TempDir dir;
  const std::string bom = "\xEF\xBB\xBF";
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"a.xyz", "1 2 3\n4 5 6\n"},
           {"a.obj", "v 1 2 3\nv 4 5 6\n"},
           {"a.ply",
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n1 2 3\n4 5 6\n"}}) {
    const core::PointCloud cloud = readPointCloud(dir.write(name, bom + text));
    ASSERT_EQ(cloud.size(), 2u) << name;
    EXPECT_EQ(cloud.points[0], core::Vec3(1, 2, 3)) << name;
  }
}

TEST(ReadPointCloud, StlAsciiAndBinaryMergeCorners) {
  TempDir dir;
  const std::string ascii =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  EXPECT_EQ(readPointCloud(dir.write("a.stl", ascii)).size(), 4u);
  std::string binary(80, 's');  // a binary header may start with "solid" too
  binary.replace(0, 5, "solid");
  appendBytes<std::uint32_t>(binary, 2);
  const float corners[2][3][3] = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
  for (const auto& triangle : corners) {
    for (int k = 0; k < 3; ++k) appendBytes(binary, 0.0f);
    for (const auto& corner : triangle) {
      for (float c : corner) appendBytes(binary, c);
    }
    appendBytes<std::uint16_t>(binary, 0);
  }
  const auto file = dir.write("b.stl", binary);
  EXPECT_EQ(readPointCloud(file).size(), 4u);
  EXPECT_EQ(readPointCloud(file, {.meshMode = MeshMode::Sample, .meshSamples = 20, .seed = 3}).size(), 20u);
}

// ---- the shared real shapes --------------------------------------------------------------------------------

TEST(ReadPointCloud, RealCamelNoffSk) {
  SKIP_WITHOUT_SHARED_DATA();
  const core::PointCloud cloud = readPointCloud(sharedData("paper_models/camel3n.off"));
  EXPECT_EQ(cloud.size(), 17036u);
  ASSERT_TRUE(cloud.hasNormals());
  EXPECT_NEAR(cloud.normals[0].norm(), 1.0, 1e-3);
  EXPECT_NEAR(cloud.points[0].x(), -0.224943, 1e-12);
}

TEST(ReadPointCloud, RealWomanNoff) {
  SKIP_WITHOUT_SHARED_DATA();
  const core::PointCloud cloud = readPointCloud(sharedData("paper_models/woman_11690.off"));
  EXPECT_EQ(cloud.size(), 11690u);
  EXPECT_TRUE(cloud.hasNormals());
}

TEST(ReadPointCloud, RealToscaCatVertices) {
  SKIP_WITHOUT_SHARED_DATA();
  EXPECT_EQ(readPointCloud(sharedData("tosca_sym/cat0.off")).size(), 5000u);
}

TEST(ReadPointCloud, RealArmadilloObj) {
  SKIP_WITHOUT_SHARED_DATA();
  const core::PointCloud vertices = readPointCloud(sharedData("meshes/armadillo.obj"));
  EXPECT_EQ(vertices.size(), 43243u);
  EXPECT_EQ(
      readPointCloud(sharedData("meshes/armadillo.obj"), {.meshMode = MeshMode::Sample, .meshSamples = 3000}).size(),
      3000u);
}

TEST(ReadPointCloud, RealDinopetXyzWithCountLine) {
  SKIP_WITHOUT_SHARED_DATA();
  const core::PointCloud cloud = readPointCloud(sharedData("paper_models/Dinopet_gaussian_0.001000.xyz"));
  EXPECT_EQ(cloud.size(), 3916u);
  EXPECT_TRUE(cloud.hasNormals());
}

// ---- one test per class of bad input -----------------------------------------------------------------------

TEST(ReadPointCloudRejects, MissingFile) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir / "absent.ply"); }), HasSubstr("absent.ply: no such file"));
}

TEST(ReadPointCloudRejects, EmptyFile) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("empty.xyz", "")); }),
              HasSubstr("empty.xyz: the file is empty"));
}

TEST(ReadPointCloudRejects, UnknownExtensionListsSupported) {
  TempDir dir;
  const std::string message = inputErrorOf([&] { (void)readPointCloud(dir.write("cloud.las", "1 2 3\n")); });
  EXPECT_THAT(message, HasSubstr("cloud.las"));
  EXPECT_THAT(message, HasSubstr(".ply, .xyz"));
}

TEST(ReadPointCloudRejects, TruncatedAsciiFile) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] {
                (void)readPointCloud(dir.write("t.off", "OFF\n3 0 0\n0.000000 0.000000 0.000000\n1.000000 0 0\n"));
              }),
              HasSubstr("t.off:4: the file ends after 2 of 3 vertices"));
}

TEST(ReadPointCloudRejects, TruncatedBinaryPly) {
  TempDir dir;
  std::string bytes = binaryPly(false);
  bytes.resize(bytes.size() - 18);  // inside the second vertex (the sizes still pass the count check)
  const std::string message = inputErrorOf([&] { (void)readPointCloud(dir.write("t.ply", bytes)); });
  EXPECT_THAT(message, HasSubstr("t.ply: byte "));
  EXPECT_THAT(message, HasSubstr("ends inside"));
}

TEST(ReadPointCloudRejects, LyingPlyHeaderFailsFastWithoutAllocating) {
  TempDir dir;
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  const auto start = std::chrono::steady_clock::now();
  const std::string message = inputErrorOf([&] { (void)readPointCloud(dir.write("lie.ply", header + "0123")); });
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_THAT(message, HasSubstr("lie.ply: byte "));
  EXPECT_THAT(message, HasSubstr("1000000000"));
  std::string ascii = header;
  ascii.replace(ascii.find("binary_little_endian"), 20, "ascii");
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("lie2.ply", ascii + "1 2 3\n")); }),
              HasSubstr("lie2.ply:7: the header declares 1000000000"));
}

TEST(ReadPointCloudRejects, LyingOffHeader) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("lie.off", "OFF\n999999999 0 0\n0 0 0\n")); }),
              HasSubstr("lie.off:2: the header declares 999999999 vertices"));
}

TEST(ReadPointCloudRejects, NonFiniteCoordinate) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("n.xyz", "0 0 0\n1 nan 0\n")); }),
              HasSubstr("n.xyz:2: expected a finite number for the point y, found 'nan'"));
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  appendBytes(bytes, 0.0f);
  appendBytes(bytes, std::numeric_limits<float>::infinity());
  appendBytes(bytes, 0.0f);
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("n.ply", bytes)); }),
              HasSubstr("n.ply: byte 115: vertex 0: expected finite coordinates"));
}

TEST(ReadPointCloudRejects, NonNumericText) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("w.xyz", "1 2 3\n4 five 6\n")); }),
              HasSubstr("w.xyz:2: expected a number for the point y, found 'five'"));
}

TEST(ReadPointCloudRejects, HeaderTextAfterTheFirstLine) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("h.csv", "1,2,3\nx,y,z\n")); }),
              HasSubstr("h.csv:2: expected a number"));
}

TEST(ReadPointCloudRejects, CountLineThatLies) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf(
                  [&] { (void)readPointCloud(dir.write("c.pts", "3\n1.0000 2.0000 3.0000\n4.0000 5.0000 6.0000\n")); }),
              HasSubstr("c.pts:1: the count line declares 3 points, but the file has 2"));
}

TEST(ReadPointCloudRejects, ZeroPoints) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("z.off", "OFF\n0 0 0\n")); }),
              HasSubstr("z.off: the file has no points"));
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("z.csv", "x,y,z\n")); }),
              HasSubstr("z.csv: the file has no points"));
}

TEST(ReadPointCloudRejects, FaceIndexOutOfRange) {
  TempDir dir;
  EXPECT_THAT(
      inputErrorOf([&] { (void)readPointCloud(dir.write("f.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")); }),
      HasSubstr("f.off:6: expected vertex indices in 0 ... 2, found 3"));
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("f.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n")); }),
              HasSubstr("f.obj:3: vertex index 3 is out of range"));
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("g.obj", "v 0 0 0\nv 1 0 0\nf 0 1 2\n")); }),
              HasSubstr("g.obj:3: expected a vertex index, found 0 (OBJ indices are 1-based)"));
}

TEST(ReadPointCloudRejects, MalformedHeader) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] {
                (void)readPointCloud(dir.write("m.ply",
                                               "ply\nformat ascii 1.0\nelement vertex 1\n"
                                               "property float x\n"));
              }),
              HasSubstr("m.ply:4: the header has no 'end_header' line"));
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("m.off", "MOFF\n0 0 0\n")); }),
              HasSubstr("m.off:1: expected an OFF header"));
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(dir.write("m.pcd", "FIELDS x y\nDATA ascii\n1 2\n")); }),
              HasSubstr("m.pcd:2: expected FIELDS x y z"));
}

TEST(ReadPointCloudRejects, ZeroAreaMeshWhenSampling) {
  TempDir dir;
  const auto file = dir.write("flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  EXPECT_EQ(readPointCloud(file).size(), 3u);
  EXPECT_THAT(inputErrorOf([&] { (void)readPointCloud(file, {.meshMode = MeshMode::Sample}); }),
              HasSubstr("flat.off: the faces have zero total area"));
}

// A text cloud is refused at its first NUL byte wherever it lies (an OBJ followed by zeros, as a damaged or sparse
// file is), not read on to its end; before, only the first 4 kB were checked and the rest was read and accepted.
TEST(ReadPointCloud, ANulByteAfterTheFirstChunkIsRefusedWhereItIs) {
  TempDir dir;
  std::string obj;
  for (int i = 0; i < 40000; ++i) obj += "v " + std::to_string(i) + " 1 2\n";  // far past the first 4 kB
  const std::size_t at = obj.size();
  obj += std::string(1000, '\0');
  const std::string message = inputErrorOf([&] { (void)readPointCloud(dir.write("zeros.obj", obj)); });
  EXPECT_THAT(message, HasSubstr("zeros.obj: byte " + std::to_string(at) + ": a NUL byte"));
}

// Line ends of every kind: LF, CR LF and the classic Mac OS's lone CR (an OBJ of lone CRs read as one point before).
TEST(ReadPointCloud, LinesEndWithLfCrLfOrALoneCr) {
  TempDir dir;
  for (const std::string end : {"\n", "\r\n", "\r"}) {
    const std::string text =
        "# a comment" + end + "v 0 0 0" + end + "v 1 0 0" + end + "v 0 1 0" + end + "v 0 0 1" + end;
    const core::PointCloud cloud = readPointCloud(dir.write("ends.obj", text));
    ASSERT_EQ(cloud.size(), 4u) << "line end of " << end.size() << " bytes";
    EXPECT_EQ(cloud.points[3], core::Vec3(0, 0, 1));
    const core::PointCloud table = readPointCloud(dir.write("ends.xyz", "0 0 0" + end + "1 2 3" + end + "4 5 6"));
    ASSERT_EQ(table.size(), 3u);
    EXPECT_EQ(table.points[2], core::Vec3(4, 5, 6));
  }
}

}  // namespace
}  // namespace symskel::io
