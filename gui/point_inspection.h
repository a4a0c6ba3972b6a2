// What the studio shows about one picked point of the cloud: where it is, its region, the partner the detection
// maps it to and, with a ground truth, the true partner and the error. The point-level map is defined on the FPS
// samples (§3.5), so a point is inspected through its nearest sample, as the view colours it.
#pragma once

#include "document.h"

#include "symskel/core/pipeline.h"
#include "symskel/core/types.h"

#include <vector>

namespace symskel::gui {

struct PointInspection {
  int point = -1;  ///< the picked cloud point, -1: nothing to show
  core::Vec3 position{0, 0, 0};
  int sample = -1;                ///< its nearest sample (the view's colouring), -1 without a sampling of this cloud
  int samplePoint = -1;           ///< the sample's cloud point
  int region = -1;                ///< the sample's region, -1 for none
  int regionPartner = -1;         ///< the other region of its pair, -1 for a self-symmetric region
  int partnerPoint = -1;          ///< the sample's detected counterpart (cloud point), -1 for none
  double partnerDistance = 0;     ///< |sample − partner| in the cloud's units
  std::vector<int> truePartners;  ///< the sample point's true partners (empty without a ground truth)
  /// The sample's error against the truth, a fraction of the diagonal as the evaluation measures it; negative when
  /// not evaluated (no truth, no true partner), infinite when no detected partner lies within reach.
  double error = -1;
};

/// Inspects `point` of `cloud`. `pointToSample` is the view's nearest-sample map of the cloud (empty if there is no
/// sampling of it); `result` and `evaluation` (may be null) are used only where they belong to that sampling.
[[nodiscard]] PointInspection inspectPoint(int point, const core::PointCloud& cloud,
                                           const std::vector<int>& pointToSample, const core::DetectionResult& result,
                                           const Evaluation* evaluation);

}  // namespace symskel::gui
