// Completed scans (§4.6 hole filling): the input points followed by the synthesized ones, with a per-point
// `synthesized` flag, in the point formats SymSkel reads back.
#pragma once

#include "symskel/core/types.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io {

class OutputGroup;  // output.h

/// How a completed scan is written as .xyz: with a header line naming a `synthesized` column (SymSkel reads the
/// flags back), or plain `x y z [nx ny nz]` rows that any tool reads (the flags are not kept).
enum class XyzLayout { Flagged, Plain };

/// Writes `cloud` by the extension of `path` with one flag per point (1 = made by completion, 0 = input):
/// .ply binary little-endian with `property uchar synthesized` (and normals, colours when present); .xyz ascii
/// with a header line `x y z [nx ny nz] synthesized` and one point per line (XyzLayout::Flagged), or plain rows
/// without header and flag (XyzLayout::Plain); .pcd ascii with FIELDS
/// x y z [normal_x normal_y normal_z] synthesized (SIZE 1, TYPE U). readPointCloud reads all three back (the flag
/// is an extra column it skips). Atomic (writeFileAtomically); throws OutputError for another extension, a flag
/// count that differs from the point count, or `path` being one of `protectedInputs`.
void writeFlaggedCloud(const std::filesystem::path& path, const core::PointCloud& cloud,
                       const std::vector<std::uint8_t>& synthesized,
                       const std::vector<std::filesystem::path>& protectedInputs = {},
                       XyzLayout xyz = XyzLayout::Flagged, OutputGroup* group = nullptr);

/// The `synthesized` flags of a file in one of the layouts above (PLY of any encoding with a vertex property
/// `synthesized`; .xyz whose header line names a `synthesized` column; ascii .pcd with a `synthesized` field), one
/// per point; empty if the file has no such column. Throws InputError for unreadable or malformed files.
[[nodiscard]] std::vector<std::uint8_t> readSynthesizedFlags(const std::filesystem::path& path);
/// readSynthesizedFlags on the bytes of a file already in memory, `name` standing for its path.
[[nodiscard]] std::vector<std::uint8_t> parseSynthesizedFlags(std::string_view bytes, const std::string& name);

}  // namespace symskel::io
