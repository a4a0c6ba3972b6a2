// How far a detected symmetric map can be trusted, read off the map itself (no ground truth). An intrinsic
// symmetry is an isometry of the surface (paper §1, §3): it keeps the distances between nearby points and is its
// own inverse. A map that sends some part to the wrong place tears neighbourhoods apart or fails to come back, so
// the two defects below measure it. Not in the paper, which presents every result alike.
#pragma once

#include "symskel/core/types.h"

#include <string>
#include <vector>

namespace symskel::core {

struct ConfidenceOptions {
  int neighbours = 8;  ///< each sample is compared with its k nearest samples (their distances should be kept)
  /// The estimated rate is 1 − (distortion − floor) / scale, clipped to [0, 1], times the share of mapped samples.
  /// The floor is what sampling and snapping leave of a correct map, the scale how much more makes it wholly
  /// wrong: the least-squares line of the rate at 5% against the distortion over the real benchmark's 126 runs
  /// (docs/results.md; rate = 1.375 − 1.77 × distortion: 1 at 0.21, 0 at 0.78).
  double distortionFloor = 0.21;
  double distortionScale = 0.57;
  double warnBelow = 0.8;  ///< an estimated rate below this is reported as a poor map, with a warning
  friend bool operator==(const ConfidenceOptions&, const ConfidenceOptions&) = default;
};

struct MapConfidence {
  /// Mean over the mapped samples a and their mapped neighbours b of |‖a − b‖ − ‖T(a) − T(b)‖|, in units of the
  /// mean ‖a − b‖ (the sample spacing): 0 for an isometry. T(a) is the sample's partner point.
  double distortion = 0;
  /// Mean over the mapped samples of ‖T(T(a)) − a‖ in the same unit, T of a point taken as that of its nearest
  /// sample (a return trip that ends unmapped counts as 2k spacings): 0 for an involution. Reported beside the
  /// distortion; the estimated rate does not use it (over the real benchmark it correlated −0.74 with the true
  /// rate, the distortion −0.85, and adding it did not help).
  double involution = 0;
  double mappedShare = 0;  ///< share of the samples with a partner
  double score = 0;        ///< the estimated rate at 5% in [0, 1] (see ConfidenceOptions::distortionScale)
  /// The same line before the clip to [0, 1] (times the mapped share): ranks maps that both clip to 0 or 1.
  double linearScore = 0;
  bool poor = true;  ///< score < ConfidenceOptions::warnBelow (also for a map that could not be measured)
  /// #M per sample: its own distortion (mean over its mapped neighbours, same unit); −1 for a sample without a
  /// partner or without a mapped neighbour.
  std::vector<double> sampleDistortion;
};

/// The confidence of the map `partnerPoint` (#M point index of each sample's partner, −1 for none) of the samples
/// `samples` (#M point indices) of `points`. Depends only on distances: the same under any rigid motion, uniform
/// scale and order of the points. Empty or unmapped input gives score 0.
[[nodiscard]] MapConfidence mapConfidence(const std::vector<Vec3>& points, const std::vector<int>& samples,
                                          const std::vector<int>& partnerPoint, const ConfidenceOptions& options = {});

/// The estimated rate of the samples listed in `members` (indices into the samples), from their own distortion:
/// the confidence of one region. 0 where none of them has a distortion.
[[nodiscard]] double groupScore(const MapConfidence& confidence, const std::vector<int>& members,
                                const ConfidenceOptions& options = {});

/// The plain warning for a poor map (empty when the map is not poor): what is wrong and the next step to take.
/// `extracted`: the skeleton was extracted from the cloud (not given by the user); `suggestFaces`: giving the mesh's
/// faces is a step the caller can take (not when they were used already, nor where they cannot be passed).
[[nodiscard]] std::string confidenceWarning(const MapConfidence& confidence, bool extracted, bool suggestFaces = true);

}  // namespace symskel::core
