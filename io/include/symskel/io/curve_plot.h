// Curves (e.g. `symskel eval`'s correspondence rate against ε) as PNG, SVG and CSV, without a GUI toolkit: the
// PNG is rasterised here (anti-aliased lines, a built-in 5×7 bitmap font) and compressed with zlib.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace symskel::io {

struct CurveSeries {
  std::string name;                     ///< CSV column, e.g. "rate_diagonal"
  std::string label;                    ///< legend text
  std::vector<double> y;                ///< one value per CurvePlot::x, plotted on [0, 1]
  std::array<std::uint8_t, 3> color{};  ///< RGB
};

struct CurvePlot {
  std::string title;
  std::string xName;   ///< CSV column of x, e.g. "epsilon"
  std::string xLabel;  ///< axis labels (UTF-8; the PNG font draws ASCII, ε and √)
  std::string yLabel;
  std::vector<double> x;  ///< ascending, at least two values
  std::vector<CurveSeries> series;
  double markerX = -1;      ///< a dashed vertical line at this x (e.g. ε = 0.05); none outside the x range
  std::string markerLabel;  ///< its label, e.g. "5%"
};

/// 800×560 RGB PNG: axes from x.front() to x.back() and 0 to 1, ticks, grid, labels, legend, marker. Throws
/// InputError for an unusable plot (fewer than two x, a series of the wrong length), OutputError on failure.
void writeCurvePng(const std::filesystem::path& path, const CurvePlot& plot,
                   const std::vector<std::filesystem::path>& protectedInputs = {});
/// The same figure as SVG.
void writeCurveSvg(const std::filesystem::path& path, const CurvePlot& plot,
                   const std::vector<std::filesystem::path>& protectedInputs = {});
/// One row per x: xName, then each series' name, comma-separated, with a header row.
void writeCurveCsv(const std::filesystem::path& path, const CurvePlot& plot,
                   const std::vector<std::filesystem::path>& protectedInputs = {});

}  // namespace symskel::io
