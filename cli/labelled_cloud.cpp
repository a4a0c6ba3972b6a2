#include "labelled_cloud.h"

#include <nanoflann.hpp>

#include <cstdint>
#include <vector>

namespace symskel::cli {
namespace {

/// nanoflann's dataset interface over the sample positions (its method names are nanoflann's).
// NOLINTBEGIN(readability-identifier-naming)
struct SampleCloud {
  const std::vector<core::Vec3>* positions = nullptr;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return positions->size(); }
  [[nodiscard]] double kdtree_get_pt(std::size_t index, std::size_t dim) const {
    return (*positions)[index][static_cast<Eigen::Index>(dim)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box& /*box*/) const {
    return false;
  }
};
// NOLINTEND(readability-identifier-naming)

using SampleTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, SampleCloud>, SampleCloud,
                                                       3, std::uint32_t>;

int entry(const std::vector<int>* values, std::size_t index) {
  return values != nullptr && index < values->size() ? (*values)[index] : -1;
}

}  // namespace

io::PointAttributes labelledAttributes(const core::PointCloud& cloud, const core::DetectionResult& result) {
  const std::size_t pointCount = cloud.size();
  io::PointAttributes attributes;
  attributes.label.assign(pointCount, -1);
  attributes.region.assign(pointCount, -1);
  attributes.partner.assign(pointCount, -1);

  const std::vector<int>* labels = result.spectral ? &result.spectral->labels : nullptr;
  const std::vector<int>* regions = result.regions ? &result.regions->regionOfSample : nullptr;
  const std::vector<int>* partners = result.pointMap ? &result.pointMap->partnerPoint : nullptr;

  if (result.sampling && !result.sampling->samples.empty()) {
    const std::vector<int>& samples = result.sampling->samples;
    std::vector<core::Vec3> positions;
    positions.reserve(samples.size());
    for (const int point : samples) positions.push_back(cloud.points.at(static_cast<std::size_t>(point)));

    const SampleCloud dataset{&positions};
    const SampleTree tree(3, dataset, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    for (std::size_t point = 0; point < pointCount; ++point) {
      std::uint32_t nearest = 0;
      double squaredDistance = 0;
      tree.knnSearch(cloud.points[point].data(), 1, &nearest, &squaredDistance);
      attributes.label[point] = entry(labels, nearest);
      attributes.region[point] = entry(regions, nearest);
    }
    for (std::size_t sample = 0; sample < samples.size(); ++sample) {
      const auto point = static_cast<std::size_t>(samples[sample]);
      attributes.label[point] = entry(labels, sample);
      attributes.region[point] = entry(regions, sample);
      attributes.partner[point] = entry(partners, sample);
    }
  }

  attributes.colors.reserve(pointCount);
  for (const int region : attributes.region) attributes.colors.push_back(io::labelColor(region));
  return attributes;
}

}  // namespace symskel::cli
