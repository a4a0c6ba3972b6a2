// §3.4 electors voting for symmetric node pairs, and detection of the nodes on the symmetry axis.
#pragma once

#include "symskel/core/electors.h"
#include "symskel/core/types.h"

#include <Eigen/Core>

#include <vector>

namespace symskel::core {

struct VoteOptions {
  /// A node pair is symmetric if its votes exceed threshold · max votes. Paper §3.4: 0.1. Default 0.5:
  /// measured to give near one-to-one node pairs (np 0.95 → 0.97, docs/calibration.md); at 0.1 each limb
  /// node gets ~5 partners.
  double threshold = 0.5;
  /// Beyond the paper: a pair must also have at least rowRatio × the largest vote in the rows of both its
  /// nodes, which removes the weaker "sliding" pairs around junctions while keeping nodes with several
  /// comparable partners. 0 = off (the paper).
  double rowRatio = 0.9;
  /// Beyond the paper: a symmetric pair must satisfy Eq. 1, within consistencyTolerance · h, with at least
  /// consistencyShare × as many other symmetric pairs as the best-agreeing pair does, i.e. belong to a
  /// prominent symmetry. Removes pairs that are locally plausible but globally wrong (a hind-leg root paired
  /// with the front junction of a quadruped). 0 = off (the paper). Relative to the best-agreeing pair, not to
  /// all pairs: on an extracted skeleton whose junctions sit off-centre, each limb's pairs agree among
  /// themselves but not with another limb's, and a share of all pairs dropped the minority limb (TOSCA david0:
  /// the legs; rate at 5% 0.74 → 0.98 with axisTolerance 4).
  double consistencyShare = 0.5;
  double consistencyTolerance = 2.0;
  /// Beyond the paper: mark axis nodes (equidistant from both nodes of the symmetric pairs) so that
  /// self-symmetric regions can arise (the Branch filter removes every {n, n} pair). Paper: off.
  bool detectAxis = true;
  /// A node is on the axis if |d_S(n,p) − d_S(n,q)| ≤ axisTolerance · h for at least axisShare of the
  /// symmetric node pairs {p, q}. 4 h measured (2 h before): extracted skeletons place junctions a few h
  /// off-centre, which offsets every spine node's two distances by as much (TOSCA david0 kept 2 of its ~50
  /// spine nodes at 2 h). Limb nodes within axisTolerance / 2 spacings of their junction are marked too.
  double axisTolerance = 4.0;
  double axisShare = 0.9;
  friend bool operator==(const VoteOptions&, const VoteOptions&) = default;
};

struct VotedPair {
  NodePair pair;
  double votes = 0;
};

struct VoteResult {
  Eigen::MatrixXd votes;  ///< #N by #N symmetric vote matrix (§3.4, Fig. 4)
  double maxVotes = 0;
  std::vector<VotedPair> symmetricPairs;  ///< P_node, sorted by descending votes
  std::vector<int> axisNodes;             ///< nodes on the symmetry axis, ascending (empty unless detectAxis)
};

/// Every elector casts one vote for each node pair it contains.
[[nodiscard]] VoteResult voteNodePairs(const ElectorResult& electors, const Eigen::MatrixXd& geodesics, double spacing,
                                       const VoteOptions& options);

/// For each node, its partners among the symmetric pairs (axis nodes: themselves), strongest first.
[[nodiscard]] std::vector<std::vector<int>> nodePartners(const VoteResult& votes, int nodeCount);

}  // namespace symskel::core
