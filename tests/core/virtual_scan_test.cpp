// core::virtualScan and core::vertexNormals (core/src/virtual_scan.cpp) on clouds whose visibility is known: a
// sphere (one scanner sees a cap), two stacked squares (the upper hides the lower), a closed mesh.
#include "symskel/core/virtual_scan.h"

#include "symskel/core/error.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace symskel::core {
namespace {

/// n points spread evenly on the unit sphere (Fibonacci lattice); their positions are their outward normals.
std::vector<Vec3> sphere(int n) {
  std::vector<Vec3> points;
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double y = 1 - 2 * (i + 0.5) / n;
    const double r = std::sqrt(1 - y * y);
    points.emplace_back(r * std::cos(golden * i), y, r * std::sin(golden * i));
  }
  return points;
}

/// Two squares of side 1 in the planes z = 0 and z = 1, on a grid of `side` × `side` points each, normals +z.
void stackedSquares(int side, std::vector<Vec3>& points, std::vector<Vec3>& normals) {
  for (const double z : {0.0, 1.0}) {
    for (int i = 0; i < side; ++i) {
      for (int j = 0; j < side; ++j) {
        points.emplace_back(static_cast<double>(i) / (side - 1), static_cast<double>(j) / (side - 1), z);
        normals.push_back(Vec3::UnitZ());
      }
    }
  }
}

TEST(VirtualScan, OneScannerSeesTheCapFacingIt) {
  const std::vector<Vec3> points = sphere(4000);
  VirtualScanOptions options;
  options.views = 1;
  options.elevation = 0;
  const VirtualScanResult scan = virtualScan(points, points, options);
  ASSERT_EQ(scan.visible.size(), points.size());
  // The cap n · d > 0.1 covers (1 − 0.1) / 2 = 45% of a sphere's area; the depth test removes nothing of a
  // convex surface.
  EXPECT_NEAR(static_cast<double>(scan.kept.size()) / points.size(), 0.45, 0.02);
  Vec3 centre = Vec3::Zero();
  for (const int i : scan.kept) centre += points[i];
  centre /= static_cast<double>(scan.kept.size());
  // The scanner lies in the horizon plane (elevation 0): the kept cap's centre has no vertical component.
  EXPECT_NEAR(centre.y(), 0, 0.02);
  EXPECT_GT(centre.norm(), 0.5);
  for (std::size_t k = 1; k < scan.kept.size(); ++k) EXPECT_LT(scan.kept[k - 1], scan.kept[k]);
  for (const int i : scan.kept) EXPECT_TRUE(scan.visible[i]);
}

TEST(VirtualScan, TheNearerSurfaceHidesTheFartherOne) {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;
  stackedSquares(30, points, normals);
  VirtualScanOptions options;
  options.views = 2;
  options.up = Vec3::UnitZ();
  options.elevation = 90;  // straight down the z axis, whatever the azimuth
  const VirtualScanResult scan = virtualScan(points, normals, options);
  const std::size_t perSquare = points.size() / 2;
  for (std::size_t i = 0; i < perSquare; ++i) EXPECT_FALSE(scan.visible[i]) << "lower square, point " << i;
  for (std::size_t i = perSquare; i < points.size(); ++i) EXPECT_TRUE(scan.visible[i]) << "upper square, point " << i;
}

TEST(VirtualScan, TheScannersCircleTheUpAxis) {
  const std::vector<Vec3> points = sphere(4000);
  for (const Vec3& up : {Vec3(Vec3::UnitY()), Vec3(Vec3::UnitZ()), Vec3(1, 1, 0)}) {
    VirtualScanOptions options;
    options.views = 6;
    options.elevation = 0;
    options.up = up;
    const VirtualScanResult scan = virtualScan(points, points, options);
    const Vec3 axis = up.normalized();
    int poles = 0;
    int seenPoles = 0;
    int equator = 0;
    int seenEquator = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double height = std::abs(points[i].dot(axis));
      if (height > 0.996) {
        ++poles;
        seenPoles += scan.visible[i] ? 1 : 0;
      } else if (height < 0.05) {
        ++equator;
        seenEquator += scan.visible[i] ? 1 : 0;
      }
    }
    ASSERT_GT(poles, 0);
    EXPECT_EQ(seenPoles, 0) << "up " << up.transpose() << ": the poles face no scanner on the horizon";
    EXPECT_EQ(seenEquator, equator) << "up " << up.transpose() << ": six scanners see all of the equator";
  }
}

TEST(VirtualScan, IsDeterministicFromTheSeed) {
  const std::vector<Vec3> points = sphere(3000);
  VirtualScanOptions options;
  options.views = 2;
  options.seed = 5;
  const VirtualScanResult first = virtualScan(points, points, options);
  EXPECT_EQ(virtualScan(points, points, options).visible, first.visible);
  options.seed = 6;
  EXPECT_NE(virtualScan(points, points, options).visible, first.visible) << "the seed places the scanners";
}

TEST(VirtualScan, RejectsUnusableInput) {
  const std::vector<Vec3> points = sphere(100);
  VirtualScanOptions options;
  EXPECT_THROW((void)virtualScan(points, std::vector<Vec3>(99, Vec3::UnitX()), options), InputError);
  options.views = 0;
  EXPECT_THROW((void)virtualScan(points, points, options), ParameterError);
  options.views = 1;
  options.up = Vec3::Zero();
  EXPECT_THROW((void)virtualScan(points, points, options), InputError);
  options.up = Vec3::UnitY();
  EXPECT_TRUE(virtualScan({}, {}, options).kept.empty());
}

TEST(VertexNormals, PointOutwardsOnACounterClockwiseMesh) {
  // A cube of side 2 centred at the origin, two counter-clockwise (seen from outside) triangles per face.
  std::vector<Vec3> vertices;
  for (int i = 0; i < 8; ++i) vertices.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  const std::vector<std::array<int, 3>> triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                                     {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const std::vector<Vec3> normals = vertexNormals(vertices, triangles);
  ASSERT_EQ(normals.size(), vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    EXPECT_NEAR(normals[i].norm(), 1, 1e-12);
    // Each corner's normal leans outwards, along its diagonal.
    EXPECT_GT(normals[i].dot(vertices[i].normalized()), 0.8) << "vertex " << i;
  }
  EXPECT_EQ(vertexNormals({Vec3::Zero()}, {}).front(), Vec3::Zero()) << "a vertex of no triangle";
  EXPECT_THROW((void)vertexNormals(vertices, {{0, 1, 8}}), InputError);
}

}  // namespace
}  // namespace symskel::core
