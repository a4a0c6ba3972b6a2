// §4.6 hole filling; see completion.h for the method and the choice of the mirror plane.
#include "symskel/core/completion.h"

#include "icp.h"

#include "symskel/core/error.h"
#include "symskel/core/point_index.h"
#include "symskel/core/point_map.h"
#include "symskel/core/skeleton_graph.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>

namespace symskel::core {

namespace {

using Mat3 = Eigen::Matrix3d;
using Adjacency = std::vector<std::vector<std::pair<int, double>>>;

constexpr double kTiny = 1e-12;

/// x ↦ linear · x + offset (det linear = −1 for the mirrored transports).
struct NodeTransform {
  Mat3 linear = Mat3::Identity();
  Vec3 offset = Vec3::Zero();
};

/// The nodes of a shortest skeleton path from `from` to `to`, both included (Dijkstra over the bones).
std::vector<int> shortestPath(const Adjacency& adjacent, int from, int to) {
  const std::size_t n = adjacent.size();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<int> previous(n, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  distance[static_cast<std::size_t>(from)] = 0;
  queue.emplace(0.0, from);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (v == to) break;
    if (d > distance[static_cast<std::size_t>(v)]) continue;
    for (const auto& [u, length] : adjacent[static_cast<std::size_t>(v)]) {
      if (d + length < distance[static_cast<std::size_t>(u)]) {
        distance[static_cast<std::size_t>(u)] = d + length;
        previous[static_cast<std::size_t>(u)] = v;
        queue.emplace(d + length, u);
      }
    }
  }
  std::vector<int> path;
  if (from != to && previous[static_cast<std::size_t>(to)] < 0) return path;
  for (int v = to; v != -1; v = v == from ? -1 : previous[static_cast<std::size_t>(v)]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

/// Unit tangents of a polyline at each vertex, taken between the vertices `reach` behind and ahead along it
/// (one-sided at the ends), which smooths the node-to-node zigzag of a refined skeleton.
std::vector<Vec3> pathTangents(const std::vector<Vec3>& x, double reach) {
  const std::size_t m = x.size();
  std::vector<double> arc(m, 0.0);
  for (std::size_t i = 1; i < m; ++i) arc[i] = arc[i - 1] + (x[i] - x[i - 1]).norm();
  std::vector<Vec3> tangents(m, Vec3::UnitX());
  for (std::size_t i = 0; i < m; ++i) {
    std::size_t ahead = i;
    while (ahead + 1 < m && arc[ahead] < arc[i] + reach) ++ahead;
    std::size_t behind = i;
    while (behind > 0 && arc[behind] > arc[i] - reach) --behind;
    const Vec3 direction = x[ahead] - x[behind];
    if (direction.norm() > kTiny)
      tangents[i] = direction.normalized();
    else if (i > 0)
      tangents[i] = tangents[i - 1];
  }
  return tangents;
}

/// The rotation Q taking the rotation-minimising frame at the polyline's first vertex to the one at its last,
/// by the double reflection method (Wang, Jüttler, Zheng, Liu 2008, Algorithm 1): each step reflects the frame
/// in the bisector plane of the chord x_i → x_{i+1}, then in the plane that takes the reflected tangent onto
/// t_{i+1}. Q t_0 = t_m.
Mat3 rotationMinimisingTransport(const std::vector<Vec3>& x, const std::vector<Vec3>& t) {
  const std::size_t m = x.size();
  const Vec3 r0 = t.front().unitOrthogonal();
  Vec3 r = r0;
  for (std::size_t i = 0; i + 1 < m; ++i) {
    const Vec3 v1 = x[i + 1] - x[i];
    const double c1 = v1.squaredNorm();
    Vec3 rL = r;
    Vec3 tL = t[i];
    if (c1 > kTiny) {
      rL = r - (2.0 / c1) * v1.dot(r) * v1;
      tL = t[i] - (2.0 / c1) * v1.dot(t[i]) * v1;
    }
    const Vec3 v2 = t[i + 1] - tL;
    const double c2 = v2.squaredNorm();
    r = c2 > kTiny ? Vec3(rL - (2.0 / c2) * v2.dot(rL) * v2) : rL;
    // Keep the frame orthonormal against round-off over long paths.
    r = (r - r.dot(t[i + 1]) * t[i + 1]).normalized();
  }
  Mat3 from;
  from << t.front(), r0, t.front().cross(r0);
  Mat3 to;
  to << t.back(), r, t.back().cross(r);
  return to * from.transpose();
}

/// Rotation about the unit axis `d` by `angle`.
Mat3 rotationAbout(const Vec3& d, double angle) { return Eigen::AngleAxisd(angle, d).toRotationMatrix(); }

/// Mean distance from each of (up to 2000 evenly chosen) `subset` points to its nearest other input point.
double meanSpacingOf(const std::vector<Vec3>& points, const PointIndex& index, const std::vector<int>& subset) {
  if (subset.empty()) return 0;
  const std::size_t stride = std::max<std::size_t>(1, subset.size() / 2000);
  double total = 0;
  int count = 0;
  std::vector<double> d2;
  for (std::size_t k = 0; k < subset.size(); k += stride) {
    const std::vector<int> found = index.nearestK(points[static_cast<std::size_t>(subset[k])], 2, &d2);
    if (found.size() < 2) continue;
    total += std::sqrt(d2[1]);
    ++count;
  }
  return count > 0 ? total / count : 0;
}

/// Poisson-disk acceptance on a hash grid of cell `radius`.
class DiskGrid {
 public:
  explicit DiskGrid(double radius) : m_radius(radius) {}
  /// Adds `p` unless a point already added lies closer than the radius; returns whether it was added.
  bool tryAdd(const Vec3& p) {
    if (!(m_radius > 0)) return true;
    const Eigen::Vector3i cell = cellOf(p);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto found = m_cells.find(key(cell + Eigen::Vector3i(dx, dy, dz)));
          if (found == m_cells.end()) continue;
          for (const Vec3& q : found->second) {
            if ((q - p).squaredNorm() < m_radius * m_radius) return false;
          }
        }
      }
    }
    m_cells[key(cell)].push_back(p);
    return true;
  }

 private:
  [[nodiscard]] Eigen::Vector3i cellOf(const Vec3& p) const {
    return {static_cast<int>(std::floor(p.x() / m_radius)), static_cast<int>(std::floor(p.y() / m_radius)),
            static_cast<int>(std::floor(p.z() / m_radius))};
  }
  static std::uint64_t key(const Eigen::Vector3i& c) {
    const auto part = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v) & 0x1FFFFFU); };
    return part(c.x()) | (part(c.y()) << 21U) | (part(c.z()) << 42U);
  }
  double m_radius;
  std::unordered_map<std::uint64_t, std::vector<Vec3>> m_cells;
};

void checkInputs(const CompletionInputs& in) {
  if (in.cloud == nullptr || in.skeleton == nullptr || in.pointToNode == nullptr || in.symmetricPairs == nullptr) {
    throw InputError(
        "completion: the cloud, the refined skeleton, the point-to-node map and the symmetric node "
        "pairs are all needed");
  }
  const int n = in.skeleton->nodeCount();
  if (in.pointToNode->size() != in.cloud->size()) {
    throw InputError("completion: the point-to-node map has " + std::to_string(in.pointToNode->size()) +
                     " entries for " + std::to_string(in.cloud->size()) + " points");
  }
  for (const int node : *in.pointToNode) {
    if (node >= n)
      throw InputError("completion: the point-to-node map names node " + std::to_string(node) + " of a skeleton with " +
                       std::to_string(n) + " nodes");
  }
  if (in.axisNodes != nullptr) {
    for (const int k : *in.axisNodes) {
      if (k < 0 || k >= n) {
        throw InputError("completion: axis node " + std::to_string(k) + " is out of range for " + std::to_string(n) +
                         " nodes");
      }
    }
  }
  for (const VotedPair& pair : *in.symmetricPairs) {
    if (pair.pair.a < 0 || pair.pair.b < 0 || pair.pair.a >= n || pair.pair.b >= n) {
      throw InputError("completion: symmetric node pair {" + std::to_string(pair.pair.a) + ", " +
                       std::to_string(pair.pair.b) + "} is out of range for " + std::to_string(n) + " nodes");
    }
  }
  if (in.geodesics != nullptr && (in.geodesics->rows() != n || in.geodesics->cols() != n)) {
    throw InputError("completion: the geodesic matrix is not " + std::to_string(n) + " by " + std::to_string(n));
  }
  if (in.cloud->hasNormals() && in.cloud->normals.size() != in.cloud->size()) {
    throw InputError("completion: the cloud has " + std::to_string(in.cloud->normals.size()) + " normals for " +
                     std::to_string(in.cloud->size()) + " points");
  }
}

/// The hole's region as a ball; throws InputError for a malformed hole (`number` names it, 1-based).
void holeBall(const Hole& hole, const std::vector<Vec3>& points, std::size_t number, Vec3& centre, double& radius) {
  const std::string name = "hole " + std::to_string(number);
  if (hole.kind == Hole::Kind::Sphere) {
    if (!hole.centre.allFinite() || !std::isfinite(hole.radius) || !(hole.radius > 0)) {
      throw InputError(name + ": expected a finite centre and a radius > 0");
    }
    centre = hole.centre;
    radius = hole.radius;
    return;
  }
  if (hole.indices.empty()) throw InputError(name + ": expected at least one point index");
  centre = Vec3::Zero();
  for (const int i : hole.indices) {
    if (i < 0 || static_cast<std::size_t>(i) >= points.size()) {
      throw InputError(name + ": point index " + std::to_string(i) + " is out of range (the cloud has " +
                       std::to_string(points.size()) + " points)");
    }
    centre += points[static_cast<std::size_t>(i)];
  }
  centre /= static_cast<double>(hole.indices.size());
  radius = 0;
  for (const int i : hole.indices) radius = std::max(radius, (points[static_cast<std::size_t>(i)] - centre).norm());
}

/// Everything per skeleton that all holes share.
struct SkeletonData {
  const std::vector<Vec3>* nodes = nullptr;
  Adjacency adjacent;
  Eigen::MatrixXd ownGeodesics;
  const Eigen::MatrixXd* geodesics = nullptr;
  double spacing = 0;
  double maxPathLength = 0;
  std::vector<std::vector<int>> nodePoints;                   ///< per node, its input points
  std::vector<double> nodeRadius;                             ///< per node, the median distance of its points from it
  std::vector<std::vector<std::pair<int, double>>> partners;  ///< per node, (partner, votes), strongest first
  std::vector<NodePair> fitPairs;  ///< the symmetric node pairs and {k, k} per axis node: the mirror-plane fit's data
};

SkeletonData prepare(const CompletionInputs& in, const CompletionOptions& options) {
  SkeletonData data;
  const Skeleton& skeleton = *in.skeleton;
  const int n = skeleton.nodeCount();
  data.nodes = &skeleton.nodes;
  data.adjacent = adjacency(skeleton);
  if (in.geodesics != nullptr) {
    data.geodesics = in.geodesics;
  } else {
    data.ownGeodesics = geodesicDistances(skeleton);
    data.geodesics = &data.ownGeodesics;
  }
  data.spacing = in.spacing;
  if (!(data.spacing > 0)) {
    double total = 0;
    for (const auto& [a, b] : skeleton.edges) total += (skeleton.nodes[a] - skeleton.nodes[b]).norm();
    data.spacing = skeleton.edges.empty() ? 0 : total / static_cast<double>(skeleton.edges.size());
  }
  data.maxPathLength = in.maxPathLength;
  if (!(data.maxPathLength > 0)) {
    const Eigen::MatrixXd& g = *data.geodesics;
    data.maxPathLength = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (std::isfinite(g(i, j))) data.maxPathLength = std::max(data.maxPathLength, g(i, j));
      }
    }
  }
  data.nodePoints.resize(static_cast<std::size_t>(n));
  data.nodeRadius.assign(static_cast<std::size_t>(n), 0.0);
  const auto& points = in.cloud->points;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const int node = (*in.pointToNode)[p];
    if (node >= 0) data.nodePoints[static_cast<std::size_t>(node)].push_back(static_cast<int>(p));
  }
  // The median distance, not the largest: a junction node's map also holds a few points of the neighbouring
  // parts, which would make it look as thick as the torso.
  for (int v = 0; v < n; ++v) {
    std::vector<double> distances;
    for (const int p : data.nodePoints[static_cast<std::size_t>(v)]) {
      distances.push_back((points[static_cast<std::size_t>(p)] - skeleton.nodes[v]).norm());
    }
    if (distances.empty()) continue;
    const auto middle = distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2);
    std::nth_element(distances.begin(), middle, distances.end());
    data.nodeRadius[static_cast<std::size_t>(v)] = *middle;
  }
  data.partners.resize(static_cast<std::size_t>(n));
  for (const VotedPair& pair : *in.symmetricPairs) {
    if (pair.pair.a == pair.pair.b) continue;
    data.partners[static_cast<std::size_t>(pair.pair.a)].emplace_back(pair.pair.b, pair.votes);
    data.partners[static_cast<std::size_t>(pair.pair.b)].emplace_back(pair.pair.a, pair.votes);
  }
  for (const VotedPair& pair : *in.symmetricPairs) {
    if (pair.pair.a != pair.pair.b) data.fitPairs.push_back(pair.pair);
  }
  if (in.axisNodes != nullptr) {
    for (const int k : *in.axisNodes) data.fitPairs.push_back({k, k});
  }
  for (auto& list : data.partners) {
    std::stable_sort(list.begin(), list.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
  }
  // The mapped pairs (CompletionInputs::sampleNodes): after the voted ones, so a voted partner is preferred.
  if (in.sampleNodes != nullptr && in.samplePartnerNodes != nullptr &&
      in.sampleNodes->size() == in.samplePartnerNodes->size()) {
    std::vector<std::map<int, int>> counts(static_cast<std::size_t>(n));
    std::vector<int> mapped(static_cast<std::size_t>(n), 0);
    for (std::size_t i = 0; i < in.sampleNodes->size(); ++i) {
      const int a = (*in.sampleNodes)[i];
      const int b = (*in.samplePartnerNodes)[i];
      if (a < 0 || b < 0 || a >= n || b >= n) continue;
      ++mapped[static_cast<std::size_t>(a)];
      ++counts[static_cast<std::size_t>(a)][b];
    }
    for (int t = 0; t < n; ++t) {
      auto& list = data.partners[static_cast<std::size_t>(t)];
      if (!list.empty() || counts[static_cast<std::size_t>(t)].empty()) continue;
      const auto best =
          std::max_element(counts[static_cast<std::size_t>(t)].begin(), counts[static_cast<std::size_t>(t)].end(),
                           [](const auto& x, const auto& y) { return x.second < y.second; });
      const double share = static_cast<double>(best->second) / mapped[static_cast<std::size_t>(t)];
      if (best->first == t || best->second < 2 || share < options.minMappedShare) continue;
      list.emplace_back(best->first, 0.0);
      data.fitPairs.push_back({t, best->first});
    }
  }
  return data;
}

/// The transport G_φ of completion.h for the pair (s, t), with φ fitted to `fitPairs` (the symmetric node pairs
/// and the axis nodes as {k, k}) in a growing geodesic window of s. Returns false if s and t are not connected.
bool pairTransform(const SkeletonData& data, const std::vector<NodePair>& fitPairs, SourceTarget& pair,
                   const CompletionOptions& options, NodeTransform& transform, bool& planeDetermined) {
  const std::vector<Vec3>& nodes = *data.nodes;
  const Eigen::MatrixXd& g = *data.geodesics;
  const int s = pair.source;
  const int t = pair.target;
  const std::vector<int> path = shortestPath(data.adjacent, s, t);
  if (path.size() < 2) return false;
  std::vector<Vec3> x;
  x.reserve(path.size());
  for (const int v : path) x.push_back(nodes[static_cast<std::size_t>(v)]);
  const std::vector<Vec3> tangents = pathTangents(x, options.tangentSpacings * data.spacing);
  const Vec3 d = tangents.front();
  const Mat3 q = rotationMinimisingTransport(x, tangents);
  const Mat3 householder = Mat3::Identity() - 2.0 * d * d.transpose();

  // Maximise Σ b·R(d, φ) a = A cos φ + B sin φ over the oriented node pairs (k near s, k' near t).
  double angle = 0;
  planeDetermined = false;
  double window = std::max(options.windowRadius * data.maxPathLength, 2 * data.spacing);
  const double minimumOffset = 2 * data.spacing;
  for (;;) {
    double sumA = 0;
    double sumB = 0;
    double scale = 0;
    for (const NodePair& candidate : fitPairs) {
      int k = candidate.a;
      int kp = candidate.b;
      if (g(s, kp) + g(t, k) < g(s, k) + g(t, kp)) std::swap(k, kp);
      if (!(g(s, k) <= window)) continue;
      const Vec3 a = householder * (nodes[static_cast<std::size_t>(k)] - nodes[static_cast<std::size_t>(s)]);
      const Vec3 b = q.transpose() * (nodes[static_cast<std::size_t>(kp)] - nodes[static_cast<std::size_t>(t)]);
      const Vec3 aPerp = a - a.dot(d) * d;
      const Vec3 bPerp = b - b.dot(d) * d;
      sumA += b.dot(aPerp);
      sumB += b.dot(d.cross(aPerp));
      // Only nodes well off the tangent line (beyond the refined polyline's zigzag) can fix the plane.
      if (aPerp.norm() >= minimumOffset && bPerp.norm() >= minimumOffset) scale += aPerp.norm() * bPerp.norm();
    }
    const double strength = std::hypot(sumA, sumB);
    if (strength > kTiny) angle = std::atan2(sumB, sumA);
    if (scale > 0 && strength >= options.planeDeterminacy * scale) {
      planeDetermined = true;
      break;
    }
    if (window >= data.maxPathLength) break;
    window *= std::max(options.windowGrowth, 1.01);
  }
  pair.planeAngle = angle;
  transform.linear = q * rotationAbout(d, angle) * householder;
  transform.offset = nodes[static_cast<std::size_t>(t)] - transform.linear * nodes[static_cast<std::size_t>(s)];
  return true;
}

/// The reflection (orthogonal, det −1) x ↦ R x + t that takes `from` closest to `to` in the least-squares sense
/// (fitReflection with equal weights); false for fewer than 3 points or a degenerate (collinear) spread.
bool fitMirror(const std::vector<Vec3>& from, const std::vector<Vec3>& to, Eigen::Matrix3d& rotation,
               Vec3& translation) {
  if (from.size() < 3 || from.size() != to.size()) return false;
  double singularRatio = 0;
  const std::vector<double> equal(from.size(), 1.0);
  return fitReflection(from, to, equal, rotation, translation, &singularRatio) && singularRatio > kTiny;
}

}  // namespace

CompletionInputs completionInputs(const PointCloud& cloud, const DetectionResult& detection) {
  if (!detection.skeleton || !detection.surface || !detection.votes) {
    throw InputError("completion: the detection result lacks the skeleton, surface map or voting stage");
  }
  CompletionInputs in;
  in.cloud = &cloud;
  in.skeleton = &detection.skeleton->refined.skeleton;
  in.pointToNode = &detection.surface->pointToNode;
  in.symmetricPairs = &detection.votes->symmetricPairs;
  in.axisNodes = &detection.votes->axisNodes;
  in.geodesics = &detection.skeleton->geodesics;
  in.cloudIndex = detection.surface->cloudIndex.get();
  if (detection.pointMap && detection.sampling &&
      detection.pointMap->partnerNode.size() == detection.sampling->sampleNode.size()) {
    in.sampleNodes = &detection.sampling->sampleNode;
    in.samplePartnerNodes = &detection.pointMap->partnerNode;
    in.samples = &detection.sampling->samples;
    in.pointMap = detection.pointMap.get();
  }
  in.spacing = detection.skeleton->refined.spacing;
  in.maxPathLength = detection.skeleton->refined.maxPathLength;
  return in;
}

CompletionResult completeHoles(const CompletionInputs& in, const std::vector<Hole>& holes,
                               const CompletionOptions& options, ProgressSink* sink) {
  checkInputs(in);
  const std::vector<Vec3>& points = in.cloud->points;
  if (holes.size() > kMaxHoles) {
    throw InputError(std::to_string(holes.size()) + " holes, more than the " + std::to_string(kMaxHoles) +
                     " one completion fills (docs/cli.md: Limits); fill them in several runs, or as larger holes");
  }
  // Validate every hole before any work.
  std::vector<Vec3> centres(holes.size());
  std::vector<double> radii(holes.size());
  for (std::size_t h = 0; h < holes.size(); ++h) holeBall(holes[h], points, h + 1, centres[h], radii[h]);

  CompletionResult result;
  if (points.empty() || holes.empty()) return result;
  const SkeletonData data = prepare(in, options);
  const std::vector<Vec3>& nodes = *data.nodes;
  const Eigen::MatrixXd& g = *data.geodesics;
  std::optional<PointIndex> ownIndex;
  if (in.cloudIndex == nullptr) ownIndex.emplace(points);
  const PointIndex& index = in.cloudIndex != nullptr ? *in.cloudIndex : *ownIndex;
  const bool normals = in.cloud->hasNormals();
  std::vector<int> everyPoint(points.size());
  std::iota(everyPoint.begin(), everyPoint.end(), 0);
  const double globalSpacing = meanSpacingOf(points, index, everyPoint);
  const double sigma = std::max(options.blendSigma, 1e-3) * data.spacing;

  for (std::size_t h = 0; h < holes.size(); ++h) {
    if (isCancelled(sink)) {
      result.status = Status::Cancelled;
      return result;
    }
    report(sink, static_cast<double>(h) / static_cast<double>(holes.size()), "completion");
    HoleCompletion hole;
    const Vec3 c = centres[h];
    double r = radii[h];
    // The cloud spacing around the hole (the density the fill must have).
    std::vector<int> around = index.withinRadius(c, r * (1 + options.bandFraction));
    hole.spacing = around.size() >= 10 ? meanSpacingOf(points, index, around) : globalSpacing;
    if (holes[h].kind == Hole::Kind::Indices) r = std::max(r, 2 * hole.spacing);
    hole.centre = c;
    hole.radius = r;
    const double band = std::max(options.bandFraction * r, options.minBandSpacings * hole.spacing);

    // Target nodes, found two ways. By the surface they map to (beyond the paper, issue 24): the nodes of the
    // points on the hole's rim (its band) serve the hole, wherever they lie; a hole in a limb's flank has the limb's
    // nodes about a limb radius from its centre, and a skeleton extracted from the holed cloud pulls them farther
    // away. By distance: their surface (of the partner's thickness) reaches into the hole or its band. Each takes
    // its strongest intact partner (centre outside the hole, enough points).
    std::vector<char> onRim(nodes.size(), 0);
    for (const int p : index.withinRadius(c, r + band)) {
      const int node = (*in.pointToNode)[static_cast<std::size_t>(p)];
      if (node >= 0 && (points[static_cast<std::size_t>(p)] - c).norm() > r) onRim[static_cast<std::size_t>(node)] = 1;
    }
    bool anyNear = false;
    for (int t = 0; t < static_cast<int>(nodes.size()); ++t) {
      const double reach = (nodes[static_cast<std::size_t>(t)] - c).norm();
      const bool rim = onRim[static_cast<std::size_t>(t)] != 0;
      bool near = rim;
      for (const auto& [s, votes] : data.partners[static_cast<std::size_t>(t)]) {
        near = near || reach - data.nodeRadius[static_cast<std::size_t>(s)] <= r + band;
      }
      if (!near && reach > r) continue;
      anyNear = true;
      for (const auto& [s, votes] : data.partners[static_cast<std::size_t>(t)]) {
        const bool intact =
            static_cast<int>(data.nodePoints[static_cast<std::size_t>(s)].size()) >= options.minSourcePoints &&
            (nodes[static_cast<std::size_t>(s)] - c).norm() > r;
        if (!intact || (!rim && reach - data.nodeRadius[static_cast<std::size_t>(s)] > r + band)) continue;
        hole.pairs.push_back({s, t, votes, 0.0});
        break;
      }
    }
    if (!anyNear) hole.notes.push_back(CompletionNote::NoTargetNodes);
    // A node in the hole is left out only if no target lies within the blend's reach of it (the sparse voted
    // pairs leave gaps that the blend bridges).
    for (int t = 0; t < static_cast<int>(nodes.size()); ++t) {
      if ((nodes[static_cast<std::size_t>(t)] - c).norm() > r) continue;
      const bool reached = std::any_of(hole.pairs.begin(), hole.pairs.end(),
                                       [&](const SourceTarget& pair) { return g(t, pair.target) <= 3 * sigma; });
      if (!reached) {
        hole.notes.push_back(CompletionNote::NoIntactPartner);
        break;
      }
    }

    std::vector<NodeTransform> transforms;
    std::vector<SourceTarget> used;
    bool undetermined = false;
    for (SourceTarget pair : hole.pairs) {
      NodeTransform transform;
      bool determined = false;
      if (!pairTransform(data, data.fitPairs, pair, options, transform, determined)) continue;
      undetermined = undetermined || !determined;
      transforms.push_back(transform);
      used.push_back(pair);
    }
    hole.pairs = used;
    if (undetermined) hole.notes.push_back(CompletionNote::PlaneUndetermined);

    std::vector<Vec3> moved;
    std::vector<Vec3> movedNormals;
    std::vector<int> origin;
    // Beyond the paper: the surface across from the rim, carried by the point map's reflections.
    if (options.mappedTransport && in.pointMap != nullptr && in.samples != nullptr &&
        in.pointMap->partnerPoint.size() == in.samples->size() && in.pointMap->nodeHasFit.size() == nodes.size()) {
      std::vector<char> taken(points.size(), 0);
      std::vector<Vec3> mapped;
      std::vector<Vec3> mappedNormals;
      std::vector<int> mappedOrigin;
      // The rim's samples and their partners: one reflection fitted to all of them (Kabsch with det −1) takes
      // the partner side's surface onto the hole's.
      std::vector<Vec3> rimPoints;
      std::vector<Vec3> partnerPoints;
      for (std::size_t i = 0; i < in.samples->size(); ++i) {
        const int sample = (*in.samples)[i];
        const int partner = in.pointMap->partnerPoint[i];
        if (sample < 0 || partner < 0) continue;
        const double distance = (points[static_cast<std::size_t>(sample)] - c).norm();
        if (distance <= r || distance > r + band) continue;
        rimPoints.push_back(points[static_cast<std::size_t>(sample)]);
        partnerPoints.push_back(points[static_cast<std::size_t>(partner)]);
      }
      // Trimmed: a few of the rim's partners may be wrong (another limb); the pairs farther than twice the
      // median residual (and two spacings) from the fit are dropped and the reflection fitted again.
      Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
      Vec3 translation = Vec3::Zero();
      bool fitted = rimPoints.size() >= 4 && fitMirror(partnerPoints, rimPoints, rotation, translation);
      for (int round = 0; fitted && round < 3; ++round) {
        std::vector<double> residuals(rimPoints.size());
        for (std::size_t i = 0; i < rimPoints.size(); ++i) {
          residuals[i] = (rotation * partnerPoints[i] + translation - rimPoints[i]).norm();
        }
        std::vector<double> sorted = residuals;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
        const double cut = std::max(2 * sorted[sorted.size() / 2], 2 * hole.spacing);
        std::vector<Vec3> keptRim;
        std::vector<Vec3> keptPartner;
        for (std::size_t i = 0; i < rimPoints.size(); ++i) {
          if (residuals[i] > cut) continue;
          keptRim.push_back(rimPoints[i]);
          keptPartner.push_back(partnerPoints[i]);
        }
        if (keptRim.size() == rimPoints.size() || keptRim.size() < 4) break;
        rimPoints = std::move(keptRim);
        partnerPoints = std::move(keptPartner);
        fitted = fitMirror(partnerPoints, rimPoints, rotation, translation);
      }
      std::vector<int> sources;
      for (const Vec3& partner : partnerPoints) {
        for (const int y : index.withinRadius(partner, 2 * r + band)) {
          if (taken[static_cast<std::size_t>(y)]) continue;
          taken[static_cast<std::size_t>(y)] = 1;
          sources.push_back(y);
        }
      }
      if (fitted) {
        for (const int y : sources) {
          mapped.push_back(rotation * points[static_cast<std::size_t>(y)] + translation);
          if (normals) mappedNormals.push_back(rotation * in.cloud->normals[static_cast<std::size_t>(y)]);
          mappedOrigin.push_back(y);
        }
      }
      moved = std::move(mapped);
      movedNormals = std::move(mappedNormals);
      origin = std::move(mappedOrigin);
    }
    // §4.6, where the point map gave nothing to carry: transport every point of the nodes within 3σ of a source
    // along the skeleton (the voted pairs are sparse on some shapes; this bridges the unpaired nodes between
    // them), a Gaussian-weighted average of its images under the transforms of the pairs whose source lies
    // within 3σ of the point's node.
    if (moved.empty()) {
      for (int k = 0; k < static_cast<int>(nodes.size()); ++k) {
        if ((nodes[static_cast<std::size_t>(k)] - c).norm() <= r) continue;  // not intact
        std::vector<std::size_t> nearby;
        for (std::size_t j = 0; j < used.size(); ++j) {
          if (g(k, used[j].source) <= 3 * sigma) nearby.push_back(j);
        }
        if (nearby.empty()) continue;
        for (const int p : data.nodePoints[static_cast<std::size_t>(k)]) {
          const Vec3& x = points[static_cast<std::size_t>(p)];
          std::vector<double> d2(nearby.size());
          double least = std::numeric_limits<double>::infinity();
          for (std::size_t q = 0; q < nearby.size(); ++q) {
            d2[q] = (x - nodes[static_cast<std::size_t>(used[nearby[q]].source)]).squaredNorm();
            least = std::min(least, d2[q]);
          }
          Vec3 position = Vec3::Zero();
          Vec3 normal = Vec3::Zero();
          double total = 0;
          for (std::size_t q = 0; q < nearby.size(); ++q) {
            const double w = std::exp(-(d2[q] - least) / (2 * sigma * sigma));
            const NodeTransform& transform = transforms[nearby[q]];
            position += w * (transform.linear * x + transform.offset);
            if (normals) normal += w * (transform.linear * in.cloud->normals[static_cast<std::size_t>(p)]);
            total += w;
          }
          moved.push_back(position / total);
          if (normals) movedNormals.push_back(normal.norm() > kTiny ? Vec3(normal.normalized()) : Vec3::UnitZ());
          origin.push_back(p);
        }
      }
    }
    hole.transported = moved.size();

    // ICP on the overlap: transported points outside the hole but within its band.
    std::vector<Vec3> overlap;
    for (const Vec3& p : moved) {
      const double distance = (p - c).norm();
      if (distance > r && distance <= r + band) overlap.push_back(p);
    }
    constexpr std::size_t kMinimumOverlap = 10;
    if (options.icp && !moved.empty()) {
      if (overlap.size() < kMinimumOverlap) {
        hole.notes.push_back(CompletionNote::IcpNoOverlap);
      } else {
        const IcpOutcome icp = runIcp(overlap, points, index, hole.spacing, options, sink);
        hole.initialResidual = icp.initialResidual;
        hole.icpIterations = icp.iterations;
        hole.icpCorrespondences = icp.correspondences;
        if (icp.improved) {
          hole.icpResidual = icp.residual;
          for (Vec3& p : moved) p = icp.rotation * p + icp.translation;
          for (Vec3& n : movedNormals) n = icp.rotation * n;
        } else {
          hole.icpResidual = icp.initialResidual;
          hole.notes.push_back(CompletionNote::IcpNotImproved);
        }
      }
    } else if (overlap.size() >= kMinimumOverlap) {
      hole.initialResidual =
          correspond(overlap, points, index, options.icpRejectFactor, hole.spacing, nullptr, nullptr);
      hole.icpResidual = hole.initialResidual;
    }

    // A patch that does not meet the rim (beyond the paper): it landed beside the missing surface, and its points
    // would be new surface where there is none. Reported, not written.
    if (options.maxResidual > 0 && hole.icpCorrespondences > 0 &&
        hole.icpResidual > options.maxResidual * hole.spacing) {
      hole.notes.push_back(CompletionNote::PoorFit);
      result.holes.push_back(std::move(hole));
      continue;
    }

    // Keep what falls into the hole, away from existing surface, at the cloud's density (also against the new
    // points of earlier holes). A single point's gap to the input says little (a random sample has wide gaps
    // between its points), so the test is on the gap averaged over the transported neighbours within
    // smoothRadius spacings: it is large only where surface is missing over an area.
    const double smoothRadius = options.smoothRadius * hole.spacing;
    std::vector<double> gap(moved.size(), 0.0);
    for (std::size_t i = 0; i < moved.size(); ++i) {
      if ((moved[i] - c).norm() > r + smoothRadius) continue;
      gap[i] = (points[static_cast<std::size_t>(index.nearest(moved[i]))] - moved[i]).norm();
    }
    DiskGrid disk(options.thinning * hole.spacing);
    for (const Vec3& p : result.points) {
      if ((p - c).norm() <= r + options.thinning * hole.spacing) disk.tryAdd(p);
    }
    if (moved.empty()) {
      result.holes.push_back(std::move(hole));
      continue;
    }
    const PointIndex movedIndex(moved);
    bool inHole = false;
    for (std::size_t i = 0; i < moved.size(); ++i) {
      if ((moved[i] - c).norm() > r) continue;
      inHole = true;
      if (gap[i] <= options.minGap * hole.spacing) continue;
      double sum = 0;
      int count = 0;
      for (const int j : movedIndex.withinRadius(moved[i], smoothRadius)) {
        if ((moved[static_cast<std::size_t>(j)] - c).norm() > r + smoothRadius) continue;
        sum += gap[static_cast<std::size_t>(j)];
        ++count;
      }
      if (count == 0 || sum / count <= options.keepDistance * hole.spacing) continue;
      if (!disk.tryAdd(moved[i])) continue;
      result.points.push_back(moved[i]);
      if (normals) result.normals.push_back(movedNormals[i]);
      result.sourcePoint.push_back(origin[i]);
      result.hole.push_back(static_cast<int>(h));
      ++hole.pointsAdded;
    }
    if (inHole && hole.pointsAdded == 0) hole.notes.push_back(CompletionNote::NothingMissing);
    result.holes.push_back(std::move(hole));
  }
  report(sink, 1.0, "completion");
  return result;
}

PointCloud completedCloud(const PointCloud& cloud, const CompletionResult& completion,
                          std::vector<std::uint8_t>* synthesized) {
  PointCloud out = cloud;
  out.points.insert(out.points.end(), completion.points.begin(), completion.points.end());
  if (cloud.hasNormals()) {
    if (completion.normals.size() == completion.points.size()) {
      out.normals.insert(out.normals.end(), completion.normals.begin(), completion.normals.end());
    } else {
      out.normals.clear();
    }
  }
  if (cloud.hasColors()) {
    for (const int source : completion.sourcePoint)
      out.colors.push_back(cloud.colors[static_cast<std::size_t>(source)]);
  }
  if (synthesized != nullptr) {
    synthesized->assign(cloud.size(), 0);
    synthesized->resize(out.size(), 1);
  }
  return out;
}

}  // namespace symskel::core
