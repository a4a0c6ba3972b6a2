#include "symskel/core/sampling.h"

#include "symskel/core/point_index.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>

namespace symskel::core {

namespace {

/// The farthest point loop both samplings share: picks a seeded first point, then repeatedly the point farthest
/// from all picks so far (the lowest index on ties), until `count` picks or until no point is farther than
/// `stopRadius` (negative: never). `nearestPick`, when given, receives each point's nearest pick (#points).
/// `keepGoing(picks)` is asked after every pick; false stops with Cancelled. Returns the picks.
///
/// Exactly the picks of the textbook loop, which updates every point's distance after every pick: O(count ·
/// points), 5·10¹⁰ distances for 50K picks of 1M points. That loop runs only while a pick still brings many points
/// closer (the first picks, whose balls cover much of the cloud; it is a cheap parallel scan). Then: a pick c
/// chosen at distance r from the earlier picks can only bring closer the points within r of c (every point is
/// within r of a pick already), so only that ball is visited (kd-tree radius query), and the farthest point
/// comes from a max-heap with lazy deletion (an entry is stale when its distance is no longer the point's).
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
  // Max-heap of (squared distance, point): the larger distance first, then the lower index.
  using Entry = std::pair<double, int>;
  const auto lower = [](const Entry& a, const Entry& b) {
    return a.first < b.first || (a.first == b.first && a.second > b.second);
  };
  const auto stale = [&](const Entry& e) { return e.first != nearest[e.second]; };
  std::vector<Entry> heap;
  std::unique_ptr<PointIndex> index;  // built when the scan phase ends
  std::vector<int> ball;
  while (static_cast<int>(picks.size()) < count) {
    const int pick = static_cast<int>(picks.size());
    picks.push_back(current);
    const Vec3 c = points[current];
    double bestDistance = -1;
    int best = current;
    if (index == nullptr) {
      // Scan phase: the textbook loop.
      long long changed = 0;
#pragma omp parallel if (n > 50000)
      {
        double localBest = -1;
        int localIndex = current;
        long long localChanged = 0;
#pragma omp for nowait schedule(static)
        for (int i = 0; i < n; ++i) {
          const double d = (points[i] - c).squaredNorm();
          if (d < nearest[i]) {
            nearest[i] = d;
            if (nearestPick != nullptr) (*nearestPick)[i] = pick;
            ++localChanged;
          }
          if (nearest[i] > localBest) {
            localBest = nearest[i];
            localIndex = i;
          }
        }
#pragma omp critical
        {
          changed += localChanged;
          if (localBest > bestDistance || (localBest == bestDistance && localIndex < best)) {
            bestDistance = localBest;
            best = localIndex;
          }
        }
      }
      // Once a pick changes fewer than 1/kScanShare of the points, visiting balls pays (the balls hold many more
      // points than change). Measured, 1M points, 2K picks: 16 → 12–17 s, 256 → 12 s, 1024 → 17 s (load 5).
      constexpr long long kScanShare = 256;
      if (changed * kScanShare < n) {
        index = std::make_unique<PointIndex>(points);
        heap.reserve(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) heap.emplace_back(nearest[i], i);
        std::make_heap(heap.begin(), heap.end(), lower);
      }
    } else {
      // Ball phase. r² is the largest distance of any point to the earlier picks; the ball is slightly widened
      // (the kd-tree sums the squares in its own order; the update decides with the scan's expression).
      const double reach = nearest[current];
      ball = index->withinRadius(c, std::sqrt(reach) * (1 + 1e-9));
      for (const int i : ball) {
        const double d = (points[i] - c).squaredNorm();
        if (d < nearest[i]) {
          nearest[i] = d;
          if (nearestPick != nullptr) (*nearestPick)[i] = pick;
          heap.emplace_back(d, i);
          std::push_heap(heap.begin(), heap.end(), lower);
        }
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
      if (!heap.empty()) bestDistance = heap.front().first, best = heap.front().second;
    }
    if (!keepGoing(pick + 1)) {
      status = Status::Cancelled;
      return picks;
    }
    if (bestDistance < 0 || (stopRadius >= 0 && bestDistance <= stopSquared)) break;
    current = best;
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
