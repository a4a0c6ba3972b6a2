// §3.1 skeleton refinement: "the distance between every two adjacent nodes is about 0.01 times the maximal path
// length on the skeleton". Coarse skeletons get nodes inserted on their bones; over-dense ones (a thinned voxel
// skeleton, one node per voxel) first lose the chain nodes closer than that, so that N, and with it every N×N
// array of the detection, stays what the paper's sampling rate gives.
#pragma once

#include "symskel/core/types.h"

#include <cstddef>
#include <vector>

namespace symskel::core {

struct RefineOptions {
  double spacingFraction = 0.01;  ///< §3.1: node spacing as a fraction of the maximal skeleton path length
  /// Drop chain nodes of an over-dense skeleton before inserting (see refineSkeleton). Not in the paper, whose
  /// skeletons are coarse ("typically of low resolution") and are only refined; it changes nothing for a skeleton
  /// whose bones are all at least h/2 long. false: insert only, keeping every input node (the paper's literal
  /// step; a 5,000-node skeleton then needs tens of GB in the Symmetry-Support filter).
  bool decimate = true;
  friend bool operator==(const RefineOptions&, const RefineOptions&) = default;
};

struct RefinedSkeleton {
  Skeleton skeleton;           ///< the refined skeleton; its first nodes are the kept input nodes, in input order
  std::vector<int> inputNode;  ///< per refined node: its input node index, or -1 for an inserted node
  std::vector<int> inputEdge;  ///< per refined node: the bone (index into inputEdges) it was inserted on, or -1
  /// The bones refinement split, as pairs of input node indices: the input skeleton's edges, or after decimation
  /// the chords between consecutive kept nodes.
  std::vector<std::pair<int, int>> inputEdges;
  std::vector<int> nodeOfInput;  ///< per input node: its refined node (a dropped node: the nearest kept one)
  int droppedNodes = 0;          ///< input nodes removed by the decimation
  double spacing = 0;            ///< the target spacing h (same unit as the coordinates)
  double maxPathLength = 0;      ///< the maximal geodesic distance between two nodes of the input skeleton
};

/// The most nodes a refined skeleton may have. The detection's N×N stages (geodesics, the candidate pairs, the
/// votes) then stay within a few seconds and under 2 GB (docs/results.md, docs/cli.md: Limits); the skeletons of real
/// shapes have 150–350 nodes after refinement, the bundled elephant's 191. Only a skeleton
/// whose bones are long for its maximal path (a complete graph on 30 nodes: 31,000 nodes) or a refine.spacing far
/// below the default reaches it.
inline constexpr std::size_t kMaxRefinedNodes = 5000;

/// Decimation (options.decimate): on every chain of degree-2 nodes between two other nodes, a node is kept if
/// one of its two bones is at least h/2 long or the chain has run at least h since the last kept node; the
/// others are dropped, their neighbours joined by a chord (a loop that would lose all its inner nodes keeps its
/// middle one). Nodes of degree ≠ 2 are always kept. Then each bone of length L is split into max(1, round(L / h))
/// equal segments. h = spacingFraction × the input's maximal path length (exact for trees and below 4,000
/// nodes; for a larger skeleton with cycles the best of eight farthest-node sweeps, a lower bound).
/// The input must be valid (see validateSkeleton). The maximal path length is invariant under insertion.
/// Throws InputError, before inserting anything, when the refined skeleton would have more than kMaxRefinedNodes.
[[nodiscard]] RefinedSkeleton refineSkeleton(const Skeleton& skeleton, const RefineOptions& options);

/// The maximal geodesic distance between two nodes (as refineSkeleton computes it, without an N×N matrix).
[[nodiscard]] double maximalPathLength(const Skeleton& skeleton);

}  // namespace symskel::core
