// Basic data types shared by every stage of the pipeline.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace symskel::core {

using Vec3 = Eigen::Vector3d;

/// A point cloud: positions, and optionally per-point normals and 8-bit RGB colours (same length when present).
struct PointCloud {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;                        ///< empty or one per point
  std::vector<std::array<std::uint8_t, 3>> colors;  ///< empty or one per point

  [[nodiscard]] std::size_t size() const { return points.size(); }
  [[nodiscard]] bool empty() const { return points.empty(); }
  [[nodiscard]] bool hasNormals() const { return !normals.empty(); }
  [[nodiscard]] bool hasColors() const { return !colors.empty(); }
};

/// A curve skeleton: nodes in the cloud's coordinates and undirected edges (0-based node indices, i != j).
struct Skeleton {
  std::vector<Vec3> nodes;
  std::vector<std::pair<int, int>> edges;

  [[nodiscard]] int nodeCount() const { return static_cast<int>(nodes.size()); }
};

/// Axis-aligned bounding box.
struct BoundingBox {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  [[nodiscard]] double diagonal() const { return (max - min).norm(); }
};

[[nodiscard]] BoundingBox boundingBox(const std::vector<Vec3>& points);

/// The spread a cloud may have, as the largest side of its bounding box: between these bounds every squared
/// distance SymSkel forms stays finite and normal, so no test flips on overflow or underflow. A cloud outside them
/// is refused with cloudSpanProblem's message (rescale it) rather than given a meaningless result.
inline constexpr double kMinCloudSpan = 1e-100;
inline constexpr double kMaxCloudSpan = 1e100;

/// Empty when the points' spread is usable; otherwise what is wrong with it, as a message tail ("all points
/// coincide", "the points spread over 1e+200 units; …"). Points must be finite.
[[nodiscard]] std::string cloudSpanProblem(const std::vector<Vec3>& points);

/// The box around points in their principal axes (the eigenvectors of their covariance): unlike the axis-aligned
/// box, its extents are the same under any rigid motion of the points.
struct PrincipalFrame {
  Vec3 centre = Vec3::Zero();                          ///< the box's centre, in the points' coordinates
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< columns: the principal axes, a rotation (det +1)
  Vec3 extent = Vec3::Zero();                          ///< the box's sides along the axes
  [[nodiscard]] double diagonal() const { return extent.norm(); }
  [[nodiscard]] Vec3 toLocal(const Vec3& p) const { return axes.transpose() * (p - centre); }
  [[nodiscard]] Vec3 fromLocal(const Vec3& q) const { return axes * q + centre; }
};

/// The principal frame of `points` (identity axes and zero extent for fewer than two points).
[[nodiscard]] PrincipalFrame principalFrame(const std::vector<Vec3>& points);

/// principalFrame(points).diagonal(): the rigid-motion invariant counterpart of the bounding-box diagonal.
[[nodiscard]] double principalDiagonal(const std::vector<Vec3>& points);

/// An unordered node pair {a, b}, stored with a <= b.
struct NodePair {
  int a = 0;
  int b = 0;
  friend bool operator==(const NodePair&, const NodePair&) = default;
  friend auto operator<=>(const NodePair&, const NodePair&) = default;
};

[[nodiscard]] inline NodePair makePair(int i, int j) { return i <= j ? NodePair{i, j} : NodePair{j, i}; }

}  // namespace symskel::core
