#include "symskel/core/skeleton_edit.h"

#include "symskel/core/error.h"

#include <algorithm>
#include <string>
#include <utility>

namespace symskel::core {
namespace {

void checkNode(const Skeleton& skeleton, int node) {
  if (node < 0 || node >= skeleton.nodeCount()) {
    throw ParameterError("skeleton node " + std::to_string(node) + " does not exist (the skeleton has " +
                         std::to_string(skeleton.nodeCount()) + " nodes)");
  }
}

bool hasEdge(const Skeleton& skeleton, int a, int b) {
  return std::any_of(skeleton.edges.begin(), skeleton.edges.end(), [&](const std::pair<int, int>& edge) {
    return (edge.first == a && edge.second == b) || (edge.first == b && edge.second == a);
  });
}

// Drops `removed` from the nodes: the others keep their order, edges and map entries are renumbered, and points of
// `removed` take `mappedTo` (an old index, or -1).
EditedSkeleton withoutNode(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int removed, int mappedTo) {
  auto renumber = [removed](int node) { return node < removed ? node : node - 1; };
  EditedSkeleton out;
  for (int i = 0; i < skeleton.nodeCount(); ++i) {
    if (i != removed) out.skeleton.nodes.push_back(skeleton.nodes[i]);
  }
  for (const auto& [a, b] : skeleton.edges) {
    if (a == removed || b == removed) continue;
    out.skeleton.edges.emplace_back(renumber(a), renumber(b));
  }
  out.surfaceMap.reserve(surfaceMap.size());
  for (int node : surfaceMap) {
    if (node == removed) node = mappedTo;
    out.surfaceMap.push_back(node < 0 ? -1 : renumber(node));
  }
  return out;
}

}  // namespace

EditedSkeleton deleteNode(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int node) {
  checkNode(skeleton, node);
  if (skeleton.nodeCount() <= 2) throw ParameterError("a skeleton needs at least two nodes");
  return withoutNode(skeleton, surfaceMap, node, -1);
}

EditedSkeleton deleteEdge(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int a, int b) {
  checkNode(skeleton, a);
  checkNode(skeleton, b);
  if (!hasEdge(skeleton, a, b)) {
    throw ParameterError("there is no edge between nodes " + std::to_string(a) + " and " + std::to_string(b));
  }
  EditedSkeleton out{skeleton, surfaceMap};
  std::erase_if(out.skeleton.edges, [&](const std::pair<int, int>& edge) {
    return (edge.first == a && edge.second == b) || (edge.first == b && edge.second == a);
  });
  return out;
}

EditedSkeleton addEdge(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int a, int b) {
  checkNode(skeleton, a);
  checkNode(skeleton, b);
  if (a == b) throw ParameterError("an edge needs two different nodes");
  if (hasEdge(skeleton, a, b)) {
    throw ParameterError("nodes " + std::to_string(a) + " and " + std::to_string(b) + " are already connected");
  }
  EditedSkeleton out{skeleton, surfaceMap};
  out.skeleton.edges.emplace_back(a, b);
  return out;
}

EditedSkeleton mergeNodes(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int a, int b) {
  checkNode(skeleton, a);
  checkNode(skeleton, b);
  if (a == b) throw ParameterError("merging needs two different nodes");
  Skeleton moved = skeleton;
  moved.nodes[a] = 0.5 * (skeleton.nodes[a] + skeleton.nodes[b]);
  for (auto& [from, to] : moved.edges) {
    if (from == b) from = a;
    if (to == b) to = a;
  }
  // The edge {a, b} becomes a loop and goes; edges that now join the same two nodes twice go too.
  std::erase_if(moved.edges, [](const std::pair<int, int>& edge) { return edge.first == edge.second; });
  std::vector<std::pair<int, int>> unique;
  for (const auto& [from, to] : moved.edges) {
    const std::pair<int, int> key = std::minmax(from, to);
    if (std::find(unique.begin(), unique.end(), key) == unique.end()) unique.push_back(key);
  }
  moved.edges = std::move(unique);
  return withoutNode(moved, surfaceMap, b, a);
}

EditedSkeleton moveNode(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int node, const Vec3& position) {
  checkNode(skeleton, node);
  if (!position.allFinite()) throw ParameterError("a node position must be finite");
  EditedSkeleton out{skeleton, surfaceMap};
  out.skeleton.nodes[node] = position;
  return out;
}

}  // namespace symskel::core
