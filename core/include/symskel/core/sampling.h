// §3.1 farthest point sampling of the input cloud (Euclidean).
#pragma once

#include "symskel/core/progress.h"
#include "symskel/core/types.h"

#include <cstdint>
#include <vector>

namespace symskel::core {

struct SamplingOptions {
  int sampleCount = 2000;  ///< M, §4.4: "about 2 K" samples per shape; clamped to the cloud size
  std::uint64_t seed = 1;  ///< chooses the first sample
  friend bool operator==(const SamplingOptions&, const SamplingOptions&) = default;
};

struct SamplingResult {
  std::vector<int> indices;  ///< #M input point indices, in the order they were picked
  Status status = Status::Ok;
};

[[nodiscard]] SamplingResult farthestPointSampling(const std::vector<Vec3>& points, const SamplingOptions& options,
                                                   ProgressSink* sink = nullptr);

}  // namespace symskel::core
