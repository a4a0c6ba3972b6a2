// "Standard K-means clustering in the space of SFE" (§3.6): seeded k-means++ with restarts, in parallel and
// independent of the thread count.
#include "spectral_internal.h"

#include "symskel/core/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace symskel::core::spectral_detail {

namespace {

constexpr int kKMeansIterations = 300;
constexpr double kInertiaTieTolerance = 1e-9;  // k-means distances and inertias closer than this (relative) tie

}  // namespace

// Portable draws from the engine (the std distributions differ between standard libraries).
Index drawIndex(std::mt19937_64& rng, Index n) { return static_cast<Index>(rng() % static_cast<std::uint64_t>(n)); }
double drawUnit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Clustering {
  std::vector<int> labels;
  double inertia = std::numeric_limits<double>::infinity();
};

double squaredDistance(const RowMatrix& x, Index i, const RowMatrix& centres, Index c) {
  double sum = 0;
  for (Index d = 0; d < x.cols(); ++d) {
    const double diff = x(i, d) - centres(c, d);
    sum += diff * diff;
  }
  return sum;
}

// One k-means++ seeding followed by Lloyd iterations until no label changes.
Clustering lloyd(const RowMatrix& x, Index k, std::mt19937_64& rng) {
  const Index n = x.rows();
  const bool parallel = n * k * x.cols() > 2000000;  // below this a fork per Lloyd step costs more than it saves
  RowMatrix centres(k, x.cols());
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  centres.row(0) = x.row(drawIndex(rng, n));
  for (Index c = 1; c < k; ++c) {
#pragma omp parallel for schedule(static) if (parallel)
    for (Index i = 0; i < n; ++i) nearest[i] = std::min(nearest[i], squaredDistance(x, i, centres, c - 1));
    double total = 0;
    for (const double d : nearest) total += d;
    Index pick = n - 1;
    if (total > 0) {
      const double target = drawUnit(rng) * total;
      double sum = 0;
      for (Index i = 0; i < n; ++i) {
        sum += nearest[i];
        if (sum > target) {
          pick = i;
          break;
        }
      }
    } else {
      pick = drawIndex(rng, n);
    }
    centres.row(c) = x.row(pick);
  }

  Clustering out;
  out.labels.assign(static_cast<std::size_t>(n), -1);
  std::vector<double> distance(static_cast<std::size_t>(n));
  double previousInertia = std::numeric_limits<double>::infinity();
  Index reseeds = 0;  // bounded, so that clusters emptied again and again cannot keep Lloyd going
  for (int iteration = 0; iteration < kKMeansIterations; ++iteration) {
    Index changed = 0;
#pragma omp parallel for schedule(static) reduction(+ : changed) if (parallel)
    for (Index i = 0; i < n; ++i) {
      // Ties keep the current cluster, so that Lloyd's inertia strictly falls and the loop ends; distances equal
      // up to rounding are ties (a sample on the mirror plane of a symmetric embedding is equidistant from two
      // mirror centres, and the last digit must not choose).
      Index best = out.labels[i] >= 0 ? out.labels[i] : 0;
      double bestDistance = squaredDistance(x, i, centres, best);
      for (Index c = 0; c < k; ++c) {
        const double d = squaredDistance(x, i, centres, c);
        if (d < bestDistance * (1 - kInertiaTieTolerance)) bestDistance = d, best = c;
      }
      distance[i] = bestDistance;
      if (out.labels[i] != best) out.labels[i] = static_cast<int>(best), ++changed;
    }
    double inertia = 0;
    for (const double d : distance) inertia += d;
    // Lloyd's inertia never rises; stop when it no longer falls noticeably (reseeding empty clusters could cycle,
    // and near-coincident SFE points otherwise creep for hundreds of iterations).
    if (changed == 0 || inertia >= previousInertia * (1 - 1e-6)) break;
    previousInertia = inertia;
    centres.setZero();
    std::vector<Index> members(static_cast<std::size_t>(k), 0);
    for (Index i = 0; i < n; ++i) {
      centres.row(out.labels[i]) += x.row(i);
      ++members[out.labels[i]];
    }
    for (Index c = 0; c < k; ++c) {
      if (members[c] > 0) {
        centres.row(c) /= static_cast<double>(members[c]);
        continue;
      }
      // An empty cluster takes the point farthest from its centre (from a cluster that can spare it).
      Index far = -1;
      for (Index i = 0; i < n; ++i)
        if (members[out.labels[i]] > 1 && distance[i] > 0 && (far < 0 || distance[i] > distance[far])) far = i;
      if (far < 0 || reseeds == k) continue;
      ++reseeds;
      centres.row(c) = x.row(far);
      --members[out.labels[far]];
      ++members[c];
      out.labels[far] = static_cast<int>(c);
      distance[far] = 0;
    }
  }
  out.inertia = 0;
  for (const double d : distance) out.inertia += d;
  return out;
}

// Labels renumbered in order of first appearance, so that the smallest sample of cluster 0 precedes that of 1…
int relabelByFirstSample(std::vector<int>& labels) {
  std::vector<int> map;
  for (int& label : labels) {
    if (label < 0) continue;
    if (static_cast<std::size_t>(label) >= map.size()) map.resize(static_cast<std::size_t>(label) + 1, -1);
    if (map[label] < 0)
      map[label] = static_cast<int>(std::count_if(map.begin(), map.end(), [](int m) { return m >= 0; }));
    label = map[label];
  }
  return static_cast<int>(std::count_if(map.begin(), map.end(), [](int m) { return m >= 0; }));
}

// Seeded k-means++ with restarts; false when cancelled between restarts.
bool kMeansRows(const RowMatrix& x, int clusters, int restarts, std::uint64_t seed, ProgressSink* sink,
                std::vector<int>& labels) {
  const Index n = x.rows();
  labels.clear();
  if (n == 0) return true;
  const Index k = std::min<Index>(clusters, n);
  // The restarts run in parallel, each from its own engine (seeded by the seed and the restart's number), so
  // that the result does not depend on the threads; the winner is chosen in restart order afterwards.
  std::vector<Clustering> runs(static_cast<std::size_t>(restarts));
  std::vector<char> done(static_cast<std::size_t>(restarts), 0);
  ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 1) if (n * k * x.cols() > 20000)
  for (int r = 0; r < restarts; ++r) {
    if (isCancelled(sink)) continue;
    failure.run([&] {
      std::mt19937_64 rng(seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(r));
      runs[r] = lloyd(x, k, rng);
      done[r] = 1;
    });
  }
  failure.rethrow();
  Clustering best;
  for (int r = 0; r < restarts; ++r) {
    if (done[r] == 0) return false;
    // A restart must be lower by more than rounding: a mirror-symmetric embedding has optima in symmetric
    // pairs of equal inertia, and a last-digit difference would pick between them (the dense and the sparse
    // spectral paths, isometric to 1e-11, then disagreed on 28 of 300 samples).
    if (runs[r].inertia < best.inertia * (1 - kInertiaTieTolerance)) best = std::move(runs[r]);
  }
  labels = std::move(best.labels);
  relabelByFirstSample(labels);
  return true;
}

}  // namespace symskel::core::spectral_detail
