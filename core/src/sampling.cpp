#include "symskel/core/sampling.h"

#include "symskel/core/point_index.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

namespace symskel::core {

namespace {

/// The farthest point loop both samplings share: picks a seeded first point, then repeatedly the point farthest
/// from all picks so far (the lowest index on ties), until `count` picks or until no point is farther than
/// `stopRadius` (negative: never). `nearestPick`, when given, receives each point's nearest pick (#points).
/// `keepGoing(picks)` is asked after every pick; false stops with Cancelled. Returns the picks.
///
/// Exactly the picks of the textbook loop (every point's distance updated after every pick, O(count · points)),
/// in about O(points · log points): a pick c chosen at distance r from the earlier picks can only bring closer
/// the points within r of c (every point is within r of a pick already), so only that ball is visited
/// (kd-tree radius query), and the farthest point comes from a max-heap with lazy deletion: an entry is stale
/// when its distance is no longer the point's. At 1M points and 50K picks the textbook loop took minutes.
std::vector<int> farthestPoints(const std::vector<Vec3>& points, int count, double stopRadius, std::uint64_t seed,
                                std::vector<int>* nearestPick, const std::function<bool(int)>& keepGoing,
                                Status& status) {
  std::vector<int> picks;
  const int n = static_cast<int>(points.size());
  if (count <= 0 || n == 0) return picks;
  picks.reserve(static_cast<std::size_t>(std::min(count, n)));
  if (nearestPick != nullptr) nearestPick->assign(static_cast<std::size_t>(n), -1);
  const double stopSquared = stopRadius * stopRadius;

  std::mt19937_64 rng(seed);
  int current = static_cast<int>(std::uniform_int_distribution<long long>(0, n - 1)(rng));
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  const PointIndex index(points);
  // Max-heap of (squared distance, point): the larger distance first, then the lower index.
  using Entry = std::pair<double, int>;
  const auto lower = [](const Entry& a, const Entry& b) {
    return a.first < b.first || (a.first == b.first && a.second > b.second);
  };
  std::vector<Entry> heap;
  heap.reserve(static_cast<std::size_t>(n));
  const auto stale = [&](const Entry& e) { return e.first != nearest[e.second]; };
  std::vector<int> ball;
  while (static_cast<int>(picks.size()) < count) {
    const int pick = static_cast<int>(picks.size());
    picks.push_back(current);
    const Vec3 c = points[current];
    const auto update = [&](int i) {
      const double d = (points[i] - c).squaredNorm();
      if (d < nearest[i]) {
        nearest[i] = d;
        if (nearestPick != nullptr) (*nearestPick)[i] = pick;
        heap.emplace_back(d, i);
        std::push_heap(heap.begin(), heap.end(), lower);
      }
    };
    const double reach = nearest[current];  // r²: the largest distance of any point to the earlier picks
    if (std::isinf(reach)) {
      for (int i = 0; i < n; ++i) update(i);
    } else {
      // Slightly widened: the kd-tree sums the squares in its own order; `update` decides with the loop's.
      ball = index.withinRadius(c, std::sqrt(reach) * (1 + 1e-9));
      for (const int i : ball) update(i);
    }
    while (!heap.empty() && stale(heap.front())) {
      std::pop_heap(heap.begin(), heap.end(), lower);
      heap.pop_back();
    }
    // Stale entries are dropped lazily; past 4n of them the heap is rebuilt from the live ones.
    if (heap.size() > 4 * static_cast<std::size_t>(n)) {
      std::erase_if(heap, stale);
      std::make_heap(heap.begin(), heap.end(), lower);
    }
    if (!keepGoing(pick + 1)) {
      status = Status::Cancelled;
      return picks;
    }
    const double bestDistance = heap.empty() ? -1 : heap.front().first;
    if (heap.empty() || (stopRadius >= 0 && bestDistance <= stopSquared)) break;
    current = heap.front().second;
  }
  return picks;
}

}  // namespace

SamplingResult farthestPointSampling(const std::vector<Vec3>& points, const SamplingOptions& options,
                                     ProgressSink* sink) {
  SamplingResult result;
  const int count = std::clamp(options.sampleCount, 0, static_cast<int>(points.size()));
  const int reportEvery = std::max(1, count / 50);
  const auto keepGoing = [&](int picks) {
    if ((picks - 1) % reportEvery != 0) return true;
    report(sink, static_cast<double>(picks - 1) / count, "sampling");
    return !isCancelled(sink);
  };
  result.indices = farthestPoints(points, count, -1, options.seed, nullptr, keepGoing, result.status);
  return result;
}

BallCover farthestPointBalls(const std::vector<Vec3>& points, double radius, std::uint64_t seed, ProgressSink* sink) {
  BallCover cover;
  const auto keepGoing = [&](int picks) { return picks % 64 != 0 || !isCancelled(sink); };
  cover.centres =
      farthestPoints(points, static_cast<int>(points.size()), radius, seed, &cover.ball, keepGoing, cover.status);
  return cover;
}

}  // namespace symskel::core
