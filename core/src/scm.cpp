#include "symskel/core/scm.h"

#include "symskel/core/point_index.h"
#include "symskel/core/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace symskel::core {

namespace {

struct RelevantPair {
  std::uint64_t key;    // point pair i < j as i·M + j
  float distance;       // d̃({x_i, x_j}, {n_p, n_q})
  float dissimilarity;  // D_{n_p, n_q}
};

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// η_p for every node (§3.5).
std::vector<std::vector<int>> neighbourhoods(const std::vector<Vec3>& samples, const std::vector<int>& sampleNode,
                                             const Skeleton& skeleton, const ScmOptions& options) {
  const int n = skeleton.nodeCount();
  std::vector<std::vector<int>> eta(static_cast<std::size_t>(n));
  if (options.neighbourhood == Neighbourhood::Knn) {
    const PointIndex index(samples);
    for (int p = 0; p < n; ++p) eta[p] = index.nearestK(skeleton.nodes[p], options.k);
  } else {
    const auto graph = adjacency(skeleton);
    for (std::size_t s = 0; s < sampleNode.size(); ++s) {
      const int v = sampleNode[s];
      eta[v].push_back(static_cast<int>(s));
      for (const auto& [u, length] : graph[v]) eta[u].push_back(static_cast<int>(s));
    }
  }
  return eta;
}

}  // namespace

ScmResult buildScm(const std::vector<Vec3>& samples, const std::vector<int>& sampleNode, const Skeleton& skeleton,
                   const ElectorResult& electors, const VoteResult& votes, const ScmOptions& options,
                   ProgressSink* sink) {
  ScmResult result;
  const auto m = static_cast<std::uint64_t>(samples.size());
  const int n = skeleton.nodeCount();

  // D_{n_p,n_q}: the minimal intrinsic deviation over the electors containing the pair (§3.5).
  std::unordered_map<std::uint64_t, double> electorDeviation;
  for (const Elector& elector : electors.electors) {
    for (const NodePair& pair : elector.pairs) {
      const std::uint64_t key = static_cast<std::uint64_t>(pair.a) * n + pair.b;
      auto [it, inserted] = electorDeviation.emplace(key, elector.deviation);
      if (!inserted) it->second = std::min(it->second, elector.deviation);
    }
  }
  std::vector<std::pair<NodePair, double>>& pairs = result.nodePairDissimilarity;
  if (options.pairSource == ScmPairSource::Electors) {
    for (const auto& [key, deviation] : electorDeviation) {
      pairs.push_back({{static_cast<int>(key / n), static_cast<int>(key % n)}, deviation});
    }
    std::sort(pairs.begin(), pairs.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  } else {
    for (const VotedPair& voted : votes.symmetricPairs) {
      const auto it = electorDeviation.find(static_cast<std::uint64_t>(voted.pair.a) * n + voted.pair.b);
      // A voted pair got its votes from electors, so it is in one; guard anyway.
      if (it != electorDeviation.end()) pairs.push_back({voted.pair, it->second});
    }
  }
  if (options.axisPairs && !votes.axisNodes.empty()) {
    // An axis pair {n, n} is in no elector; it takes the median dissimilarity of the symmetric pairs, so it
    // is neither the most nor the least trusted correspondence.
    std::vector<double> values;
    for (const auto& [pair, deviation] : pairs) values.push_back(deviation);
    const double axisDeviation = median(values);
    for (int v : votes.axisNodes) pairs.push_back({{v, v}, axisDeviation});
  }

  const auto eta = neighbourhoods(samples, sampleNode, skeleton, options);
  report(sink, 0.2, "scm");
  if (isCancelled(sink)) {
    result.status = Status::Cancelled;
    return result;
  }

  // Relevant node pairs Γ_ij of every point pair, with d̃ (max of the two point-to-node distances).
  std::vector<RelevantPair> relevant;
  auto add = [&](int i, int j, double distance, double dissimilarity) {
    if (i == j) return;
    const std::uint64_t key = i < j ? i * m + j : j * m + i;
    relevant.push_back({key, static_cast<float>(distance), static_cast<float>(dissimilarity)});
  };
  for (const auto& [pair, deviation] : pairs) {
    const auto& etaP = eta[pair.a];
    const auto& etaQ = eta[pair.b];
    const Vec3& np = skeleton.nodes[pair.a];
    const Vec3& nq = skeleton.nodes[pair.b];
    for (int i : etaP) {
      const double di = (samples[i] - np).norm();
      for (int j : etaQ) add(i, j, std::max(di, (samples[j] - nq).norm()), deviation);
    }
  }
  report(sink, 0.5, "scm");
  if (isCancelled(sink)) {
    result.status = Status::Cancelled;
    return result;
  }
  std::sort(relevant.begin(), relevant.end(),
            [](const RelevantPair& x, const RelevantPair& y) { return x.key < y.key; });

  // Eq. 3 per point pair.
  std::vector<std::pair<std::uint64_t, double>> blended;
  for (std::size_t begin = 0; begin < relevant.size();) {
    std::size_t end = begin;
    double maxDistance = 0;
    while (end < relevant.size() && relevant[end].key == relevant[begin].key) {
      maxDistance = std::max(maxDistance, static_cast<double>(relevant[end].distance));
      ++end;
    }
    double weighted = 0;
    double weights = 0;
    for (std::size_t r = begin; r < end; ++r) {
      double w = 1.0;
      if (options.blending == Blending::Paper) {
        if (maxDistance > 0) w = std::pow(1.0 - relevant[r].distance / maxDistance, 2);
      } else if (maxDistance > 0) {
        // The printed weight gives the farthest relevant pair weight 0, so a point pair with a single relevant
        // pair would get D = 0 (66% of all entries, paper-calibration.md); halving the ratio keeps every
        // relevant pair in the blend, and the weighted mean keeps D on the scale of the node dissimilarities.
        w = std::pow(1.0 - 0.5 * relevant[r].distance / maxDistance, 2);
      }
      weighted += w * relevant[r].dissimilarity;
      weights += w;
    }
    const double dissimilarity =
        options.blending == Blending::Paper ? weighted : (weights > 0 ? weighted / weights : 0.0);
    blended.emplace_back(relevant[begin].key, dissimilarity);
    begin = end;
  }
  relevant.clear();
  relevant.shrink_to_fit();

  double maxDissimilarity = 0;
  for (const auto& [key, d] : blended) maxDissimilarity = std::max(maxDissimilarity, std::abs(d));
  result.maxDissimilarity = maxDissimilarity;
  const double scale = options.sigma * maxDissimilarity;

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(2 * blended.size() + m);
  std::vector<char> covered(m, 0);
  for (const auto& [key, d] : blended) {
    const int i = static_cast<int>(key / m);
    const int j = static_cast<int>(key % m);
    // Gaussian kernel C_ij = exp(−(D / (σ·D_max))²); identical dissimilarities everywhere (an exactly symmetric
    // skeleton gives D = 0) make every relevant pair fully symmetric.
    const double c = scale > 0 ? std::exp(-std::pow(d / scale, 2)) : 1.0;
    if (c <= 0) continue;  // underflow: as dissimilar as a pair with no relevant node pair
    triplets.emplace_back(i, j, c);
    triplets.emplace_back(j, i, c);
    covered[i] = covered[j] = 1;
  }
  for (std::uint64_t i = 0; i < m; ++i) triplets.emplace_back(static_cast<int>(i), static_cast<int>(i), 1.0);
  result.matrix.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  result.matrix.setFromTriplets(triplets.begin(), triplets.end());
  result.nonZeros = triplets.size() - m;
  result.coveredSamples = static_cast<int>(std::count(covered.begin(), covered.end(), 1));
  report(sink, 1.0, "scm");
  return result;
}

}  // namespace symskel::core
