#include "icp.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace symskel::core {

namespace {

using Mat3 = Eigen::Matrix3d;

}  // namespace

/// RMS of the inlier distances of `moved` to the cloud; fills the inlier pairs.
double correspond(const std::vector<Vec3>& moved, const std::vector<Vec3>& cloud, const PointIndex& index,
                  double rejectFactor, double floor, Eigen::Matrix3Xd* from, Eigen::Matrix3Xd* to) {
  std::vector<double> distance(moved.size());
  std::vector<int> nearest(moved.size());
  for (std::size_t i = 0; i < moved.size(); ++i) {
    nearest[i] = index.nearest(moved[i]);
    distance[i] = (cloud[static_cast<std::size_t>(nearest[i])] - moved[i]).norm();
  }
  std::vector<double> sorted = distance;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double limit = std::max(rejectFactor * sorted[sorted.size() / 2], floor);
  std::vector<std::size_t> inliers;
  double sum = 0;
  for (std::size_t i = 0; i < moved.size(); ++i) {
    if (distance[i] <= limit) {
      inliers.push_back(i);
      sum += distance[i] * distance[i];
    }
  }
  if (from != nullptr) {
    from->resize(3, static_cast<Eigen::Index>(inliers.size()));
    to->resize(3, static_cast<Eigen::Index>(inliers.size()));
    for (std::size_t k = 0; k < inliers.size(); ++k) {
      from->col(static_cast<Eigen::Index>(k)) = moved[inliers[k]];
      to->col(static_cast<Eigen::Index>(k)) = cloud[static_cast<std::size_t>(nearest[inliers[k]])];
    }
  }
  return inliers.empty() ? 0 : std::sqrt(sum / static_cast<double>(inliers.size()));
}

IcpOutcome runIcp(const std::vector<Vec3>& overlap, const std::vector<Vec3>& cloud, const PointIndex& index,
                  double spacing, const CompletionOptions& options, ProgressSink* sink) {
  IcpOutcome outcome;
  std::vector<Vec3> moved = overlap;
  Eigen::Matrix3Xd from;
  Eigen::Matrix3Xd to;
  // The floor keeps exact fits from rejecting every correspondence but the closest.
  const double floor = spacing;
  outcome.initialResidual = correspond(moved, cloud, index, options.icpRejectFactor, floor, &from, &to);
  double residual = outcome.initialResidual;
  for (int iteration = 0; iteration < options.icpIterations && from.cols() >= 3; ++iteration) {
    if (isCancelled(sink)) break;
    const Eigen::Matrix4d step = Eigen::umeyama(from, to, false);
    const Mat3 r = step.topLeftCorner<3, 3>();
    const Vec3 tr = step.topRightCorner<3, 1>();
    double largestMove = 0;
    for (Vec3& p : moved) {
      const Vec3 next = r * p + tr;
      largestMove = std::max(largestMove, (next - p).norm());
      p = next;
    }
    outcome.rotation = r * outcome.rotation;
    outcome.translation = r * outcome.translation + tr;
    outcome.iterations = iteration + 1;
    residual = correspond(moved, cloud, index, options.icpRejectFactor, floor, &from, &to);
    if (largestMove < options.icpTolerance * spacing) break;
  }
  outcome.residual = residual;
  outcome.correspondences = static_cast<std::size_t>(from.cols());
  outcome.improved = residual <= outcome.initialResidual;
  return outcome;
}

}  // namespace symskel::core
