// A detection in the form core::evaluateCorrespondence scores. One construction for every caller: `symskel sweep`
// and the Python module (from a pipeline result), `symskel eval` (from a result file) and the studio's Evaluation
// panel (from the stages it holds).
#pragma once

#include "symskel/core/evaluation.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/regions.h"

#include <vector>

namespace symskel::core {

/// `samples` (#M point indices), their detected partners (`partnerPoint`, #M point indices, -1 none; resized to
/// #M with -1, so an empty one means no point map) and, when there are `regions` (their `samples` are sample
/// indices), each sample's region, orbit (its region's cluster) and the regions' counterparts (itself for a
/// self-symmetric region, the partner for one of a pair). Regions with a negative id and sample indices out of
/// range are skipped.
[[nodiscard]] EvaluatedDetection evaluatedDetection(const std::vector<int>& samples,
                                                    const std::vector<int>& partnerPoint,
                                                    const std::vector<Region>& regions);

/// The same of a pipeline result. Throws InputError if the result has no sampling stage.
[[nodiscard]] EvaluatedDetection evaluatedDetection(const DetectionResult& result);

}  // namespace symskel::core
