// The options of §4.6's hole filling (completion.h), apart so that the parameter table (params.h) can hold them
// without the completion's dependencies.
#pragma once

namespace symskel::core {

/// Every default below is SymSkel's: §4.6 gives no values. "Checked" = chosen, then verified on the synthetic
/// cuts of tests/core/completion_test and the real cuts of tests/cli/complete_test (not swept); "measured" =
/// picked among the values tried on those cuts, with the figure that decided.
struct CompletionOptions {
  /// Width of the band around the hole, as a fraction of the hole's radius: target nodes whose surface reaches
  /// into the hole or this band are filled, and the transported points in the band are the overlap for ICP.
  /// Checked (both sides of a cut limb overlap).
  double bandFraction = 0.5;
  /// The band is at least this many cloud spacings wide (small holes still get an overlap). Checked.
  double minBandSpacings = 6.0;
  /// A source node needs at least this many associated points to count as intact. Checked.
  int minSourcePoints = 5;
  /// Geodesic window of the mirror-plane fit, as a fraction of the maximal skeleton path length. Measured: 0.3
  /// (twice the point map's window; 0.15 covered 90% of TOSCA horse0's cut hind leg, 0.3 99%, the other shapes
  /// within 1%).
  double windowRadius = 0.3;
  /// Factor by which the window grows until the node pairs in it fix the plane. Checked.
  double windowGrowth = 1.5;
  /// The plane counts as determined when |(A, B)| (the sums of the fit in the header comment) ≥ this × Σ |a⊥||b⊥|
  /// over the pairs at least 2 h off the tangent line, and there is such a pair; else the window grows (1 for
  /// pairs that agree exactly). Checked.
  double planeDeterminacy = 0.2;
  /// Skeleton tangents are taken over this many node spacings h (smooths the refined polyline). Checked.
  double tangentSpacings = 3.0;
  /// σ of the Gaussian blend of the node transforms (§4.6), in node spacings h; the points of every intact node
  /// within 3σ of a source (along the skeleton) are carried, by the pairs whose source is within 3σ. Measured:
  /// 2.5 (1.5 covered 86% of TOSCA david0's cut forearm, whose node pairs are sparse; 2.5 100%).
  double blendSigma = 2.5;
  bool icp = true;         ///< §4.6: refine with ICP on the overlap; false: the skeleton transport only
  int icpIterations = 40;  ///< upper bound of point-to-point ICP iterations (converged in 5–40 on the test cuts)
  /// Correspondences farther than this × their median distance are dropped (robust to overlap mismatch). Checked.
  double icpRejectFactor = 2.5;
  /// ICP stops when an iteration moves the points by less than this × the cloud spacing.
  double icpTolerance = 1e-3;
  /// A transported point in the hole is kept only if its distance to the nearest input point, averaged over the
  /// transported points within smoothRadius, exceeds this × the cloud spacing: it fills missing surface instead
  /// of doubling existing one. Measured: a single point's distance > 1.0 spacing put 70 new points into a ball
  /// of 150 intact input points (a random sample has wide gaps); the average > 1.5 puts 5, and still covers
  /// ≥ 94% of the synthetic cuts.
  double keepDistance = 1.5;
  /// Radius of that average, × the cloud spacing (about eight neighbours). Checked.
  double smoothRadius = 2.5;
  /// A kept point's own distance to the nearest input point must exceed this × the cloud spacing. Checked.
  double minGap = 0.5;
  /// Poisson-disk radius of the new points, × the cloud spacing (the mean nearest-neighbour distance of the
  /// input points around the hole): new points closer than this to a kept one are dropped, so that the fill has
  /// about the cloud's density where several sources overlap (new / removed points 0.8–0.9 on the test cuts).
  /// Checked.
  double thinning = 0.6;
  /// Beyond the paper (§4.6 pairs a hole's nodes by the voted node pairs only): a node without a voted partner
  /// takes the node its samples' counterparts in the point map mostly lie at (CompletionInputs::sampleNodes)
  /// when at least this share of them agree; above 1: voted pairs only, as printed. On skeletons extracted from
  /// a holed scan the voted pairs cover a sixth to a third of the nodes, and a hole in a limb's flank often has
  /// none among its rim's nodes.
  double minMappedShare = 0.5;
  /// Beyond the paper: carry the surface across from the hole's rim — the points around the point map's partners
  /// of the rim's samples — by one reflection fitted to those pairs (trimmed of outliers), then ICP as §4.6,
  /// instead of along the skeleton. Needs the point map (CompletionInputs::pointMap); without it, or with fewer
  /// than four rim samples mapped, the skeleton transport is used. A hole in a limb's flank is filled from the
  /// matching patch of the other limb, where the skeleton transport lands a limb radius off on a skeleton
  /// extracted from the holed scan (docs/results.md).
  bool mappedTransport = true;
  /// Beyond the paper (§4.6 keeps whatever ICP gives): a hole whose carried surface fits the band around it with an
  /// ICP residual above this × the cloud spacing gets no points (CompletionNote::PoorFit): the patch landed beside
  /// the missing surface. 0: no check, as printed; without ICP (`icp` false) there is no fit to judge by and no
  /// check. Measured on the synthetic flank and shin cuts with exact and
  /// extracted skeletons (48 cases; seeds 3, 5, 8 tuned, 11, 13, 21 checked; docs/results.md): the fills kept
  /// (all with the exact skeleton, coverage 0.80–1.00; extracted, 0.77–1.00) had residuals ≤ 1.21, the fills
  /// refused (extracted skeletons, flank holes: coverage 0–0.73, mean error 0.79–1.58% of the diagonal) ≥ 1.37.
  double maxResidual = 1.25;
  friend bool operator==(const CompletionOptions&, const CompletionOptions&) = default;
};

}  // namespace symskel::core
