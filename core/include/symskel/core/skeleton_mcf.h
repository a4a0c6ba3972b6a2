// Curve skeletons of closed triangle meshes by mean curvature flow: Tagliasacchi, Alhashim, Olson, Zhang, "Mean
// curvature skeletons", SGP 2012, as CGAL implements it (Surface_mesh_skeletonization, Debian's libcgal-dev; GPL).
// Not in Jiang et al. 2013. The flow contracts the surface along its own connectivity, so parts that touch in space
// (a hand on a hip) stay apart, which no neighbourhood of the points alone can promise.
#pragma once

#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/types.h"

#include <array>
#include <vector>

namespace symskel::core {

/// The mean curvature skeleton of the closed triangle mesh (`points`, `triangles`: 0-based vertex indices), with
/// CGAL's default parameters, run in the mesh's principal frame (types.h: CGAL's lengths are relative to the
/// axis-aligned box, which would turn with the mesh). Every vertex maps to the skeleton node its surface collapsed to;
/// `contracted` holds that node's position. Throws InputError for a mesh that is not a closed 2-manifold (a border,
/// a face CGAL cannot add, a vertex in no face), or fewer than 4 vertices.
[[nodiscard]] SkeletonExtraction extractMeanCurvatureSkeleton(const std::vector<Vec3>& points,
                                                              const std::vector<std::array<int, 3>>& triangles);

}  // namespace symskel::core
