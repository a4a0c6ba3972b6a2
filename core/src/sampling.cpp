#include "symskel/core/sampling.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <random>

namespace symskel::core {

namespace {

/// The farthest point loop both samplings share: picks a seeded first point, then repeatedly the point farthest
/// from all picks so far (the lowest index on ties), until `count` picks or until no point is farther than
/// `stopRadius` (negative: never). `nearestPick`, when given, receives each point's nearest pick (#points).
/// `keepGoing(picks)` is asked after every pick; false stops with Cancelled. Returns the picks.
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
  while (static_cast<int>(picks.size()) < count) {
    const int pick = static_cast<int>(picks.size());
    picks.push_back(current);
    const Vec3 c = points[current];
    double bestDistance = -1;
    int best = current;
    // Threads pay only on large clouds: a parallel region per pick costs more than a small cloud's loop.
#pragma omp parallel if (n > 50000)
    {
      double localBest = -1;
      int localIndex = current;
#pragma omp for nowait schedule(static)
      for (int i = 0; i < n; ++i) {
        const double d = (points[i] - c).squaredNorm();
        if (d < nearest[i]) {
          nearest[i] = d;
          if (nearestPick != nullptr) (*nearestPick)[i] = pick;
        }
        if (nearest[i] > localBest) {
          localBest = nearest[i];
          localIndex = i;
        }
      }
#pragma omp critical
      {
        if (localBest > bestDistance || (localBest == bestDistance && localIndex < best)) {
          bestDistance = localBest;
          best = localIndex;
        }
      }
    }
    if (!keepGoing(pick + 1)) {
      status = Status::Cancelled;
      return picks;
    }
    if (stopRadius >= 0 && bestDistance <= stopSquared) break;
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
