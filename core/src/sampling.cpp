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

/// The farthest of n positions, kept as the farthest of each block of kBlock consecutive positions and a
/// tournament tree over the blocks (both farthest point loops use it). `Farther(a, b)` orders positions (-1 for
/// none loses); a block's leaf is set by rescan or by the caller (setLeaf, then raise or rebuild).
template <class Farther>
class BlockMaxima {
 public:
  static constexpr int kBlock = 1024;
  BlockMaxima(int n, Farther farther) : m_n(n), m_blocks((n + kBlock - 1) / kBlock), m_farther(farther) {
    while (m_leaves < m_blocks) m_leaves *= 2;
    m_winner.assign(2 * static_cast<std::size_t>(m_leaves), -1);  // node k's children are 2k and 2k + 1
  }
  [[nodiscard]] int blocks() const { return m_blocks; }
  [[nodiscard]] int begin(int b) const { return b * kBlock; }
  [[nodiscard]] int end(int b) const { return std::min(m_n, (b + 1) * kBlock); }
  [[nodiscard]] int leaf(int b) const { return m_winner[m_leaves + b]; }
  [[nodiscard]] int farthest() const { return m_winner[1]; }
  void setLeaf(int b, int position) { m_winner[m_leaves + b] = position; }
  /// The tree above block b's leaf, after it changed.
  void raise(int b) {
    for (int node = (m_leaves + b) / 2; node >= 1; node /= 2) combine(node);
  }
  /// The whole tree from its leaves.
  void rebuild() {
    for (int node = m_leaves - 1; node >= 1; --node) combine(node);
  }
  /// Block b's farthest position found anew, and the tree above it.
  void rescan(int b) {
    int farthest = -1;
    for (int i = begin(b); i < end(b); ++i)
      if (m_farther(i, farthest)) farthest = i;
    setLeaf(b, farthest);
    raise(b);
  }

 private:
  void combine(int node) {
    const int l = m_winner[2 * node], r = m_winner[2 * node + 1];
    m_winner[node] = m_farther(l, r) ? l : r;
  }
  int m_n, m_blocks, m_leaves = 1;
  Farther m_farther;
  std::vector<int> m_winner;
};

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
/// comes from the maxima of blocks of consecutive points, kept in a tournament tree: a block is rescanned only
/// when its farthest point came closer. (A max-heap of all points did the same with a push per point that came
/// closer, each a cache miss in a heap of the cloud's size: most of the sampling of 10M points.)
std::vector<int> farthestPoints(const std::vector<Vec3>& points, int count, double stopRadius, std::uint64_t seed,
                                std::vector<int>* nearestPick, const std::function<bool(int)>& keepGoing,
                                Status& status, const PointIndex* givenIndex = nullptr) {
  std::vector<int> picks;
  const int n = static_cast<int>(points.size());
  if (count <= 0 || n == 0) return picks;
  picks.reserve(static_cast<std::size_t>(std::min(count, n)));
  if (nearestPick != nullptr) nearestPick->assign(static_cast<std::size_t>(n), -1);
  const double stopSquared = stopRadius * stopRadius;

  std::mt19937_64 rng(seed);
  int current = static_cast<int>(std::uniform_int_distribution<long long>(0, n - 1)(rng));
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  // The farther point, the lower index on ties.
  const auto farther = [&](int a, int b) {
    return b < 0 || (a >= 0 && (nearest[a] > nearest[b] || (nearest[a] == nearest[b] && a < b)));
  };
  // Ball phase: each block's farthest point and the farthest of all (filled when the scan phase ends).
  BlockMaxima maxima(n, farther);
  std::vector<char> dirty;
  std::vector<int> dirtyBlocks;
  std::unique_ptr<PointIndex> builtIndex;  // built when the scan phase ends, unless one is given
  const PointIndex* index = nullptr;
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
      // points than change); 1/256 was the fastest share on 1M points (docs/results.md).
      constexpr long long kScanShare = 256;
      if (changed * kScanShare < n) {
        if (givenIndex == nullptr) builtIndex = std::make_unique<PointIndex>(points);
        index = givenIndex != nullptr ? givenIndex : builtIndex.get();
        dirty.assign(static_cast<std::size_t>(maxima.blocks()), 0);
        for (int b = 0; b < maxima.blocks(); ++b) maxima.rescan(b);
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
          // Only the block's farthest point coming closer can change the block's maximum (distances only fall).
          const int b = i / maxima.kBlock;
          if (maxima.leaf(b) == i && dirty[b] == 0) dirty[b] = 1, dirtyBlocks.push_back(b);
        }
      }
      for (const int b : dirtyBlocks) {
        maxima.rescan(b);
        dirty[b] = 0;
      }
      dirtyBlocks.clear();
      best = maxima.farthest();
      bestDistance = nearest[best];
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

/// The same picks as farthestPoints for a large cloud, from its points in Morton order (`order`, `layout`: the
/// cloud's point order[k] is layout[k]) cut into blocks of consecutive points with their bounding boxes. A pick
/// can only bring closer the points of a block whose box is nearer to it than the block's farthest point is to
/// the earlier picks, so only those blocks are scanned (all of them at first, a few around the pick later), in
/// parallel; the farthest point comes from the block maxima in a tournament tree. No kd-tree is needed, and the
/// scan reads consecutive memory (a several times faster sampling of 10M points than farthestPoints':
/// docs/results.md).
std::vector<int> farthestPointsInBlocks(const std::vector<Vec3>& points, const std::vector<unsigned int>& order,
                                        const std::vector<Vec3>& layout, int count, std::uint64_t seed,
                                        const std::function<bool(int)>& keepGoing, Status& status) {
  std::vector<int> picks;
  const int n = static_cast<int>(layout.size());
  if (count <= 0 || n == 0) return picks;
  picks.reserve(static_cast<std::size_t>(std::min(count, n)));
  std::mt19937_64 rng(seed);
  int current = static_cast<int>(std::uniform_int_distribution<long long>(0, n - 1)(rng));
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  // Layout positions compared as farthestPoints compares points: the farther, then the lower cloud index.
  const auto farther = [&](int a, int b) {
    return b < 0 || (a >= 0 && (nearest[a] > nearest[b] || (nearest[a] == nearest[b] && order[a] < order[b])));
  };
  BlockMaxima maxima(n, farther);
  const int blocks = maxima.blocks();
  std::vector<Vec3> low(static_cast<std::size_t>(blocks)), high(static_cast<std::size_t>(blocks));
  for (int b = 0; b < blocks; ++b) {
    low[b] = high[b] = layout[static_cast<std::size_t>(maxima.begin(b))];
    for (int k = maxima.begin(b); k < maxima.end(b); ++k)
      low[b] = low[b].cwiseMin(layout[k]), high[b] = high[b].cwiseMax(layout[k]);
    maxima.setLeaf(b, maxima.begin(b));  // every distance is still infinite
  }
  maxima.rebuild();
  std::vector<char> changed(static_cast<std::size_t>(blocks), 0);
  while (static_cast<int>(picks.size()) < count) {
    const int pick = static_cast<int>(picks.size());
    picks.push_back(current);
    const Vec3 c = points[current];
#pragma omp parallel for schedule(dynamic, 16)
    for (int b = 0; b < blocks; ++b) {
      changed[b] = 0;
      // The box's squared distance to c is at most any of its points' (with a margin for the order of the sums).
      const double gap = (c - c.cwiseMax(low[b]).cwiseMin(high[b])).squaredNorm();
      if (gap > nearest[maxima.leaf(b)] * (1 + 1e-9)) continue;
      int farthest = -1;
      for (int k = maxima.begin(b); k < maxima.end(b); ++k) {
        const double d = (layout[k] - c).squaredNorm();
        if (d < nearest[k]) nearest[k] = d, changed[b] = 1;
        if (farther(k, farthest)) farthest = k;
      }
      maxima.setLeaf(b, farthest);  // each thread its own blocks' leaves; the tree is raised below, serially
    }
    for (int b = 0; b < blocks; ++b)
      if (changed[b] != 0) maxima.raise(b);
    if (!keepGoing(pick + 1)) {
      status = Status::Cancelled;
      return picks;
    }
    current = static_cast<int>(order[maxima.farthest()]);
  }
  return picks;
}

}  // namespace

SamplingResult farthestPointSampling(const std::vector<Vec3>& points, const SamplingOptions& options,
                                     ProgressSink* sink, const PointIndex* index) {
  SamplingResult result;
  const int count = std::clamp(options.sampleCount, 0, static_cast<int>(points.size()));
  const int reportEvery = std::max(1, count / 50);
  const auto keepGoing = [&](int picks) {
    if ((picks - 1) % reportEvery != 0) return true;
    report(sink, static_cast<double>(picks - 1) / count, "sampling");
    return !isCancelled(sink);
  };
  if (points.size() >= kSpatialOrderFrom) {
    // The tree's Morton layout where one is given, else one of its own.
    std::vector<unsigned int> order;
    std::vector<Vec3> layout;
    if (index == nullptr || index->order().empty()) {
      order = spatialOrder(points);
      layout.reserve(order.size());
      for (const unsigned int k : order) layout.push_back(points[k]);
    }
    const bool given = order.empty();
    result.indices = farthestPointsInBlocks(points, given ? index->order() : order, given ? index->layout() : layout,
                                            count, options.seed, keepGoing, result.status);
  } else {
    result.indices = farthestPoints(points, count, -1, options.seed, nullptr, keepGoing, result.status, index);
  }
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
