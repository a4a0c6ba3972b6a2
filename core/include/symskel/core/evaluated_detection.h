// A pipeline result in the form core::evaluateCorrespondence scores (the same form `symskel eval` builds from a
// result file): for `symskel sweep`, which scores detections it ran itself.
#pragma once

#include "symskel/core/evaluation.h"
#include "symskel/core/pipeline.h"

namespace symskel::core {

/// The samples, their detected partners (pointMap->partnerPoint; all -1 without a point map) and, when the
/// result has regions, each sample's region, orbit (its region's cluster) and the regions' counterparts (itself
/// for a self-symmetric region, the partner for one of a pair). Throws InputError if the result has no sampling
/// stage.
[[nodiscard]] EvaluatedDetection evaluatedDetection(const DetectionResult& result);

}  // namespace symskel::core
