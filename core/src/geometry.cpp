#include "symskel/core/types.h"

#include <Eigen/Eigenvalues>

#include <cstdio>
#include <limits>

namespace symskel::core {

BoundingBox boundingBox(const std::vector<Vec3>& points) {
  BoundingBox box;
  if (points.empty()) return box;
  box.min = box.max = points.front();
  for (const Vec3& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

std::string cloudSpanProblem(const std::vector<Vec3>& points) {
  const BoundingBox box = boundingBox(points);
  const double span = (box.max - box.min).maxCoeff();  // no squares: the norm itself may overflow
  if (!(span > 0)) return "all points coincide";
  if (span >= kMinCloudSpan && span <= kMaxCloudSpan) return {};
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", span);
  return std::string("the points spread over ") + text + " units; a spread between 1e-100 and 1e+100 is needed " +
         "(squared distances " + (span > kMaxCloudSpan ? "overflow" : "underflow") + " beyond): rescale the cloud";
}

PrincipalFrame principalFrame(const std::vector<Vec3>& points) {
  PrincipalFrame frame;
  if (points.size() < 2) {
    if (!points.empty()) frame.centre = points.front();
    return frame;
  }
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(covariance);
  frame.axes = pca.eigenvectors();
  if (frame.axes.determinant() < 0) frame.axes.col(0) = -frame.axes.col(0);
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 high = -low;
  for (const Vec3& p : points) {
    const Vec3 local = frame.axes.transpose() * (p - mean);
    low = low.cwiseMin(local);
    high = high.cwiseMax(local);
  }
  frame.centre = frame.axes * (0.5 * (low + high)) + mean;
  frame.extent = high - low;
  return frame;
}

double principalDiagonal(const std::vector<Vec3>& points) { return principalFrame(points).diagonal(); }

}  // namespace symskel::core
