// Ground-truth symmetric maps for `symskel eval`: the TOSCA/BCICP pair of vertex lists (X.vts + X.sym.vts) and
// a plain per-point partner list.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io {

struct SymmetryTruth {
  /// #points: each point's true partners (0-based), several where the truth lists the point in several pairs
  /// (TOSCA's lists repeat vertices), empty for points without one.
  std::vector<std::vector<int>> partners;
  std::size_t pairCount = 0;       ///< pairs (.vts lines) or points with a partner (plain file) read
  std::vector<std::string> files;  ///< the files read
};

/// Reads a ground truth for a cloud of `pointCount` points. Two formats, by name:
/// - `X.vts` (or `X.sym.vts`): line i of X.vts and line i of X.sym.vts name two 1-based vertices that are
///   partners of each other (TOSCA/BCICP, Ren et al. 2018). The other file is found next to the given one
///   unless `partnerList` names it. Both lists must have the same number of lines.
/// - anything else: one line per point (non-blank lines, '#' starts a comment), the 0-based index of the
///   point's partner, -1 for none.
/// Throws InputError "FILE:LINE: what was expected" for a non-integer, an index out of range, a wrong line
/// count, and "FILE: ..." for a missing partner list.
[[nodiscard]] SymmetryTruth readSymmetryTruth(const std::filesystem::path& path, std::size_t pointCount,
                                              const std::optional<std::filesystem::path>& partnerList = std::nullopt);

/// The two formats of readSymmetryTruth on files already in memory, the names standing for their paths: a pair of
/// vertex lists (`vertices` = X.vts, `partners` = X.sym.vts) and a plain partner list.
[[nodiscard]] SymmetryTruth parseVertexListPair(std::string_view vertices, const std::string& name,
                                                std::string_view partners, const std::string& partnerName,
                                                std::size_t pointCount);
[[nodiscard]] SymmetryTruth parsePartnerList(std::string_view text, const std::string& name, std::size_t pointCount);

/// A per-point part labelling for `symskel eval --parts` (the limbs with their side: trunk, left arm, right arm, …),
/// against which the detected orbits and regions are scored: one line per point (non-blank lines, '#' starts a
/// comment), the point's part as an integer 0 … 999999, -1 for a point in no part. Throws InputError
/// "FILE:LINE: what was expected" for a non-integer, a label out of range or a wrong line count.
[[nodiscard]] std::vector<int> readPartLabels(const std::filesystem::path& path, std::size_t pointCount);
[[nodiscard]] std::vector<int> parsePartLabels(std::string_view text, const std::string& name, std::size_t pointCount);
/// The text parsePartLabels reads: a header comment and one label per line.
[[nodiscard]] std::string formatPartLabels(const std::vector<int>& labels);
/// The partner list of a TOSCA vertex list: X.vts ↔ X.sym.vts, or nothing if `path` does not end in .vts.
[[nodiscard]] std::optional<std::filesystem::path> partnerVertexList(const std::filesystem::path& path);

}  // namespace symskel::io
