// A 3D kd-tree over a vector of points (nanoflann) for nearest-neighbour queries: the stages, the CLI and the
// test support all use it. The indexed vector must outlive the index.
//
// A cloud of kSpatialOrderFrom points or more is indexed through a copy of its points in Morton (Z-curve)
// order: the tree's build visits the points of each node, which in a scan's order are scattered through memory,
// and in the curve's order lie close together (the build takes less than half the time, ordering included:
// docs/results.md).
// Queries answer with the cloud's own indices either way; which of several equidistant points a query returns
// depends on the layout, which is why smaller clouds keep theirs.
#pragma once

#include "symskel/core/memory.h"
#include "symskel/core/types.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace symskel::core {

/// The cloud size from which PointIndex lays the points out along a Morton curve.
inline constexpr std::size_t kSpatialOrderFrom = 1'000'000;

/// The indices of `points` ordered along a Morton curve through their bounding box (21 bits per axis; ties by
/// index), or empty below kSpatialOrderFrom points.
[[nodiscard]] std::vector<unsigned int> spatialOrder(const std::vector<Vec3>& points);

class PointIndex {
 public:
  using Index = unsigned int;
  explicit PointIndex(const std::vector<Vec3>& points)
      : m_order(spatialOrder(points)),
        m_layout(laidOut(points, m_order)),
        m_adaptor{m_order.empty() ? points : m_layout},
        m_tree(3, m_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    m_tree.buildIndex();
  }
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  /// Index of the nearest point to `query` (the indexed set must not be empty).
  [[nodiscard]] int nearest(const Vec3& query) const {
    Index index = 0;
    double distanceSquared = 0;
    m_tree.knnSearch(query.data(), 1, &index, &distanceSquared);
    return original(index);
  }

  /// Up to k nearest points, closest first; squared distances in `distancesSquared` when given.
  [[nodiscard]] std::vector<int> nearestK(const Vec3& query, int k,
                                          std::vector<double>* distancesSquared = nullptr) const {
    const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(k), m_adaptor.points.size());
    std::vector<Index> indices(count);
    std::vector<double> d2(count);
    const std::size_t found = m_tree.knnSearch(query.data(), count, indices.data(), d2.data());
    std::vector<int> result(found);
    for (std::size_t k = 0; k < found; ++k) result[k] = original(indices[k]);
    if (distancesSquared != nullptr)
      *distancesSquared = std::vector<double>(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(found));
    return result;
  }

  /// The layout the tree is built on: point k of layout() is the cloud's point order()[k]. Both empty when the
  /// tree is built on the cloud's own vector (below kSpatialOrderFrom points).
  [[nodiscard]] const std::vector<Index>& order() const { return m_order; }
  [[nodiscard]] const std::vector<Vec3>& layout() const { return m_layout; }

  /// All points within `radius` of `query` (unordered).
  [[nodiscard]] std::vector<int> withinRadius(const Vec3& query, double radius) const {
    std::vector<std::pair<Index, double>> matches;
    nanoflann::SearchParams params;
    params.sorted = false;
    m_tree.radiusSearch(query.data(), radius * radius, matches, params);
    std::vector<int> result;
    result.reserve(matches.size());
    for (const auto& match : matches) result.push_back(original(match.first));
    return result;
  }

 private:
  [[nodiscard]] int original(Index index) const { return static_cast<int>(m_order.empty() ? index : m_order[index]); }
  [[nodiscard]] static std::vector<Vec3> laidOut(const std::vector<Vec3>& points, const std::vector<Index>& order) {
    std::vector<Vec3> layout;
    layout.reserve(order.size());
    adviseHugePages(layout.data(), order.size() * sizeof(Vec3));
    for (const Index k : order) layout.push_back(points[k]);
    return layout;
  }

  struct Adaptor {
    const std::vector<Vec3>& points;
    [[nodiscard]] std::size_t kdtree_get_point_count() const { return points.size(); }
    [[nodiscard]] double kdtree_get_pt(std::size_t index, std::size_t dim) const {
      return points[index][static_cast<int>(dim)];
    }
    template <class Box>
    bool kdtree_get_bbox(Box& /*box*/) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>, Adaptor, 3, Index>;

  std::vector<Index> m_order;  ///< the layout's point k is the cloud's point m_order[k]; empty: the cloud's own
  std::vector<Vec3> m_layout;  ///< the points in that order (empty with the cloud's own layout)
  Adaptor m_adaptor;
  Tree m_tree;
};

/// For each of `points` the index of its nearest among `sites` (as PointIndex::nearest: among equidistant sites
/// the one the tree's traversal meets first, deterministically), in parallel over the points; all -1 when there
/// are no sites. #points.
[[nodiscard]] std::vector<int> nearestSites(const std::vector<Vec3>& points, const std::vector<Vec3>& sites);

/// Mean distance of a point to its nearest other point at a distance (repeated points, as in merged scans, would
/// make it 0), over about 2,000 points spread evenly through `points`, which `index` indexes; 0 when none has one.
[[nodiscard]] inline double sampledMeanSpacing(const std::vector<Vec3>& points, const PointIndex& index) {
  const std::size_t stride = std::max<std::size_t>(1, points.size() / 2000);
  double sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    std::vector<double> squared;
    (void)index.nearestK(points[i], 8, &squared);
    const auto other = std::find_if(squared.begin(), squared.end(), [](double d) { return d > 0; });
    if (other == squared.end()) continue;
    sum += std::sqrt(*other);
    ++count;
  }
  return count > 0 ? sum / count : 0;
}

}  // namespace symskel::core
