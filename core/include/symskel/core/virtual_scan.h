// Partial scans from a few virtual views (the missing-data experiments of the paper's Fig. 9): which points of a
// cloud with normals a ring of orthographic depth scanners would see. Deterministic from a seed.
#pragma once

#include "symskel/core/types.h"

#include <array>
#include <cstdint>
#include <vector>

namespace symskel::core {

struct VirtualScanOptions {
  int views = 3;            ///< scanners, evenly spread in azimuth around `up` (>= 1)
  std::uint64_t seed = 1;   ///< draws the azimuth of the first scanner
  double elevation = 20;    ///< degrees above the plane perpendicular to `up` that every scanner looks from
  Vec3 up = Vec3::UnitY();  ///< the axis the scanners circle (need not be unit length, must not be zero)
  double cellSize = 0;      ///< depth-buffer cell, in the cloud's units; 0: the mean point spacing
  double noiseSigma = 0;    ///< Gaussian noise already on the positions (units): widens the depth tolerance
                            ///< by 3 sigma so that noise does not hide a surface from itself
  double minFacing = 0.1;   ///< a point is seen only if n · (direction to the scanner) exceeds this
};

struct VirtualScanResult {
  std::vector<bool> visible;  ///< #P: seen by at least one scanner
  std::vector<int> kept;      ///< the indices of the visible points, ascending
};

/// Each scanner looks along −d (d: unit direction to the scanner) and keeps the points whose normal faces it
/// (n · d > minFacing) and that lie within a depth tolerance of the nearest surface in their depth-buffer cell;
/// every point splats over 3×3 cells, and the tolerance grows with the slope of the surface and the noise.
/// `normals` (#P, unit, outward) should be those of the clean surface. Throws InputError if the normals do not
/// match the points or `up` is zero, ParameterError if views < 1 or cellSize < 0.
[[nodiscard]] VirtualScanResult virtualScan(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                            const VirtualScanOptions& options);

/// Area-weighted vertex normals of a triangle mesh (#V unit vectors; zero for vertices of no non-degenerate
/// triangle). They point outwards where the triangles are ordered counter-clockwise seen from outside.
[[nodiscard]] std::vector<Vec3> vertexNormals(const std::vector<Vec3>& vertices,
                                              const std::vector<std::array<int, 3>>& triangles);

/// Mean Euclidean distance from each point to its nearest other point (0 for fewer than two points).
[[nodiscard]] double meanSpacing(const std::vector<Vec3>& points);

}  // namespace symskel::core
