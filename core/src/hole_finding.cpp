#include "symskel/core/hole_finding.h"

#include "disjoint_sets.h"
#include "symskel/core/error.h"
#include "symskel/core/point_index.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace symskel::core {

namespace {

/// The unit normal (up to sign) of each of `which` points: the least principal axis of its `k` nearest points; the
/// others keep +z.
std::vector<Vec3> pcaNormals(const std::vector<Vec3>& points, const PointIndex& index, int k,
                             const std::vector<int>& which) {
  std::vector<Vec3> normals(points.size(), Vec3::UnitZ());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t n = 0; n < static_cast<std::ptrdiff_t>(which.size()); ++n) {
    const auto i = static_cast<std::size_t>(which[static_cast<std::size_t>(n)]);
    const std::vector<int> near = index.nearestK(points[i], k);
    if (near.size() < 3) continue;
    Vec3 mean = Vec3::Zero();
    for (const int j : near) mean += points[static_cast<std::size_t>(j)];
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const int j : near) {
      const Vec3 d = points[static_cast<std::size_t>(j)] - mean;
      covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    normals[i] = solver.eigenvectors().col(0);
  }
  return normals;
}

}  // namespace

std::vector<FoundHole> findHoles(const PointCloud& cloud, const DetectionResult& detection,
                                 const HoleFindingOptions& options) {
  if (!detection.surface || !detection.pointMap) {
    throw InputError("finding holes: the detection has no surface map or point map (run the whole detection)");
  }
  const std::vector<int>& pointToNode = detection.surface->pointToNode;
  const PointMapResult& map = *detection.pointMap;
  if (pointToNode.size() != cloud.size()) {
    throw InputError("finding holes: the detection ran on " + std::to_string(pointToNode.size()) +
                     " points, the cloud has " + std::to_string(cloud.size()));
  }
  const std::vector<Vec3>& points = cloud.points;
  if (points.size() < 2) return {};
  const PointIndex index(points);
  const double spacing = sampledMeanSpacing(points, index);
  if (!(spacing > 0)) return {};
  const double empty = options.emptySpacings * spacing;

  // Witnesses: points whose mirror image (the reflection fitted at their node) lands where the cloud is not.
  std::vector<int> witnesses;
  std::vector<Vec3> mirrored;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const int node = pointToNode[p];
    if (node < 0 || static_cast<std::size_t>(node) >= map.nodeHasFit.size() ||
        !map.nodeHasFit[static_cast<std::size_t>(node)]) {
      continue;
    }
    const Vec3 q = map.nodeRotation[static_cast<std::size_t>(node)] * points[p] +
                   map.nodeTranslation[static_cast<std::size_t>(node)];
    if ((points[static_cast<std::size_t>(index.nearest(q))] - q).norm() <= empty) continue;
    witnesses.push_back(static_cast<int>(p));
    mirrored.push_back(q);
  }
  if (witnesses.empty()) return {};

  // One group per set of touching mirrored positions (union-find over the pairs within the link distance).
  const PointIndex mirroredIndex(mirrored);
  std::vector<int> parent(mirrored.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t w = 0; w < mirrored.size(); ++w) {
    for (const int other : mirroredIndex.withinRadius(mirrored[w], options.linkSpacings * spacing)) {
      unite(parent, static_cast<int>(w), other);
    }
  }
  std::vector<std::vector<int>> groups(mirrored.size());
  for (std::size_t w = 0; w < mirrored.size(); ++w)
    groups[static_cast<std::size_t>(findRoot(parent, static_cast<int>(w)))].push_back(static_cast<int>(w));
  std::vector<int> candidates;  // the witnesses of groups large enough to be a hole
  for (const std::vector<int>& group : groups) {
    if (static_cast<int>(group.size()) >= options.minWitnesses)
      candidates.insert(candidates.end(), group.begin(), group.end());
  }
  if (candidates.empty()) return {};

  // Which of their mirrored positions lie in a gap of the surface rather than off it. The input points nearest to a
  // position in a hole surround it along the surface: their directions from it cancel out and run along their
  // tangent planes. Off the surface (a reflection that misses: above a patch, or inside a limb) they lie to one
  // side of it, or around it but facing it (inside a tube). The ring of each position first, then the normals of
  // the ring points only.
  std::vector<std::vector<int>> rings(candidates.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t c = 0; c < static_cast<std::ptrdiff_t>(candidates.size()); ++c) {
    const Vec3& q = mirrored[static_cast<std::size_t>(candidates[static_cast<std::size_t>(c)])];
    std::vector<double> d2;
    std::vector<int> near = index.nearestK(q, options.ringPoints, &d2);
    if (near.empty()) continue;
    const double nearest = std::sqrt(d2.front());
    const double reach = std::max(nearest + options.ringSpacings * spacing, options.ringReach * nearest);
    std::size_t count = 0;
    while (count < near.size() && std::sqrt(d2[count]) <= reach) ++count;
    near.resize(count);
    rings[static_cast<std::size_t>(c)] = std::move(near);
  }
  std::vector<int> ringPoints;
  for (const std::vector<int>& ring : rings) ringPoints.insert(ringPoints.end(), ring.begin(), ring.end());
  std::sort(ringPoints.begin(), ringPoints.end());
  ringPoints.erase(std::unique(ringPoints.begin(), ringPoints.end()), ringPoints.end());
  const std::vector<Vec3> normals = pcaNormals(points, index, options.normalNeighbours, ringPoints);
  std::vector<char> inGap(mirrored.size(), 0);
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::vector<int>& ring = rings[c];
    if (ring.size() < 3) continue;
    const Vec3& q = mirrored[static_cast<std::size_t>(candidates[c])];
    Vec3 sum = Vec3::Zero();
    double facing = 0;
    for (const int x : ring) {
      const Vec3 u = (points[static_cast<std::size_t>(x)] - q).normalized();
      sum += u;
      facing += std::abs(u.dot(normals[static_cast<std::size_t>(x)]));
    }
    const auto n = static_cast<double>(ring.size());
    inGap[static_cast<std::size_t>(candidates[c])] =
        sum.norm() / n <= options.maxOneSidedness && facing / n <= options.maxFacing ? 1 : 0;
  }

  std::vector<FoundHole> holes;
  for (const std::vector<int>& group : groups) {
    if (static_cast<int>(group.size()) < options.minWitnesses) continue;
    FoundHole hole;
    const auto gaps =
        std::count_if(group.begin(), group.end(), [&](int w) { return inGap[static_cast<std::size_t>(w)] != 0; });
    if (gaps < options.minInGap) continue;
    hole.inGap = static_cast<std::size_t>(gaps);
    for (const int w : group) hole.centre += mirrored[static_cast<std::size_t>(w)];
    hole.centre /= static_cast<double>(group.size());
    double reach = 0;
    for (const int w : group) {
      reach = std::max(reach, (mirrored[static_cast<std::size_t>(w)] - hole.centre).norm());
      hole.witnesses.push_back(witnesses[static_cast<std::size_t>(w)]);
    }
    hole.radius = reach + options.marginSpacings * spacing;
    std::sort(hole.witnesses.begin(), hole.witnesses.end());
    holes.push_back(std::move(hole));
  }
  std::stable_sort(holes.begin(), holes.end(),
                   [](const FoundHole& a, const FoundHole& b) { return a.witnesses.size() > b.witnesses.size(); });
  return holes;
}

}  // namespace symskel::core
