// Hand edits of a curve skeleton and its point -> node map. The paper (§4.7) names a wrong skeleton as the main
// cause of failure; these let the user repair one. Each returns the edited skeleton with the map renumbered
// (points of a removed node become -1, unmapped) and throws ParameterError for an edit that does not apply.
#pragma once

#include "symskel/core/types.h"

#include <vector>

namespace symskel::core {

struct EditedSkeleton {
  Skeleton skeleton;
  std::vector<int> surfaceMap;  ///< empty if the input map was empty
};

/// Removes `node` and its edges.
[[nodiscard]] EditedSkeleton deleteNode(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int node);
/// Removes the edge {a, b}.
[[nodiscard]] EditedSkeleton deleteEdge(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int a, int b);
/// Adds the edge {a, b} (a != b, not already there).
[[nodiscard]] EditedSkeleton addEdge(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int a, int b);
/// Merges `b` into `a`: the node moves to their midpoint, b's edges move to a, b's points map to a.
[[nodiscard]] EditedSkeleton mergeNodes(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int a, int b);
/// Moves `node` to `position`.
[[nodiscard]] EditedSkeleton moveNode(const Skeleton& skeleton, const std::vector<int>& surfaceMap, int node,
                                      const Vec3& position);

}  // namespace symskel::core
