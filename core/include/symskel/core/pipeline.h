// The whole detection (Algorithm 1) as a pipeline object that caches each stage's result keyed by its
// inputs and options: changing one parameter recomputes only the stages after it (live tuning in the
// studio). The stage functions it calls are the free functions of the other headers.
#pragma once

#include "symskel/core/confidence.h"
#include "symskel/core/electors.h"
#include "symskel/core/node_features.h"
#include "symskel/core/params.h"
#include "symskel/core/point_map.h"
#include "symskel/core/progress.h"
#include "symskel/core/regions.h"
#include "symskel/core/scm.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/core/skeleton_refine.h"
#include "symskel/core/spectral.h"
#include "symskel/core/types.h"
#include "symskel/core/voting.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace symskel::core {

/// What the user gave: a cloud, its skeleton and optionally the extraction's point → skeleton-node map.
struct PipelineInputs {
  PointCloud cloud;
  Skeleton skeleton;
  std::vector<int> surfaceMap;      ///< empty, or per point an input skeleton node (-1: unmapped)
  std::string cloudName = "cloud";  ///< used in error messages (a file name)
  std::string skeletonName = "skeleton";
};

/// §3.1: the refined skeleton and everything pre-computed on it.
struct SkeletonStage {
  RefinedSkeleton refined;
  Eigen::MatrixXd geodesics;  ///< #N by #N
  SkeletonTopology topology;
};

/// The refined skeleton's node for every input point, and the node features derived from it.
struct SurfaceStage {
  std::vector<int> pointToNode;  ///< #points
  NodeFeatures features;
  /// The pipeline's kd-tree over the cloud's points (it keeps the inputs it indexes alive), built once per cloud and
  /// shared with the sampling: neither a parameter nor a skeleton change rebuilds it.
  std::shared_ptr<const PointIndex> cloudIndex;
};

/// §3.1 farthest point samples (the sampling itself is cached apart from the surface map: it only depends on
/// the cloud and the sampling options).
struct SamplingStage {
  std::vector<int> samples;     ///< #M input point indices
  std::vector<Vec3> positions;  ///< #M
  std::vector<int> sampleNode;  ///< #M node of each sample
};

/// Survivors of one of the first three filters (Fig. 3 b–d).
struct FilterStage {
  PairList pairs;
};

/// Wall-clock time of each stage in milliseconds, as last computed (cached stages keep their time).
struct StageTimings {
  double preprocess = 0;  ///< refinement, geodesics, topology, sampling, surface map, node features
  double electors = 0;    ///< the four filters and Eq. 2
  double vote = 0;
  double scm = 0;
  double pointMap = 0;
  double spectral = 0;
  double regions = 0;
  double total = 0;  ///< sum of the above
};

/// Counts behind the paper's Fig. 3 and the studio's panels.
struct DetectionStats {
  std::size_t nodes = 0;
  std::size_t samples = 0;
  std::size_t terminals = 0;
  std::size_t junctions = 0;
  std::size_t branches = 0;
  std::size_t candidatePairs = 0;
  std::size_t afterSimilarity = 0;
  std::size_t afterBranch = 0;
  std::size_t afterProfile = 0;
  std::size_t afterSupport = 0;  ///< = number of electors
  std::size_t electorPairs = 0;  ///< |Π_e|, distinct node pairs over all electors
  std::size_t symmetricPairs = 0;
  std::size_t axisNodes = 0;
  std::size_t scmNonZeros = 0;
  int scmCoveredSamples = 0;
  std::size_t scmSamples = 0;  ///< samples the SCM spans: all, or the first scm.max_samples
  int clusterCount = 0;        ///< orbits: the spectral clusters after merging (RegionResult::clusterCount)
  int spectralClusters = 0;    ///< the spectral analysis's count K (§3.6), before merging
  std::size_t regions = 0;
  std::size_t mappedSamples = 0;  ///< samples with a counterpart
};

/// A consistent snapshot of every stage's result. Shared pointers to immutable data: copying is cheap, and a
/// later run of the pipeline never changes a snapshot handed out before.
struct DetectionResult {
  Params params;
  std::shared_ptr<const SkeletonStage> skeleton;
  std::shared_ptr<const SamplingStage> sampling;
  std::shared_ptr<const SurfaceStage> surface;
  std::shared_ptr<const FilterStage> similarity;
  std::shared_ptr<const FilterStage> branch;
  std::shared_ptr<const FilterStage> profile;
  std::shared_ptr<const ElectorResult> electors;
  std::shared_ptr<const VoteResult> votes;
  std::shared_ptr<const ScmResult> scm;
  std::shared_ptr<const PointMapResult> pointMap;
  std::shared_ptr<const MapConfidence> confidence;  ///< of pointMap (confidence.h); null where pointMap is
  std::shared_ptr<const SpectralResult> spectral;
  std::shared_ptr<const RegionResult> regions;
  StageTimings timings;
  DetectionStats stats;
  /// False for a run that stopped before the spectral analysis: after voting (run(sink, Stage::Vote)) scm,
  /// pointMap, confidence, spectral and regions are null (the studio shows the filter counts and the vote matrix
  /// from such a run first); after the point map (Stage::PointMap) only spectral and regions are (the skeleton
  /// choice reads the map's confidence alone).
  bool complete = true;
  int recomputedStages = 0;  ///< how many stages this run computed (the rest came from the cache)
  Status status = Status::Ok;
};

/// Names of the cached stages, in order (for the studio's progress and tests of the cache).
enum class Stage {
  Skeleton,
  Surface,
  Sampling,
  Similarity,
  Branch,
  Profile,
  Electors,
  Vote,
  Scm,
  PointMap,
  Spectral,
  Regions
};
inline constexpr int kStageCount = 12;

/// Refuses (ParameterError) settings whose cost follows from the sample count alone, before any work, for a run up
/// to `last`: the dense reference beyond kMaxDenseSamples (the SCM's past the voting, the eigensolver's past the
/// point map), or a sparse eigensolver restart beyond kMaxEigenWork operations (past the point map). run() calls
/// it; so does `symskel detect` before its skeleton extraction, so that such a refusal does not wait for it.
void checkSampleWork(std::size_t cloudPoints, const Params& params, Stage last = Stage::Regions);

/// The cache entries a run() up to `last` brings up to date, and so the most DetectionResult::recomputedStages can
/// count: the stages up to `last` and the farthest point sampling, which is cached apart from the Sampling stage
/// (it depends on the cloud alone).
[[nodiscard]] constexpr int cacheEntriesUpTo(Stage last) { return static_cast<int>(last) + 2; }

class Pipeline {
 public:
  Pipeline();
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;
  Pipeline(Pipeline&&) noexcept;
  Pipeline& operator=(Pipeline&&) noexcept;

  /// Replaces the inputs; every stage depending on a changed part is invalidated. Validation happens in run().
  /// The pipeline holds the parts apart (shared, never copied by setInputs): setSkeleton() after setInputs()
  /// replaces the skeleton and keeps the cloud where it is.
  void setInputs(std::shared_ptr<const PipelineInputs> inputs);
  void setCloud(PointCloud cloud, std::string name = "cloud");
  void setSkeleton(Skeleton skeleton, std::string name = "skeleton");
  void setSurfaceMap(std::vector<int> pointToInputNode);
  void setParams(const Params& params);

  [[nodiscard]] const Params& params() const;
  /// The memory the detection may use, in bytes (0: no limit, the default). run() compares it with
  /// estimateDetectionMemory (memory.h) before the skeleton stage and again once the refined node count is known,
  /// and throws InputError (a skeleton with too many nodes) or ParameterError (too many samples for the dense
  /// reference) instead of allocating more than there is.
  void setMemoryLimit(std::uint64_t bytes);
  /// A copy of the inputs held (cloud, skeleton, surface map and names), for callers that want them as one object.
  [[nodiscard]] std::shared_ptr<const PipelineInputs> inputs() const;

  /// Brings every stage up to `last` up to date and returns the snapshot. Throws InputError for unusable inputs
  /// (with the cloud's or skeleton's name). On cancellation returns status Cancelled with the stages finished
  /// so far cached; results of stages not reached are null. `last` decides three cuts (DetectionResult::complete):
  /// up to Stage::Vote the voting, up to Stage::PointMap (or Scm) also the SCM, the point map and its confidence,
  /// beyond that everything.
  [[nodiscard]] DetectionResult run(ProgressSink* sink = nullptr, Stage last = Stage::Regions);

  /// Which stages the next run() would recompute (true = stale), at most: a recomputed stage whose result the
  /// later stages would read unchanged (the filters, the electors, the vote) leaves them fresh.
  [[nodiscard]] std::vector<bool> staleStages() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// One-shot convenience: a fresh pipeline run on `inputs` with `params`.
[[nodiscard]] DetectionResult detectSymmetry(const PipelineInputs& inputs, const Params& params,
                                             ProgressSink* sink = nullptr);

}  // namespace symskel::core
