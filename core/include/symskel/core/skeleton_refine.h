// §3.1 skeleton refinement: insert nodes on the bones until adjacent nodes are about
// spacingFraction × (maximal path length) apart.
#pragma once

#include "symskel/core/types.h"

#include <vector>

namespace symskel::core {

struct RefineOptions {
  double spacingFraction = 0.01;  ///< §3.1: node spacing as a fraction of the maximal skeleton path length
  friend bool operator==(const RefineOptions&, const RefineOptions&) = default;
};

struct RefinedSkeleton {
  Skeleton skeleton;           ///< the refined skeleton; its first nodes are the input nodes, in order
  std::vector<int> inputNode;  ///< per refined node: its input node index, or -1 for an inserted node
  std::vector<int> inputEdge;  ///< per refined node: the input edge it was inserted on, -1 for input nodes
  std::vector<std::pair<int, int>> inputEdges;  ///< the input skeleton's edges (what inputEdge refers to)
  double spacing = 0;                           ///< the target spacing h (same unit as the coordinates)
  double maxPathLength = 0;  ///< the maximal geodesic distance between two nodes of the input skeleton
};

/// Each bone of length L is split into max(1, round(L / h)) equal segments. The input must be valid
/// (see validateSkeleton). The maximal path length is invariant under refinement.
[[nodiscard]] RefinedSkeleton refineSkeleton(const Skeleton& skeleton, const RefineOptions& options);

}  // namespace symskel::core
