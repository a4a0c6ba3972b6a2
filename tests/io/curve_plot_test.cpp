// io::writeCurvePng / writeCurveSvg / writeCurveCsv (io/src/curve_plot.cpp): a valid, decodable PNG of the
// documented size, a well-formed SVG, the CSV rows, and refusals.
#include "io_test_support.h"

#include "symskel/core/error.h"
#include "symskel/io/curve_plot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace symskel::io {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing::TempDir;

std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::uint32_t bigEndian(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t k = 0; k < 4; ++k) value = value << 8 | static_cast<unsigned char>(bytes[at + k]);
  return value;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

CurvePlot samplePlot() {
  CurvePlot plot;
  plot.title = "cat & dog";
  plot.xName = "epsilon";
  plot.xLabel = "ε / diagonal";
  plot.yLabel = "rate";
  for (int k = 0; k <= 100; ++k) plot.x.push_back(0.0025 * k);
  CurveSeries a{"rate_diagonal", "ε / diagonal", {}, {31, 119, 180}};
  CurveSeries b{"rate_sqrt_area", "ε / √area", {}, {255, 127, 14}};
  for (const double x : plot.x) {
    a.y.push_back(std::min(1.0, 8 * x));
    b.y.push_back(std::min(1.0, 4 * x));
  }
  plot.series = {a, b};
  plot.markerX = 0.05;
  plot.markerLabel = "5%";
  return plot;
}

struct Png {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  int bitDepth = 0;
  int colorType = 0;
  std::string pixels;  ///< filtered scanlines, inflated
};

/// Walks the chunks, checking every CRC, and inflates the image data.
Png decode(const std::string& bytes) {
  Png png;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string compressed;
  std::size_t at = 8;
  bool ended = false;
  while (at + 12 <= bytes.size() && !ended) {
    const std::uint32_t length = bigEndian(bytes, at);
    const std::string type = bytes.substr(at + 4, 4);
    const std::string data = bytes.substr(at + 8, length);
    const auto crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + at + 4), static_cast<uInt>(length + 4)));
    EXPECT_EQ(bigEndian(bytes, at + 8 + length), crc) << type;
    if (type == "IHDR") {
      EXPECT_EQ(length, 13U);
      png.width = bigEndian(data, 0);
      png.height = bigEndian(data, 4);
      png.bitDepth = static_cast<unsigned char>(data[8]);
      png.colorType = static_cast<unsigned char>(data[9]);
    } else if (type == "IDAT") {
      compressed += data;
    } else if (type == "IEND") {
      ended = true;
    }
    at += 12 + length;
  }
  EXPECT_TRUE(ended);
  EXPECT_EQ(at, bytes.size());
  uLongf size = static_cast<uLongf>(png.height) * (png.width * 3 + 1);
  png.pixels.assign(size, '\0');
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(png.pixels.data()), &size,
                       reinterpret_cast<const Bytef*>(compressed.data()), static_cast<uLong>(compressed.size())),
            Z_OK);
  EXPECT_EQ(size, png.pixels.size());
  return png;
}

TEST(CurvePlot, PngIsValidDecodableAndDrawsTheCurves) {
  TempDir dir;
  writeCurvePng(dir / "curve.png", samplePlot());
  const Png png = decode(readBytes(dir / "curve.png"));
  EXPECT_EQ(png.width, 800U);
  EXPECT_EQ(png.height, 560U);
  EXPECT_EQ(png.bitDepth, 8);
  EXPECT_EQ(png.colorType, 2);  // RGB
  std::size_t blue = 0;
  std::size_t orange = 0;
  std::size_t marker = 0;
  const std::size_t row = png.width * 3 + 1;
  for (std::size_t y = 0; y < png.height; ++y) {
    EXPECT_EQ(png.pixels[y * row], '\0');  // filter type 0
    for (std::size_t x = 0; x < png.width; ++x) {
      const auto* p = reinterpret_cast<const unsigned char*>(png.pixels.data() + y * row + 1 + x * 3);
      blue += p[0] == 31 && p[1] == 119 && p[2] == 180;
      orange += p[0] == 255 && p[1] == 127 && p[2] == 14;
      marker += p[0] == 190 && p[1] == 30 && p[2] == 45;
    }
  }
  EXPECT_GT(blue, 500U);  // each curve is some 700 px long and 2.5 px wide
  EXPECT_GT(orange, 500U);
  EXPECT_GT(marker, 100U);       // the dashed 5% line
  EXPECT_EQ(dir.entries(), 1U);  // no temporary file left
}

TEST(CurvePlot, SvgIsWellFormedAndEscapesText) {
  TempDir dir;
  writeCurveSvg(dir / "curve.svg", samplePlot());
  const std::string svg = readBytes(dir / "curve.svg");
  EXPECT_THAT(svg, StartsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "));
  EXPECT_THAT(svg, HasSubstr("</svg>\n"));
  EXPECT_EQ(count(svg, "<polyline"), 2U);
  EXPECT_EQ(count(svg, "<text"), count(svg, "</text>"));
  EXPECT_EQ(count(svg, "<g"), count(svg, "</g>"));
  EXPECT_EQ(count(svg, "<"), count(svg, ">"));
  EXPECT_THAT(svg, HasSubstr(">cat &amp; dog</text>"));
  EXPECT_THAT(svg, HasSubstr("stroke-dasharray"));
  EXPECT_THAT(svg, HasSubstr(">0.05</text>"));
}

TEST(CurvePlot, CsvHasAHeaderAndOneRowPerX) {
  TempDir dir;
  writeCurveCsv(dir / "curve.csv", samplePlot());
  std::istringstream csv(readBytes(dir / "curve.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "epsilon,rate_diagonal,rate_sqrt_area");
  std::getline(csv, line);
  EXPECT_EQ(line, "0,0,0");
  std::getline(csv, line);
  EXPECT_EQ(line, "0.0025,0.02,0.01");
  std::size_t rows = 2;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 101U);
}

TEST(CurvePlot, RefusesUnusablePlotsAndInputs) {
  TempDir dir;
  CurvePlot plot = samplePlot();
  plot.series[1].y.pop_back();
  EXPECT_THROW(writeCurvePng(dir / "a.png", plot), InputError);
  plot.x = {0.0};
  EXPECT_THROW(writeCurveSvg(dir / "a.svg", plot), InputError);
  const auto input = dir.write("input.png", "keep");
  EXPECT_THROW(writeCurvePng(input, samplePlot(), {input}), OutputError);
  EXPECT_EQ(readBytes(input), "keep");
}

}  // namespace
}  // namespace symskel::io
