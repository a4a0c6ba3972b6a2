#include "symskel/core/regions.h"

#include "symskel/core/point_index.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>

namespace symskel::core {

namespace {

// Splits the samples of a pair cluster into two sides; returns a side (0/1) per sample of `members`, or an
// empty vector if one side would be empty.
std::vector<int> splitSides(const std::vector<int>& members, const RegionInputs& in) {
  const auto& sampleNode = *in.sampleNode;
  const auto& partnerNode = *in.partnerNode;
  std::map<int, int> local;  // node → row
  for (int s : members) local.emplace(sampleNode[s], 0);
  int rows = 0;
  for (auto& [node, row] : local) row = rows++;
  Eigen::MatrixXd adjacency = Eigen::MatrixXd::Zero(rows, rows);
  for (const auto& [a, b] : in.skeleton->edges) {
    const auto ia = local.find(a);
    const auto ib = local.find(b);
    if (ia != local.end() && ib != local.end()) {
      adjacency(ia->second, ib->second) += 1;
      adjacency(ib->second, ia->second) += 1;
    }
  }
  // Counterpart links push the two nodes to opposite sides; each node's links add up to weight 2 so that they
  // outweigh its (at most two) chain edges inside a limb.
  std::vector<int> links(rows, 0);
  for (int s : members) {
    if (partnerNode[s] >= 0 && local.count(partnerNode[s]) != 0) ++links[local[sampleNode[s]]];
  }
  for (int s : members) {
    const auto it = local.find(partnerNode[s]);
    if (partnerNode[s] < 0 || it == local.end()) continue;
    const int u = local[sampleNode[s]];
    const int v = it->second;
    if (u == v) continue;
    const double w = 2.0 / links[u];
    adjacency(u, v) -= w;
    adjacency(v, u) -= w;
  }
  // Signed Laplacian L = D̄ − A with D̄ the absolute row sums: its smallest eigenvector's signs give the
  // two-sided split that breaks the fewest same-side and opposite-side links.
  Eigen::MatrixXd laplacian = -adjacency;
  for (int r = 0; r < rows; ++r) laplacian(r, r) = adjacency.row(r).cwiseAbs().sum() - adjacency(r, r);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(laplacian);
  const Eigen::VectorXd vector = solver.eigenvectors().col(0);
  std::vector<int> side(members.size());
  int ones = 0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    side[k] = vector(local[sampleNode[members[k]]]) > 0 ? 1 : 0;
    ones += side[k];
  }
  if (ones == 0 || ones == static_cast<int>(members.size())) return {};
  return side;
}

}  // namespace

std::vector<int> fillUnlabelled(const std::vector<int>& labels, const std::vector<int>& sampleNode,
                                const std::vector<Vec3>& samples, const Eigen::MatrixXd& geodesics) {
  std::vector<int> filled = labels;
  std::vector<int> labelled;
  for (std::size_t s = 0; s < labels.size(); ++s) {
    if (labels[s] >= 0) labelled.push_back(static_cast<int>(s));
  }
  if (labelled.empty()) return filled;
  for (std::size_t s = 0; s < labels.size(); ++s) {
    if (labels[s] >= 0) continue;
    double bestGeodesic = std::numeric_limits<double>::infinity();
    double bestEuclidean = std::numeric_limits<double>::infinity();
    for (int t : labelled) {
      const double g = geodesics(sampleNode[s], sampleNode[t]);
      const double e = (samples[s] - samples[t]).squaredNorm();
      if (g < bestGeodesic || (g == bestGeodesic && e < bestEuclidean)) {
        bestGeodesic = g;
        bestEuclidean = e;
        filled[s] = labels[t];
      }
    }
  }
  return filled;
}

std::vector<int> nearestCoreSamples(int coreCount, const std::vector<Vec3>& samples, const std::vector<int>& sampleNode,
                                    const Skeleton& skeleton, int candidates) {
  const int m = static_cast<int>(samples.size());
  std::vector<int> core(static_cast<std::size_t>(m));
  std::iota(core.begin(), core.end(), 0);
  if (coreCount <= 0 || coreCount >= m) return core;
  std::vector<std::vector<int>> neighbours(skeleton.nodes.size());
  for (const auto& [a, b] : skeleton.edges) {
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }
  const std::vector<Vec3> corePositions(samples.begin(), samples.begin() + coreCount);
  const PointIndex index(corePositions);
#pragma omp parallel for schedule(dynamic, 256)
  for (int s = coreCount; s < m; ++s) {
    const std::vector<int> nearest = index.nearestK(samples[s], candidates);
    const int node = sampleNode[s];
    const auto& adjacent = neighbours[node];
    core[s] = nearest.front();
    for (int c : nearest) {
      const int other = sampleNode[c];
      if (other == node || std::find(adjacent.begin(), adjacent.end(), other) != adjacent.end()) {
        core[s] = c;
        break;
      }
    }
  }
  return core;
}

RegionResult extractRegions(const RegionInputs& in, const RegionOptions& options) {
  RegionResult result;
  const auto& labels = *in.labels;
  result.regionOfSample.assign(labels.size(), -1);
  const int clusters = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<std::vector<int>> members(std::max(clusters, 0));
  for (std::size_t s = 0; s < labels.size(); ++s) {
    if (labels[s] >= 0) members[labels[s]].push_back(static_cast<int>(s));
  }
  const double far = options.farDistance * in.spacing;
  auto addRegion = [&](int cluster, RegionKind kind, std::vector<int> samples) {
    Region region;
    region.id = static_cast<int>(result.regions.size());
    region.kind = kind;
    region.cluster = cluster;
    std::sort(samples.begin(), samples.end());
    for (int s : samples) result.regionOfSample[s] = region.id;
    region.samples = std::move(samples);
    result.regions.push_back(std::move(region));
    return static_cast<int>(result.regions.size()) - 1;
  };
  for (int c = 0; c < clusters; ++c) {
    const auto& group = members[c];
    if (group.empty()) continue;
    int farCount = 0;
    for (int s : group) {
      const int pn = (*in.partnerNode)[s];
      if (pn >= 0 && (*in.geodesics)((*in.sampleNode)[s], pn) > far) ++farCount;
    }
    const bool pair = farCount >= options.pairShare * static_cast<double>(group.size());
    std::vector<int> side = pair ? splitSides(group, in) : std::vector<int>{};
    if (side.empty()) {
      addRegion(c, RegionKind::Self, group);
      continue;
    }
    std::vector<int> first;
    std::vector<int> second;
    for (std::size_t k = 0; k < group.size(); ++k) (side[k] == 0 ? first : second).push_back(group[k]);
    // The side holding the smallest sample index comes first, so ids are stable.
    if (second.front() < first.front()) std::swap(first, second);
    const int a = addRegion(c, RegionKind::Pair, std::move(first));
    const int b = addRegion(c, RegionKind::Pair, std::move(second));
    result.regions[a].partner = b;
    result.regions[b].partner = a;
  }
  return result;
}

}  // namespace symskel::core
