// Scoring a detected symmetric map against a ground truth: the correspondence-rate curve of Kim et al. 2010 /
// SHREC (the paper leaves quantitative evaluation to future work, §4.5), coverage and orbit consistency.
#pragma once

#include "symskel/core/types.h"

#include <array>
#include <vector>

namespace symskel::core {

/// How the distance between a detected partner and a true partner is measured.
enum class EvaluationDistance {
  Euclidean,    ///< straight-line distance (default; defined for clouds and meshes)
  MeshGeodesic  ///< shortest path along the mesh edges (Dijkstra; needs triangles; overestimates the surface
                ///< geodesic by the edge graph's metrication error, a few percent on regular meshes)
};

struct EvaluationOptions {
  double maxThreshold = 0.25;     ///< the curve runs from ε = 0 to this (normalised distance)
  double thresholdStep = 0.0025;  ///< step of ε along the curve
  double reportThreshold = 0.05;  ///< the headline figure: rate at 5% (the SHREC / Kim et al. 2010 protocol)
  double secondThreshold = 0.10;  ///< a second figure: rate at 10%
  EvaluationDistance distance = EvaluationDistance::Euclidean;
};

/// The detection to score, on the same points as the truth.
struct EvaluatedDetection {
  std::vector<int> samples;          ///< #M input point indices the detection mapped or tried to (its samples)
  std::vector<int> detectedPartner;  ///< #M input index of each sample's detected partner, -1 for none
  std::vector<int> sampleRegion;     ///< #M region id of each sample (-1: none), or empty (no regions)
  /// Per region id: the region the partners of its points belong to — the region itself for a self-symmetric
  /// region, its partner region for one of a pair (paper §3, Fig. 1(4)); -1 for unused ids.
  std::vector<int> regionCounterpart;
  std::vector<int> sampleOrbit;  ///< #M orbit (cluster) of each sample (-1: none), or empty
};

/// Rates along the curve for one normalisation of the distance.
struct RateCurve {
  double normaliser = 0;     ///< the length ε is relative to (bounding-box diagonal, or √area)
  std::vector<double> rate;  ///< per threshold: share of evaluated samples within ε · normaliser
  double atReport = 0;       ///< rate at EvaluationOptions::reportThreshold (exact, not read off the grid)
  double atSecond = 0;       ///< rate at EvaluationOptions::secondThreshold
};

struct CorrespondenceEvaluation {
  std::size_t sampleCount = 0;     ///< #M samples of the detection
  std::size_t evaluatedCount = 0;  ///< samples with at least one true partner: the denominator of every share
  std::size_t mappedCount = 0;     ///< evaluated samples with a detected partner
  double coverage = 0;             ///< mappedCount / evaluatedCount
  /// Share of evaluated samples whose true partner lies in the sample's orbit (cluster); a sample with k true
  /// partners counts the share of them that do. A sample in no orbit counts as inconsistent.
  double orbitConsistency = 0;
  /// Stricter: the true partner lies in the sample's region counterpart (same region for a self-symmetric
  /// region, the partner region for a pair).
  double regionConsistency = 0;
  std::size_t unassignedCount = 0;  ///< evaluated samples in no orbit
  bool hasRegions = false;          ///< false when the detection gave no orbits (consistencies are then 0)
  std::vector<double> thresholds;   ///< ε along the curve: 0, step, …, maxThreshold
  RateCurve diagonal;               ///< ε relative to the bounding-box diagonal of all points
  bool hasArea = false;             ///< true when triangles were given
  RateCurve sqrtArea;               ///< ε relative to √(total triangle area), when hasArea
  /// #M normalised (by the diagonal) error of each sample: distance from its detected partner to the nearest of
  /// its true partners; -1 for samples not evaluated, +inf for evaluated samples without a detected partner or
  /// (geodesic) without a path within maxThreshold of the larger normaliser.
  std::vector<double> sampleError;
};

/// Scores `detection` on `points` (#P) against `truePartners` (#P; each point's true partners, empty for none,
/// several where the ground truth lists the point in several pairs). `triangles` (0-based vertex indices of
/// `points`, may be empty) give the √area normalisation and the mesh geodesic distance. The region of a true
/// partner that is not a sample is that of its nearest sample (Euclidean), as in the labelled PLY.
/// Throws InputError if sizes differ, an index is out of range, a geodesic is asked for without triangles or
/// no sample has a true partner.
[[nodiscard]] CorrespondenceEvaluation evaluateCorrespondence(const std::vector<Vec3>& points,
                                                              const EvaluatedDetection& detection,
                                                              const std::vector<std::vector<int>>& truePartners,
                                                              const std::vector<std::array<int, 3>>& triangles,
                                                              const EvaluationOptions& options = {});

/// Hubert & Arabie's adjusted Rand index of two labellings of the same items: 1 for the same partition, about 0
/// for labellings no better than chance, negative for worse. Items whose `truth` is < 0 are skipped; a `detected`
/// -1 (no cluster) is one more label. 1 when both give the skipped-free items one label each; InputError if the
/// sizes differ.
[[nodiscard]] double adjustedRandIndex(const std::vector<int>& detected, const std::vector<int>& truth);

/// How well the detection's orbits and regions are the parts a researcher expects (paper §3.6: a cluster is one
/// symmetry orbit, e.g. the arms of a human; its regions the left and the right arm).
struct PartEvaluation {
  std::size_t labelledSamples = 0;  ///< samples whose point has a part
  std::vector<int> partOrbit;       ///< per part: its orbit, derived from the true partners (see evaluateParts)
  std::size_t orbitCount = 0;       ///< distinct orbits among the labelled samples' parts
  std::size_t partCount = 0;        ///< distinct parts among the labelled samples
  bool hasRegions = false;          ///< false when the detection gave no regions (the indices are then 0)
  double clusterAri = 0;            ///< adjusted Rand index of the samples' clusters against their parts' orbits
  double regionAri = 0;             ///< adjusted Rand index of the samples' regions against their parts
};

/// Scores the detection's orbits and regions against `pointPart` (#P part of each point, -1 for none). Two parts
/// are one orbit when at least a fifth of the points of one with a true partner have it in the other (the left
/// and the right arm; a part whose points map into itself is an orbit of its own). Throws InputError if the
/// sizes differ or no sample has a part.
[[nodiscard]] PartEvaluation evaluateParts(const EvaluatedDetection& detection, const std::vector<int>& pointPart,
                                           const std::vector<std::vector<int>>& truePartners);

}  // namespace symskel::core
