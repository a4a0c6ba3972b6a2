#include "symskel/core/sampling.h"

#include <gtest/gtest.h>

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
