// Symmetry regions: each cluster (an orbit) typed as self-symmetric, or split into the two mutually
// symmetric regions of a pair (paper §3, Fig. 1(4)).
#pragma once

#include "symskel/core/types.h"

#include <Eigen/Core>

#include <vector>

namespace symskel::core {

enum class RegionKind { Self, Pair };

struct Region {
  int id = 0;
  RegionKind kind = RegionKind::Self;
  int partner = -1;          ///< the other region of a pair, -1 for self-symmetric regions
  int cluster = 0;           ///< the cluster (orbit) it came from
  std::vector<int> samples;  ///< sample indices (0 … M−1), ascending
};

struct RegionOptions {
  /// A cluster is a pair of regions if at least this share of its samples have a counterpart whose node is
  /// farther than `farDistance` along the skeleton (paper: silent; spatial connectivity fails where legs
  /// touch, docs/calibration.md).
  double pairShare = 0.5;
  double farDistance = 5.0;  ///< in node spacings h
  /// Beyond the paper: clusters of the same kind (both self-symmetric, or both pairs) that touch along the surface
  /// are one orbit, and are merged. The SFE separates every connected piece of the SCM's graph, so one limb comes
  /// out as several clusters along its length (upper arm, forearm, hand) with no symmetry boundary between them;
  /// a boundary is where the kind changes (the arms leave the self-symmetric trunk). False: the paper's clusters.
  bool mergeTouching = true;
  /// Two clusters touch when at least this share of the smaller one's samples has a neighbour (one of its
  /// `neighbours` nearest samples, whose node lies within `touchDistance` of its own along the skeleton: limbs
  /// that only touch in space do not count) in the other.
  double touchShare = 0.05;
  double touchDistance = 3.0;  ///< in node spacings h
  /// Beyond the paper: a region's pieces that are not connected to its largest piece through its own samples and
  /// hold less than this share of it join the region they touch most (one pass, decided on the regions before it:
  /// two pieces that touch only each other can swap and stay apart); 0 keeps every piece.
  double fragmentShare = 0.5;
  /// Beyond the paper: an orbit with fewer samples than this share of all joins, piece by piece, the regions it
  /// touches most (a few samples cut off where the kinds meet are no part of the shape); 0 keeps every orbit.
  double minOrbitShare = 0.02;
  int neighbours = 8;  ///< the sample neighbourhood of the two rules above
  friend bool operator==(const RegionOptions&, const RegionOptions&) = default;
};

struct RegionInputs {
  const std::vector<int>* labels = nullptr;       ///< #M cluster per sample (-1: none)
  const std::vector<int>* sampleNode = nullptr;   ///< #M
  const std::vector<int>* partnerNode = nullptr;  ///< #M counterpart's node per sample (-1: none)
  const Skeleton* skeleton = nullptr;             ///< refined skeleton
  const Eigen::MatrixXd* geodesics = nullptr;
  double spacing = 0;
  /// #M the samples' positions: with them clusters that touch are merged and regions made connected
  /// (RegionOptions::mergeTouching, fragmentShare); without, neither is done.
  const std::vector<Vec3>* positions = nullptr;
};

struct RegionResult {
  std::vector<Region> regions;
  std::vector<int> regionOfSample;  ///< #M, -1 for samples in no cluster
  /// #M the orbit of each sample (its region's cluster: the spectral clusters after merging, renumbered 0 … n−1 in
  /// the order of their first sample before fragments moved), -1 for samples in no cluster.
  std::vector<int> clusterOfSample;
  int clusterCount = 0;  ///< orbits after merging
  /// Per orbit: the spectral clusters merged into it (ascending; not updated for fragments that moved).
  std::vector<std::vector<int>> mergedClusters;
  std::size_t movedFragmentSamples = 0;  ///< samples moved to another region to make the regions connected
};

/// `labels` with every -1 replaced by the label of the labelled sample whose node is nearest along the
/// skeleton (Euclidean distance between the samples breaks ties). Unchanged if no sample is labelled.
[[nodiscard]] std::vector<int> fillUnlabelled(const std::vector<int>& labels, const std::vector<int>& sampleNode,
                                              const std::vector<Vec3>& samples, const Eigen::MatrixXd& geodesics);

/// Beyond the paper (scale, ScmOptions::maxSamples): for each of the #M samples, the core sample (index below
/// `coreCount`) whose cluster it takes. A core sample is its own (every sample, if coreCount ≤ 0 or ≥ #M); any
/// other takes the nearest core sample
/// (Euclidean) whose node is its own node or a skeleton neighbour of it, among its `candidates` nearest core
/// samples, and the nearest one if none of them is (a sample on a limb touching another takes its own limb's).
[[nodiscard]] std::vector<int> nearestCoreSamples(int coreCount, const std::vector<Vec3>& samples,
                                                  const std::vector<int>& sampleNode, const Skeleton& skeleton,
                                                  int candidates = 8);

/// Clusters that touch are merged first (RegionOptions::mergeTouching). A pair cluster is split in two sides by the
/// sign of the smallest eigenvector of a signed node graph: skeleton edges between the cluster's nodes pull nodes to
/// the same side, counterpart links (node of a sample, node of its counterpart) push them to opposite sides. Samples
/// take their node's side. Last, small pieces of a region cut off from the rest join the region they touch most
/// (RegionOptions::fragmentShare).
[[nodiscard]] RegionResult extractRegions(const RegionInputs& inputs, const RegionOptions& options);

}  // namespace symskel::core
