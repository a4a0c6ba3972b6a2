#include "symskel/core/surface_map.h"

#include "symskel/core/error.h"
#include "symskel/core/point_index.h"

#include <limits>
#include <string>

namespace symskel::core {

std::vector<int> nearestNodeMap(const std::vector<Vec3>& points, const std::vector<Vec3>& nodes) {
  return nearestSites(points, nodes);
}

std::vector<int> transferSurfaceMap(const std::vector<Vec3>& points, const RefinedSkeleton& refined,
                                    const std::vector<int>& pointToInputNode) {
  if (pointToInputNode.size() != points.size()) {
    throw InputError("surface map: " + std::to_string(pointToInputNode.size()) + " entries for " +
                     std::to_string(points.size()) + " points; expected one node index per point");
  }
  const int inputNodes = static_cast<int>(refined.nodeOfInput.size());
  // Per input node: its refined node (itself, or for a node the decimation dropped the kept one it joined) and
  // the refined nodes inserted on the bones of a kept node.
  std::vector<std::vector<int>> candidates(static_cast<std::size_t>(inputNodes));
  for (int v = 0; v < inputNodes; ++v) candidates[v].push_back(refined.nodeOfInput[v]);
  for (std::size_t r = 0; r < refined.inputEdge.size(); ++r) {
    const int e = refined.inputEdge[r];
    if (e < 0) continue;
    candidates[refined.inputEdges[e].first].push_back(static_cast<int>(r));
    candidates[refined.inputEdges[e].second].push_back(static_cast<int>(r));
  }
  const auto& nodes = refined.skeleton.nodes;
  const PointIndex index(nodes);
  std::vector<int> map(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int v = pointToInputNode[i];
    if (v >= inputNodes) {
      throw InputError("surface map: entry " + std::to_string(i + 1) + " names node " + std::to_string(v) +
                       " but the skeleton has " + std::to_string(inputNodes) + " nodes (0-based)");
    }
    if (v < 0) {
      map[i] = index.nearest(points[i]);
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (int r : candidates[v]) {
      const double d = (nodes[r] - points[i]).squaredNorm();
      if (d < best) {
        best = d;
        map[i] = r;
      }
    }
  }
  return map;
}

}  // namespace symskel::core
