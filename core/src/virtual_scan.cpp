#include "symskel/core/virtual_scan.h"

#include "symskel/core/error.h"
#include "symskel/core/point_index.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace symskel::core {

VirtualScanResult virtualScan(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                              const VirtualScanOptions& options) {
  if (normals.size() != points.size()) {
    throw InputError("virtual scan: the cloud has " + std::to_string(points.size()) + " points but " +
                     std::to_string(normals.size()) + " normals (a scan needs one normal per point)");
  }
  if (options.views < 1) {
    throw ParameterError("virtual scan: expected at least one view, got " + std::to_string(options.views));
  }
  if (!(options.cellSize >= 0)) throw ParameterError("virtual scan: the cell size must be >= 0");
  if (!(options.up.norm() > 0)) throw InputError("virtual scan: the up axis is zero");

  VirtualScanResult result;
  result.visible.assign(points.size(), false);
  const double cell = options.cellSize > 0 ? options.cellSize : meanSpacing(points);
  if (points.empty() || !(cell > 0)) return result;

  // The scanners' ring: azimuth measured from `front` towards `side`, both perpendicular to `up` (for up = y:
  // side = x, front = z).
  const Vec3 up = options.up.normalized();
  Vec3 side = Vec3::UnitX() - Vec3::UnitX().dot(up) * up;
  if (side.norm() < 1e-6) side = Vec3::UnitZ() - Vec3::UnitZ().dot(up) * up;
  side.normalize();
  const Vec3 front = side.cross(up);

  std::mt19937_64 rng(options.seed);
  const double azimuth0 = std::uniform_real_distribution<double>(0, 2 * std::numbers::pi)(rng);
  const double elevation = options.elevation * std::numbers::pi / 180.0;
  for (int view = 0; view < options.views; ++view) {
    const double azimuth = azimuth0 + 2 * std::numbers::pi * view / options.views;
    const Vec3 toScanner =
        std::cos(elevation) * (std::sin(azimuth) * side + std::cos(azimuth) * front) + std::sin(elevation) * up;
    const Vec3 b1 = toScanner.unitOrthogonal();
    const Vec3 b2 = toScanner.cross(b1);
    double min1 = 1e300, min2 = 1e300, max1 = -1e300, max2 = -1e300;
    for (const Vec3& p : points) {
      min1 = std::min(min1, p.dot(b1));
      max1 = std::max(max1, p.dot(b1));
      min2 = std::min(min2, p.dot(b2));
      max2 = std::max(max2, p.dot(b2));
    }
    const int w = static_cast<int>((max1 - min1) / cell) + 3;
    const int h = static_cast<int>((max2 - min2) / cell) + 3;
    auto cellOf = [&](const Vec3& p) {
      return std::pair<int, int>{static_cast<int>((p.dot(b1) - min1) / cell) + 1,
                                 static_cast<int>((p.dot(b2) - min2) / cell) + 1};
    };
    // Depth = distance in front of the scanner's plane, smaller = nearer; each point splats over 3×3 cells.
    std::vector<double> nearest(static_cast<std::size_t>(w) * h, 1e300);
    for (const Vec3& p : points) {
      const auto [cx, cy] = cellOf(p);
      const double depth = -p.dot(toScanner);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          double& slot = nearest[static_cast<std::size_t>(cy + dy) * w + (cx + dx)];
          slot = std::min(slot, depth);
        }
      }
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double facing = normals[i].dot(toScanner);
      if (facing <= options.minFacing) continue;
      // A slanted surface spans more depth within a splat.
      const double slope = std::min(std::sqrt(1 - facing * facing) / facing, 5.0);
      const double tolerance = cell * (2 + 2 * slope) + 3 * options.noiseSigma;
      const auto [cx, cy] = cellOf(points[i]);
      if (-points[i].dot(toScanner) <= nearest[static_cast<std::size_t>(cy) * w + cx] + tolerance) {
        result.visible[i] = true;
      }
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (result.visible[i]) result.kept.push_back(static_cast<int>(i));
  }
  return result;
}

std::vector<Vec3> vertexNormals(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& triangles) {
  std::vector<Vec3> normals(vertices.size(), Vec3::Zero());
  const auto n = static_cast<int>(vertices.size());
  for (const auto& [a, b, c] : triangles) {
    if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n) {
      throw InputError("vertex normals: a triangle names a vertex outside 0.." + std::to_string(n - 1));
    }
    // The cross product's length is twice the area: summing it weights each face by its area.
    const Vec3 weighted = (vertices[b] - vertices[a]).cross(vertices[c] - vertices[a]);
    normals[a] += weighted;
    normals[b] += weighted;
    normals[c] += weighted;
  }
  for (Vec3& normal : normals) {
    const double length = normal.norm();
    normal = length > 0 ? Vec3(normal / length) : Vec3::Zero();
  }
  return normals;
}

double meanSpacing(const std::vector<Vec3>& points) {
  if (points.size() < 2) return 0;
  const PointIndex index(points);
  double sum = 0;
  for (const Vec3& p : points) {
    std::vector<double> squared;
    (void)index.nearestK(p, 2, &squared);
    sum += std::sqrt(squared[1]);  // [0] is the point itself (or a duplicate at distance 0)
  }
  return sum / static_cast<double>(points.size());
}

}  // namespace symskel::core
