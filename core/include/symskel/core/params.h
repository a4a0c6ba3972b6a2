// Every parameter of the pipeline in one place: the options of each stage, and a table naming them (for
// `symskel params`, `--set NAME=VALUE`, parameter files, the studio's panels and session files).
#pragma once

#include "symskel/core/completion_options.h"
#include "symskel/core/confidence.h"
#include "symskel/core/electors.h"
#include "symskel/core/point_map.h"
#include "symskel/core/regions.h"
#include "symskel/core/sampling.h"
#include "symskel/core/scm.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/skeleton_refine.h"
#include "symskel/core/spectral.h"
#include "symskel/core/voting.h"

#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace symskel::core {

struct Params {
  /// Only used for a cloud without a skeleton (`symskel skeletonize`, `detect` without --skeleton, the studio's
  /// "Extract skeleton"): Cao et al. 2010, which the paper cites for its skeletons.
  SkeletonExtractionOptions extraction;
  RefineOptions refine;
  SamplingOptions sampling;
  SimilarityOptions similarity;
  BranchOptions branch;
  ProfileOptions profile;
  SupportOptions support;
  VoteOptions vote;
  ScmOptions scm;
  PointMapOptions pointMap;
  SpectralOptions spectral;
  RegionOptions regions;
  ConfidenceOptions confidence;
  /// Only used by hole filling (§4.6: `symskel complete`, the studio's Completion panel), not by the detection.
  CompletionOptions completion;
  friend bool operator==(const Params&, const Params&) = default;
};

/// The method exactly as printed, wherever SymSkel's defaults depart from it (for comparisons): support over
/// all pairs, signed Eq. 2, vote threshold 0.1, no axis nodes, kNN neighbourhoods over Π_e, Eq. 3 as printed
/// with σ = 0.01, the raw SCM, the point map by SCM argmax.
[[nodiscard]] Params paperParams();

/// "default" (SymSkel's measured defaults) or "paper"; throws ParameterError otherwise.
[[nodiscard]] Params presetParams(std::string_view name);

enum class ParamType { Bool, Int, Double, Choice };
using ParamValue = std::variant<bool, long long, double, std::string>;

struct ParamInfo {
  std::string name;  ///< dotted, e.g. "similarity.threshold"
  ParamType type = ParamType::Double;
  std::string unit;                  ///< e.g. "× SDFmax", "samples", "" for plain numbers
  std::string section;               ///< the paper section, e.g. "§3.3.1"
  std::string description;           ///< one line
  std::string paperValue;            ///< the paper's value, or "silent" where it gives none, "—" beyond the paper
  std::vector<std::string> choices;  ///< for Choice
  double min = 0;                    ///< inclusive bounds for Int and Double
  double max = 0;
  std::function<ParamValue(const Params&)> get;
  std::function<void(Params&, const ParamValue&)> set;
};

/// The table of all parameters, in pipeline order.
[[nodiscard]] std::vector<ParamInfo> parameterTable();

/// The entry named `name`; throws ParameterError naming the closest known names otherwise.
[[nodiscard]] ParamInfo findParameter(std::string_view name);

/// Parses `text` for `info` (true/false/1/0/on/off, integers, decimals, choice names) and checks bounds;
/// throws ParameterError with the name and what was expected.
[[nodiscard]] ParamValue parseParameterValue(const ParamInfo& info, std::string_view text);

/// Checks the type and bounds of `value` for `info` and stores it; throws ParameterError otherwise.
void setParameter(Params& params, const ParamInfo& info, const ParamValue& value);
/// findParameter + parseParameterValue + setParameter.
void setParameter(Params& params, std::string_view name, std::string_view text);

[[nodiscard]] std::string formatParameterValue(const ParamValue& value);

}  // namespace symskel::core
