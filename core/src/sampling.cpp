#include "symskel/core/sampling.h"

#include <algorithm>
#include <limits>
#include <random>

namespace symskel::core {

SamplingResult farthestPointSampling(const std::vector<Vec3>& points, const SamplingOptions& options,
                                     ProgressSink* sink) {
  SamplingResult result;
  const int n = static_cast<int>(points.size());
  const int count = std::clamp(options.sampleCount, 0, n);
  if (count == 0) return result;
  result.indices.reserve(static_cast<std::size_t>(count));

  std::mt19937_64 rng(options.seed);
  int current = static_cast<int>(std::uniform_int_distribution<long long>(0, n - 1)(rng));
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  const int reportEvery = std::max(1, count / 50);
  for (int s = 0; s < count; ++s) {
    result.indices.push_back(current);
    const Vec3 c = points[current];
    double bestDistance = -1;
    int best = current;
    // Threads pay only on large clouds: a parallel region per pick costs more than a small cloud's loop.
#pragma omp parallel if (n > 100000)
    {
      double localBest = -1;
      int localIndex = current;
#pragma omp for nowait schedule(static)
      for (int i = 0; i < n; ++i) {
        const double d = (points[i] - c).squaredNorm();
        if (d < nearest[i]) nearest[i] = d;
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
    current = best;
    if (s % reportEvery == 0) {
      report(sink, static_cast<double>(s) / count, "sampling");
      if (isCancelled(sink)) {
        result.status = Status::Cancelled;
        return result;
      }
    }
  }
  return result;
}

}  // namespace symskel::core
