#include "symskel/io/curve_plot.h"

#include "symskel/core/error.h"
#include "symskel/io/output.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string_view>

namespace symskel::io {
namespace {

using Color = std::array<std::uint8_t, 3>;

constexpr int kWidth = 800;
constexpr int kHeight = 560;
constexpr Color kBlack{0, 0, 0};
constexpr Color kGrid{222, 222, 222};
constexpr Color kText{40, 40, 40};
constexpr Color kMarker{190, 30, 45};

void validate(const std::filesystem::path& path, const CurvePlot& plot) {
  const std::string file = path.string();
  if (plot.x.size() < 2 || !(plot.x.back() > plot.x.front())) {
    throw InputError(file + ": cannot plot a curve with fewer than two distinct x values");
  }
  for (const CurveSeries& series : plot.series) {
    if (series.y.size() != plot.x.size()) {
      throw InputError(file + ": series '" + series.name + "' has " + std::to_string(series.y.size()) + " values for " +
                       std::to_string(plot.x.size()) + " x values");
    }
  }
}

// ---- layout shared by the PNG and the SVG ---------------------------------------------------------------

/// Ticks at multiples of 1, 2 or 5 × 10^k, at most about eight over [low, high].
std::vector<double> ticks(double low, double high) {
  const double raw = (high - low) / 8;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double step = (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * magnitude;
  std::vector<double> values;
  for (double k = std::ceil(low / step - 1e-9); k * step <= high + step * 1e-9; k += 1) values.push_back(k * step);
  return values;
}

/// A tick value with as few decimals as it needs ("0", "0.05", "0.1").
std::string tickLabel(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", std::abs(value) < 1e-12 ? 0.0 : value);
  std::string text = buffer;
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text;
}

struct Layout {
  double left = 90, right = kWidth - 30, top = 56, bottom = kHeight - 84;
  double xMin = 0, xMax = 1;
  std::vector<double> xTicks, yTicks;
  explicit Layout(const CurvePlot& plot)
      : xMin(plot.x.front()), xMax(plot.x.back()), xTicks(ticks(xMin, xMax)), yTicks(ticks(0, 1)) {}
  [[nodiscard]] double px(double x) const { return left + (x - xMin) / (xMax - xMin) * (right - left); }
  [[nodiscard]] double py(double y) const { return bottom - std::clamp(y, 0.0, 1.0) * (bottom - top); }
  [[nodiscard]] bool hasMarker(double x) const { return x >= xMin && x <= xMax; }
};

// ---- PNG ---------------------------------------------------------------------------------------------

/// 5×7 glyphs of ASCII 32…126 (drawn for this file), one byte per row, bit 4 = leftmost column.
constexpr std::array<std::array<std::uint8_t, 7>, 95> kFont{{
    {{0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},  // ' '
    {{0x04, 0x04, 0x04, 0x04, 0x04, 0x00, 0x04}},  // '!'
    {{0x0A, 0x0A, 0x0A, 0x00, 0x00, 0x00, 0x00}},  // '"'
    {{0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A}},  // '#'
    {{0x04, 0x0F, 0x14, 0x0E, 0x05, 0x1E, 0x04}},  // '$'
    {{0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},  // '%'
    {{0x0C, 0x12, 0x14, 0x08, 0x15, 0x12, 0x0D}},  // '&'
    {{0x04, 0x04, 0x08, 0x00, 0x00, 0x00, 0x00}},  // "'"
    {{0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},  // '('
    {{0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},  // ')'
    {{0x00, 0x04, 0x15, 0x0E, 0x15, 0x04, 0x00}},  // '*'
    {{0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},  // '+'
    {{0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},  // ','
    {{0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},  // '-'
    {{0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},  // '.'
    {{0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}},  // '/'
    {{0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},  // '0'
    {{0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},  // '1'
    {{0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},  // '2'
    {{0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},  // '3'
    {{0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},  // '4'
    {{0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},  // '5'
    {{0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},  // '6'
    {{0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},  // '7'
    {{0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},  // '8'
    {{0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},  // '9'
    {{0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},  // ':'
    {{0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x04, 0x08}},  // ';'
    {{0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}},  // '<'
    {{0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},  // '='
    {{0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08}},  // '>'
    {{0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04}},  // '?'
    {{0x0E, 0x11, 0x01, 0x0D, 0x15, 0x15, 0x0E}},  // '@'
    {{0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},  // 'A'
    {{0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},  // 'B'
    {{0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},  // 'C'
    {{0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},  // 'D'
    {{0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},  // 'E'
    {{0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},  // 'F'
    {{0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},  // 'G'
    {{0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},  // 'H'
    {{0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},  // 'I'
    {{0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},  // 'J'
    {{0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},  // 'K'
    {{0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},  // 'L'
    {{0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},  // 'M'
    {{0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},  // 'N'
    {{0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},  // 'O'
    {{0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},  // 'P'
    {{0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},  // 'Q'
    {{0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},  // 'R'
    {{0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},  // 'S'
    {{0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},  // 'T'
    {{0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},  // 'U'
    {{0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},  // 'V'
    {{0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},  // 'W'
    {{0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},  // 'X'
    {{0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}},  // 'Y'
    {{0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},  // 'Z'
    {{0x0E, 0x08, 0x08, 0x08, 0x08, 0x08, 0x0E}},  // '['
    {{0x00, 0x10, 0x08, 0x04, 0x02, 0x01, 0x00}},  // '\\'
    {{0x0E, 0x02, 0x02, 0x02, 0x02, 0x02, 0x0E}},  // ']'
    {{0x04, 0x0A, 0x11, 0x00, 0x00, 0x00, 0x00}},  // '^'
    {{0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}},  // '_'
    {{0x08, 0x04, 0x02, 0x00, 0x00, 0x00, 0x00}},  // '`'
    {{0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F}},  // 'a'
    {{0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x1E}},  // 'b'
    {{0x00, 0x00, 0x0E, 0x10, 0x10, 0x11, 0x0E}},  // 'c'
    {{0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}},  // 'd'
    {{0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},  // 'e'
    {{0x06, 0x09, 0x08, 0x1C, 0x08, 0x08, 0x08}},  // 'f'
    {{0x0F, 0x11, 0x11, 0x13, 0x0D, 0x01, 0x0E}},  // 'g'
    {{0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x11}},  // 'h'
    {{0x04, 0x00, 0x0C, 0x04, 0x04, 0x04, 0x0E}},  // 'i'
    {{0x02, 0x00, 0x06, 0x02, 0x02, 0x12, 0x0C}},  // 'j'
    {{0x10, 0x10, 0x12, 0x14, 0x18, 0x14, 0x12}},  // 'k'
    {{0x0C, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},  // 'l'
    {{0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}},  // 'm'
    {{0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11}},  // 'n'
    {{0x00, 0x00, 0x0E, 0x11, 0x11, 0x11, 0x0E}},  // 'o'
    {{0x1E, 0x11, 0x11, 0x11, 0x1E, 0x10, 0x10}},  // 'p'
    {{0x0F, 0x11, 0x11, 0x11, 0x0F, 0x01, 0x01}},  // 'q'
    {{0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}},  // 'r'
    {{0x00, 0x00, 0x0E, 0x10, 0x0E, 0x01, 0x1E}},  // 's'
    {{0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06}},  // 't'
    {{0x00, 0x00, 0x11, 0x11, 0x11, 0x13, 0x0D}},  // 'u'
    {{0x00, 0x00, 0x11, 0x11, 0x11, 0x0A, 0x04}},  // 'v'
    {{0x00, 0x00, 0x11, 0x11, 0x15, 0x15, 0x0A}},  // 'w'
    {{0x00, 0x00, 0x11, 0x0A, 0x04, 0x0A, 0x11}},  // 'x'
    {{0x11, 0x11, 0x11, 0x11, 0x0F, 0x01, 0x0E}},  // 'y'
    {{0x00, 0x00, 0x1F, 0x02, 0x04, 0x08, 0x1F}},  // 'z'
    {{0x02, 0x04, 0x04, 0x08, 0x04, 0x04, 0x02}},  // '{'
    {{0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},  // '|'
    {{0x08, 0x04, 0x04, 0x02, 0x04, 0x04, 0x08}},  // '}'
    {{0x00, 0x00, 0x08, 0x15, 0x02, 0x00, 0x00}},  // '~'
}};
/// g p q y have descenders: their rows start two rows lower than the other glyphs'.
constexpr std::string_view kDescenderLetters = "gpqy";
constexpr std::array<std::uint8_t, 7> kEpsilon{0x00, 0x00, 0x0E, 0x10, 0x0C, 0x10, 0x0E};
constexpr std::array<std::uint8_t, 7> kSquareRoot{0x07, 0x04, 0x04, 0x04, 0x14, 0x0C, 0x04};
constexpr std::array<std::uint8_t, 7> kUnknown{0x1F, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1F};

struct Glyph {
  const std::array<std::uint8_t, 7>* rows = nullptr;
  int drop = 0;  ///< rows below the top of the line where the glyph starts
};

/// The glyphs of UTF-8 `text`: ASCII, ε and √; a box for anything else.
std::vector<Glyph> glyphs(std::string_view text) {
  std::vector<Glyph> result;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      const bool descender = kDescenderLetters.find(static_cast<char>(c)) != std::string_view::npos;
      result.push_back({c >= 32 && c < 127 ? &kFont[c - 32] : &kUnknown, descender ? 2 : 0});
      ++i;
      continue;
    }
    const std::size_t length = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
    const std::string_view code = text.substr(i, length);
    result.push_back({code == "\u03b5" ? &kEpsilon : code == "\u221a" ? &kSquareRoot : &kUnknown, 0});
    i += length;
  }
  return result;
}

class Image {
 public:
  Image(int width, int height) : m_width(width), m_height(height), m_rgb(std::size_t(width) * height * 3, 255) {}

  void blend(int x, int y, const Color& color, double alpha) {
    if (x < 0 || y < 0 || x >= m_width || y >= m_height || alpha <= 0) return;
    alpha = std::min(alpha, 1.0);
    std::uint8_t* pixel = &m_rgb[(std::size_t(y) * m_width + x) * 3];
    for (int c = 0; c < 3; ++c)
      pixel[c] = static_cast<std::uint8_t>(std::lround(pixel[c] * (1 - alpha) + color[c] * alpha));
  }

  /// An anti-aliased segment of the given width: coverage falls off over one pixel at the edge.
  void line(double x0, double y0, double x1, double y1, double width, const Color& color) {
    const double half = width / 2;
    const int xa = static_cast<int>(std::floor(std::min(x0, x1) - half - 1));
    const int xb = static_cast<int>(std::ceil(std::max(x0, x1) + half + 1));
    const int ya = static_cast<int>(std::floor(std::min(y0, y1) - half - 1));
    const int yb = static_cast<int>(std::ceil(std::max(y0, y1) + half + 1));
    const double dx = x1 - x0;
    const double dy = y1 - y0;
    const double lengthSquared = dx * dx + dy * dy;
    for (int y = ya; y <= yb; ++y) {
      for (int x = xa; x <= xb; ++x) {
        const double cx = x + 0.5 - x0;
        const double cy = y + 0.5 - y0;
        const double t = lengthSquared > 0 ? std::clamp((cx * dx + cy * dy) / lengthSquared, 0.0, 1.0) : 0.0;
        const double distance = std::hypot(cx - t * dx, cy - t * dy);
        blend(x, y, color, half + 0.5 - distance);
      }
    }
  }

  void dashedLine(double x0, double y0, double x1, double y1, double width, const Color& color) {
    const double length = std::hypot(x1 - x0, y1 - y0);
    constexpr double kDash = 8;
    for (double s = 0; s < length; s += 2 * kDash) {
      const double e = std::min(s + kDash, length);
      line(x0 + (x1 - x0) * s / length, y0 + (y1 - y0) * s / length, x0 + (x1 - x0) * e / length,
           y0 + (y1 - y0) * e / length, width, color);
    }
  }

  void fill(int x0, int y0, int x1, int y1, const Color& color) {
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) blend(x, y, color, 1);
    }
  }

  /// Text with its top-left corner at (x, y), `scale` pixels per font pixel; `vertical` reads bottom to top
  /// with (x, y) the bottom-left corner.
  void text(int x, int y, std::string_view text, int scale, const Color& color, bool vertical = false) {
    int pen = 0;
    for (const Glyph& glyph : glyphs(text)) {
      for (int row = 0; row < 7; ++row) {
        for (int column = 0; column < 5; ++column) {
          if (((*glyph.rows)[row] >> (4 - column) & 1) == 0) continue;
          const int u = (pen + column) * scale;
          const int v = (row + glyph.drop) * scale;
          if (vertical) {
            fill(x + v, y - u - scale, x + v + scale, y - u, color);
          } else {
            fill(x + u, y + v, x + u + scale, y + v + scale, color);
          }
        }
      }
      pen += 6;
    }
  }

  static int textWidth(std::string_view text, int scale) {
    const auto count = static_cast<int>(glyphs(text).size());
    return count == 0 ? 0 : (count * 6 - 1) * scale;
  }

  [[nodiscard]] int width() const { return m_width; }
  [[nodiscard]] int height() const { return m_height; }
  [[nodiscard]] const std::vector<std::uint8_t>& rgb() const { return m_rgb; }

 private:
  int m_width;
  int m_height;
  std::vector<std::uint8_t> m_rgb;
};

void appendBigEndian(std::string& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>(value >> shift & 0xFF));
}

void appendChunk(std::string& out, const char* type, const std::string& data) {
  appendBigEndian(out, static_cast<std::uint32_t>(data.size()));
  const std::string typed = std::string(type, 4) + data;
  out += typed;
  appendBigEndian(out, static_cast<std::uint32_t>(
                           crc32(0, reinterpret_cast<const Bytef*>(typed.data()), static_cast<uInt>(typed.size()))));
}

/// 8-bit RGB PNG (filter 0 on every row, zlib at level 9).
std::string encodePng(const Image& image, const std::filesystem::path& path) {
  const std::size_t rowBytes = std::size_t(image.width()) * 3;
  std::string raw;
  raw.reserve((rowBytes + 1) * image.height());
  for (int y = 0; y < image.height(); ++y) {
    raw.push_back('\0');
    raw.append(reinterpret_cast<const char*>(image.rgb().data() + y * rowBytes), rowBytes);
  }
  uLongf compressedSize = compressBound(static_cast<uLong>(raw.size()));
  std::string compressed(compressedSize, '\0');
  if (compress2(reinterpret_cast<Bytef*>(compressed.data()), &compressedSize,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 9) != Z_OK) {
    throw OutputError(path.string() + ": zlib could not compress the image");
  }
  compressed.resize(compressedSize);

  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header;
  appendBigEndian(header, static_cast<std::uint32_t>(image.width()));
  appendBigEndian(header, static_cast<std::uint32_t>(image.height()));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filter 0, no interlace
  appendChunk(png, "IHDR", header);
  appendChunk(png, "IDAT", compressed);
  appendChunk(png, "IEND", "");
  return png;
}

Image render(const CurvePlot& plot) {
  const Layout layout(plot);
  Image image(kWidth, kHeight);
  constexpr int kScale = 2;
  constexpr int kGlyphHeight = 7 * kScale;
  for (const double x : layout.xTicks) {
    const double px = layout.px(x);
    image.line(px, layout.top, px, layout.bottom, 1, kGrid);
    image.line(px, layout.bottom, px, layout.bottom + 6, 1.5, kBlack);
    const std::string label = tickLabel(x);
    image.text(static_cast<int>(px) - Image::textWidth(label, kScale) / 2, static_cast<int>(layout.bottom) + 12, label,
               kScale, kText);
  }
  for (const double y : layout.yTicks) {
    const double py = layout.py(y);
    image.line(layout.left, py, layout.right, py, 1, kGrid);
    image.line(layout.left - 6, py, layout.left, py, 1.5, kBlack);
    const std::string label = tickLabel(y);
    image.text(static_cast<int>(layout.left) - 12 - Image::textWidth(label, kScale),
               static_cast<int>(py) - kGlyphHeight / 2, label, kScale, kText);
  }
  if (layout.hasMarker(plot.markerX)) {
    const double px = layout.px(plot.markerX);
    image.dashedLine(px, layout.bottom, px, layout.top, 2, kMarker);
    image.text(static_cast<int>(px) + 6, static_cast<int>(layout.top) + 6, plot.markerLabel, kScale, kMarker);
  }
  for (const CurveSeries& series : plot.series) {
    for (std::size_t k = 1; k < plot.x.size(); ++k) {
      image.line(layout.px(plot.x[k - 1]), layout.py(series.y[k - 1]), layout.px(plot.x[k]), layout.py(series.y[k]),
                 2.5, series.color);
    }
  }
  image.line(layout.left, layout.bottom, layout.right, layout.bottom, 1.5, kBlack);
  image.line(layout.left, layout.top, layout.left, layout.bottom, 1.5, kBlack);

  image.text((kWidth - Image::textWidth(plot.title, kScale)) / 2, 18, plot.title, kScale, kBlack);
  image.text(static_cast<int>(layout.left + layout.right) / 2 - Image::textWidth(plot.xLabel, kScale) / 2, kHeight - 36,
             plot.xLabel, kScale, kBlack);
  image.text(18, static_cast<int>(layout.top + layout.bottom) / 2 + Image::textWidth(plot.yLabel, kScale) / 2,
             plot.yLabel, kScale, kBlack, true);

  // Legend at the bottom right, where rate curves (rising to 1) leave room.
  int legendWidth = 0;
  for (const CurveSeries& series : plot.series)
    legendWidth = std::max(legendWidth, Image::textWidth(series.label, kScale));
  const int rowHeight = kGlyphHeight + 10;
  const int boxWidth = legendWidth + 60;
  const int boxHeight = static_cast<int>(plot.series.size()) * rowHeight + 10;
  const int boxX = static_cast<int>(layout.right) - boxWidth - 12;
  const int boxY = static_cast<int>(layout.bottom) - boxHeight - 12;
  if (!plot.series.empty()) {
    image.fill(boxX, boxY, boxX + boxWidth, boxY + boxHeight, {255, 255, 255});
    image.line(boxX, boxY, boxX + boxWidth, boxY, 1, kGrid);
    image.line(boxX, boxY + boxHeight, boxX + boxWidth, boxY + boxHeight, 1, kGrid);
    image.line(boxX, boxY, boxX, boxY + boxHeight, 1, kGrid);
    image.line(boxX + boxWidth, boxY, boxX + boxWidth, boxY + boxHeight, 1, kGrid);
  }
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const int rowY = boxY + 10 + static_cast<int>(k) * rowHeight;
    image.line(boxX + 10, rowY + kGlyphHeight / 2.0, boxX + 40, rowY + kGlyphHeight / 2.0, 2.5, plot.series[k].color);
    image.text(boxX + 50, rowY, plot.series[k].label, kScale, kText);
  }
  return image;
}

// ---- SVG ---------------------------------------------------------------------------------------------

std::string xmlEscape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string rgb(const Color& c) {
  return "rgb(" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + ")";
}

void writeSvg(std::ostream& out, const CurvePlot& plot) {
  const Layout l(plot);
  out.setf(std::ios::fixed);
  out.precision(2);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
      << "\" viewBox=\"0 0 " << kWidth << " " << kHeight << "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g stroke=\"" << rgb(kGrid)
      << "\" stroke-width=\"1\">\n";
  for (const double x : l.xTicks)
    out << "<line x1=\"" << l.px(x) << "\" y1=\"" << l.top << "\" x2=\"" << l.px(x) << "\" y2=\"" << l.bottom
        << "\"/>\n";
  for (const double y : l.yTicks)
    out << "<line x1=\"" << l.left << "\" y1=\"" << l.py(y) << "\" x2=\"" << l.right << "\" y2=\"" << l.py(y)
        << "\"/>\n";
  out << "</g>\n<g font-size=\"14\" fill=\"" << rgb(kText) << "\">\n";
  for (const double x : l.xTicks) {
    out << "<line x1=\"" << l.px(x) << "\" y1=\"" << l.bottom << "\" x2=\"" << l.px(x) << "\" y2=\"" << l.bottom + 6
        << "\" stroke=\"black\"/><text x=\"" << l.px(x) << "\" y=\"" << l.bottom + 24 << "\" text-anchor=\"middle\">"
        << tickLabel(x) << "</text>\n";
  }
  for (const double y : l.yTicks) {
    out << "<line x1=\"" << l.left - 6 << "\" y1=\"" << l.py(y) << "\" x2=\"" << l.left << "\" y2=\"" << l.py(y)
        << "\" stroke=\"black\"/><text x=\"" << l.left - 12 << "\" y=\"" << l.py(y) + 5 << "\" text-anchor=\"end\">"
        << tickLabel(y) << "</text>\n";
  }
  out << "</g>\n";
  if (l.hasMarker(plot.markerX)) {
    const double px = l.px(plot.markerX);
    out << "<line x1=\"" << px << "\" y1=\"" << l.bottom << "\" x2=\"" << px << "\" y2=\"" << l.top << "\" stroke=\""
        << rgb(kMarker) << "\" stroke-width=\"2\" stroke-dasharray=\"8 8\"/>\n<text x=\"" << px + 6 << "\" y=\""
        << l.top + 18 << "\" font-size=\"14\" fill=\"" << rgb(kMarker) << "\">" << xmlEscape(plot.markerLabel)
        << "</text>\n";
  }
  for (const CurveSeries& series : plot.series) {
    out << "<polyline fill=\"none\" stroke=\"" << rgb(series.color) << "\" stroke-width=\"2.5\" points=\"";
    for (std::size_t k = 0; k < plot.x.size(); ++k)
      out << (k ? " " : "") << l.px(plot.x[k]) << "," << l.py(series.y[k]);
    out << "\"/>\n";
  }
  out << "<path d=\"M" << l.left << "," << l.top << " V" << l.bottom << " H" << l.right
      << "\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
  out << "<text x=\"" << kWidth / 2 << "\" y=\"32\" font-size=\"16\" text-anchor=\"middle\">" << xmlEscape(plot.title)
      << "</text>\n";
  out << "<text x=\"" << (l.left + l.right) / 2 << "\" y=\"" << kHeight - 24
      << "\" font-size=\"15\" text-anchor=\"middle\">" << xmlEscape(plot.xLabel) << "</text>\n";
  out << "<text transform=\"translate(28," << (l.top + l.bottom) / 2
      << ") rotate(-90)\" font-size=\"15\" text-anchor=\"middle\">" << xmlEscape(plot.yLabel) << "</text>\n";
  const double rowHeight = 24;
  const double boxY = l.bottom - 12 - 10 - rowHeight * static_cast<double>(plot.series.size());
  if (!plot.series.empty()) {
    out << "<rect x=\"" << l.right - 310 << "\" y=\"" << boxY << "\" width=\"298\" height=\""
        << rowHeight * static_cast<double>(plot.series.size()) + 10 << "\" fill=\"white\" stroke=\"" << rgb(kGrid)
        << "\"/>\n";
  }
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const double y = boxY + 10 + rowHeight * static_cast<double>(k) + 12;
    out << "<line x1=\"" << l.right - 300 << "\" y1=\"" << y << "\" x2=\"" << l.right - 270 << "\" y2=\"" << y
        << "\" stroke=\"" << rgb(plot.series[k].color) << "\" stroke-width=\"2.5\"/><text x=\"" << l.right - 260
        << "\" y=\"" << y + 5 << "\" font-size=\"14\">" << xmlEscape(plot.series[k].label) << "</text>\n";
  }
  out << "</svg>\n";
}

}  // namespace

void writeCurvePng(const std::filesystem::path& path, const CurvePlot& plot,
                   const std::vector<std::filesystem::path>& protectedInputs) {
  validate(path, plot);
  const std::string png = encodePng(render(plot), path);
  writeFileAtomically(
      path, [&](std::ostream& out) { out.write(png.data(), static_cast<std::streamsize>(png.size())); },
      protectedInputs);
}

void writeCurveSvg(const std::filesystem::path& path, const CurvePlot& plot,
                   const std::vector<std::filesystem::path>& protectedInputs) {
  validate(path, plot);
  writeFileAtomically(
      path, [&](std::ostream& out) { writeSvg(out, plot); }, protectedInputs);
}

void writeCurveCsv(const std::filesystem::path& path, const CurvePlot& plot,
                   const std::vector<std::filesystem::path>& protectedInputs) {
  validate(path, plot);
  writeFileAtomically(
      path,
      [&](std::ostream& out) {
        out << plot.xName;
        for (const CurveSeries& series : plot.series) out << ',' << series.name;
        out << '\n';
        out.precision(10);
        for (std::size_t k = 0; k < plot.x.size(); ++k) {
          out << plot.x[k];
          for (const CurveSeries& series : plot.series) out << ',' << series.y[k];
          out << '\n';
        }
      },
      protectedInputs);
}

}  // namespace symskel::io
