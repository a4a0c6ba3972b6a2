// Scores of a detection against the ground truth of a synthetic shape (docs/calibration.md's np, pr, oc, lc),
// used by the end-to-end tests and `symskel eval`. The result must come from running the pipeline on exactly
// `shape.cloud` and `shape.skeleton`; every function throws std::invalid_argument if a stage it reads is
// missing or does not match the shape.
#pragma once

#include "symskel/core/pipeline.h"
#include "symskel/testing/synthetic_shapes.h"

#include <cstddef>
#include <iosfwd>

namespace symskel::testing {

/// np: the share of the reported symmetric node pairs (votes->symmetricPairs, refined nodes) that are true
/// mirror pairs. A refined node lies on an input bone at some fraction of its length; its true mirror is the
/// point at the same fraction of the mirror bone. {a, b} is true if b lies within 2 h (refined spacing), along
/// the skeleton, of a's true mirror; an axis pair {n, n} is true if n lies on a mid-plane bone. 0 if no pair
/// is reported.
[[nodiscard]] double nodePairPrecision(const core::DetectionResult& result, const SyntheticShape& shape);

/// pr: the share of samples whose detected partner point (pointMap->partnerPoint; none counts as wrong) lies
/// within `threshold` × the cloud's bounding-box diagonal of their true partner (Euclidean, posed shape).
/// Samples whose true partner was removed by a partial scan are left out.
[[nodiscard]] double pointMapAccuracy(const core::DetectionResult& result, const SyntheticShape& shape,
                                      double threshold = 0.04);

/// oc: the share of samples in the same cluster (spectral->labels) as their true partner, whose cluster is that
/// of the sample nearest to the true partner point. Unclustered samples (-1) count as inconsistent; samples
/// whose true partner was removed are left out.
[[nodiscard]] double orbitConsistency(const core::DetectionResult& result, const SyntheticShape& shape);

/// lc: the share of all samples that fall in the largest cluster (near 1: a trivial clustering).
[[nodiscard]] double largestClusterShare(const core::DetectionResult& result);

struct DetectionScores {
  double nodePairPrecision = 0;
  double pointMapAccuracy = 0;
  double orbitConsistency = 0;
  double largestClusterShare = 0;
  int clusterCount = 0;   ///< the spectral analysis's K (§3.6)
  int orbitCount = 0;     ///< the orbits after merging (RegionResult::clusterCount)
  double clusterAri = 0;  ///< adjusted Rand index of the orbits against the limbs' orbits (core::evaluateParts)
  double regionAri = 0;   ///< of the regions against the limbs with their side
  std::size_t symmetricPairs = 0;
  std::size_t selfRegions = 0;
  std::size_t pairRegions = 0;  ///< regions of kind Pair (two per mutually symmetric pair)
};

/// All of the above at once (pointMapAccuracy at `threshold`).
[[nodiscard]] DetectionScores evaluate(const core::DetectionResult& result, const SyntheticShape& shape,
                                       double threshold = 0.04);

/// One line: "np 0.970 pr 0.990 oc 0.980 lc 0.310 K 6 pairs 180 regions 2 self + 4 pair".
std::ostream& operator<<(std::ostream& out, const DetectionScores& scores);

}  // namespace symskel::testing
