#include "colour_maps.h"

#include "symskel/io/output.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace symskel::gui {
namespace {

using Stop = std::array<double, 3>;

// Nine evenly spaced stops of matplotlib's viridis and inferno (van der Walt & Smith, CC0), linearly interpolated.
constexpr std::array<Stop, 9> kViridis{{{0.267, 0.005, 0.329},
                                        {0.283, 0.141, 0.458},
                                        {0.254, 0.265, 0.530},
                                        {0.207, 0.372, 0.553},
                                        {0.164, 0.471, 0.558},
                                        {0.128, 0.567, 0.551},
                                        {0.135, 0.659, 0.518},
                                        {0.267, 0.749, 0.441},
                                        {0.993, 0.906, 0.144}}};
constexpr std::array<Stop, 9> kInferno{{{0.001, 0.000, 0.014},
                                        {0.122, 0.047, 0.282},
                                        {0.331, 0.059, 0.427},
                                        {0.533, 0.134, 0.417},
                                        {0.735, 0.216, 0.330},
                                        {0.890, 0.343, 0.197},
                                        {0.976, 0.538, 0.043},
                                        {0.978, 0.764, 0.164},
                                        {0.988, 0.998, 0.645}}};

}  // namespace

QColor labelColour(int label) {
  const auto rgb = io::labelColor(label);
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
