// Curve-skeleton extraction from the level sets of an intrinsic function: the discrete Reeb graph of the average
// geodesic distance (Hilaga, Shinagawa, Kohmura, Kunii, "Topology matching for fully automatic similarity
// estimation of 3D shapes", SIGGRAPH 2001; level-set skeletons after Verroust & Lazarus, "Extracting skeletal
// curves from 3D scattered data", 1999/2000). Not in Jiang et al. 2013, whose skeletons come from Laplacian
// contraction (Cao et al. 2010, skeleton_extraction.h).
//
// Why a second extractor: the average geodesic distance f(p) = mean_q g(p, q) is intrinsic, so an intrinsic
// symmetry T keeps it, f(T(p)) = f(p), and the level sets of f, hence the skeleton's nodes, come in mirrored pairs
// whatever the pose. Its cross-sections are centred by construction, and nothing in it is iterative or seeded, so
// it does not flip on rounding as the contraction's stopping rule and ball sampling do. Its weakness is the kNN
// graph's bridges where parts touch; a bridge turns the Reeb graph's tree into a graph with a cycle, and the
// cycle is cut at its weakest link (fewest graph edges), where the contact is.
#pragma once

#include "symskel/core/progress.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/types.h"

#include <array>
#include <vector>

namespace symskel::core {

/// The level-set skeleton of `points` and the map of every point to its node (the component of its level it lies
/// in; −1 for points outside the graph's largest connected piece, which a note reports). `contracted` holds each
/// point's node position. The junctions need no repair (skeleton_junctions.h): a junction node is the centroid of
/// the cross-section where the parts meet, and the contraction's repair moved them off it (measured on the real
/// benchmark: mean rate at 5% of the level-set candidate 0.69 → 0.53 with it). With `triangles` (0-based vertex
/// indices of `points`) the geodesics run on the mesh's edges instead of the kNN graph, which knows touching parts
/// apart. Throws InputError for fewer than 4·(k + 1) points or non-finite coordinates and
/// ParameterError for options out of range. Progress stage: "level sets".
[[nodiscard]] SkeletonExtraction extractLevelSetSkeleton(const std::vector<Vec3>& points,
                                                         const LevelSetOptions& options = {},
                                                         ProgressSink* sink = nullptr,
                                                         const std::vector<std::array<int, 3>>* triangles = nullptr);

}  // namespace symskel::core
