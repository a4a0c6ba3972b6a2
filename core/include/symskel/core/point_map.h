// The point-level symmetric map: each sample's symmetric counterpart (or none).
#pragma once

#include "symskel/core/progress.h"
#include "symskel/core/types.h"
#include "symskel/core/voting.h"

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <vector>

namespace symskel::core {
class PointIndex;  // point_index.h
}  // namespace symskel::core

namespace symskel::core {

enum class PointMapMethod {
  /// Beyond the paper (default): per node, an improper rigid transform (a reflection) fitted to the symmetric
  /// node pairs within a geodesic window; each sample is mirrored by a blend of its nodes' transforms and
  /// snapped to the nearest input point associated with the partner node (measured against the paper's reading:
  /// docs/results.md, where SymSkel departs from the paper).
  ReflectiveAlignment,
  /// The paper's reading: the sample j ≠ i with the largest C_ij in the SCM.
  ScmArgmax,
};

struct PointMapOptions {
  PointMapMethod method = PointMapMethod::ReflectiveAlignment;
  double windowRadius = 0.15;  ///< geodesic window for the fit, as a fraction of the maximal path length
  double windowGrowth = 1.3;   ///< factor by which an axis node's window grows until the fit is determined
  double planarity = 0.01;     ///< second/first singular value of the cross-covariance needed for a fit
  double blendRadius = 2.0;    ///< samples blend the transforms of nodes within this many node spacings
  double snapRadius = 3.0;     ///< the partner point must map to a node within this many spacings of the
                               ///< partner node (along the skeleton)
  /// An axis node's reflection: the plane through it that contains the axis and whose normal the symmetric
  /// pairs' directions agree on (each pair votes by direction); false: the least-squares reflection of the pairs
  /// like any other node's, which a limb articulated near the axis turns (synthetic quadruped, second pose: rate
  /// at 5% 0.89 → 0.93; see docs/results.md, Robustness).
  bool axisPlane = true;
  double axisRootScale = 0.05;  ///< with axisPlane, pairs weighted by a Gaussian of their distance from the axis
                                ///< of this width (× max path length; 0: unweighted): articulation grows along a
                                ///< limb
  friend bool operator==(const PointMapOptions&, const PointMapOptions&) = default;
};

struct PointMapResult {
  std::vector<int> partnerPoint;  ///< #M input point index of each sample's counterpart, -1 for none
  std::vector<int> partnerNode;   ///< #M the node the counterpart is associated with, -1 for none
  /// #N per node: the reflection x ↦ R x + t (det R = −1) fitted at that node; identity where none was fitted.
  std::vector<Eigen::Matrix3d> nodeRotation;
  std::vector<Vec3> nodeTranslation;
  std::vector<bool> nodeHasFit;
  Status status = Status::Ok;
};

struct PointMapInputs {
  const std::vector<Vec3>* points = nullptr;      ///< all input points
  const PointIndex* pointIndex = nullptr;         ///< a kd-tree over *points, or null (built here)
  const std::vector<int>* pointToNode = nullptr;  ///< all input points' nodes
  const std::vector<int>* samples = nullptr;      ///< #M input indices of the samples
  const Skeleton* skeleton = nullptr;             ///< refined skeleton
  const Eigen::MatrixXd* geodesics = nullptr;
  double spacing = 0;  ///< h
  double maxPathLength = 0;
  const VoteResult* votes = nullptr;
  const Eigen::SparseMatrix<double>* scm = nullptr;  ///< needed by ScmArgmax only
};

[[nodiscard]] PointMapResult computePointMap(const PointMapInputs& inputs, const PointMapOptions& options,
                                             ProgressSink* sink = nullptr);

/// Weighted least-squares improper rigid transform (det R = −1) taking `from[i]` to `to[i]` (Umeyama with
/// the determinant forced to −1). Returns false if fewer than two distinct points are given.
bool fitReflection(const std::vector<Vec3>& from, const std::vector<Vec3>& to, const std::vector<double>& weights,
                   Eigen::Matrix3d& rotation, Vec3& translation, double* singularRatio = nullptr);

}  // namespace symskel::core
