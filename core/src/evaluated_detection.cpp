#include "symskel/core/evaluated_detection.h"

#include "symskel/core/error.h"

#include <algorithm>

namespace symskel::core {

EvaluatedDetection evaluatedDetection(const std::vector<int>& samples, const std::vector<int>& partnerPoint,
                                      const std::vector<Region>& regions) {
  EvaluatedDetection detection;
  detection.samples = samples;
  const std::size_t m = detection.samples.size();
  detection.detectedPartner = partnerPoint;
  detection.detectedPartner.resize(m, -1);
  if (regions.empty()) return detection;
  detection.sampleRegion.assign(m, -1);
  detection.sampleOrbit.assign(m, -1);
  int maxId = -1;
  for (const Region& region : regions) maxId = std::max({maxId, region.id, region.partner});
  detection.regionCounterpart.assign(static_cast<std::size_t>(maxId) + 1, -1);
  for (const Region& region : regions) {
    if (region.id < 0) continue;
    detection.regionCounterpart[static_cast<std::size_t>(region.id)] =
        region.kind == RegionKind::Self ? region.id : region.partner;
    for (const int s : region.samples) {
      if (s < 0 || static_cast<std::size_t>(s) >= m) continue;
      detection.sampleRegion[static_cast<std::size_t>(s)] = region.id;
      detection.sampleOrbit[static_cast<std::size_t>(s)] = region.cluster;
    }
  }
  return detection;
}

EvaluatedDetection evaluatedDetection(const DetectionResult& result) {
  if (!result.sampling) throw InputError("evaluation: the detection result has no samples");
  static const std::vector<Region> kNoRegions;
  return evaluatedDetection(result.sampling->samples,
                            result.pointMap ? result.pointMap->partnerPoint : std::vector<int>{},
                            result.regions ? result.regions->regions : kNoRegions);
}

}  // namespace symskel::core
