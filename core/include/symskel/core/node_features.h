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

/// The most profile entries the Distance-Profile step may compare: C(#N, 2) node pairs × #T terminals (the
/// profiles' scale and §3.3.3's filter each go over all node pairs). Real skeletons need at most a few million
/// (150–350 refined nodes, 5–20 terminals); a binary tree of depth 10 (a 65 kB skeleton file: 4,510 refined nodes,
/// 1,024 terminals) would need 10¹⁰, about 40 s, before another bound refused it (docs/cli.md: Limits).
inline constexpr double kMaxProfileTerms = 1e9;

/// C(#N, 2) × #T, what kMaxProfileTerms bounds.
[[nodiscard]] inline double profileTerms(int nodes, int terminals) { return 0.5 * nodes * (nodes - 1.0) * terminals; }

/// `pointToNode` maps every point of `points` to a node of the skeleton that `geodesics` and `topology`
/// describe.
[[nodiscard]] NodeFeatures computeNodeFeatures(const std::vector<Vec3>& points, const std::vector<int>& pointToNode,
                                               const Skeleton& skeleton, const Eigen::MatrixXd& geodesics,
                                               const SkeletonTopology& topology);

}  // namespace symskel::core
