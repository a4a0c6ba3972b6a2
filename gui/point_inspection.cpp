#include "point_inspection.h"

namespace symskel::gui {

PointInspection inspectPoint(int point, const core::PointCloud& cloud, const std::vector<int>& pointToSample,
                             const core::DetectionResult& result, const Evaluation* evaluation) {
  PointInspection out;
  if (point < 0 || static_cast<std::size_t>(point) >= cloud.size()) return out;
  const auto p = static_cast<std::size_t>(point);
  out.point = point;
  out.position = cloud.points[p];
  if (p >= pointToSample.size() || !result.sampling) return out;
  const int sample = pointToSample[p];
  if (sample < 0 || static_cast<std::size_t>(sample) >= result.sampling->samples.size()) return out;
  const auto s = static_cast<std::size_t>(sample);
  out.sample = sample;
  out.samplePoint = result.sampling->samples[s];

  if (result.regions && s < result.regions->regionOfSample.size()) {
    out.region = result.regions->regionOfSample[s];
    const auto& regions = result.regions->regions;
    if (out.region >= 0 && static_cast<std::size_t>(out.region) < regions.size())
      out.regionPartner = regions[static_cast<std::size_t>(out.region)].partner;
  }
  if (result.pointMap && s < result.pointMap->partnerPoint.size()) {
    const int partner = result.pointMap->partnerPoint[s];
    if (partner >= 0 && static_cast<std::size_t>(partner) < cloud.size() && out.samplePoint >= 0 &&
        static_cast<std::size_t>(out.samplePoint) < cloud.size()) {
      out.partnerPoint = partner;
      out.partnerDistance =
          (cloud.points[static_cast<std::size_t>(partner)] - cloud.points[static_cast<std::size_t>(out.samplePoint)])
              .norm();
    }
  }
  // The evaluation scores the sampling it was computed for: only that one's errors describe this sample.
  if (evaluation != nullptr && evaluation->truth && evaluation->sampling == result.sampling &&
      s < evaluation->figures.sampleError.size()) {
    const auto& partners = evaluation->truth->map.partners;
    if (out.samplePoint >= 0 && static_cast<std::size_t>(out.samplePoint) < partners.size())
      out.truePartners = partners[static_cast<std::size_t>(out.samplePoint)];
    out.error = evaluation->figures.sampleError[s];
  }
  return out;
}

}  // namespace symskel::gui
