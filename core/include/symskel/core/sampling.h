// §3.1 farthest point sampling of the input cloud (Euclidean), and the ball cover that Cao et al. 2010 (§4) build
// from the same loop.
#pragma once

#include "symskel/core/progress.h"
#include "symskel/core/types.h"

#include <cstdint>
#include <vector>

namespace symskel::core {

class PointIndex;

struct SamplingOptions {
  int sampleCount = 2000;  ///< M, §4.4: "about 2 K" samples per shape; clamped to the cloud size
  std::uint64_t seed = 1;  ///< chooses the first sample
  friend bool operator==(const SamplingOptions&, const SamplingOptions&) = default;
};

struct SamplingResult {
  std::vector<int> indices;  ///< #M input point indices, in the order they were picked
  Status status = Status::Ok;
};

/// `index`, when given, is a kd-tree over `points` (it saves building one for the ball phase of a large cloud; the
/// samples are the same with or without it).
[[nodiscard]] SamplingResult farthestPointSampling(const std::vector<Vec3>& points, const SamplingOptions& options,
                                                   ProgressSink* sink = nullptr, const PointIndex* index = nullptr);

struct BallCover {
  std::vector<int> centres;  ///< input point indices of the ball centres, in the order they were picked
  std::vector<int> ball;     ///< #points: index into `centres` of each point's nearest centre (the earlier on ties)
  Status status = Status::Ok;
};

/// Farthest point sampling that stops once every point lies within `radius` of a centre (Cao et al. 2010, §4:
/// the ball sampling of the contracted points); the first centre is chosen by `seed` as in farthestPointSampling,
/// so the centres are a prefix of its samples. Checks the sink for cancellation only (the count is not known).
[[nodiscard]] BallCover farthestPointBalls(const std::vector<Vec3>& points, double radius, std::uint64_t seed,
                                           ProgressSink* sink = nullptr);

}  // namespace symskel::core
