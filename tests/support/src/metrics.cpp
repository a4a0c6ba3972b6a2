#include "symskel/testing/metrics.h"

#include "symskel/core/evaluated_detection.h"
#include "symskel/core/evaluation.h"

#include "symskel/core/point_index.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>

namespace symskel::testing {

namespace {

using core::Vec3;

template <class T>
const T& stage(const std::shared_ptr<const T>& pointer, const char* name) {
  if (!pointer) throw std::invalid_argument(std::string("metrics: the detection result has no ") + name + " stage");
  return *pointer;
}

double boundingBoxDiagonal(const std::vector<Vec3>& points) {
  if (points.empty()) return 0;
  Vec3 lo = points.front();
  Vec3 hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

void checkSamples(const core::DetectionResult& result, const SyntheticShape& shape) {
  for (const int s : stage(result.sampling, "sampling").samples) {
    if (s < 0 || static_cast<std::size_t>(s) >= shape.cloud.size()) {
      throw std::invalid_argument("metrics: a sample index lies outside the shape's cloud");
    }
  }
}

/// Where each refined node's true mirror lies: a position on the refined skeleton, and the refined nodes on
/// the mirror bone through which a path can reach it.
class MirrorLocator {
 public:
  MirrorLocator(const core::RefinedSkeleton& refined, const SyntheticShape& shape)
      : m_refined(refined), m_shape(shape) {
    const int inputNodes = shape.skeleton.nodeCount();
    const int refinedNodes = refined.skeleton.nodeCount();
    if (static_cast<int>(refined.inputNode.size()) != refinedNodes ||
        static_cast<int>(refined.inputEdge.size()) != refinedNodes || refinedNodes < inputNodes) {
      throw std::invalid_argument("metrics: the refined skeleton's bookkeeping is inconsistent");
    }
    for (int v = 0; v < inputNodes; ++v) {
      if (refined.inputNode[v] != v)
        throw std::invalid_argument("metrics: the refined skeleton does not start with the input nodes");
    }
    m_nodesOnEdge.resize(shape.skeleton.edges.size());
    for (int n = 0; n < refinedNodes; ++n) {
      const int e = refined.inputEdge[n];
      if (e >= static_cast<int>(shape.skeleton.edges.size())) {
        throw std::invalid_argument("metrics: a refined node refers to an unknown input bone");
      }
      if (e >= 0) m_nodesOnEdge[e].push_back(n);
    }
  }

  /// True if refined node n lies on a mid-plane bone (or is a mid-plane joint).
  [[nodiscard]] bool onMidPlane(int n) const {
    const int v = m_refined.inputNode[n];
    if (v >= 0) return m_shape.trueSkeletonPartner[v] == v;
    const int e = m_refined.inputEdge[n];
    return e >= 0 && m_shape.trueBonePartner[e] == e;
  }

  /// Distance along the refined skeleton from node `from` to the true mirror of node `n`.
  [[nodiscard]] double distanceToMirror(int n, int from, const Eigen::MatrixXd& geodesics) const {
    const int v = m_refined.inputNode[n];
    if (v >= 0) return geodesics(from, m_shape.trueSkeletonPartner[v]);
    const int e = m_refined.inputEdge[n];
    if (e < 0) throw std::invalid_argument("metrics: a refined node is neither an input node nor on an input bone");
    const auto& nodes = m_refined.skeleton.nodes;
    const auto [u, w] = m_shape.skeleton.edges[e];
    const double length = (nodes[w] - nodes[u]).norm();
    const double fraction = length > 0 ? (nodes[n] - nodes[u]).norm() / length : 0.0;
    const int mu = m_shape.trueSkeletonPartner[u];
    const int mw = m_shape.trueSkeletonPartner[w];
    const Vec3 target = nodes[mu] + fraction * (nodes[mw] - nodes[mu]);
    // The target lies on the mirror bone: every path reaches it through one of the bone's refined nodes.
    double best =
        std::min(geodesics(from, mu) + (nodes[mu] - target).norm(), geodesics(from, mw) + (nodes[mw] - target).norm());
    for (const int r : m_nodesOnEdge[m_shape.trueBonePartner[e]]) {
      best = std::min(best, geodesics(from, r) + (nodes[r] - target).norm());
    }
    return best;
  }

 private:
  const core::RefinedSkeleton& m_refined;
  const SyntheticShape& m_shape;
  std::vector<std::vector<int>> m_nodesOnEdge;
};

}  // namespace

double nodePairPrecision(const core::DetectionResult& result, const SyntheticShape& shape) {
  const auto& skeleton = stage(result.skeleton, "skeleton");
  const auto& votes = stage(result.votes, "vote");
  if (votes.symmetricPairs.empty()) return 0;
  const MirrorLocator locator(skeleton.refined, shape);
  const double tolerance = 2 * skeleton.refined.spacing;
  const int nodeCount = skeleton.refined.skeleton.nodeCount();
  int correct = 0;
  for (const core::VotedPair& voted : votes.symmetricPairs) {
    const auto [a, b] = voted.pair;
    if (a < 0 || b < 0 || a >= nodeCount || b >= nodeCount) {
      throw std::invalid_argument("metrics: a symmetric node pair refers to an unknown node");
    }
    const bool ok = a == b ? locator.onMidPlane(a) : locator.distanceToMirror(a, b, skeleton.geodesics) <= tolerance;
    if (ok) ++correct;
  }
  return static_cast<double>(correct) / static_cast<double>(votes.symmetricPairs.size());
}

double pointMapAccuracy(const core::DetectionResult& result, const SyntheticShape& shape, double threshold) {
  const auto& samples = stage(result.sampling, "sampling").samples;
  const auto& partners = stage(result.pointMap, "point map").partnerPoint;
  if (partners.size() != samples.size()) throw std::invalid_argument("metrics: point map and samples differ in size");
  checkSamples(result, shape);
  const auto& points = shape.cloud.points;
  const double tolerance = threshold * boundingBoxDiagonal(points);
  int counted = 0;
  int correct = 0;
  for (std::size_t m = 0; m < samples.size(); ++m) {
    const int truth = shape.truePartner[samples[m]];
    if (truth < 0) continue;
    ++counted;
    const int found = partners[m];
    if (found >= 0 && static_cast<std::size_t>(found) < points.size() &&
        (points[found] - points[truth]).norm() <= tolerance) {
      ++correct;
    }
  }
  return counted > 0 ? static_cast<double>(correct) / counted : 0.0;
}

double orbitConsistency(const core::DetectionResult& result, const SyntheticShape& shape) {
  const auto& samples = stage(result.sampling, "sampling").samples;
  const auto& labels = stage(result.spectral, "spectral").labels;
  if (labels.size() != samples.size()) throw std::invalid_argument("metrics: labels and samples differ in size");
  if (samples.empty()) return 0;
  checkSamples(result, shape);
  std::vector<Vec3> positions;
  positions.reserve(samples.size());
  for (const int s : samples) positions.push_back(shape.cloud.points[s]);
  const core::PointIndex index(positions);
  int counted = 0;
  int consistent = 0;
  for (std::size_t m = 0; m < samples.size(); ++m) {
    const int truth = shape.truePartner[samples[m]];
    if (truth < 0) continue;
    ++counted;
    const int other = index.nearest(shape.cloud.points[truth]);
    if (labels[m] >= 0 && labels[other] == labels[m]) ++consistent;
  }
  return counted > 0 ? static_cast<double>(consistent) / counted : 0.0;
}

double largestClusterShare(const core::DetectionResult& result) {
  const auto& labels = stage(result.spectral, "spectral").labels;
  if (labels.empty()) return 0;
  std::map<int, int> sizes;
  for (const int label : labels) {
    if (label >= 0) ++sizes[label];
  }
  int largest = 0;
  for (const auto& [label, size] : sizes) largest = std::max(largest, size);
  return static_cast<double>(largest) / static_cast<double>(labels.size());
}

DetectionScores evaluate(const core::DetectionResult& result, const SyntheticShape& shape, double threshold) {
  DetectionScores scores;
  scores.nodePairPrecision = nodePairPrecision(result, shape);
  scores.pointMapAccuracy = pointMapAccuracy(result, shape, threshold);
  scores.orbitConsistency = orbitConsistency(result, shape);
  scores.largestClusterShare = largestClusterShare(result);
  scores.clusterCount = stage(result.spectral, "spectral").clusterCount;
  scores.orbitCount = stage(result.regions, "regions").clusterCount;
  std::vector<std::vector<int>> truth(shape.truePartner.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (shape.truePartner[i] >= 0) truth[i] = {shape.truePartner[i]};
  }
  const core::PartEvaluation parts = core::evaluateParts(core::evaluatedDetection(result), shape.pointPart, truth);
  scores.clusterAri = parts.clusterAri;
  scores.regionAri = parts.regionAri;
  scores.symmetricPairs = stage(result.votes, "vote").symmetricPairs.size();
  for (const core::Region& region : stage(result.regions, "regions").regions) {
    if (region.kind == core::RegionKind::Self) {
      ++scores.selfRegions;
    } else {
      ++scores.pairRegions;
    }
  }
  return scores;
}

std::ostream& operator<<(std::ostream& out, const DetectionScores& scores) {
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << std::fixed << std::setprecision(3) << "np " << scores.nodePairPrecision << " pr " << scores.pointMapAccuracy
      << " oc " << scores.orbitConsistency << " lc " << scores.largestClusterShare << " K " << scores.clusterCount
      << " orbits " << scores.orbitCount << " ARI " << scores.clusterAri << " / " << scores.regionAri << " pairs "
      << scores.symmetricPairs << " regions " << scores.selfRegions << " self + " << scores.pairRegions << " pair";
  out.flags(flags);
  out.precision(precision);
  return out;
}

}  // namespace symskel::testing
