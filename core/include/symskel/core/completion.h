// §4.6 application: filling the missing regions of a scan from their intrinsic symmetric counterparts.
//
// For a hole near node n_t whose symmetric partner n_s is intact, the points associated with n_s are mirrored,
// carried along the skeleton's geodesic path n_s → n_t with rotation-minimising frames (Wang, Jüttler, Zheng,
// Liu, "Computation of rotation minimizing frames", ACM TOG 27(1), 2008: the double reflection method), blended
// over neighbouring nodes with a Gaussian kernel, aligned to the surface around the hole by ICP (Besl & McKay
// 1992, the paper's [29]) and kept where they fall into the hole, at the cloud's density. The input points are
// never moved or dropped: the result holds the new points only.
//
// The mirror (§4.6: "a mirror transformation along any plane whose normal is perpendicular to the tangent of the
// curve skeleton at n_s") is fixed as follows. Let d_s be the unit tangent of the path at n_s (pointing along the
// path) and Q the rotation that takes the rotation-minimising frame at n_s to the one at n_t (so Q d_s = d_t).
// The symmetry traverses the path in the opposite direction (the left hand's way to the body is the right
// hand's way out), so the map G must take d_s to −d_t. The maps of the form "mirror in a plane through n_s that
// contains d_s, half-turn about a fixed axis ⊥ d_s, transport by Q" are exactly
//   G_φ(x) = n_t + Q · R(d_s, φ) · (I − 2 d_s d_sᵀ) · (x − n_s),
// one per angle φ of the mirror plane about the tangent. The plane is the one whose mirrored frame matches the
// frame at n_t: φ minimises Σ |G_φ(n_k) − n_k'|² over the symmetric node pairs {k, k'} with k within a geodesic
// window of n_s (a closed form, atan2 of two sums), so that the mirrored frame agrees with the partner nodes'
// layout across junctions and bends, where the tangent alone does not fix it.
#pragma once

#include "symskel/core/completion_options.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/point_map.h"
#include "symskel/core/progress.h"
#include "symskel/core/types.h"
#include "symskel/core/voting.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace symskel::core {

/// A missing region. A sphere is the region itself. An index set names input points that border or lie in the
/// hole (what a user paints); the region is then the ball about their centroid that contains them all.
struct Hole {
  enum class Kind { Sphere, Indices };
  Kind kind = Kind::Sphere;
  Vec3 centre = Vec3::Zero();  ///< Sphere: centre, in the cloud's coordinates
  double radius = 0;           ///< Sphere: radius (> 0), same unit
  std::vector<int> indices;    ///< Indices: input point indices (0-based, at least one)

  [[nodiscard]] static Hole sphere(const Vec3& centre, double radius) { return {Kind::Sphere, centre, radius, {}}; }
  [[nodiscard]] static Hole fromIndices(std::vector<int> indices) {
    return {Kind::Indices, Vec3::Zero(), 0, std::move(indices)};
  }
};

/// What completion reads. Pointers to caller-owned data (they must outlive the call), as in PointMapInputs.
struct CompletionInputs {
  const PointCloud* cloud = nullptr;                       ///< the incomplete cloud, #P points (+ normals, colours)
  const Skeleton* skeleton = nullptr;                      ///< the refined skeleton, #N nodes
  const std::vector<int>* pointToNode = nullptr;           ///< #P refined node of each point (-1: none)
  const std::vector<VotedPair>* symmetricPairs = nullptr;  ///< §3.4 P_node
  /// Nodes on the symmetry axis (VoteResult::axisNodes), or null: each is its own partner in the mirror-plane fit,
  /// which fixes the plane where the limb itself is straight.
  const std::vector<int>* axisNodes = nullptr;
  /// The point map's node of each sample and of its counterpart (SamplingStage::sampleNode,
  /// PointMapResult::partnerNode; -1: none), or null. Beyond the paper: the voted pairs are sparse (a third of
  /// the nodes or fewer on skeletons extracted from a scan), so each node without one takes the node its
  /// samples' counterparts mostly lie at, where at least `CompletionOptions::minMappedShare` of them agree.
  const std::vector<int>* sampleNodes = nullptr;
  const std::vector<int>* samplePartnerNodes = nullptr;
  /// The samples' input indices and the point map (its partner points and per-node reflections), or null.
  /// Beyond the paper: with them the surface across from the hole's rim is carried over by the reflections the
  /// point map fitted at its nodes (CompletionOptions::mappedTransport), not along the skeleton.
  const std::vector<int>* samples = nullptr;
  const PointMapResult* pointMap = nullptr;
  /// A kd-tree over cloud->points, or null (built): the pipeline's (SurfaceStage::cloudIndex), which a large cloud
  /// would otherwise have built twice (its memory and its time).
  const PointIndex* cloudIndex = nullptr;
  const Eigen::MatrixXd* geodesics = nullptr;  ///< #N by #N skeleton geodesics, or null (computed)
  double spacing = 0;                          ///< node spacing h (RefinedSkeleton::spacing); 0: the mean edge length
  double maxPathLength = 0;                    ///< maximal geodesic distance between nodes; 0: computed
};

/// The inputs of a detection result on `cloud` (the cloud it ran on). The result must hold the skeleton,
/// surface and vote stages; its point map, where it has one, adds the mapped node pairs.
[[nodiscard]] CompletionInputs completionInputs(const PointCloud& cloud, const DetectionResult& detection);

/// Why a hole got fewer points than one might expect (codes: the CLI and the studio word them).
enum class CompletionNote {
  NoTargetNodes,      ///< no skeleton node lies in or near the hole
  NoIntactPartner,    ///< a node in the hole is farther than the blend's reach from every node with an intact partner
  PlaneUndetermined,  ///< a mirror plane was not fixed by the node pairs (φ = 0 used)
  IcpNoOverlap,       ///< too few transported points overlap existing surface; ICP skipped
  IcpNotImproved,     ///< ICP raised the residual; the skeleton transport was kept
  NothingMissing,     ///< every transported point in the hole lies on existing surface
  PoorFit,            ///< the carried surface fits the rim worse than CompletionOptions::maxResidual: nothing added
};

struct SourceTarget {
  int source = 0;  ///< n_s, refined node
  int target = 0;  ///< n_t, refined node near the hole
  double votes = 0;
  double planeAngle = 0;  ///< φ of the mirror plane (radians)
};

struct HoleCompletion {
  Vec3 centre = Vec3::Zero();  ///< the hole region as used (indices: the enclosing ball)
  double radius = 0;
  double spacing = 0;                  ///< cloud spacing around the hole
  std::vector<SourceTarget> pairs;     ///< the node pairs used, by target
  std::size_t transported = 0;         ///< source points carried over (before the hole and density filters)
  std::size_t icpCorrespondences = 0;  ///< inlier pairs of the last ICP iteration
  int icpIterations = 0;
  double initialResidual = 0;  ///< RMS distance of the overlap to the input points before ICP
  double icpResidual = 0;      ///< the same after ICP (= initialResidual without ICP)
  std::size_t pointsAdded = 0;
  std::vector<CompletionNote> notes;
};

struct CompletionResult {
  std::vector<Vec3> points;           ///< #A new points, the holes' in order
  std::vector<Vec3> normals;          ///< #A (empty if the cloud has no normals)
  std::vector<int> sourcePoint;       ///< #A input point each new point was carried from
  std::vector<int> hole;              ///< #A index of its hole
  std::vector<HoleCompletion> holes;  ///< one per hole, in the order given
  Status status = Status::Ok;         ///< Cancelled: the holes finished so far are filled
};

/// The most holes completeHoles fills in one call: each costs its own transport and fit (about 18 ms on the
/// elephant with the defaults, 0.13 s with completion.icp_iterations at 1000), so the bound keeps a call to seconds.
inline constexpr std::size_t kMaxHoles = 100;

/// Fills each hole in turn (later holes do not duplicate the points of earlier ones). Throws InputError for more
/// than kMaxHoles holes, a hole that is malformed (radius ≤ 0 or not finite, no or out-of-range indices) or inputs of
/// mismatched sizes.
[[nodiscard]] CompletionResult completeHoles(const CompletionInputs& inputs, const std::vector<Hole>& holes,
                                             const CompletionOptions& options = {}, ProgressSink* sink = nullptr);

/// The input cloud followed by the new points (colours copied from the source points); `synthesized` receives
/// #P zeros then #A ones when given.
[[nodiscard]] PointCloud completedCloud(const PointCloud& cloud, const CompletionResult& completion,
                                        std::vector<std::uint8_t>* synthesized = nullptr);

}  // namespace symskel::core
