#include "symskel/core/sampling.h"

#include "symskel/core/point_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

namespace symskel::core {
namespace {

std::vector<Vec3> randomCube(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  return points;
}

TEST(FarthestPointSampling, PicksDistinctWellSpreadPoints) {
  const auto points = randomCube(5000, 3);
  const SamplingResult result = farthestPointSampling(points, {200, 11});
  ASSERT_EQ(result.indices.size(), 200u);
  EXPECT_EQ(std::set<int>(result.indices.begin(), result.indices.end()).size(), 200u);
  // Covering radius: every point is near a sample; and no two samples are closer than the covering radius.
  double cover = 0;
  for (const Vec3& p : points) {
    double nearest = 1e9;
    for (int s : result.indices) nearest = std::min(nearest, (points[s] - p).norm());
    cover = std::max(cover, nearest);
  }
  double separation = 1e9;
  for (std::size_t i = 0; i < result.indices.size(); ++i) {
    for (std::size_t j = i + 1; j < result.indices.size(); ++j) {
      separation = std::min(separation, (points[result.indices[i]] - points[result.indices[j]]).norm());
    }
  }
  EXPECT_LT(cover, 0.25);
  EXPECT_GE(separation, 0.5 * cover);  // FPS's 2-approximation property, with slack for the last pick
}

TEST(FarthestPointSampling, IsSeededAndClamped) {
  const auto points = randomCube(300, 4);
  EXPECT_EQ(farthestPointSampling(points, {50, 5}).indices, farthestPointSampling(points, {50, 5}).indices);
  EXPECT_NE(farthestPointSampling(points, {50, 5}).indices, farthestPointSampling(points, {50, 6}).indices);
  EXPECT_EQ(farthestPointSampling(points, {1000, 5}).indices.size(), 300u);
}

// The textbook farthest point loop (every distance updated after every pick; lowest index on ties), as the
// reference the kd-tree and heap implementation must reproduce pick for pick.
std::vector<int> textbookFarthestPoints(const std::vector<Vec3>& points, int count, double stopRadius,
                                        std::uint64_t seed, std::vector<int>* nearestPick) {
  const int n = static_cast<int>(points.size());
  std::mt19937_64 rng(seed);
  int current = static_cast<int>(std::uniform_int_distribution<long long>(0, n - 1)(rng));
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  if (nearestPick != nullptr) nearestPick->assign(static_cast<std::size_t>(n), -1);
  std::vector<int> picks;
  while (static_cast<int>(picks.size()) < count) {
    const int pick = static_cast<int>(picks.size());
    picks.push_back(current);
    double best = -1;
    int bestIndex = current;
    for (int i = 0; i < n; ++i) {
      const double d = (points[i] - points[current]).squaredNorm();
      if (d < nearest[i]) {
        nearest[i] = d;
        if (nearestPick != nullptr) (*nearestPick)[i] = pick;
      }
      if (nearest[i] > best) best = nearest[i], bestIndex = i;
    }
    if (stopRadius >= 0 && best <= stopRadius * stopRadius) break;
    current = bestIndex;
  }
  return picks;
}

// A grid (many exactly tied distances), its points repeated (zero distances) and shuffled, plus noise points.
std::vector<Vec3> tiedCloud(unsigned seed) {
  std::vector<Vec3> points;
  for (int x = 0; x < 12; ++x)
    for (int y = 0; y < 12; ++y)
      for (int z = 0; z < 3; ++z) points.emplace_back(x, y, 0.5 * z);
  const std::size_t grid = points.size();
  for (std::size_t i = 0; i < grid; i += 7) points.push_back(points[i]);
  std::mt19937 rng(seed);
  std::shuffle(points.begin(), points.end(), rng);
  for (const Vec3& p : randomCube(300, seed)) points.push_back(12.0 * p);
  return points;
}

TEST(FarthestPointSampling, ReproducesTheTextbookLoopPickForPick) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    for (const auto& points : {randomCube(3000, seed), tiedCloud(seed)}) {
      const int n = static_cast<int>(points.size());
      for (const int count : {1, 2, 50, 400, n}) {
        EXPECT_EQ(farthestPointSampling(points, {count, seed}).indices,
                  textbookFarthestPoints(points, count, -1, seed, nullptr))
            << "seed " << seed << ", " << n << " points, " << count << " picks";
      }
      for (const double radius : {0.0, 0.05, 0.3, 2.0}) {
        const BallCover cover = farthestPointBalls(points, radius, seed);
        std::vector<int> ball;
        EXPECT_EQ(cover.centres, textbookFarthestPoints(points, n, radius, seed, &ball)) << "radius " << radius;
        EXPECT_EQ(cover.ball, ball) << "radius " << radius;
      }
    }
  }
}

// A cloud large enough for the index's Morton layout and for the ball phase, given the index or not: the same
// picks as the textbook loop (which needs no index).
TEST(FarthestPointSampling, AGivenIndexInMortonLayoutGivesTheTextbookPicks) {
  // An integer lattice in shuffled order: many points lie exactly equally far from the picks, and which of them has
  // the lower cloud index (the textbook's tie-break) has nothing to do with their places along the Morton curve.
  std::vector<Vec3> points;
  for (int x = 0; x < 101; ++x)
    for (int y = 0; y < 100; ++y)
      for (int z = 0; z < 100; ++z) points.emplace_back(x, y, z);
  ASSERT_GE(points.size(), kSpatialOrderFrom);
  std::mt19937 shuffle(7);
  std::shuffle(points.begin(), points.end(), shuffle);
  const PointIndex index(points);
  const std::vector<int> textbook = textbookFarthestPoints(points, 600, -1, 4, nullptr);
  EXPECT_EQ(farthestPointSampling(points, {600, 4}, nullptr, &index).indices, textbook);
  EXPECT_EQ(farthestPointSampling(points, {600, 4}).indices, textbook);
}

class CancelAfter : public ProgressSink {
 public:
  void report(double, std::string_view) override { ++m_reports; }
  [[nodiscard]] bool cancelled() const override { return m_reports > 2; }

 private:
  int m_reports = 0;
};

TEST(FarthestPointSampling, StopsWhenCancelled) {
  const auto points = randomCube(20000, 5);
  CancelAfter sink;
  const SamplingResult result = farthestPointSampling(points, {5000, 1}, &sink);
  EXPECT_EQ(result.status, Status::Cancelled);
  EXPECT_LT(result.indices.size(), 5000u);
}

}  // namespace
}  // namespace symskel::core
