#include "symskel/core/point_map.h"
#include "symskel/core/parallel.h"

#include "symskel/core/point_index.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace symskel::core {

bool fitReflection(const std::vector<Vec3>& from, const std::vector<Vec3>& to, const std::vector<double>& weights,
                   Eigen::Matrix3d& rotation, Vec3& translation, double* singularRatio) {
  double total = 0;
  Vec3 cFrom = Vec3::Zero();
  Vec3 cTo = Vec3::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    total += weights[i];
    cFrom += weights[i] * from[i];
    cTo += weights[i] * to[i];
  }
  if (from.size() < 2 || total <= 0) return false;
  cFrom /= total;
  cTo /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i)
    covariance += weights[i] * (to[i] - cTo) * (from[i] - cFrom).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  if (s(0) <= 0) return false;
  // Umeyama (1991) with the determinant forced to −1: the best reflection rather than the best rotation.
  // covariance = U S Vᵀ maps from → to, so R = U · diag(1, 1, −det(U Vᵀ)) · Vᵀ.
  const double d = (svd.matrixU() * svd.matrixV().transpose()).determinant();
  const Eigen::Vector3d signs(1.0, 1.0, -d);
  rotation = svd.matrixU() * signs.asDiagonal() * svd.matrixV().transpose();
  translation = cTo - rotation * cFrom;
  if (singularRatio != nullptr) *singularRatio = s(1) / s(0);
  return true;
}

namespace {

// Each node's partner: its strongest symmetric partner, itself for axis nodes, -1 for none.
std::vector<int> strongestPartner(const VoteResult& votes, int nodeCount) {
  std::vector<int> partner(static_cast<std::size_t>(nodeCount), -1);
  const auto partners = nodePartners(votes, nodeCount);
  for (int v = 0; v < nodeCount; ++v) {
    if (!partners[v].empty()) partner[v] = partners[v].front();
  }
  for (int v : votes.axisNodes) partner[v] = v;
  return partner;
}

// The weight of a correspondence at geodesic distance `distance` in a fit window of `radius` (both fits).
double windowWeight(double distance, double radius) { return std::exp(-std::pow(distance / (0.5 * radius), 2)); }

// Geodesic distance of each node from the nearest axis node (0 for all without axis nodes).
std::vector<double> distanceFromAxis(const Eigen::MatrixXd& geodesics, const std::vector<int>& axisNodes) {
  const auto n = static_cast<int>(geodesics.rows());
  std::vector<double> distance(static_cast<std::size_t>(n), 0.0);
  if (axisNodes.empty()) return distance;
  for (int u = 0; u < n; ++u) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const int a : axisNodes) nearest = std::min(nearest, geodesics(u, a));
    distance[u] = std::isfinite(nearest) ? nearest : 0.0;
  }
  return distance;
}

// Beyond the paper (PointMapOptions::axisPlane): the mirror plane at the axis node v, for the window `radius`.
// It passes through v and, where the window holds at least two axis nodes, contains the axis's tangent there
// (their principal direction). Its normal is the direction the symmetric pairs' differences agree on best: the
// leading eigenvector of Σ w_u d_u d_uᵀ over the nodes u in the window that have a partner, d_u = p_u −
// p_partner(u) with its tangent part removed, normalised (a pair votes by direction), w_u the window's Gaussian
// times, with a root scale, a Gaussian of u's distance from the axis relative to the nearest such u's (the same
// relative weights, no underflow). One vote per node: the reflection the other nodes fit (Umeyama) weights a pair by
// its lever arm, so an articulated limb's far nodes turn the plane about the axis (the synthetic quadruped's rear torso
// in its second pose: normal 23° off, 65% of its samples mapped wrong). False when the window holds no pair.
bool fitAxisPlane(int v, double radius, const PointMapInputs& in, const std::vector<int>& partner,
                  const std::vector<double>& axisDistance, double rootScale, Eigen::Matrix3d& rotation,
                  Vec3& translation) {
  const auto& geodesics = *in.geodesics;
  const auto& nodes = in.skeleton->nodes;
  Vec3 mean = Vec3::Zero();
  int count = 0;
  for (const int a : in.votes->axisNodes) {
    if (geodesics(v, a) <= radius) mean += nodes[a], ++count;
  }
  Vec3 tangent = Vec3::Zero();
  if (count >= 2) {
    mean /= count;
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
    for (const int a : in.votes->axisNodes) {
      if (geodesics(v, a) <= radius) spread += (nodes[a] - mean) * (nodes[a] - mean).transpose();
    }
    tangent = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvectors().col(2);
  }
  std::vector<int> voters;
  double nearest = std::numeric_limits<double>::infinity();
  for (int u = 0; u < static_cast<int>(nodes.size()); ++u) {
    if (partner[u] < 0 || partner[u] == u || geodesics(v, u) > radius) continue;
    voters.push_back(u);
    nearest = std::min(nearest, axisDistance[u]);
  }
  Eigen::Matrix3d votes = Eigen::Matrix3d::Zero();
  bool any = false;
  for (const int u : voters) {
    const Vec3 difference = nodes[u] - nodes[partner[u]];
    Vec3 d = difference - difference.dot(tangent) * tangent;
    if (!(d.norm() > 0)) continue;
    d.normalize();
    double w = windowWeight(geodesics(v, u), radius);
    if (rootScale > 0) w *= std::exp(-(std::pow(axisDistance[u], 2) - std::pow(nearest, 2)) / (rootScale * rootScale));
    votes += w * d * d.transpose();
    any = any || w > 0;
  }
  if (!any) return false;
  const Vec3 normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(votes).eigenvectors().col(2);
  rotation = Eigen::Matrix3d::Identity() - 2 * normal * normal.transpose();
  translation = 2 * normal.dot(nodes[v]) * normal;
  return true;
}

PointMapResult scmArgmax(const PointMapInputs& in) {
  PointMapResult result;
  const auto& scm = *in.scm;
  const auto& samples = *in.samples;
  result.partnerPoint.assign(samples.size(), -1);
  result.partnerNode.assign(samples.size(), -1);
  for (int i = 0; i < scm.outerSize(); ++i) {
    double best = 0;
    int bestJ = -1;
    for (Eigen::SparseMatrix<double>::InnerIterator it(scm, i); it; ++it) {
      if (it.index() != i && it.value() > best) {
        best = it.value();
        bestJ = static_cast<int>(it.index());
      }
    }
    if (bestJ >= 0) {
      result.partnerPoint[i] = samples[bestJ];
      result.partnerNode[i] = (*in.pointToNode)[samples[bestJ]];
    }
  }
  return result;
}

}  // namespace

PointMapResult computePointMap(const PointMapInputs& in, const PointMapOptions& options, ProgressSink* sink) {
  const int n = in.skeleton->nodeCount();
  PointMapResult result;
  result.nodeRotation.assign(n, Eigen::Matrix3d::Identity());
  result.nodeTranslation.assign(n, Vec3::Zero());
  result.nodeHasFit.assign(n, false);
  if (options.method == PointMapMethod::ScmArgmax) {
    PointMapResult argmax = scmArgmax(in);
    argmax.nodeRotation = std::move(result.nodeRotation);
    argmax.nodeTranslation = std::move(result.nodeTranslation);
    argmax.nodeHasFit = std::move(result.nodeHasFit);
    return argmax;
  }

  const auto& geodesics = *in.geodesics;
  const auto& nodes = in.skeleton->nodes;
  const std::vector<int> partner = strongestPartner(*in.votes, n);

  // Per node: a reflection fitted to the (node, partner) correspondences in a geodesic window, grown until
  // the correspondences span at least a plane (an axis node whose window holds only the collinear spine
  // cannot fix the mirror plane).
  const double startRadius = options.windowRadius * in.maxPathLength;
  const double largest = geodesics.array().isFinite().select(geodesics.array(), 0.0).maxCoeff();
  // One byte per node: the threads write neighbouring flags, and std::vector<bool> packs them into shared words
  // (writing them concurrently lost fits under load and made the point map differ from run to run).
  std::vector<char> hasFit(static_cast<std::size_t>(n), 0);
  const std::vector<double> axisDistance =
      options.axisPlane ? distanceFromAxis(geodesics, in.votes->axisNodes) : std::vector<double>();
  const double rootScale = options.axisRootScale * in.maxPathLength;
  const auto fitNode = [&](int v) {
    if (options.axisPlane && partner[v] == v) {
      for (double radius = startRadius; radius > 0; radius *= options.windowGrowth) {
        if (fitAxisPlane(v, radius, in, partner, axisDistance, rootScale, result.nodeRotation[v],
                         result.nodeTranslation[v])) {
          hasFit[v] = 1;
          break;
        }
        if (radius > largest) break;
      }
      return;
    }
    std::vector<Vec3> from;
    std::vector<Vec3> to;
    std::vector<double> weights;
    for (double radius = startRadius; radius > 0; radius *= options.windowGrowth) {
      from.clear();
      to.clear();
      weights.clear();
      for (int u = 0; u < n; ++u) {
        if (partner[u] < 0 || geodesics(v, u) > radius) continue;
        // Only correspondences that start on v's side: in an asymmetric pose the map from the other side is
        // the inverse of this side's map, not the same reflection.
        if (geodesics(v, u) > geodesics(v, partner[u]) + in.spacing) continue;
        from.push_back(nodes[u]);
        to.push_back(nodes[partner[u]]);
        weights.push_back(windowWeight(geodesics(v, u), radius));
      }
      Eigen::Matrix3d rotation;
      Vec3 translation;
      double ratio = 0;
      const bool fitted = from.size() >= 3 && fitReflection(from, to, weights, rotation, translation, &ratio);
      if (fitted && (ratio >= options.planarity || radius > largest)) {
        result.nodeRotation[v] = rotation;
        result.nodeTranslation[v] = translation;
        hasFit[v] = 1;
        break;
      }
      if (radius > largest) break;
    }
  };
  ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 4)
  for (int v = 0; v < n; ++v) failure.run([&] { fitNode(v); });
  failure.rethrow();
  for (int v = 0; v < n; ++v) result.nodeHasFit[v] = hasFit[v] != 0;
  report(sink, 0.3, "point map");
  if (isCancelled(sink)) {
    result.status = Status::Cancelled;
    return result;
  }

  // Nodes without a fit borrow the transform of the geodesically nearest node that has one.
  std::vector<int> source(n, -1);
  for (int v = 0; v < n; ++v) {
    if (result.nodeHasFit[v]) {
      source[v] = v;
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (int u = 0; u < n; ++u) {
      if (result.nodeHasFit[u] && geodesics(v, u) < best) {
        best = geodesics(v, u);
        source[v] = u;
      }
    }
  }

  const auto& points = *in.points;
  const auto& pointToNode = *in.pointToNode;
  const auto& samples = *in.samples;
  result.partnerPoint.assign(samples.size(), -1);
  result.partnerNode.assign(samples.size(), -1);
  if (std::none_of(source.begin(), source.end(), [](int s) { return s >= 0; })) return result;

  const double blendRadius = options.blendRadius * in.spacing;
  const double snapRadius = options.snapRadius * in.spacing;
  std::vector<std::vector<int>> blendNodes(n);
  for (int v = 0; v < n; ++v) {
    for (int u = 0; u < n; ++u) {
      if (geodesics(v, u) <= blendRadius && source[u] >= 0) blendNodes[v].push_back(u);
    }
  }
  std::optional<PointIndex> ownIndex;
  const PointIndex& index = in.pointIndex != nullptr ? *in.pointIndex : ownIndex.emplace(points);
  const PointIndex nodeIndex(nodes);
  constexpr int kSnapCandidates = 32;
  constexpr int kFirstCandidates = 8;
  const auto mapSample = [&](long long s) {
    const Vec3& x = points[samples[s]];
    const int v = pointToNode[samples[s]];
    // Blend the mirrored positions of the nearby nodes' transforms (inverse distance weights).
    Vec3 mirrored = Vec3::Zero();
    double total = 0;
    for (int u : blendNodes[v]) {
      const int f = source[u];
      const double w = 1.0 / std::max((x - nodes[u]).norm(), 1e-3 * in.spacing);
      mirrored += w * (result.nodeRotation[f] * x + result.nodeTranslation[f]);
      total += w;
    }
    if (total <= 0) {
      const int f = source[v];
      if (f < 0) return;
      mirrored = result.nodeRotation[f] * x + result.nodeTranslation[f];
    } else {
      mirrored /= total;
    }
    // Snap to the nearest input point associated with (a node near) the partner node.
    const int expected = partner[v] >= 0 ? partner[v] : nodeIndex.nearest(mirrored);
    // The nearest kFirstCandidates first: most samples find their point among them (the same point as among the
    // kSnapCandidates nearest, which are searched only when none does), which saves a third of the stage's time.
    int chosen = -1;
    for (const int k : {kFirstCandidates, kSnapCandidates}) {
      const std::vector<int> candidates = index.nearestK(mirrored, k);
      chosen = candidates.empty() ? -1 : candidates.front();
      bool found = false;
      for (int c : candidates) {
        if (geodesics(pointToNode[c], expected) <= snapRadius) {
          chosen = c;
          found = true;
          break;
        }
      }
      if (found || static_cast<int>(candidates.size()) < k) break;
    }
    result.partnerPoint[s] = chosen;
    result.partnerNode[s] = chosen >= 0 ? pointToNode[chosen] : -1;
  };
  ParallelFailure sampleFailure;
#pragma omp parallel for schedule(dynamic, 64)
  for (long long s = 0; s < static_cast<long long>(samples.size()); ++s) sampleFailure.run([&] { mapSample(s); });
  sampleFailure.rethrow();
  report(sink, 1.0, "point map");
  return result;
}

}  // namespace symskel::core
