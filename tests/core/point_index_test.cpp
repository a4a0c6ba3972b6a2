#include "symskel/core/point_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

namespace symskel::core {
namespace {

// A sphere's surface with every tenth point repeated (equidistant answers), as a scan in no spatial order.
std::vector<Vec3> shuffledSphere(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::vector<Vec3> points;
  while (points.size() < n) {
    const Vec3 p = Vec3(g(rng), g(rng), g(rng)).normalized();
    points.push_back(p);
    if (points.size() % 10 == 0 && points.size() < n) points.push_back(p);
  }
  std::shuffle(points.begin(), points.end(), rng);
  return points;
}

std::vector<double> bruteDistances(const std::vector<Vec3>& points, const Vec3& query) {
  std::vector<double> d(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) d[i] = (points[i] - query).squaredNorm();
  return d;
}

TEST(PointIndex, SpatialOrderIsAPermutationFromItsThresholdOn) {
  EXPECT_TRUE(spatialOrder(shuffledSphere(kSpatialOrderFrom - 1, 1)).empty());
  const std::vector<Vec3> points = shuffledSphere(kSpatialOrderFrom, 1);
  std::vector<unsigned int> order = spatialOrder(points);
  ASSERT_EQ(order.size(), points.size());
  // Neighbours along the curve are close in space: far closer on average than points taken at random.
  double along = 0;
  for (std::size_t k = 1; k < order.size(); ++k) along += (points[order[k]] - points[order[k - 1]]).norm();
  EXPECT_LT(along / static_cast<double>(order.size()), 0.05);
  std::sort(order.begin(), order.end());
  for (std::size_t k = 0; k < order.size(); ++k) ASSERT_EQ(order[k], k);
}

TEST(PointIndex, AnswersInTheCloudsIndicesInEitherLayout) {
  for (const std::size_t n : {std::size_t{20000}, kSpatialOrderFrom + 5000}) {
    const std::vector<Vec3> points = shuffledSphere(n, 2);
    const PointIndex index(points);
    std::mt19937 rng(3);
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    for (int q = 0; q < 40; ++q) {
      const Vec3 query = points[pick(rng)] * 1.01 + Vec3(1e-3, -2e-3, 0) * q;
      const std::vector<double> d = bruteDistances(points, query);
      std::vector<double> sorted = d;
      std::partial_sort(sorted.begin(), sorted.begin() + 8, sorted.end());

      const int nearest = index.nearest(query);
      EXPECT_DOUBLE_EQ(d[static_cast<std::size_t>(nearest)], sorted[0]) << n << " points, query " << q;
      std::vector<double> squared;
      const std::vector<int> k = index.nearestK(query, 8, &squared);
      ASSERT_EQ(k.size(), 8u);
      for (std::size_t j = 0; j < k.size(); ++j) {
        EXPECT_DOUBLE_EQ(d[static_cast<std::size_t>(k[j])], sorted[j]);
        EXPECT_DOUBLE_EQ(squared[j], sorted[j]);
      }
      const double radius = std::sqrt(sorted[7]) * 1.5;
      const std::vector<int> ball = index.withinRadius(query, radius);
      std::set<int> expected;
      for (std::size_t i = 0; i < n; ++i)
        if (d[i] <= radius * radius * (1 - 1e-12)) expected.insert(static_cast<int>(i));
      const std::set<int> found(ball.begin(), ball.end());
      for (const int i : expected) EXPECT_TRUE(found.count(i)) << "point " << i << " missing, query " << q;
      for (const int i : found) EXPECT_LE(d[static_cast<std::size_t>(i)], radius * radius * (1 + 1e-12));
    }
  }
}

}  // namespace
}  // namespace symskel::core
