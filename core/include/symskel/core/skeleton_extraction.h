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

/// The level-set extractor's options (skeleton_levelset.h). Lengths are multiples of the cloud's principal-box
/// diagonal (principalDiagonal, types.h): unit-free and the same under any rigid motion.
struct LevelSetOptions {
  int neighbours = 10;       ///< k of the symmetrised kNN graph the geodesic distances run on (a mesh: its edges)
  int sources = 48;          ///< f is averaged over the distances from this many farthest-point sources
  double levelWidth = 0.02;  ///< the width of one level of f, × the diagonal (as the contraction's ball radius)
  int minimumPoints = 4;     ///< a level's component with fewer points joins its best-connected neighbour
  double twigReach = 1.5;    ///< a terminal branch whose points stay within this × its junction's cross-section
                             ///< radius of the junction's centre (as ThinningOptions::twigReach) …
  double twigLevels = 3;     ///< … and that rises or falls no more than this many levels of f from its junction is
                             ///< a twig (the patches around f's minimum, fingers, ripples of the levels on noise; a
                             ///< head is as short as a twig but rises many levels)
  friend bool operator==(const LevelSetOptions&, const LevelSetOptions&) = default;
};

enum class SkeletonChoiceRule {
  Confidence,  ///< the candidate whose map has the highest estimated rate (confidence.h)
  Agreement,   ///< the candidate whose map agrees most with the others' (pointMapAgreement, skeleton_choice.h)
};

/// The contraction refuses a cloud whose least-squares system would cost more than this many operations per step
/// to factorise (Σ c_k² over the column counts of its Cholesky factor, from the symbolic analysis). Surface samples
/// of skeleton.max_points points need a few 10⁸; a filled volume of 10,000 points needs 3·10⁹, and the
/// cost grows about as the square of its points.
inline constexpr double kMaxContractionWork = 1e9;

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
  /// point takes the node of its nearest chosen point; 0: all points, as Cao 2010. Not in Cao 2010. The
  /// contraction's time and memory grow faster than the point count (docs/cli.md: Large inputs), so the bound keeps
  /// the extraction of any cloud to a few seconds; on dense synthetic shapes a subset of 20,000–40,000 points detects
  /// as well as the whole cloud, while far sparser subsets (half of a 5,000-point TOSCA or FAUST shape) lower the
  /// rate (docs/results.md, 2026-12-25).
  int maxPoints = 30000;
  /// Used by chooseSkeleton (skeleton_choice.h), not by extractSkeleton; not in Cao 2010, whose single extraction
  /// is candidates = 1. Skeletons extracted with the seeds seed … seed + candidates − 1, each detected, and the one
  /// whose point map agrees most with the others' kept. 9, measured: on the TOSCA shapes with noise 0.5 × the point
  /// spacing (3 noise seeds each) the rate at 5% was 0.72 with the first seed alone, 0.77 on average over seeds,
  /// 0.87 with 3 candidates and 0.90 with 5 (the best of 5: 0.94); in `symskel sweep` (noise 0.5, the four TOSCA
  /// shapes) 0.54–0.78 with one, 0.58–0.97 with 3, 0.77–1.00 with 5 and 0.86–1.00 with 9 candidates.
  int candidates = 9;
  /// Two detections agree on a sample when its partners lie within this × the cloud's principal-box diagonal
  /// (the 5% at which `symskel eval` reports).
  double agreementRadius = 0.05;
  /// Used by chooseSkeleton: also a level-set skeleton (skeleton_levelset.h) among the candidates. Not in Cao 2010.
  bool levelSet = true;
  LevelSetOptions levelSetOptions;
  /// Used by chooseSkeleton when it is given a closed mesh's faces: also the mean curvature skeleton of the mesh
  /// (skeleton_mcf.h) among the candidates. Not in Cao 2010. Off by default, measured on the real benchmark with
  /// the faces (docs/results.md): the worst shape 0.01 → 0.21 and the mean 0.782 → 0.788, but 16 → 19 shapes
  /// with a motion below 0.80, and 6 poor runs not warned (its maps fool the confidence: 0.64 estimated 0.86).
  bool meanCurvature = false;
  /// How chooseSkeleton picks among the candidates: by the confidence of each one's map (confidence.h; default) or,
  /// as before it, by the agreement of the maps (the medoid).
  SkeletonChoiceRule choice = SkeletonChoiceRule::Confidence;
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

/// `count` extractions with the seeds seed, seed + 1, …, seed + count − 1, sharing the contraction (only the ball
/// sampling and what follows it depend on the seed): the k-th equals extractSkeleton with seed + k, except above
/// `maxPoints`, where every one is skeletonised from the subset chosen by `seed`. Throws as extractSkeleton, and
/// ParameterError for count < 1. Cancelled: a single extraction with status Cancelled.
[[nodiscard]] std::vector<SkeletonExtraction> extractSkeletons(const std::vector<Vec3>& points,
                                                               const SkeletonExtractionOptions& options, int count,
                                                               ProgressSink* sink = nullptr);

/// The points a cloud is skeletonised from: empty for all of them (at most `maxPoints`), else the seeded subset of
/// `maxPoints` (ascending indices) that extractSkeleton uses. Throws ParameterError for maxPoints < 0 and, for a
/// subset, InputError / ParameterError as extractSkeleton does for the whole cloud.
[[nodiscard]] std::vector<int> extractionSubset(const std::vector<Vec3>& points,
                                                const SkeletonExtractionOptions& options);

/// `part`, an extraction of points[subset[0]], points[subset[1]], …, for all of `points`: every other point takes the
/// node and the contracted offset of its nearest subset point; a note says so (what extractSkeleton does above
/// `maxPoints`).
[[nodiscard]] SkeletonExtraction extendToAllPoints(SkeletonExtraction part, const std::vector<Vec3>& points,
                                                   const std::vector<int>& subset);

/// The fewest points `extractSkeleton` accepts with these options: 4·(k + 1).
[[nodiscard]] int minimumPoints(const ContractionOptions& options);

}  // namespace symskel::core
