// Skeleton-to-surface mapping (§3.1, §3.3.1): every input point is associated with one refined skeleton node.
#pragma once

#include "symskel/core/skeleton_refine.h"
#include "symskel/core/types.h"

#include <vector>

namespace symskel::core {

/// Each point's nearest refined node (Euclidean), the paper's fallback when the skeleton extraction did not
/// provide a mapping. #points.
[[nodiscard]] std::vector<int> nearestNodeMap(const std::vector<Vec3>& points, const std::vector<Vec3>& nodes);

/// Transfers a given point → input-node mapping to the refined skeleton: a point mapped to input node v goes
/// to the nearest refined node among v and the nodes inserted on v's bones, which keeps the extraction's
/// decision (which bone) and only refines where along it. Entries < 0 (unmapped) fall back to the nearest
/// refined node. Throws InputError if a node index is out of range or the sizes differ.
[[nodiscard]] std::vector<int> transferSurfaceMap(const std::vector<Vec3>& points, const RefinedSkeleton& refined,
                                                  const std::vector<int>& pointToInputNode);

}  // namespace symskel::core
