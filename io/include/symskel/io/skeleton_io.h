// Reading and writing curve skeletons and skeleton-to-surface maps.
#pragma once

#include "symskel/core/types.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io {

class OutputGroup;  // output.h

/// Reads a skeleton by extension / name: .cg (`# D:3 NV:n NE:m`, `v x y z`, `e i j`, 1-based), .obj (`v` +
/// `l` polylines), .ply (vertex + edge elements), .polylines.txt (CGAL: `n x1 y1 z1 … xn yn zn` per line,
/// shared end points merged), .swc (`id type x y z radius parent`), .tgf (`id x y z`, `#`, `a b`), .skeleton
/// (`id x y z parent`, parent -1 = root), .csv / .json (Kinect v1/v2 and Azure Kinect joint sets, bones from the
/// SDK's hierarchy: joint_skeleton.h). Throws InputError naming file and line for malformed content,
/// out-of-range or 0-based indices in a 1-based format, self-loops, NaN/inf. Connectivity is checked by the
/// pipeline (core::validateSkeleton), not here.
[[nodiscard]] core::Skeleton readSkeleton(const std::filesystem::path& path);
/// readSkeleton on the bytes of a file already in memory: `name` gives the format and names the file in messages.
[[nodiscard]] core::Skeleton parseSkeleton(std::string_view bytes, const std::string& name);

/// Writes `.cg` (1-based) or `.ply` (vertex + edge elements) by extension, atomically (with a `group`: staged in
/// it, output.h).
void writeSkeleton(const std::filesystem::path& path, const core::Skeleton& skeleton,
                   const std::vector<std::filesystem::path>& protectedInputs = {}, OutputGroup* group = nullptr);
/// Empty when writeSkeleton can write `path`'s format; otherwise why not (checked before any work is done).
[[nodiscard]] std::string skeletonWriteProblem(const std::filesystem::path& path);

/// A skeleton-to-surface map: one integer per line, the 0-based input skeleton node of each point in order,
/// -1 for an unmapped point. Throws InputError if the count differs from `pointCount` or a value is malformed.
[[nodiscard]] std::vector<int> readSurfaceMap(const std::filesystem::path& path, std::size_t pointCount, int nodeCount);
[[nodiscard]] std::vector<int> parseSurfaceMap(std::string_view text, const std::string& name, std::size_t pointCount,
                                               int nodeCount);
void writeSurfaceMap(const std::filesystem::path& path, const std::vector<int>& pointToNode,
                     const std::vector<std::filesystem::path>& protectedInputs = {}, OutputGroup* group = nullptr);

}  // namespace symskel::io
