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
  /// touch, paper-calibration.md).
  double pairShare = 0.5;
  double farDistance = 5.0;  ///< in node spacings h
  friend bool operator==(const RegionOptions&, const RegionOptions&) = default;
};

struct RegionInputs {
  const std::vector<int>* labels = nullptr;       ///< #M cluster per sample (-1: none)
  const std::vector<int>* sampleNode = nullptr;   ///< #M
  const std::vector<int>* partnerNode = nullptr;  ///< #M counterpart's node per sample (-1: none)
  const Skeleton* skeleton = nullptr;             ///< refined skeleton
  const Eigen::MatrixXd* geodesics = nullptr;
  double spacing = 0;
};

struct RegionResult {
  std::vector<Region> regions;
  std::vector<int> regionOfSample;  ///< #M, -1 for samples in no cluster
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

/// A pair cluster is split in two sides by the sign of the smallest eigenvector of a signed node graph:
/// skeleton edges between the cluster's nodes pull nodes to the same side, counterpart links (node of a
/// sample, node of its counterpart) push them to opposite sides. Samples take their node's side.
[[nodiscard]] RegionResult extractRegions(const RegionInputs& inputs, const RegionOptions& options);

}  // namespace symskel::core
