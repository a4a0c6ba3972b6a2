// Basic data types shared by every stage of the pipeline.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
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

/// An unordered node pair {a, b}, stored with a <= b.
struct NodePair {
  int a = 0;
  int b = 0;
  friend bool operator==(const NodePair&, const NodePair&) = default;
  friend auto operator<=>(const NodePair&, const NodePair&) = default;
};

[[nodiscard]] inline NodePair makePair(int i, int j) { return i <= j ? NodePair{i, j} : NodePair{j, i}; }

}  // namespace symskel::core
