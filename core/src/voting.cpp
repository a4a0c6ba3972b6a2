#include "symskel/core/voting.h"

#include <algorithm>
#include <cmath>

namespace symskel::core {

VoteResult voteNodePairs(const ElectorResult& electors, const Eigen::MatrixXd& geodesics, double spacing,
                         const VoteOptions& options) {
  const int n = static_cast<int>(geodesics.rows());
  VoteResult result;
  result.votes = Eigen::MatrixXd::Zero(n, n);
  // §3.4: every elector casts one vote for each node pair it contains (Fig. 4).
  for (const Elector& elector : electors.electors) {
    for (const NodePair& pair : elector.pairs) {
      result.votes(pair.a, pair.b) += 1;
      if (pair.a != pair.b) result.votes(pair.b, pair.a) += 1;
    }
  }
  result.maxVotes = n > 0 ? result.votes.maxCoeff() : 0.0;
  if (result.maxVotes <= 0) return result;

  const double limit = options.threshold * result.maxVotes;
  const Eigen::VectorXd rowMax = result.votes.rowwise().maxCoeff();
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double v = result.votes(i, j);
      if (v > limit && v >= options.rowRatio * rowMax(i) && v >= options.rowRatio * rowMax(j)) {
        result.symmetricPairs.push_back({{i, j}, v});
      }
    }
  }
  if (options.consistencyShare > 0 && result.symmetricPairs.size() > 1) {
    const double tolerance = options.consistencyTolerance * spacing;
    std::vector<int> agreeing(result.symmetricPairs.size(), 0);
    for (std::size_t i = 0; i < result.symmetricPairs.size(); ++i) {
      for (std::size_t j = 0; j < result.symmetricPairs.size(); ++j) {
        if (i != j &&
            supportsEachOther(geodesics, result.symmetricPairs[i].pair, result.symmetricPairs[j].pair, tolerance)) {
          ++agreeing[i];
        }
      }
    }
    const int best = *std::max_element(agreeing.begin(), agreeing.end());
    std::vector<VotedPair> consistent;
    for (std::size_t i = 0; i < result.symmetricPairs.size(); ++i) {
      if (agreeing[i] >= options.consistencyShare * best) consistent.push_back(result.symmetricPairs[i]);
    }
    result.symmetricPairs = std::move(consistent);
  }
  std::stable_sort(result.symmetricPairs.begin(), result.symmetricPairs.end(),
                   [](const VotedPair& x, const VotedPair& y) { return x.votes > y.votes; });

  if (options.detectAxis && !result.symmetricPairs.empty()) {
    // Beyond the paper (docs/calibration.md): a node on the symmetry axis is equidistant from both nodes
    // of (almost) every symmetric pair; such nodes become self-symmetric {n, n} pairs in the SCM.
    const double tolerance = options.axisTolerance * spacing;
    const double needed = options.axisShare * static_cast<double>(result.symmetricPairs.size());
    for (int v = 0; v < n; ++v) {
      int equidistant = 0;
      for (const VotedPair& pair : result.symmetricPairs) {
        if (std::abs(geodesics(v, pair.pair.a) - geodesics(v, pair.pair.b)) <= tolerance) ++equidistant;
      }
      if (equidistant >= needed) result.axisNodes.push_back(v);
    }
  }
  return result;
}

std::vector<std::vector<int>> nodePartners(const VoteResult& votes, int nodeCount) {
  std::vector<std::vector<int>> partners(static_cast<std::size_t>(nodeCount));
  for (const VotedPair& pair : votes.symmetricPairs) {  // sorted strongest first
    partners[pair.pair.a].push_back(pair.pair.b);
    partners[pair.pair.b].push_back(pair.pair.a);
  }
  for (int v : votes.axisNodes) partners[v].push_back(v);
  return partners;
}

}  // namespace symskel::core
