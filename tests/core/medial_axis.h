// The medial-axis check of the skeleton tests: extracted nodes are compared with samples of the clean shape's
// medial axis (not with its bones: see skeleton_extraction_test.cpp for why).
#pragma once

#include "symskel/core/point_index.h"
#include "symskel/core/types.h"
#include "symskel/testing/synthetic_shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace symskel::testfix {

using core::boundingBox;
using core::PointIndex;
using core::Skeleton;
using core::Vec3;
using testing::SyntheticShape;

/// Samples of the medial axis of a clean, densely sampled shape: the centres of the shrinking balls (Ma, Bai, Shen,
/// "3D medial axis point approximation using nearest neighbors and the normal field", Vis. Comput. 2012), the
/// largest ball tangent at each point along its inward normal that holds no other sample. Balls whose two contacts
/// subtend less than 45° at the centre are dropped: they are the sampling's noise near the surface, and dropping
/// true ones only shortens the axis, which makes the check stricter, never looser.
inline std::vector<Vec3> medialAxisSamples(const SyntheticShape& shape) {
  const std::vector<Vec3>& points = shape.cloud.points;
  const PointIndex index(points);
  const double limit = boundingBox(points).diagonal();
  std::vector<Vec3> centres;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    const Vec3 inward = -shape.cloud.normals[i];
    double radius = limit;
    int contact = -1;
    for (int step = 0; step < 100; ++step) {
      const Vec3 c = p + radius * inward;
      const std::vector<int> nearest = index.nearestK(c, 2);
      const int q = nearest[0] == static_cast<int>(i) ? nearest[1] : nearest[0];
      if (q == contact || (points[q] - c).norm() >= radius * (1 - 1e-9)) break;
      const Vec3 pq = points[q] - p;
      const double along = pq.dot(inward);
      if (along <= 0) break;
      radius = std::min(radius, pq.squaredNorm() / (2 * along));
      contact = q;
    }
    if (contact < 0) continue;
    const Vec3 c = p + radius * inward;
    const double cosine = (p - c).normalized().dot((points[contact] - c).normalized());
    if (cosine < std::cos(std::numbers::pi / 4)) centres.push_back(c);
  }
  return centres;
}

/// Largest distance from an extracted node to the medial-axis samples.
inline double worstMedialDistance(const Skeleton& extracted, const std::vector<Vec3>& medial) {
  const PointIndex index(medial);
  double worst = 0;
  for (const Vec3& node : extracted.nodes) {
    std::vector<double> squared;
    (void)index.nearestK(node, 1, &squared);
    worst = std::max(worst, std::sqrt(squared[0]));
  }
  return worst;
}

}  // namespace symskel::testfix
