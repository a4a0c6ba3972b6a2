#include "symskel/core/node_features.h"

#include <algorithm>
#include <limits>

namespace symskel::core {

NodeFeatures computeNodeFeatures(const std::vector<Vec3>& points, const std::vector<int>& pointToNode,
                                 const Skeleton& skeleton, const Eigen::MatrixXd& geodesics,
                                 const SkeletonTopology& topology) {
  const int n = skeleton.nodeCount();
  NodeFeatures features;

  // §3.3.1 approximate SDF: mean distance from a node to its associated surface points.
  std::vector<double> sum(n, 0.0);
  features.pointCount.assign(n, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int v = pointToNode[i];
    if (v < 0 || v >= n) continue;
    sum[v] += (points[i] - skeleton.nodes[v]).norm();
    ++features.pointCount[v];
  }
  features.sdf.assign(n, 0.0);
  for (int v = 0; v < n; ++v) {
    if (features.pointCount[v] > 0) features.sdf[v] = sum[v] / features.pointCount[v];
  }
  // Nodes with no associated point (short bones, holes) take the SDF of the geodesically nearest node that
  // has points, so they neither pass nor fail the Similarity filter by accident.
  for (int v = 0; v < n; ++v) {
    if (features.pointCount[v] > 0) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int u = 0; u < n; ++u) {
      if (features.pointCount[u] > 0 && geodesics(v, u) < best) {
        best = geodesics(v, u);
        features.sdf[v] = features.sdf[u];
      }
    }
  }
  features.sdfMax = features.sdf.empty() ? 0.0 : *std::max_element(features.sdf.begin(), features.sdf.end());

  // §3.3.3 distance profiles: sorted geodesic distances to all terminal nodes.
  const int t = static_cast<int>(topology.terminals.size());
  features.profiles.resize(n, t);
  std::vector<double> row(t);
  for (int v = 0; v < n; ++v) {
    for (int k = 0; k < t; ++k) row[k] = geodesics(v, topology.terminals[k]);
    std::sort(row.begin(), row.end());
    for (int k = 0; k < t; ++k) features.profiles(v, k) = row[k];
  }
  double maxDifference = 0;
#pragma omp parallel for reduction(max : maxDifference) schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      maxDifference = std::max(maxDifference, (features.profiles.row(i) - features.profiles.row(j)).norm());
    }
  }
  features.maxProfileDifference = maxDifference;
  return features;
}

}  // namespace symskel::core
