// Per-node descriptors used by the filters: approximate SDF (§3.3.1) and distance profiles (§3.3.3).
#pragma once

#include "symskel/core/skeleton_graph.h"
#include "symskel/core/types.h"

#include <Eigen/Core>

#include <vector>

namespace symskel::core {

struct NodeFeatures {
  /// #N approximate SDF: mean Euclidean distance from the node to its associated surface points. A node with
  /// no associated point takes the value of the nearest node (along the skeleton) that has one.
  std::vector<double> sdf;
  double sdfMax = 0;
  std::vector<int> pointCount;  ///< #N points associated with each node
  /// #N by #T: geodesic distances from each node to all terminal nodes, sorted ascending (distance profile).
  Eigen::MatrixXd profiles;
  /// The maximal L2 difference between the profiles of two nodes, over all node pairs (§3.3.3's scale).
  double maxProfileDifference = 0;
};

/// `pointToNode` maps every point of `points` to a node of the skeleton that `geodesics` and `topology`
/// describe.
[[nodiscard]] NodeFeatures computeNodeFeatures(const std::vector<Vec3>& points, const std::vector<int>& pointToNode,
                                               const Skeleton& skeleton, const Eigen::MatrixXd& geodesics,
                                               const SkeletonTopology& topology);

}  // namespace symskel::core
