#include "symskel/core/pipeline.h"

#include "symskel/core/error.h"
#include "symskel/core/memory.h"
#include "symskel/core/point_index.h"
#include "symskel/core/sampling.h"
#include "symskel/core/surface_map.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <new>
#include <sstream>
#include <string>

namespace symskel::core {

namespace {

struct NoOptions {
  friend bool operator==(const NoOptions&, const NoOptions&) = default;
};

/// One cached stage result with the key it was computed for: the serials of what it depends on and its options.
template <class T, class Options>
struct Cached {
  std::shared_ptr<const T> value;
  std::vector<std::uint64_t> deps;
  Options options{};
  std::uint64_t serial = 0;
  double ms = 0;
  std::shared_ptr<const T> previous;  ///< the value before the last change, and its serial (see sameForLaterStages)
  std::uint64_t previousSerial = 0;

  [[nodiscard]] bool fresh(const std::vector<std::uint64_t>& currentDeps, const Options& currentOptions) const {
    return value != nullptr && deps == currentDeps && options == currentOptions;
  }
};

// Early cut-off: a stage that was recomputed but whose result is the same as far as the later stages read it
// keeps its serial, so that the stages after it stay fresh. A filter threshold nudged without changing which
// pairs pass then costs the filters and the electors, not the SCM and the spectral analysis (the studio's sliders
// move in such steps most of the time). Only the stages before the SCM are compared: later results are large
// and nothing expensive follows them. The sampling is compared too: a sample count changed, its run cancelled
// and the change undone gives the earlier samples again, whose SCM and spectral results are still cached.
template <class T>
bool sameForLaterStages(const T& /*a*/, const T& /*b*/) {
  return false;
}

bool sameForLaterStages(const SamplingResult& a, const SamplingResult& b) {
  return a.status == b.status && a.indices == b.indices;
}

bool sameForLaterStages(const SamplingStage& a, const SamplingStage& b) {
  return a.samples == b.samples && a.sampleNode == b.sampleNode;
}

bool sameForLaterStages(const FilterStage& a, const FilterStage& b) { return a.pairs == b.pairs; }

// The later stages read the electors (seed, pairs, D_E), not ε or the support threshold they were found with.
bool sameForLaterStages(const ElectorResult& a, const ElectorResult& b) {
  return a.status == b.status && std::equal(a.electors.begin(), a.electors.end(), b.electors.begin(), b.electors.end(),
                                            [](const Elector& x, const Elector& y) {
                                              return x.seed == y.seed && x.pairs == y.pairs &&
                                                     x.deviation == y.deviation;
                                            });
}

bool sameForLaterStages(const VoteResult& a, const VoteResult& b) {
  return a.votes.rows() == b.votes.rows() && a.votes.cols() == b.votes.cols() && a.votes == b.votes &&
         a.maxVotes == b.maxVotes && a.axisNodes == b.axisNodes &&
         std::equal(a.symmetricPairs.begin(), a.symmetricPairs.end(), b.symmetricPairs.begin(), b.symmetricPairs.end(),
                    [](const VotedPair& x, const VotedPair& y) { return x.pair == y.pair && x.votes == y.votes; });
}

using Clock = std::chrono::steady_clock;

double elapsedMs(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Scales a stage's own 0..1 progress into its slot of the whole run.
class StageSink : public ProgressSink {
 public:
  StageSink(ProgressSink* outer, double begin, double end) : m_outer(outer), m_begin(begin), m_end(end) {}
  void report(double fraction, std::string_view stage) override {
    if (m_outer != nullptr) m_outer->report(m_begin + fraction * (m_end - m_begin), stage);
  }
  [[nodiscard]] bool cancelled() const override { return isCancelled(m_outer); }

 private:
  ProgressSink* m_outer;
  double m_begin;
  double m_end;
};

void validateCloud(const PointCloud& cloud, const std::string& name) {
  constexpr std::size_t kMinimumPoints = 10;
  if (cloud.size() < kMinimumPoints) {
    throw InputError(name + ": " + std::to_string(cloud.size()) + " point(s); at least " +
                     std::to_string(kMinimumPoints) + " are needed");
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.points[i].allFinite()) {
      throw InputError(name + ": point " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
  }
  if (const std::string problem = cloudSpanProblem(cloud.points); !problem.empty())
    throw InputError(name + ": " + problem);
}

/// The pipeline's inputs as the stages read them (the parts the pipeline holds, pipeline.h).
struct InputView {
  const PointCloud& cloud;
  const Skeleton& skeleton;
  const std::vector<int>& surfaceMap;
  const std::string& cloudName;
  const std::string& skeletonName;
};

/// A skeleton whose nodes all lie at one point (within 1e-9 of the cloud's size) has bones of no length: every
/// geodesic is 0, and the detection would report a result that means nothing (issue 25, item 8). Refused even
/// where a foreign skeleton is allowed (--any-skeleton).
void checkSkeletonHasLength(const InputView& in) {
  if (skeletonHasLength(in.skeleton, in.cloud.points)) return;
  const BoundingBox cloud = boundingBox(in.cloud.points);
  const BoundingBox bones = boundingBox(in.skeleton.nodes);
  const double cloudSpan = (cloud.max - cloud.min).maxCoeff();
  const double skeletonSpan = (bones.max - bones.min).maxCoeff();
  char text[64];
  std::snprintf(text, sizeof text, "%.3g against the cloud's %.3g", skeletonSpan, cloudSpan);
  throw InputError(in.skeletonName + ": all " + std::to_string(in.skeleton.nodeCount()) +
                   " nodes lie at one point (they spread over " + text +
                   "): its bones have no length; expected a skeleton of this cloud");
}

// Beyond the paper (scale, ScmOptions::maxSamples): the samples after the SCM's take the cluster and the SFE row
// of their nearest core sample (nearestCoreSamples, regions.h).
void extendToAllSamples(SpectralResult& result, const SamplingStage& sampling, const Skeleton& skeleton) {
  const std::vector<int> core =
      nearestCoreSamples(static_cast<int>(result.labels.size()), sampling.positions, sampling.sampleNode, skeleton);
  std::vector<int> labels(core.size());
  for (std::size_t s = 0; s < core.size(); ++s) labels[s] = result.labels[core[s]];
  if (static_cast<std::size_t>(result.embedding.rows()) == result.labels.size()) {
    Eigen::MatrixXd embedding(static_cast<Eigen::Index>(core.size()), result.embedding.cols());
    for (std::size_t s = 0; s < core.size(); ++s)
      embedding.row(static_cast<Eigen::Index>(s)) = result.embedding.row(core[s]);
    result.embedding = std::move(embedding);
  }
  result.labels = std::move(labels);
}

}  // namespace

struct Pipeline::Impl {
  // The inputs, held per part (shared, immutable): replacing one keeps the others, so that a skeleton edit does not
  // copy the cloud. setInputs() points the parts into the one PipelineInputs it is given.
  std::shared_ptr<const PointCloud> cloudPart = std::make_shared<const PointCloud>();
  std::shared_ptr<const Skeleton> skeletonPart = std::make_shared<const Skeleton>();
  std::shared_ptr<const std::vector<int>> mapPart = std::make_shared<const std::vector<int>>();
  std::string cloudName = "cloud";
  std::string skeletonName = "skeleton";
  [[nodiscard]] InputView view() const { return {*cloudPart, *skeletonPart, *mapPart, cloudName, skeletonName}; }
  Params params;
  std::uint64_t memoryLimit = 0;  // bytes, 0: none
  std::uint64_t nextSerial = 1;
  std::uint64_t cloudVersion = 0;
  std::uint64_t skeletonVersion = 0;
  std::uint64_t mapVersion = 0;
  std::uint64_t validatedCloud = 0;
  std::uint64_t validatedSkeleton = 0;
  Skeleton cleanSkeleton;  // validated, duplicate edges removed

  Cached<SkeletonStage, RefineOptions> skeleton;
  Cached<SurfaceStage, NoOptions> surface;
  Cached<SamplingResult, SamplingOptions> fps;
  Cached<SamplingStage, NoOptions> sampling;
  Cached<FilterStage, SimilarityOptions> similarity;
  Cached<FilterStage, BranchOptions> branch;
  Cached<FilterStage, ProfileOptions> profile;
  Cached<ElectorResult, SupportOptions> electors;
  Cached<VoteResult, VoteOptions> vote;
  Cached<ScmResult, ScmOptions> scm;
  Cached<PointMapResult, PointMapOptions> pointMap;
  Cached<SpectralResult, SpectralOptions> spectral;
  // The SFE basis inside the Spectral stage (depends on the SCM and on three of its options): a change of the
  // diffusion time or of the clustering options re-uses it.
  Cached<SfeBasis, SfeBasisOptions> basis;
  Cached<RegionResult, RegionOptions> regions;
  // The point map's confidence (confidence.h): read off the map, recomputed with it (not a stage of its own).
  Cached<MapConfidence, ConfidenceOptions> confidence;

  void touchInputs(bool cloud, bool skeletonChanged, bool map) {
    if (cloud) cloudVersion = nextSerial++;
    if (skeletonChanged) skeletonVersion = nextSerial++;
    if (map) mapVersion = nextSerial++;
  }

  // The stage graph, once: what each stage reads (inputs, the farthest point sampling, upstream stages). deps()
  // turns it into the serials a cached entry is keyed by, staleStages() into the stages a run would recompute.
  struct Links {
    bool cloud = false, skeletonInput = false, map = false, fps = false;
    std::vector<Stage> upstream;
  };
  [[nodiscard]] Links links(Stage stage) const {
    switch (stage) {
      case Stage::Skeleton:
        return {.skeletonInput = true, .upstream = {}};
      case Stage::Surface:
        return {.cloud = true, .map = true, .upstream = {Stage::Skeleton}};
      case Stage::Sampling:
        return {.fps = true, .upstream = {Stage::Surface}};
      case Stage::Similarity:
        return {.upstream = {Stage::Surface}};
      case Stage::Branch:
        return {.upstream = {Stage::Similarity, Stage::Skeleton}};
      case Stage::Profile:
        return {.upstream = {Stage::Branch}};
      case Stage::Electors:
        return {.upstream = {Stage::Profile}};
      case Stage::Vote:
        return {.upstream = {Stage::Electors}};
      case Stage::Scm:
        return {.upstream = {Stage::Vote, Stage::Sampling}};
      case Stage::PointMap:
        // The SCM's argmax reads the SCM; the default method does not.
        if (params.pointMap.method == PointMapMethod::ScmArgmax) {
          return {.upstream = {Stage::Vote, Stage::Sampling, Stage::Scm}};
        }
        return {.upstream = {Stage::Vote, Stage::Sampling}};
      case Stage::Spectral:
        return {.upstream = {Stage::Scm}};
      case Stage::Regions:
        return {.upstream = {Stage::Spectral, Stage::PointMap}};
    }
    return {};
  }

  [[nodiscard]] std::uint64_t serial(Stage stage) const {
    switch (stage) {
      case Stage::Skeleton:
        return skeleton.serial;
      case Stage::Surface:
        return surface.serial;
      case Stage::Sampling:
        return sampling.serial;
      case Stage::Similarity:
        return similarity.serial;
      case Stage::Branch:
        return branch.serial;
      case Stage::Profile:
        return profile.serial;
      case Stage::Electors:
        return electors.serial;
      case Stage::Vote:
        return vote.serial;
      case Stage::Scm:
        return scm.serial;
      case Stage::PointMap:
        return pointMap.serial;
      case Stage::Spectral:
        return spectral.serial;
      case Stage::Regions:
        return regions.serial;
    }
    return 0;
  }

  // The dependency serials of each stage (input versions and upstream stage serials).
  [[nodiscard]] std::vector<std::uint64_t> deps(Stage stage) const {
    const Links l = links(stage);
    std::vector<std::uint64_t> out;
    if (l.skeletonInput) out.push_back(skeletonVersion);
    if (l.cloud) out.push_back(cloudVersion);
    if (l.map) out.push_back(mapVersion);
    if (l.fps) out.push_back(fps.serial);
    for (const Stage u : l.upstream) out.push_back(serial(u));
    return out;
  }

  // One kd-tree over the cloud's points for every stage that needs one (the sampling's ball phase, the point
  // map), built when first asked for after the cloud changed: a skeleton change does not rebuild it. It keeps
  // the inputs whose points it indexes alive.
  std::shared_ptr<const PointIndex> cloudIndex;
  std::uint64_t cloudIndexVersion = 0;
  [[nodiscard]] std::shared_ptr<const PointIndex> indexOfCloud() {
    if (cloudIndex == nullptr || cloudIndexVersion != cloudVersion) {
      cloudIndex.reset();  // this reference to the old tree goes first (cached stages may still hold it)
      const std::shared_ptr<const PointCloud> indexed = cloudPart;
      cloudIndex = std::shared_ptr<const PointIndex>(new PointIndex(indexed->points),
                                                     [indexed](const PointIndex* index) { delete index; });
      cloudIndexVersion = cloudVersion;
    }
    return cloudIndex;
  }

  // Farthest point sampling depends on the cloud alone (cached apart from the Sampling stage, which also
  // needs the surface map).
  [[nodiscard]] std::vector<std::uint64_t> fpsDeps() const { return {cloudVersion}; }

  template <class T, class Options>
  bool isFresh(const Cached<T, Options>& entry, Stage stage, const Options& options) const {
    return entry.fresh(deps(stage), options);
  }

  // The N×N and M×M arrays are checked against the memory limit before they are allocated: without decimation with
  // the input's node count first (refinement then only adds nodes), and always with the refined count.
  void checkMemory(std::size_t nodes, bool refined, const Params& estimated) const {
    const std::size_t samples =
        std::min(static_cast<std::size_t>(std::max(estimated.sampling.sampleCount, 0)), cloudPart->size());
    checkDetectionMemory(estimateDetectionMemory(nodes, samples, estimated, cloudPart->size()), memoryLimit, nodes,
                         refined, samples, skeletonName, cloudPart->size(), cloudName);
  }

  // The stages, one function each (§3.1–3.6): the stage's value from the inputs and the upstream entries, or null
  // when cancelled. run() decides which are stale and keeps what they return.
  void checkRefinedSkeleton(const Params& p) const;
  [[nodiscard]] std::shared_ptr<const SkeletonStage> makeSkeleton(const Params& p, ProgressSink&);
  [[nodiscard]] std::shared_ptr<const SurfaceStage> makeSurface(const Params&, ProgressSink&);
  [[nodiscard]] std::shared_ptr<const SamplingResult> makeFps(const Params& p, ProgressSink& stageSink);
  [[nodiscard]] std::shared_ptr<const SamplingStage> makeSampling(const Params&, ProgressSink&);
  [[nodiscard]] std::shared_ptr<const FilterStage> makeSimilarity(const Params& p, ProgressSink&);
  [[nodiscard]] std::shared_ptr<const FilterStage> makeBranch(const Params& p, ProgressSink&);
  [[nodiscard]] std::shared_ptr<const FilterStage> makeProfile(const Params& p, ProgressSink&);
  [[nodiscard]] std::shared_ptr<const ElectorResult> makeElectors(const Params& p, ProgressSink& stageSink);
  [[nodiscard]] std::shared_ptr<const VoteResult> makeVote(const Params& p, ProgressSink&);
  [[nodiscard]] std::shared_ptr<const ScmResult> makeScm(const Params& p, ProgressSink& stageSink);
  [[nodiscard]] std::shared_ptr<const PointMapResult> makePointMap(const Params& p, ProgressSink& stageSink);
  [[nodiscard]] std::shared_ptr<const SpectralResult> makeSpectral(const Params& p, ProgressSink& stageSink);
  [[nodiscard]] std::shared_ptr<const RegionResult> makeRegions(const Params& p, ProgressSink&);
};

// What the refined skeleton must allow before its pairs are filtered: a branching for the Branch filter, and a
// number of Distance-Profile comparisons within the detection's bound (§3.3.2–3.3.3).
void Pipeline::Impl::checkRefinedSkeleton(const Params& p) const {
  const InputView in = view();
  const SkeletonStage& skel = *skeleton.value;
  if (p.branch.enabled && skel.topology.junctions.empty()) {
    throw InputError(in.skeletonName + ": the skeleton has no branching (no node with three or more bones, " +
                     std::to_string(skel.topology.terminals.size()) +
                     " terminal nodes): the Branch filter would leave no node pair, and the Distance-Profile "
                     "filter needs several terminal nodes to tell symmetric nodes apart (paper §4.7)");
  }
  if (const double terms =
          profileTerms(skel.refined.skeleton.nodeCount(), static_cast<int>(skel.topology.terminals.size()));
      terms > kMaxProfileTerms) {
    std::ostringstream what;
    what << std::setprecision(2) << in.skeletonName
         << ": Distance-Profile filter (§3.3.3): " << skel.refined.skeleton.nodeCount()
         << " nodes after refinement with " << skel.topology.terminals.size() << " terminal nodes are " << terms
         << " profile comparisons, more than the " << kMaxProfileTerms
         << " the detection is bounded to (docs/cli.md: Limits): the skeleton has far more branches than a shape's "
            "limbs; use a skeleton of the limbs or a larger refine.spacing";
    throw InputError(what.str());
  }
}

// The skeleton refinement (§3.1).
std::shared_ptr<const SkeletonStage> Pipeline::Impl::makeSkeleton(const Params& p, ProgressSink&) {
  const InputView in = view();
  Params withoutDense = p;
  withoutDense.scm.dense = false;
  withoutDense.spectral.dense = false;
  auto result = std::make_shared<SkeletonStage>();
  // Without decimation refinement keeps every input node (and computes their geodesics).
  if (!p.refine.decimate) checkMemory(cleanSkeleton.nodes.size(), false, withoutDense);
  try {
    result->refined = refineSkeleton(cleanSkeleton, p.refine);
  } catch (const InputError& error) {
    throw InputError(in.skeletonName + ": " + error.what());
  }
  checkMemory(result->refined.skeleton.nodes.size(), true, withoutDense);
  result->geodesics = geodesicDistances(result->refined.skeleton);
  result->topology = analyseTopology(result->refined.skeleton);
  return std::shared_ptr<const SkeletonStage>(std::move(result));
}

// The surface map and node features (§3.1–3.2).
std::shared_ptr<const SurfaceStage> Pipeline::Impl::makeSurface(const Params&, ProgressSink&) {
  const InputView in = view();
  const SkeletonStage& skel = *skeleton.value;
  auto result = std::make_shared<SurfaceStage>();
  result->pointToNode = in.surfaceMap.empty() ? nearestNodeMap(in.cloud.points, skel.refined.skeleton.nodes)
                                              : transferSurfaceMap(in.cloud.points, skel.refined, in.surfaceMap);
  result->features =
      computeNodeFeatures(in.cloud.points, result->pointToNode, skel.refined.skeleton, skel.geodesics, skel.topology);
  result->cloudIndex = indexOfCloud();
  return std::shared_ptr<const SurfaceStage>(std::move(result));
}

// The farthest point sampling (§3.1).
std::shared_ptr<const SamplingResult> Pipeline::Impl::makeFps(const Params& p, ProgressSink& stageSink) {
  const InputView in = view();
  auto result = std::make_shared<SamplingResult>(
      farthestPointSampling(in.cloud.points, p.sampling, &stageSink, indexOfCloud().get()));
  return result->status == Status::Cancelled ? nullptr : std::shared_ptr<const SamplingResult>(std::move(result));
}

// The samples' positions and nodes (§3.1).
std::shared_ptr<const SamplingStage> Pipeline::Impl::makeSampling(const Params&, ProgressSink&) {
  const InputView in = view();
  auto result = std::make_shared<SamplingStage>();
  result->samples = fps.value->indices;
  for (int index : result->samples) {
    result->positions.push_back(in.cloud.points[index]);
    result->sampleNode.push_back(surface.value->pointToNode[index]);
  }
  return std::shared_ptr<const SamplingStage>(std::move(result));
}

// The Similarity filter (§3.3.1).
std::shared_ptr<const FilterStage> Pipeline::Impl::makeSimilarity(const Params& p, ProgressSink&) {
  const SkeletonStage& skel = *skeleton.value;
  const NodeFeatures& features = surface.value->features;
  auto result = std::make_shared<FilterStage>();
  result->pairs = similarityFilter(allNodePairs(skel.refined.skeleton.nodeCount()), features, p.similarity);
  return std::shared_ptr<const FilterStage>(std::move(result));
}

// The Branch filter (§3.3.2).
std::shared_ptr<const FilterStage> Pipeline::Impl::makeBranch(const Params& p, ProgressSink&) {
  const SkeletonStage& skel = *skeleton.value;
  auto result = std::make_shared<FilterStage>();
  result->pairs = branchFilter(similarity.value->pairs, skel.topology, p.branch);
  return std::shared_ptr<const FilterStage>(std::move(result));
}

// The Distance-Profile filter (§3.3.3).
std::shared_ptr<const FilterStage> Pipeline::Impl::makeProfile(const Params& p, ProgressSink&) {
  const NodeFeatures& features = surface.value->features;
  auto result = std::make_shared<FilterStage>();
  result->pairs = profileFilter(branch.value->pairs, features, p.profile);
  return std::shared_ptr<const FilterStage>(std::move(result));
}

// The Symmetry-Support filter and the electors (§3.3.4).
std::shared_ptr<const ElectorResult> Pipeline::Impl::makeElectors(const Params& p, ProgressSink& stageSink) {
  const InputView in = view();
  const SkeletonStage& skel = *skeleton.value;
  std::shared_ptr<ElectorResult> result;
  try {
    result = std::make_shared<ElectorResult>(
        selectElectors(profile.value->pairs, skel.geodesics, skel.refined.spacing, p.support, &stageSink, memoryLimit));
  } catch (const InputError& error) {
    throw InputError(in.skeletonName + ": " + error.what());
  }
  return result->status == Status::Cancelled ? nullptr : std::shared_ptr<const ElectorResult>(std::move(result));
}

// The voting (§3.4).
std::shared_ptr<const VoteResult> Pipeline::Impl::makeVote(const Params& p, ProgressSink&) {
  const SkeletonStage& skel = *skeleton.value;
  return std::make_shared<const VoteResult>(
      voteNodePairs(*electors.value, skel.geodesics, skel.refined.spacing, p.vote));
}

// The SCM (§3.5).
std::shared_ptr<const ScmResult> Pipeline::Impl::makeScm(const Params& p, ProgressSink& stageSink) {
  const SkeletonStage& skel = *skeleton.value;
  checkMemory(skel.refined.skeleton.nodes.size(), true, p);
  auto result =
      std::make_shared<ScmResult>(buildScm(sampling.value->positions, sampling.value->sampleNode, skel.refined.skeleton,
                                           *electors.value, *vote.value, p.scm, &stageSink, memoryLimit));
  return result->status == Status::Cancelled ? nullptr : std::shared_ptr<const ScmResult>(std::move(result));
}

// The point map.
std::shared_ptr<const PointMapResult> Pipeline::Impl::makePointMap(const Params& p, ProgressSink& stageSink) {
  const InputView in = view();
  const SkeletonStage& skel = *skeleton.value;
  PointMapInputs mapInputs;
  mapInputs.points = &in.cloud.points;
  mapInputs.pointIndex = surface.value->cloudIndex.get();
  mapInputs.pointToNode = &surface.value->pointToNode;
  mapInputs.samples = &sampling.value->samples;
  mapInputs.skeleton = &skel.refined.skeleton;
  mapInputs.geodesics = &skel.geodesics;
  mapInputs.spacing = skel.refined.spacing;
  mapInputs.maxPathLength = skel.refined.maxPathLength;
  mapInputs.votes = vote.value.get();
  mapInputs.scm = &scm.value->matrix;
  if (p.pointMap.method == PointMapMethod::ScmArgmax &&
      static_cast<std::size_t>(scm.value->matrix.rows()) < sampling.value->samples.size()) {
    throw ParameterError("point_map.method: 'scm' reads each sample's SCM row, but the SCM covers the first " +
                         std::to_string(scm.value->matrix.rows()) + " of " +
                         std::to_string(sampling.value->samples.size()) +
                         " samples (scm.max_samples); set scm.max_samples=0 or use 'reflective'");
  }
  auto result = std::make_shared<PointMapResult>(computePointMap(mapInputs, p.pointMap, &stageSink));
  return result->status == Status::Cancelled ? nullptr : std::shared_ptr<const PointMapResult>(std::move(result));
}

// The spectral analysis (§3.6).
std::shared_ptr<const SpectralResult> Pipeline::Impl::makeSpectral(const Params& p, ProgressSink& stageSink) {
  const SkeletonStage& skel = *skeleton.value;
  checkMemory(skel.refined.skeleton.nodes.size(), true, p);
  const std::vector<std::uint64_t> basisDeps{scm.serial};
  const SfeBasisOptions basisKey = basisOptions(p.spectral);
  if (!basis.fresh(basisDeps, basisKey)) {
    auto computed = std::make_shared<SfeBasis>(sfeBasis(scm.value->matrix, p.spectral, &stageSink));
    if (computed->status == Status::Cancelled) return std::shared_ptr<const SpectralResult>();
    basis.value = std::move(computed);
    basis.deps = basisDeps;
    basis.options = basisKey;
  }
  auto result =
      std::make_shared<SpectralResult>(spectralAnalysis(scm.value->matrix, *basis.value, p.spectral, &stageSink));
  const SamplingStage& samples = *sampling.value;
  if (p.spectral.fillUncovered && result->status == Status::Ok) {
    result->labels = fillUnlabelled(result->labels, samples.sampleNode, samples.positions, skel.geodesics);
  }
  if (result->status == Status::Ok && result->labels.size() < samples.samples.size()) {
    extendToAllSamples(*result, samples, skel.refined.skeleton);
  }
  return result->status == Status::Cancelled ? nullptr : std::shared_ptr<const SpectralResult>(std::move(result));
}

// The region extraction.
std::shared_ptr<const RegionResult> Pipeline::Impl::makeRegions(const Params& p, ProgressSink&) {
  const SkeletonStage& skel = *skeleton.value;
  RegionInputs regionInputs;
  regionInputs.labels = &spectral.value->labels;
  regionInputs.sampleNode = &sampling.value->sampleNode;
  regionInputs.partnerNode = &pointMap.value->partnerNode;
  regionInputs.skeleton = &skel.refined.skeleton;
  regionInputs.geodesics = &skel.geodesics;
  regionInputs.spacing = skel.refined.spacing;
  regionInputs.positions = &sampling.value->positions;
  return std::make_shared<const RegionResult>(extractRegions(regionInputs, p.regions));
}

Pipeline::Pipeline() : m_impl(std::make_unique<Impl>()) {}
Pipeline::~Pipeline() = default;
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;

void Pipeline::setInputs(std::shared_ptr<const PipelineInputs> inputs) {
  if (inputs == nullptr) inputs = std::make_shared<const PipelineInputs>();
  Impl& s = *m_impl;
  // The parts share the one object: nothing is copied.
  s.cloudPart = std::shared_ptr<const PointCloud>(inputs, &inputs->cloud);
  s.skeletonPart = std::shared_ptr<const Skeleton>(inputs, &inputs->skeleton);
  s.mapPart = std::shared_ptr<const std::vector<int>>(inputs, &inputs->surfaceMap);
  s.cloudName = inputs->cloudName;
  s.skeletonName = inputs->skeletonName;
  s.touchInputs(true, true, true);
}

void Pipeline::setCloud(PointCloud cloud, std::string name) {
  Impl& s = *m_impl;
  // Parts that point into the object setInputs() was given would keep its old cloud alive: they get their own.
  const auto sharesOwner = [&](const auto& part) {
    return !part.owner_before(s.cloudPart) && !s.cloudPart.owner_before(part);
  };
  if (sharesOwner(s.skeletonPart)) s.skeletonPart = std::make_shared<const Skeleton>(*s.skeletonPart);
  if (sharesOwner(s.mapPart)) s.mapPart = std::make_shared<const std::vector<int>>(*s.mapPart);
  m_impl->cloudPart = std::make_shared<const PointCloud>(std::move(cloud));
  m_impl->cloudName = std::move(name);
  m_impl->touchInputs(true, false, false);
}

void Pipeline::setSkeleton(Skeleton skeleton, std::string name) {
  m_impl->skeletonPart = std::make_shared<const Skeleton>(std::move(skeleton));
  m_impl->skeletonName = std::move(name);
  m_impl->touchInputs(false, true, false);
}

void Pipeline::setSurfaceMap(std::vector<int> pointToInputNode) {
  m_impl->mapPart = std::make_shared<const std::vector<int>>(std::move(pointToInputNode));
  m_impl->touchInputs(false, false, true);
}

void Pipeline::setParams(const Params& params) { m_impl->params = params; }
void Pipeline::setMemoryLimit(std::uint64_t bytes) { m_impl->memoryLimit = bytes; }
const Params& Pipeline::params() const { return m_impl->params; }

std::shared_ptr<const PipelineInputs> Pipeline::inputs() const {
  const Impl& s = *m_impl;
  auto copy = std::make_shared<PipelineInputs>();
  copy->cloud = *s.cloudPart;
  copy->skeleton = *s.skeletonPart;
  copy->surfaceMap = *s.mapPart;
  copy->cloudName = s.cloudName;
  copy->skeletonName = s.skeletonName;
  return copy;
}

std::vector<bool> Pipeline::staleStages() const {
  const Impl& s = *m_impl;
  const Params& p = s.params;
  // Whether each stage's own entry is out of date (its inputs, upstream serials or options changed).
  const auto own = [&](Stage stage) {
    switch (stage) {
      case Stage::Skeleton:
        return !s.isFresh(s.skeleton, stage, p.refine);
      case Stage::Surface:
        return !s.isFresh(s.surface, stage, NoOptions{});
      case Stage::Sampling:
        return !s.isFresh(s.sampling, stage, NoOptions{});
      case Stage::Similarity:
        return !s.isFresh(s.similarity, stage, p.similarity);
      case Stage::Branch:
        return !s.isFresh(s.branch, stage, p.branch);
      case Stage::Profile:
        return !s.isFresh(s.profile, stage, p.profile);
      case Stage::Electors:
        return !s.isFresh(s.electors, stage, p.support);
      case Stage::Vote:
        return !s.isFresh(s.vote, stage, p.vote);
      case Stage::Scm:
        return !s.isFresh(s.scm, stage, p.scm);
      case Stage::PointMap:
        return !s.isFresh(s.pointMap, stage, p.pointMap);
      case Stage::Spectral:
        return !s.isFresh(s.spectral, stage, p.spectral);
      case Stage::Regions:
        return !s.isFresh(s.regions, stage, p.regions);
    }
    return true;
  };
  const bool fpsStale = !s.fps.fresh(s.fpsDeps(), p.sampling);
  // Stages are in graph order: every upstream stage is decided before the stages that read it.
  std::vector<bool> stale(kStageCount, false);
  for (int k = 0; k < kStageCount; ++k) {
    const auto stage = static_cast<Stage>(k);
    const Impl::Links l = s.links(stage);
    bool value = (l.fps && fpsStale) || own(stage);
    for (const Stage u : l.upstream) value = value || stale[static_cast<std::size_t>(u)];
    stale[static_cast<std::size_t>(k)] = value;
  }
  return stale;
}

void checkSampleWork(std::size_t cloudPoints, const Params& p, Stage last) {
  if (last <= Stage::Vote) return;
  const bool spectral = last > Stage::PointMap;
  const std::size_t sampleCount = std::min(static_cast<std::size_t>(std::max(p.sampling.sampleCount, 0)), cloudPoints);
  if ((p.scm.dense || (spectral && p.spectral.dense)) && scmSpan(sampleCount, p.scm) > kMaxDenseSamples) {
    throw ParameterError("sampling.count: " + std::to_string(scmSpan(sampleCount, p.scm)) +
                         " samples with the dense reference (scm.dense, spectral.dense): at most " +
                         std::to_string(kMaxDenseSamples) +
                         " (its eigensolver grows with the cube of the count); use fewer samples or the sparse path");
  }
  if (spectral && !p.spectral.dense) {
    const auto rows = static_cast<double>(scmSpan(sampleCount, p.scm));
    const auto subspace =
        static_cast<double>(sfeLanczosSize(scmSpan(sampleCount, p.scm), p.spectral.eigenpairs).subspace);
    if (rows * subspace * subspace > kMaxEigenWork) {
      char work[32];
      std::snprintf(work, sizeof work, "%.2g", rows * subspace * subspace);
      throw ParameterError("spectral.eigenpairs: " + std::to_string(p.spectral.eigenpairs) + " eigenpairs of " +
                           std::to_string(static_cast<long long>(rows)) + " samples give the eigensolver " + work +
                           " operations a restart, more than the 3e+09 the detection is bounded to (docs/cli.md: "
                           "Limits); use fewer eigenpairs or samples");
    }
  }
}

DetectionResult Pipeline::run(ProgressSink* sink, Stage last) {
  Impl& s = *m_impl;
  const Params& p = s.params;
  const InputView in = s.view();
  DetectionResult out;
  out.params = p;

  // Runs `compute` for `entry` unless it is fresh; returns false on cancellation (the entry is not updated).
  // `name` says in a message which stage ran out of memory: std::bad_alloc (from any thread: the parallel regions
  // pass it on, parallel.h) becomes one Error naming it and the limits a process can be under.
  auto stage = [&](const char* name, auto& entry, const std::vector<std::uint64_t>& deps, const auto& options,
                   double begin, double end, auto compute) -> bool {
    if (entry.fresh(deps, options)) return true;
    StageSink stageSink(sink, begin, end);
    const auto start = Clock::now();
    decltype(compute(stageSink)) value;
    try {
      value = compute(stageSink);
    } catch (const std::bad_alloc&) {
      throw Error(std::string("out of memory in ") + name +
                  " (the limit of this process: ulimit -v, the cgroup's memory.max or SYMSKEL_MEMORY_LIMIT, or the "
                  "machine's memory)");
    }
    if (value == nullptr) return false;
    // The same as the current value keeps the serial; the same as the one before it takes that one's serial back
    // (a change undone after a cancelled run: the later stages may still hold results of the value before).
    const bool unchanged = entry.value != nullptr && sameForLaterStages(*value, *entry.value);
    const bool asBefore = !unchanged && entry.previous != nullptr && sameForLaterStages(*value, *entry.previous);
    const std::uint64_t before = entry.previousSerial;
    if (!unchanged) {
      entry.previous = entry.value;
      entry.previousSerial = entry.serial;
    }
    entry.value = std::move(value);
    entry.deps = deps;
    entry.options = options;
    if (asBefore) {
      entry.serial = before;
    } else if (!unchanged) {
      entry.serial = s.nextSerial++;
    }
    entry.ms = elapsedMs(start);
    ++out.recomputedStages;
    return true;
  };
  auto cancelled = [&]() {
    out.status = Status::Cancelled;
    return out;
  };

  const bool checkSizes = s.validatedSkeleton != s.skeletonVersion || s.validatedCloud != s.cloudVersion;
  if (s.validatedCloud != s.cloudVersion) {
    validateCloud(in.cloud, in.cloudName);
    s.validatedCloud = s.cloudVersion;
  }
  if (s.validatedSkeleton != s.skeletonVersion) {
    validateSkeleton(in.skeleton, in.skeletonName);
    s.cleanSkeleton = withUniqueEdges(in.skeleton);
    s.validatedSkeleton = s.skeletonVersion;
  }
  if (checkSizes) checkSkeletonHasLength(in);

  // §3.1 preprocessing.
  checkSampleWork(in.cloud.size(), p, last);
  stage("the skeleton refinement (§3.1)", s.skeleton, s.deps(Stage::Skeleton), p.refine, 0.0, 0.05,
        [&](ProgressSink& k) { return s.makeSkeleton(p, k); });
  s.checkRefinedSkeleton(p);
  const SkeletonStage& skel = *s.skeleton.value;
  if (!stage("the surface map and node features (§3.1–3.2)", s.surface, s.deps(Stage::Surface), NoOptions{}, 0.05, 0.08,
             [&](ProgressSink& k) { return s.makeSurface(p, k); })) {
    return cancelled();
  }
  if (!stage("the sampling (§3.1)", s.fps, s.fpsDeps(), p.sampling, 0.08, 0.25,
             [&](ProgressSink& k) { return s.makeFps(p, k); })) {
    return cancelled();
  }
  stage("the sampling (§3.1)", s.sampling, s.deps(Stage::Sampling), NoOptions{}, 0.25, 0.26,
        [&](ProgressSink& k) { return s.makeSampling(p, k); });

  // §3.3 the filter cascade and the electors.
  stage("the Similarity filter (§3.3.1)", s.similarity, s.deps(Stage::Similarity), p.similarity, 0.26, 0.28,
        [&](ProgressSink& k) { return s.makeSimilarity(p, k); });
  stage("the Branch filter (§3.3.2)", s.branch, s.deps(Stage::Branch), p.branch, 0.28, 0.29,
        [&](ProgressSink& k) { return s.makeBranch(p, k); });
  stage("the Distance-Profile filter (§3.3.3)", s.profile, s.deps(Stage::Profile), p.profile, 0.29, 0.30,
        [&](ProgressSink& k) { return s.makeProfile(p, k); });
  if (!stage("the Symmetry-Support filter and the electors (§3.3.4)", s.electors, s.deps(Stage::Electors), p.support,
             0.30, 0.45, [&](ProgressSink& k) { return s.makeElectors(p, k); })) {
    return cancelled();
  }
  // §3.4 voting.
  stage("the voting (§3.4)", s.vote, s.deps(Stage::Vote), p.vote, 0.45, 0.47,
        [&](ProgressSink& k) { return s.makeVote(p, k); });
  // Up to the point map (and its confidence) past the voting; the spectral analysis and the regions past the map.
  const bool mapped = last > Stage::Vote;
  const bool complete = last > Stage::PointMap;
  if (mapped) {
    // §3.5 the SCM.
    if (!stage("the SCM (§3.5)", s.scm, s.deps(Stage::Scm), p.scm, 0.47, 0.65,
               [&](ProgressSink& k) { return s.makeScm(p, k); })) {
      return cancelled();
    }
    if (!stage("the point map", s.pointMap, s.deps(Stage::PointMap), p.pointMap, 0.65, 0.72,
               [&](ProgressSink& k) { return s.makePointMap(p, k); })) {
      return cancelled();
    }
    const std::vector<std::uint64_t> confidenceDeps{s.pointMap.serial};
    if (!s.confidence.fresh(confidenceDeps, p.confidence)) {
      s.confidence.value = std::make_shared<const MapConfidence>(
          mapConfidence(in.cloud.points, s.sampling.value->samples, s.pointMap.value->partnerPoint, p.confidence));
      s.confidence.deps = confidenceDeps;
      s.confidence.options = p.confidence;
    }
  }
  if (complete) {
    // §3.6 spectral analysis.
    if (!stage("the spectral analysis (§3.6)", s.spectral, s.deps(Stage::Spectral), p.spectral, 0.72, 0.97,
               [&](ProgressSink& k) { return s.makeSpectral(p, k); })) {
      return cancelled();
    }
    stage("the region extraction", s.regions, s.deps(Stage::Regions), p.regions, 0.97, 1.0,
          [&](ProgressSink& k) { return s.makeRegions(p, k); });
  }
  if (sink != nullptr) sink->report(1.0, "done");

  out.skeleton = s.skeleton.value;
  out.sampling = s.sampling.value;
  out.surface = s.surface.value;
  out.similarity = s.similarity.value;
  out.branch = s.branch.value;
  out.profile = s.profile.value;
  out.electors = s.electors.value;
  out.votes = s.vote.value;
  out.complete = complete;
  if (mapped) {
    out.scm = s.scm.value;
    out.pointMap = s.pointMap.value;
    out.confidence = s.confidence.value;
  }
  if (complete) {
    out.spectral = s.spectral.value;
    out.regions = s.regions.value;
  }

  StageTimings& t = out.timings;
  t.preprocess = s.skeleton.ms + s.surface.ms + s.fps.ms + s.sampling.ms;
  t.electors = s.similarity.ms + s.branch.ms + s.profile.ms + s.electors.ms;
  t.vote = s.vote.ms;
  if (mapped) {
    t.scm = s.scm.ms;
    t.pointMap = s.pointMap.ms;
  }
  if (complete) {
    t.spectral = s.spectral.ms;
    t.regions = s.regions.ms;
  }
  t.total = t.preprocess + t.electors + t.vote + t.scm + t.pointMap + t.spectral + t.regions;

  DetectionStats& st = out.stats;
  const int n = skel.refined.skeleton.nodeCount();
  st.nodes = static_cast<std::size_t>(n);
  st.samples = out.sampling->samples.size();
  st.terminals = skel.topology.terminals.size();
  st.junctions = skel.topology.junctions.size();
  st.branches = skel.topology.branches.size();
  st.candidatePairs = static_cast<std::size_t>(n) * (n - 1) / 2;
  st.afterSimilarity = out.similarity->pairs.size();
  st.afterBranch = out.branch->pairs.size();
  st.afterProfile = out.profile->pairs.size();
  st.afterSupport = out.electors->survivors.size();
  st.electorPairs = out.electors->distinctPairs;
  st.symmetricPairs = out.votes->symmetricPairs.size();
  st.axisNodes = out.votes->axisNodes.size();
  if (!mapped) return out;
  st.scmNonZeros = out.scm->nonZeros;
  st.scmCoveredSamples = out.scm->coveredSamples;
  st.scmSamples = static_cast<std::size_t>(out.scm->matrix.rows());
  for (int partner : out.pointMap->partnerPoint) st.mappedSamples += partner >= 0 ? 1 : 0;
  if (!complete) return out;
  st.spectralClusters = out.spectral->clusterCount;
  st.clusterCount = out.regions->clusterCount;
  st.regions = out.regions->regions.size();
  return out;
}

DetectionResult detectSymmetry(const PipelineInputs& inputs, const Params& params, ProgressSink* sink) {
  Pipeline pipeline;
  pipeline.setInputs(std::make_shared<PipelineInputs>(inputs));
  pipeline.setParams(params);
  return pipeline.run(sink);
}

}  // namespace symskel::core
