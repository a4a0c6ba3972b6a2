// Curve-skeleton extraction from a point cloud by Laplacian-based contraction: Cao, Tagliasacchi, Olson, Zhang,
// Su, "Point cloud skeletons via Laplacian-based contraction", SMI 2010 (§3 contraction, §4 topological thinning
// and re-centring). It gives the detection a skeleton and the point → node map for clouds that come without one.
#pragma once

#include "symskel/core/progress.h"
#include "symskel/core/skeleton_junctions.h"
#include "symskel/core/types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace symskel::core {

/// §3: the cloud is contracted by solving [W_L L; W_H] P' = [0; W_H P] repeatedly. Lengths are measured in the
/// frame of the authors' code (cloudcontr): the cloud centred and scaled so that its largest bounding-box side is
/// 1.6, which makes every default independent of the cloud's units.
struct ContractionOptions {
  int neighbours = 16;              ///< k of the kNN from which each point's 1-ring is built (§3.1; the paper
                                    ///< gives no k, its code uses 0.012·#points clamped to 8..30; 16 measured best)
  double initialContraction = 0.2;  ///< W_L^0 = this / ē, ē the mean 1-ring edge length (authors' code: 1/(5ē);
                                    ///< Au et al. 2008, whom §3.2 follows, print 10⁻³·√(mean face area))
  double attraction = 1.0;          ///< W_H^0, the initial attraction weight (§3.2: 1)
  double contractionGrowth = 3.0;   ///< s_L: W_L^{t+1} = s_L·W_L^t (§3.2: 3)
  double maxContraction = 2048;     ///< upper bound of W_L (authors' code), keeps the system well conditioned
  double maxAttraction = 10000;     ///< upper bound of W_H,i = W_H^0·√(A_i^0 / A_i^t) (authors' code)
  int maxIterations = 20;           ///< contraction iterations at most (authors' code: 20)
  double areaRatio = 1e-6;          ///< stop once Σ A_i^t / Σ A_i^0 (1-ring areas) falls below this (§3.2: 10⁻⁶)
  double stallDecrease = 0.06;      ///< also stop once an iteration shrinks the mean shortest 1-ring edge by less
                                    ///< than this share of its initial value; a step that lengthens it is undone
                                    ///< (authors' code: 0.01, which over-contracts limbs into clumps here; 0.06
                                    ///< measured on the synthetic shapes)
  friend bool operator==(const ContractionOptions&, const ContractionOptions&) = default;
};

/// §4: the contracted points are sampled into balls, the balls are connected where the 1-rings cross them, and
/// edges are collapsed until no triangle is left.
struct ThinningOptions {
  double sampleRadius = 0.02;  ///< r of the farthest-point ball sampling, × the cloud's bounding-box diagonal
                               ///< (§4 and the authors' code: 0.02·diagonal)
  double pruneLength = 0;      ///< terminal branches shorter than this × the diagonal are removed after the
                               ///< collapse (the paper and the authors' code keep every branch: 0; no length
                               ///< separates twigs from short limbs such as a head, see twigReach)
  double twigReach = 1.5;      ///< a terminal branch whose original points lie within this × its junction's
                               ///< cross-section radius (the farthest original point around the junction) of
                               ///< the junction is a twig of a part that did not contract fully, and is removed
                               ///< (not in the paper, which keeps every branch: 0 turns it off; measured on the
                               ///< synthetic shapes: twigs reach at most 1.33, limbs at least 1.69)
  friend bool operator==(const ThinningOptions&, const ThinningOptions&) = default;
};

struct SkeletonExtractionOptions {
  ContractionOptions contraction;
  ThinningOptions thinning;
  bool recentre = true;         ///< §4 end: move each node to the mean of the original points whose contracted
                                ///< positions lie within r of it (the paper: of its ball; see the source); a node
                                ///< with two neighbours then to the mean of those within a slab r thick across the
                                ///< local skeleton direction (not in the paper: the cross-section's centre); a
                                ///< junction up the distance to the cloud, by at most 2r (not in the paper: its
                                ///< mean leans into the limbs it joins, off the body's medial axis)
  bool repairJunctions = true;  ///< after the re-centring: junction repair (skeleton_junctions.h; not in Cao 2010,
                                ///< whose junctions sit where the first limb met the body)
  JunctionOptions junctions;
  std::uint64_t seed = 1;  ///< picks the first ball of the sampling (as SamplingOptions::seed picks the first sample)
  /// A larger cloud is skeletonised from this many of its points (a seeded uniform random subset), and every other
  /// point takes the node of its nearest chosen point; 0: all points, as Cao 2010. Not in Cao 2010. Measured: the
  /// contraction's time and memory grow faster than the point count (the seeded synthetic quadruped: 10K points
  /// 1 s, 100K 15–41 s and 344 MiB; 1M points > 3 GB and several minutes, 10M would not fit in 24 GB); 100,000
  /// points give the quadruped the same 48 nodes as its full 100K cloud, at 100K the limit changes nothing.
  int maxPoints = 100000;
  friend bool operator==(const SkeletonExtractionOptions&, const SkeletonExtractionOptions&) = default;
};

struct SkeletonExtraction {
  Skeleton skeleton;               ///< one connected curve skeleton, in the cloud's coordinates
  std::vector<int> pointToNode;    ///< #points: the node whose ball holds the point's contracted position; -1 for
                                   ///< points left out (see `notes`)
  std::vector<Vec3> contracted;    ///< #points: the contracted positions (cloud coordinates), for display
  int iterations = 0;              ///< contraction iterations done
  double areaRatio = 1.0;          ///< Σ A_i^t / Σ A_i^0 at the end of the contraction
  Status status = Status::Ok;      ///< Cancelled: the other fields are empty
  std::vector<std::string> notes;  ///< fallbacks taken (kept component, merged duplicates, …), one line each
};

/// Extracts a curve skeleton of `points` (#P) and maps each point to a node (from at most `maxPoints` of them,
/// see there; a note says so).
/// Exact duplicates are contracted as one point. When the 1-ring graph falls apart into several pieces, the
/// largest piece is skeletonised, the others' points get -1 in `pointToNode`, and a note says so.
/// Throws InputError for fewer than `minimumPoints()` points, non-finite coordinates, a cloud without extent
/// or a flat (planar or linear) cloud, and ParameterError for options out of range.
/// Progress stages: "contraction", "thinning".
[[nodiscard]] SkeletonExtraction extractSkeleton(const std::vector<Vec3>& points,
                                                 const SkeletonExtractionOptions& options = {},
                                                 ProgressSink* sink = nullptr);

/// The fewest points `extractSkeleton` accepts with these options: 4·(k + 1).
[[nodiscard]] int minimumPoints(const ContractionOptions& options);

}  // namespace symskel::core
