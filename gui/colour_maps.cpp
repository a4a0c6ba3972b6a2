#include "colour_maps.h"

#include "symskel/io/output.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace symskel::gui {
namespace {

using Stop = std::array<double, 3>;

constexpr Stop rgb(int hex) {
  return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0};
}

// Nine evenly spaced stops of matplotlib's viridis on [0, 1] (van der Walt & Smith, CC0), linearly interpolated.
constexpr std::array<Stop, 9> kViridis{{rgb(0x440154), rgb(0x472d7b), rgb(0x3b528b), rgb(0x2c728e), rgb(0x21908c),
                                        rgb(0x27ad81), rgb(0x5dc863), rgb(0xaadc32), rgb(0xfde725)}};
// Inferno on [0.2, 1] only: its near-black low end would vanish on the 3D view's dark background.
constexpr std::array<Stop, 9> kInferno{{rgb(0x420a68), rgb(0x6a176e), rgb(0x932667), rgb(0xbc3754), rgb(0xdd513a),
                                        rgb(0xf37819), rgb(0xfca50a), rgb(0xf6d746), rgb(0xfcffa4)}};

}  // namespace

QColor labelColour(int label) {
  const auto rgb = io::labelColor(label);
  return {rgb[0], rgb[1], rgb[2]};
}

QColor regionColour(const std::vector<core::Region>& regions, int region) {
  const auto rgb = io::regionColor(regions, region);
  return {rgb[0], rgb[1], rgb[2]};
}

QColor sequentialColour(double t, SequentialMap map) {
  const auto& stops = map == SequentialMap::Viridis ? kViridis : kInferno;
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(stops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - static_cast<double>(i);
  auto mix = [&](int c) { return (1 - f) * stops[i][c] + f * stops[i + 1][c]; };
  return QColor::fromRgbF(static_cast<float>(mix(0)), static_cast<float>(mix(1)), static_cast<float>(mix(2)));
}

QImage colourBar(int width, int height, SequentialMap map) {
  QImage image(std::max(width, 1), std::max(height, 1), QImage::Format_RGB32);
  for (int x = 0; x < image.width(); ++x) {
    const QRgb rgb = sequentialColour(image.width() == 1 ? 0.0 : double(x) / (image.width() - 1), map).rgb();
    for (int y = 0; y < image.height(); ++y) image.setPixel(x, y, rgb);
  }
  return image;
}

}  // namespace symskel::gui
