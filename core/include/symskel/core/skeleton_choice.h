// Beyond the paper and Cao et al. 2010: choosing among several extracted skeletons by the agreement of their
// detections. On a noisy or partial scan the extraction is unstable from one seed of its ball sampling to the next
// (a limb is lost, a junction lands off the mirror plane), and a bad skeleton misleads the whole detection. So
// several skeletons are extracted (sharing the contraction), each is detected, and the one whose point map agrees
// most with the others' is kept: a medoid, where the majority decides and no ground truth is needed.
#pragma once

#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/progress.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/types.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace symskel::core {

struct SkeletonCandidate {
  std::string method = "contraction";  ///< "contraction" (Cao et al. 2010), "level sets" (skeleton_levelset.h) or
                                       ///< "mean curvature flow" (skeleton_mcf.h)
  std::uint64_t seed = 0;              ///< a contraction's seed (skeleton.seed + k); 0 for the level sets
  int nodes = 0;
  int terminals = 0;
  int junctions = 0;
  std::size_t symmetricPairs = 0;
  double agreement = 0;   ///< mean over the other detected candidates of pointMapAgreement (1 with one candidate)
  double confidence = 0;  ///< the estimated rate of its map (MapConfidence::score); -1 where not detected
  std::string error;      ///< why its detection failed (then agreement is -1), empty otherwise
};

/// Below this agreement of the kept candidate the candidates' point maps disagree on most samples, and the
/// extracted skeleton is likely wrong (measured: the TOSCA shapes' kept candidates 0.6–0.95 under noise, the bundled
/// elephant's, whose contraction stalls on its ear sheets, 0.16–0.19).
inline constexpr double kWeakAgreement = 0.4;

struct SkeletonChoice {
  SkeletonExtraction extraction;  ///< the chosen candidate's
  std::vector<SkeletonCandidate> candidates;
  int chosen = 0;
  SkeletonChoiceRule rule = SkeletonChoiceRule::Confidence;  ///< how `chosen` was chosen
  Status status = Status::Ok;  ///< Cancelled: so is `extraction`'s, and the other fields are incomplete

  /// Several candidates, the kept one detected, and its agreement below kWeakAgreement.
  [[nodiscard]] bool candidatesDisagree() const {
    if (candidates.size() < 2) return false;
    const SkeletonCandidate& kept = candidates[static_cast<std::size_t>(chosen)];
    return kept.error.empty() && kept.agreement < kWeakAgreement;
  }
};

/// The most samples chooseSkeleton detects each candidate with (sampling.count's default).
inline constexpr int kChoiceSamples = 2000;

/// Extracts skeleton.candidates skeletons of `cloud` (extractSkeletons) and, with skeleton.level_set, a level-set
/// skeleton (on the mesh's edges when `triangles` are given), and for a closed mesh with skeleton.mean_curvature its
/// mean curvature skeleton (a mesh that is not closed gets a note instead), detects with each (`params`, but at most
/// kChoiceSamples samples, on one pipeline: the sampling is shared) and keeps the one of highest confidence
/// (skeleton.choice confidence) or agreement, the first on ties; with a single candidate only extracts. A candidate
/// whose detection throws gets agreement -1 and its error; a lone detected candidate agreement 0; if none can be
/// detected the first is kept, with a note. Throws as extractSkeleton. Above skeleton.max_points the candidates come
/// from extractSkeleton's subset and are detected on it; the kept one is then extended to every point. `memoryLimit` as
/// Pipeline::setMemoryLimit.
[[nodiscard]] SkeletonChoice chooseSkeleton(const PointCloud& cloud, const Params& params, ProgressSink* sink = nullptr,
                                            std::uint64_t memoryLimit = 0,
                                            const std::vector<std::array<int, 3>>* triangles = nullptr);

/// Entry (a, b): the share of detection a's mapped samples whose partner point lies within `radius` of the partner
/// that detection b gives the same sample (a sample b leaves unmapped counts as disagreeing); the diagonal is 1.
/// `points`: the cloud both detections ran on.
[[nodiscard]] Eigen::MatrixXd pointMapAgreement(const std::vector<Vec3>& points,
                                                const std::vector<const DetectionResult*>& detections, double radius);

}  // namespace symskel::core
