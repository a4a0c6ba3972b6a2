#include "symskel/core/point_index.h"

#include "symskel/core/memory.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace symskel::core {

namespace {

/// The low 21 bits of v spread to every third bit.
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0x1fffffULL;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::vector<unsigned int> spatialOrder(const std::vector<Vec3>& points) {
  if (points.size() < kSpatialOrderFrom) return {};
  Vec3 low = points.front(), high = points.front();
  for (const Vec3& p : points) low = low.cwiseMin(p), high = high.cwiseMax(p);
  constexpr double kCells = 2097151.0;  // 2^21 − 1
  Vec3 scale;
  for (int d = 0; d < 3; ++d) {
    const double extent = high[d] - low[d];
    scale[d] = extent > 0 && std::isfinite(extent) ? kCells / extent : 0.0;
  }
  const auto n = static_cast<std::ptrdiff_t>(points.size());
  std::vector<std::pair<std::uint64_t, unsigned int>> keys;
  keys.reserve(points.size());
  adviseHugePages(keys.data(), points.size() * sizeof(keys[0]));
  keys.resize(points.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    std::uint64_t code = 0;
    for (int d = 0; d < 3; ++d) {
      double cell = (points[i][d] - low[d]) * scale[d];
      if (!(cell > 0)) cell = 0;  // also a point that is not finite
      if (cell > kCells) cell = kCells;
      code |= spreadBits(static_cast<std::uint64_t>(cell)) << d;
    }
    keys[i] = {code, static_cast<unsigned int>(i)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<unsigned int> order;
  order.reserve(points.size());
  adviseHugePages(order.data(), points.size() * sizeof(unsigned int));
  for (const auto& key : keys) order.push_back(key.second);
  return order;
}

std::vector<int> nearestSites(const std::vector<Vec3>& points, const std::vector<Vec3>& sites) {
  std::vector<int> nearest(points.size(), -1);
  if (sites.empty()) return nearest;
  const PointIndex index(sites);
  const auto n = static_cast<std::ptrdiff_t>(points.size());
#pragma omp parallel for schedule(static) if (n > 10000)
  for (std::ptrdiff_t i = 0; i < n; ++i) nearest[i] = index.nearest(points[i]);
  return nearest;
}

}  // namespace symskel::core
