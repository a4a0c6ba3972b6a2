// What several commands share: output checks before any work, the parameter resolution (preset, file, --set), the
// mesh mode option.
#pragma once

#include "arguments.h"

#include "symskel/core/params.h"
#include "symskel/core/skeleton_choice.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/io/cloud_io.h"

#include <array>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace symskel::cli {

/// Fails before any work if `output` would replace an input, is not a regular file (a folder, a device, FIFO or
/// socket: UsageError, exit 2; the null device is allowed) or its folder does not exist, so that a long run does not
/// end in an error that was known from the start. io checks the inputs again when writing.
/// "-" is standard output: nothing to check.
void checkOutputPath(const std::string& output, const std::vector<std::filesystem::path>& inputs,
                     const std::string& option);

/// Where a command's summary goes: stderr when one of its outputs is standard output ("-"), else stdout; each line
/// passed through terminalSafe (the file names it quotes may hold control bytes).
[[nodiscard]] std::ostream& summaryStream(const std::vector<std::optional<std::string>>& outputs);

[[nodiscard]] bool sameFile(const std::string& a, const std::string& b);

/// The bundled samples (elephant.obj, elephant.tgf, ...): resources/samples when run from a checkout's root, else
/// share/symskel/samples beside the executable's folder (the build tree and the installed package alike).
[[nodiscard]] std::filesystem::path bundledSamples();

/// The preset, then the parameter file, then each --set in command-line order.
[[nodiscard]] core::Params resolveParams(const ParsedOptions& options);

[[nodiscard]] io::MeshMode parseMeshMode(const std::string& text);

/// core::chooseSkeleton (the candidate skeletons extracted and detected, the one whose map is most trusted kept)
/// with progress on stderr (unless `quiet`); `triangles`, a mesh's faces, serve the level-set candidate. An
/// InputError names `cloudPath`. The status is Cancelled after Ctrl-C.
[[nodiscard]] core::SkeletonChoice extractWithProgress(const core::PointCloud& cloud, const std::string& cloudPath,
                                                       const core::Params& params, bool quiet,
                                                       const std::vector<std::array<int, 3>>* triangles = nullptr);

/// One line on the candidates of a choice ("10 candidates (contraction seeds 1-9, level sets), confidence 0.61 0.78
/// …; kept seed 2 (…)"), empty for a single extraction.
[[nodiscard]] std::string describeChoice(const core::SkeletonChoice& choice);

}  // namespace symskel::cli
