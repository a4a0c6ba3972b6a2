// Internal: nearest-neighbour queries over a vector of points (nanoflann), for the generator and the metrics.
#pragma once

#include "symskel/core/types.h"

#include <nanoflann.hpp>

#include <cmath>
#include <vector>

namespace symskel::testing::detail {

class PointIndex {
 public:
  explicit PointIndex(const std::vector<core::Vec3>& points)
      : m_adaptor{points}, m_tree(3, m_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    m_tree.buildIndex();
  }
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  /// The `k` nearest indexed points to `query` (k ≤ 2), closest first, with their distances.
  int nearest(const core::Vec3& query, int k, std::size_t* indices, double* distances) const {
    double squared[2];
    const auto found = m_tree.knnSearch(query.data(), static_cast<std::size_t>(k), indices, squared);
    for (std::size_t i = 0; i < found; ++i) distances[i] = std::sqrt(squared[i]);
    return static_cast<int>(found);
  }

  /// Index of the indexed point nearest to `query` (the set must not be empty).
  [[nodiscard]] int nearest(const core::Vec3& query) const {
    std::size_t index = 0;
    double distance = 0;
    nearest(query, 1, &index, &distance);
    return static_cast<int>(index);
  }

 private:
  struct Adaptor {
    const std::vector<core::Vec3>& points;
    [[nodiscard]] std::size_t kdtree_get_point_count() const { return points.size(); }
    [[nodiscard]] double kdtree_get_pt(std::size_t index, std::size_t dim) const {
      return points[index][static_cast<int>(dim)];
    }
    template <class Box>
    bool kdtree_get_bbox(Box& /*box*/) const {
      return false;
    }
  };
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>, Adaptor, 3, std::size_t>;

  Adaptor m_adaptor;
  Tree m_tree;
};

}  // namespace symskel::testing::detail
