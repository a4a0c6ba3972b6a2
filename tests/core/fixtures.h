// Small hand-checkable fixtures for the core stage tests.
#pragma once

#include "symskel/core/types.h"
#include "symskel/testing/skeletons.h"

#include <Eigen/Dense>

#include <cmath>
#include <random>

namespace symskel::testfix {

using core::Skeleton;
using core::Vec3;

/// A "Y": junction 0 at the origin, arms to 1 (−1, 1, 0) and 2 (1, 1, 0), stem to 3 (0, −1.5, 0). Nodes 1 and 2
/// are mirror images (x → −x).
inline Skeleton ySkeleton() {
  Skeleton s;
  s.nodes = {Vec3(0, 0, 0), Vec3(-1, 1, 0), Vec3(1, 1, 0), Vec3(0, -1.5, 0)};
  s.edges = {{0, 1}, {0, 2}, {0, 3}};
  return s;
}

/// A stick figure symmetric in x: pelvis 0, chest 1, head 2, left/right hands 3/4, left/right feet 5/6.
inline Skeleton stickFigure() {
  Skeleton s;
  s.nodes = {Vec3(0, 0, 0),     Vec3(0, 1, 0),       Vec3(0, 1.5, 0),   Vec3(-0.9, 0.6, 0),
             Vec3(0.9, 0.6, 0), Vec3(-0.3, -1.1, 0), Vec3(0.3, -1.1, 0)};
  s.edges = {{0, 1}, {1, 2}, {1, 3}, {1, 4}, {0, 5}, {0, 6}};
  return s;
}

using symskel::testing::densified;

/// Points on tubes of `radius` around every bone of `skeleton` (about `perUnit` points per unit length),
/// seeded; the head bone (the edge to node `headNode`) gets twice the radius.
inline std::vector<Vec3> tubeCloud(const Skeleton& skeleton, double radius, int perUnit, unsigned seed = 7,
                                   int headNode = -1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> points;
  for (const auto& [a, b] : skeleton.edges) {
    const Vec3 pa = skeleton.nodes[a];
    const Vec3 pb = skeleton.nodes[b];
    const Vec3 axis = (pb - pa).normalized();
    Vec3 u = axis.unitOrthogonal();
    Vec3 v = axis.cross(u);
    const double r = (a == headNode || b == headNode) ? 2 * radius : radius;
    const int count = static_cast<int>((pb - pa).norm() * perUnit);
    for (int k = 0; k < count; ++k) {
      const double t = unit(rng);
      const double angle = 2 * M_PI * unit(rng);
      points.push_back(pa + t * (pb - pa) + r * (std::cos(angle) * u + std::sin(angle) * v));
    }
  }
  return points;
}

}  // namespace symskel::testfix
