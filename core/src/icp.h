// Point-to-point ICP for the completion (§4.6 and beyond: the carried surface aligned with the hole's rim).
// Internal to core: not installed.
#pragma once

#include "symskel/core/completion_options.h"
#include "symskel/core/point_index.h"
#include "symskel/core/progress.h"
#include "symskel/core/types.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace symskel::core {

/// Point-to-point ICP (Besl & McKay 1992) of `moving` onto the input points, the rigid step by Umeyama's SVD
/// (Eigen::umeyama, no scaling). Only `overlap` (indices into `moving`) take part; the motion is returned.
struct IcpOutcome {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  double initialResidual = 0;
  double residual = 0;
  std::size_t correspondences = 0;
  int iterations = 0;
  bool improved = false;
};

/// RMS of the inlier distances of `moved` to `cloud` (indexed by `index`), the inliers being the correspondences
/// within rejectFactor × the median distance (at least `floor`); fills the inlier pairs when `from` and `to` are
/// given.
double correspond(const std::vector<Vec3>& moved, const std::vector<Vec3>& cloud, const PointIndex& index,
                  double rejectFactor, double floor, Eigen::Matrix3Xd* from, Eigen::Matrix3Xd* to);

/// ICP of `overlap` onto `cloud` (indexed by `index`): correspondences rejected beyond
/// options.icpRejectFactor × their median distance (at least `spacing`), at most options.icpIterations steps,
/// stopping once no point moves by options.icpTolerance × `spacing`.
IcpOutcome runIcp(const std::vector<Vec3>& overlap, const std::vector<Vec3>& cloud, const PointIndex& index,
                  double spacing, const CompletionOptions& options, ProgressSink* sink);

}  // namespace symskel::core
