#include "symskel/core/skeleton_refine.h"

#include "symskel/core/skeleton_graph.h"

#include <algorithm>
#include <cmath>

namespace symskel::core {

RefinedSkeleton refineSkeleton(const Skeleton& skeleton, const RefineOptions& options) {
  RefinedSkeleton result;
  const Eigen::MatrixXd distances = geodesicDistances(skeleton);
  result.maxPathLength = distances.array().isFinite().select(distances.array(), 0.0).maxCoeff();
  result.spacing = options.spacingFraction * result.maxPathLength;

  Skeleton& refined = result.skeleton;
  refined.nodes = skeleton.nodes;
  result.inputNode.resize(skeleton.nodes.size());
  for (std::size_t i = 0; i < skeleton.nodes.size(); ++i) result.inputNode[i] = static_cast<int>(i);
  result.inputEdge.assign(skeleton.nodes.size(), -1);
  result.inputEdges = skeleton.edges;

  for (std::size_t e = 0; e < skeleton.edges.size(); ++e) {
    const auto [a, b] = skeleton.edges[e];
    const Vec3 pa = skeleton.nodes[a];
    const Vec3 pb = skeleton.nodes[b];
    const double length = (pb - pa).norm();
    const int segments = result.spacing > 0 ? std::max(1, static_cast<int>(std::lround(length / result.spacing))) : 1;
    int previous = a;
    for (int s = 1; s < segments; ++s) {
      const double t = static_cast<double>(s) / segments;
      const int id = refined.nodeCount();
      refined.nodes.push_back((1 - t) * pa + t * pb);
      result.inputNode.push_back(-1);
      result.inputEdge.push_back(static_cast<int>(e));
      refined.edges.emplace_back(previous, id);
      previous = id;
    }
    refined.edges.emplace_back(previous, b);
  }
  return result;
}

}  // namespace symskel::core
