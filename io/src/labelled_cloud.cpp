#include "symskel/io/labelled_cloud.h"

#include "symskel/core/point_index.h"

#include <cstdint>
#include <vector>

namespace symskel::io {
namespace {

int entry(const std::vector<int>* values, std::size_t index) {
  return values != nullptr && index < values->size() ? (*values)[index] : -1;
}

}  // namespace

PointAttributes labelledAttributes(const core::PointCloud& cloud, const core::DetectionResult& result) {
  const std::size_t pointCount = cloud.size();
  PointAttributes attributes;
  attributes.label.assign(pointCount, -1);
  attributes.region.assign(pointCount, -1);
  attributes.partner.assign(pointCount, -1);

  const std::vector<int>* labels = result.regions    ? &result.regions->clusterOfSample
                                   : result.spectral ? &result.spectral->labels
                                                     : nullptr;
  const std::vector<int>* regions = result.regions ? &result.regions->regionOfSample : nullptr;
  const std::vector<int>* partners = result.pointMap ? &result.pointMap->partnerPoint : nullptr;

  if (result.sampling && !result.sampling->samples.empty()) {
    const std::vector<int>& samples = result.sampling->samples;
    std::vector<core::Vec3> positions;
    positions.reserve(samples.size());
    for (const int point : samples) positions.push_back(cloud.points.at(static_cast<std::size_t>(point)));

    const std::vector<int> nearest = core::nearestSites(cloud.points, positions);
    for (std::size_t point = 0; point < pointCount; ++point) {
      attributes.label[point] = entry(labels, static_cast<std::size_t>(nearest[point]));
      attributes.region[point] = entry(regions, static_cast<std::size_t>(nearest[point]));
    }
    for (std::size_t sample = 0; sample < samples.size(); ++sample) {
      const auto point = static_cast<std::size_t>(samples[sample]);
      attributes.label[point] = entry(labels, sample);
      attributes.region[point] = entry(regions, sample);
      attributes.partner[point] = entry(partners, sample);
    }
  }

  attributes.colors.reserve(pointCount);
  static const std::vector<core::Region> kNoRegions;
  const std::vector<core::Region>& described = result.regions ? result.regions->regions : kNoRegions;
  for (const int region : attributes.region) attributes.colors.push_back(regionColor(described, region));
  return attributes;
}

}  // namespace symskel::io
