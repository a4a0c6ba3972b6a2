// The result JSON contract (`"format": "symskel-result", "version": 1`) and parameter files.
#pragma once

#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/skeleton_choice.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io {

class OutputGroup;  // output.h

/// Provenance written next to the result.
struct ResultSource {
  std::string cloudPath;
  std::string skeletonPath;
  std::string surfaceMapPath;  ///< empty if none
  std::size_t pointCount = 0;
  /// The labelled PLY written with this result (empty: none) and the run's id, which that file's
  /// "comment symskel run ID" repeats: a result and labels of different runs can be told apart.
  std::string labelsPath;
  std::string run;
};

/// Writes the result JSON (docs/cli.md: "Result JSON"): format, version, source, params (every value used, by
/// the names of core::parameterTable()), skeleton {nodes, edges} (refined), symmetric_node_pairs [[i,j,votes]],
/// axis_nodes, samples, sample_nodes, clusters, regions [{id, kind, partner, cluster, samples (input indices)}],
/// point_pairs [[i,j]] (input indices), stats {...}, timings_ms {preprocess, electors, vote, scm, point_map,
/// spectral, regions, total}.
/// With `choice` (the skeleton was extracted), also skeleton_choice {rule, kept, candidates [{method, seed, nodes,
/// terminals, junctions, confidence, agreement, error}]}; null otherwise. With a labels path in `source`, also
/// outputs {labels, run}. With a `group`, staged in it (output.h).
/// The text writeResultJson writes (the Python module returns it parsed).
[[nodiscard]] std::string formatResultJson(const core::DetectionResult& result, const ResultSource& source,
                                           const core::SkeletonChoice* choice = nullptr);
void writeResultJson(const std::filesystem::path& path, const core::DetectionResult& result, const ResultSource& source,
                     const std::vector<std::filesystem::path>& protectedInputs = {},
                     const core::SkeletonChoice* choice = nullptr, OutputGroup* group = nullptr);

/// What later tools (eval, completion) need back from a result file.
struct StoredResult {
  ResultSource source;  ///< provenance: the cloud and point count the detection ran on
  core::Params params;
  core::Skeleton skeleton;
  std::vector<std::array<double, 3>> symmetricNodePairs;  ///< i, j, votes
  std::vector<int> axisNodes;
  std::vector<int> samples;
  std::vector<int> sampleNodes;
  std::vector<int> clusters;
  std::vector<core::Region> regions;  ///< samples as input point indices
  std::vector<std::pair<int, int>> pointPairs;
};
[[nodiscard]] StoredResult readResultJson(const std::filesystem::path& path);
/// readResultJson on the text of a file already in memory, `name` standing for its path.
[[nodiscard]] StoredResult parseResultJson(std::string_view text, const std::string& name);

/// Parameter file: a JSON object of "name": value (numbers, booleans, choice strings), names as in
/// core::parameterTable(), or nested {"similarity": {"threshold": 0.05}}; an optional "preset" key
/// ("default" or "paper") applies first. Throws InputError when the file cannot be read (missing, not a regular
/// file, too large) and ParameterError, naming the file, for anything wrong with what it says (syntax, nesting,
/// unknown names, values of the wrong type or out of range).
[[nodiscard]] core::Params readParamsJson(const std::filesystem::path& path, const core::Params& base);
[[nodiscard]] core::Params parseParamsJson(std::string_view text, const std::string& name, const core::Params& base);
void writeParamsJson(const std::filesystem::path& path, const core::Params& params,
                     const std::vector<std::filesystem::path>& protectedInputs = {});
/// `symskel params`: every parameter with default, paper value, unit, section, description, type, choices,
/// bounds, as a JSON document.
[[nodiscard]] std::string parameterTableJson(const core::Params& defaults);
/// `symskel params --format markdown`: the same table as Markdown for the parameter reference (docs/parameters.md), one
/// table per stage (the name's prefix), with the values of both presets side by side.
[[nodiscard]] std::string parameterTableMarkdown(const core::Params& defaults, const core::Params& paper);

}  // namespace symskel::io
