#include "symskel/core/pipeline.h"
#include "symskel/core/memory.h"

#include "fixtures.h"
#include "symskel/core/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace symskel::core {
namespace {

std::shared_ptr<PipelineInputs> stickFigureInputs() {
  auto in = std::make_shared<PipelineInputs>();
  in->skeleton = testfix::stickFigure();
  in->cloud.points = testfix::tubeCloud(in->skeleton, 0.06, 1500, 3, 2);
  in->cloudName = "stick.ply";
  in->skeletonName = "stick.cg";
  return in;
}

/// Share of the symmetric node pairs that are mirror images in x (the stick figure's symmetry), within 3 h.
double mirroredShare(const DetectionResult& r) {
  const auto& nodes = r.skeleton->refined.skeleton.nodes;
  int mirrored = 0;
  for (const VotedPair& pair : r.votes->symmetricPairs) {
    const Vec3 a = nodes[pair.pair.a];
    const Vec3 b = nodes[pair.pair.b];
    mirrored += (a - Vec3(-b.x(), b.y(), b.z())).norm() < 3 * r.skeleton->refined.spacing ? 1 : 0;
  }
  return r.votes->symmetricPairs.empty() ? 0.0 : mirrored / static_cast<double>(r.votes->symmetricPairs.size());
}

Params smallParams() {
  Params p;
  p.sampling.sampleCount = 600;
  return p;
}

TEST(Pipeline, RunsEndToEndOnAStickFigure) {
  Pipeline pipeline;
  pipeline.setInputs(stickFigureInputs());
  pipeline.setParams(smallParams());
  const DetectionResult r = pipeline.run();
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_EQ(r.stats.terminals, 5u);
  EXPECT_EQ(r.stats.junctions, 2u);
  EXPECT_EQ(r.stats.samples, 600u);
  // The cascade only ever removes pairs.
  EXPECT_GE(r.stats.candidatePairs, r.stats.afterSimilarity);
  EXPECT_GE(r.stats.afterSimilarity, r.stats.afterBranch);
  EXPECT_GE(r.stats.afterBranch, r.stats.afterProfile);
  EXPECT_GE(r.stats.afterProfile, r.stats.afterSupport);
  EXPECT_GT(r.stats.symmetricPairs, 10u);
  // Symmetric node pairs of a figure symmetric in x are mirror images: x of one ≈ −x of the other.
  EXPECT_GE(mirroredShare(r), 0.9);
  EXPECT_EQ(r.spectral->labels.size(), 600u);
  EXPECT_GE(r.stats.clusterCount, 2);
  EXPECT_GT(r.timings.total, 0.0);
  EXPECT_EQ(r.recomputedStages, cacheEntriesUpTo(Stage::Regions));  // the stages and the farthest point sampling
  EXPECT_EQ(cacheEntriesUpTo(Stage::Regions), kStageCount + 1);
}

// Every stage gives the same result with one thread and with many, run after run: parallel loops must not
// depend on the order in which threads finish (reductions, first-come writes). A data race shows only now and
// then (the point map's threads once wrote neighbouring bits of one std::vector<bool>, and one run in six of
// the elephant differed; this test did not catch it on the stick figure): that is ThreadSanitizer's job.
TEST(Pipeline, ResultsDoNotDependOnTheThreads) {
#ifdef _OPENMP
  const auto inputs = stickFigureInputs();
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const DetectionResult serial = detectSymmetry(*inputs, smallParams());
  omp_set_num_threads(8);  // more threads than cores: they interleave
  for (int run = 0; run < 4; ++run) {
    const DetectionResult parallel = detectSymmetry(*inputs, smallParams());
    ASSERT_EQ(parallel.status, Status::Ok);
    EXPECT_EQ(parallel.sampling->samples, serial.sampling->samples);
    EXPECT_EQ(parallel.electors->survivors, serial.electors->survivors);
    EXPECT_EQ(parallel.votes->votes, serial.votes->votes);
    EXPECT_EQ((parallel.scm->matrix - serial.scm->matrix).norm(), 0.0);
    EXPECT_EQ(parallel.pointMap->nodeHasFit, serial.pointMap->nodeHasFit);
    EXPECT_EQ(parallel.pointMap->partnerPoint, serial.pointMap->partnerPoint);
    EXPECT_EQ(parallel.spectral->eigenvalues, serial.spectral->eigenvalues);
    EXPECT_EQ(parallel.spectral->labels, serial.spectral->labels);
  }
  omp_set_num_threads(threads);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

TEST(Pipeline, AThresholdChangeRecomputesOnlyTheStagesAfterIt) {
  Pipeline pipeline;
  pipeline.setInputs(stickFigureInputs());
  pipeline.setParams(smallParams());
  const DetectionResult first = pipeline.run();

  Params p = smallParams();
  p.spectral.diffusionTime = 10;
  pipeline.setParams(p);
  const auto stale = pipeline.staleStages();
  EXPECT_FALSE(stale[static_cast<int>(Stage::Scm)]);
  EXPECT_TRUE(stale[static_cast<int>(Stage::Spectral)]);
  EXPECT_TRUE(stale[static_cast<int>(Stage::Regions)]);
  const DetectionResult second = pipeline.run();
  EXPECT_EQ(second.recomputedStages, 2);
  EXPECT_EQ(second.scm, first.scm);  // the same cached object

  p.similarity.threshold = 0.1;
  pipeline.setParams(p);
  const DetectionResult third = pipeline.run();
  // similarity, branch, profile, electors, vote, scm, point map, spectral, regions
  EXPECT_EQ(third.recomputedStages, 9);
  EXPECT_EQ(third.skeleton, first.skeleton);
  EXPECT_EQ(third.sampling, first.sampling);
  EXPECT_NE(third.similarity, first.similarity);
  EXPECT_GE(third.stats.afterSimilarity, first.stats.afterSimilarity);
  // The earlier snapshot is untouched.
  EXPECT_EQ(first.stats.afterSimilarity, first.similarity->pairs.size());

  const DetectionResult again = pipeline.run();
  EXPECT_EQ(again.recomputedStages, 0);
}

// Records the first progress the Spectral stage reports in each run (the pipeline maps the stage to 0.72–0.97 of
// the run): a run that re-uses the SFE basis starts past the basis, i.e. past half of the stage. Cancels, when
// asked, once the stage has passed `cancelFrom`.
class SpectralProgress : public ProgressSink {
 public:
  void report(double fraction, std::string_view stage) override {
    if (stage == "spectral" && first < 0) first = fraction;
    if (stage == "spectral" && fraction >= cancelFrom) m_cancel = true;
  }
  [[nodiscard]] bool cancelled() const override { return m_cancel; }
  [[nodiscard]] bool reusedTheBasis() const { return first > 0.72 + 0.5 * (0.97 - 0.72); }
  double first = -1;
  double cancelFrom = 2;

 private:
  bool m_cancel = false;
};

// The Spectral stage keeps the SFE basis while only the diffusion time or the clustering options change, and
// computes it again for a new SCM or a basis option: either way the results equal those of a pipeline that computed
// everything for the new parameters.
TEST(Pipeline, ASpectralOptionChangeReusesTheBasisAndGivesWhatAFreshPipelineGives) {
  Pipeline pipeline;
  pipeline.setInputs(stickFigureInputs());
  pipeline.setParams(smallParams());
  ASSERT_EQ(pipeline.run().status, Status::Ok);
  const auto fresh = [](const Params& p) {
    Pipeline other;
    other.setInputs(stickFigureInputs());
    other.setParams(p);
    return other.run();
  };
  Params t = smallParams();
  t.spectral.diffusionTime = 5;
  t.spectral.countMethod = ClusterCount::Manual;
  t.spectral.clusterCount = 3;
  Params pairs = t;
  pairs.similarity.threshold = 0.1;  // other electors, another SCM
  Params eigenpairs = pairs;
  eigenpairs.spectral.eigenpairs = 8;  // a basis option
  const struct {
    Params params;
    int stages;
    bool reused;
  } changes[] = {{t, 2, true}, {pairs, 9, false}, {eigenpairs, 2, false}, {smallParams(), 9, false}};
  for (const auto& change : changes) {
    pipeline.setParams(change.params);
    SpectralProgress progress;
    const DetectionResult cached = pipeline.run(&progress);
    EXPECT_EQ(cached.recomputedStages, change.stages);
    EXPECT_EQ(progress.reusedTheBasis(), change.reused) << progress.first;
    const DetectionResult expected = fresh(change.params);
    EXPECT_EQ(cached.scm->matrix.nonZeros(), expected.scm->matrix.nonZeros());
    EXPECT_EQ(cached.spectral->eigenvalues, expected.spectral->eigenvalues);
    EXPECT_EQ(cached.spectral->embedding, expected.spectral->embedding);
    EXPECT_EQ(cached.spectral->labels, expected.spectral->labels);
    EXPECT_EQ(cached.stats.regions, expected.stats.regions);
  }

  // Cancelled after the basis: the next run re-uses it and finishes as a fresh pipeline does.
  pipeline.setParams(t);
  SpectralProgress cancelling;
  cancelling.cancelFrom = 0.72 + 0.5 * (0.97 - 0.72);
  EXPECT_EQ(pipeline.run(&cancelling).status, Status::Cancelled);
  SpectralProgress resumed;
  const DetectionResult done = pipeline.run(&resumed);
  ASSERT_EQ(done.status, Status::Ok);
  EXPECT_TRUE(resumed.reusedTheBasis()) << resumed.first;
  EXPECT_EQ(done.spectral->labels, fresh(t).spectral->labels);
}

// Cancels once a stage of the given name has reported progress.
class CancelAtStage : public ProgressSink {
 public:
  explicit CancelAtStage(std::string stage) : m_stage(std::move(stage)) {}
  void report(double /*fraction*/, std::string_view stage) override { m_reached = m_reached || stage == m_stage; }
  [[nodiscard]] bool cancelled() const override { return m_reached; }

 private:
  std::string m_stage;
  bool m_reached = false;
};

TEST(Pipeline, UndoingACancelledSampleCountChangeReusesTheCachedStages) {
  Pipeline pipeline;
  pipeline.setInputs(stickFigureInputs());
  pipeline.setParams(smallParams());
  const DetectionResult first = pipeline.run();

  // The new count's samples are drawn, then the run is cancelled in the SCM stage.
  Params p = smallParams();
  p.sampling.sampleCount = 300;
  pipeline.setParams(p);
  CancelAtStage sink("scm");
  ASSERT_EQ(pipeline.run(&sink).status, Status::Cancelled);

  // Back to the old count: the samples are drawn again and are the same, so the SCM and everything after it
  // come from the cache.
  pipeline.setParams(smallParams());
  const DetectionResult again = pipeline.run();
  EXPECT_EQ(again.recomputedStages, 2);  // the farthest point sampling and the sampling stage
  EXPECT_EQ(again.scm, first.scm);
  EXPECT_EQ(again.spectral, first.spectral);
  EXPECT_EQ(again.regions, first.regions);
}

// Beyond the paper (scale, scm.max_samples): the SCM and the spectral analysis of the first K samples are those of
// a K-sample run (farthest point samples come in pick order), and every later sample takes its nearest core
// sample's cluster and SFE row.
TEST(Pipeline, ACappedScmClustersTheFirstSamplesAsAloneAndExtendsToTheRest) {
  const auto inputs = stickFigureInputs();
  Params p = smallParams();
  p.scm.maxSamples = 0;
  const DetectionResult alone = detectSymmetry(*inputs, p);
  ASSERT_EQ(alone.status, Status::Ok);
  p.sampling.sampleCount = 1200;
  p.scm.maxSamples = 600;
  const DetectionResult capped = detectSymmetry(*inputs, p);
  ASSERT_EQ(capped.status, Status::Ok);
  EXPECT_EQ(capped.stats.samples, 1200u);
  EXPECT_EQ(capped.stats.scmSamples, 600u);
  EXPECT_EQ(alone.stats.scmSamples, 600u);
  const auto& samples = capped.sampling->samples;
  ASSERT_EQ(std::vector<int>(samples.begin(), samples.begin() + 600), alone.sampling->samples);
  EXPECT_EQ((capped.scm->matrix - alone.scm->matrix).norm(), 0.0);
  EXPECT_EQ(capped.spectral->eigenvalues, alone.spectral->eigenvalues);
  const auto& labels = capped.spectral->labels;
  ASSERT_EQ(labels.size(), 1200u);
  ASSERT_EQ(capped.spectral->embedding.rows(), 1200);
  EXPECT_EQ(std::vector<int>(labels.begin(), labels.begin() + 600), alone.spectral->labels);
  const std::vector<int> core = nearestCoreSamples(600, capped.sampling->positions, capped.sampling->sampleNode,
                                                   capped.skeleton->refined.skeleton);
  for (int s = 600; s < 1200; ++s) {
    ASSERT_LT(core[s], 600);
    EXPECT_EQ(labels[s], labels[core[s]]) << "sample " << s;
    EXPECT_EQ(capped.spectral->embedding.row(s), capped.spectral->embedding.row(core[s])) << "sample " << s;
  }
  EXPECT_EQ(capped.regions->regionOfSample.size(), 1200u);
  EXPECT_EQ(std::count(capped.regions->regionOfSample.begin(), capped.regions->regionOfSample.end(), -1),
            std::count(labels.begin(), labels.end(), -1));
}

TEST(Pipeline, TheScmArgmaxPointMapRefusesACappedScm) {
  Params p = smallParams();
  p.sampling.sampleCount = 1200;
  p.scm.maxSamples = 600;
  p.pointMap.method = PointMapMethod::ScmArgmax;
  try {
    (void)detectSymmetry(*stickFigureInputs(), p);
    FAIL() << "no error";
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string_view(error.what()).find("scm.max_samples"), std::string_view::npos) << error.what();
  }
  p.scm.maxSamples = 0;
  EXPECT_EQ(detectSymmetry(*stickFigureInputs(), p).status, Status::Ok);
}

TEST(Pipeline, AThresholdChangeThatPassesTheSamePairsStopsAtTheFilter) {
  Pipeline pipeline;
  pipeline.setInputs(stickFigureInputs());
  pipeline.setParams(smallParams());
  const DetectionResult first = pipeline.run();

  // A threshold just below the smallest SDF difference that passes keeps the same pairs: the similarity stage
  // is recomputed, the rest is reused.
  const NodeFeatures& features = pipeline.run().surface->features;
  double largestPassing = 0;
  for (const NodePair& pair : first.similarity->pairs)
    largestPassing = std::max(largestPassing, std::abs(features.sdf[pair.a] - features.sdf[pair.b]));
  Params p = smallParams();
  double smallestFailing = std::numeric_limits<double>::infinity();
  for (const NodePair& pair : allNodePairs(first.skeleton->refined.skeleton.nodeCount())) {
    const double d = std::abs(features.sdf[pair.a] - features.sdf[pair.b]);
    if (d > largestPassing) smallestFailing = std::min(smallestFailing, d);
  }
  ASSERT_LT(largestPassing, smallestFailing);
  p.similarity.threshold = 0.5 * (largestPassing + std::min(smallestFailing, 2 * largestPassing)) / features.sdfMax;
  ASSERT_NE(p.similarity.threshold, smallParams().similarity.threshold);
  pipeline.setParams(p);
  EXPECT_TRUE(pipeline.staleStages()[static_cast<int>(Stage::Spectral)]);  // an upper bound
  const DetectionResult second = pipeline.run();
  EXPECT_EQ(second.recomputedStages, 1);
  EXPECT_EQ(second.similarity->pairs, first.similarity->pairs);
  EXPECT_EQ(second.electors, first.electors);
  EXPECT_EQ(second.spectral, first.spectral);
  EXPECT_EQ(second.regions, first.regions);

  // The vote threshold moved within the gap between two vote counts: the vote is recomputed, nothing after it.
  p.vote.threshold = smallParams().vote.threshold * (1 + 1e-9);
  pipeline.setParams(p);
  const DetectionResult third = pipeline.run();
  EXPECT_EQ(third.recomputedStages, 1);
  EXPECT_EQ(third.scm, first.scm);
}

TEST(Pipeline, ARunUpToVotingGivesTheCountsAndTheFullRunReusesThem) {
  Pipeline pipeline;
  pipeline.setInputs(stickFigureInputs());
  pipeline.setParams(smallParams());
  const DetectionResult partial = pipeline.run(nullptr, Stage::Vote);
  ASSERT_EQ(partial.status, Status::Ok);
  EXPECT_FALSE(partial.complete);
  ASSERT_NE(partial.votes, nullptr);
  EXPECT_EQ(partial.scm, nullptr);
  EXPECT_EQ(partial.spectral, nullptr);
  EXPECT_GT(partial.stats.symmetricPairs, 0u);
  EXPECT_EQ(partial.stats.clusterCount, 0);

  const DetectionResult full = pipeline.run();
  ASSERT_TRUE(full.complete);
  EXPECT_EQ(full.votes, partial.votes);  // the same cached stage, not a recomputation
  EXPECT_EQ(full.stats.afterSupport, partial.stats.afterSupport);
  EXPECT_EQ(full.recomputedStages, 4);  // SCM, point map, spectral, regions
}

TEST(Pipeline, ARunUpToThePointMapGivesTheMapAndItsConfidenceOnly) {
  Pipeline pipeline;
  pipeline.setInputs(stickFigureInputs());
  pipeline.setParams(smallParams());
  const DetectionResult mapped = pipeline.run(nullptr, Stage::PointMap);
  ASSERT_EQ(mapped.status, Status::Ok);
  EXPECT_FALSE(mapped.complete);
  ASSERT_NE(mapped.pointMap, nullptr);
  ASSERT_NE(mapped.confidence, nullptr);
  EXPECT_EQ(mapped.spectral, nullptr);
  EXPECT_EQ(mapped.regions, nullptr);
  EXPECT_GT(mapped.stats.mappedSamples, 0u);
  EXPECT_EQ(mapped.stats.regions, 0u);

  const DetectionResult full = pipeline.run();
  ASSERT_TRUE(full.complete);
  EXPECT_EQ(full.pointMap, mapped.pointMap);  // cached, not recomputed
  EXPECT_EQ(full.confidence, mapped.confidence);
  EXPECT_EQ(full.recomputedStages, 2);  // spectral, regions
  Pipeline fresh;
  fresh.setInputs(stickFigureInputs());
  fresh.setParams(smallParams());
  EXPECT_EQ(fresh.run().confidence->score, mapped.confidence->score);
}

TEST(Pipeline, ChangingTheCloudKeepsTheSkeletonStage) {
  Pipeline pipeline;
  auto in = stickFigureInputs();
  pipeline.setInputs(in);
  pipeline.setParams(smallParams());
  const DetectionResult first = pipeline.run();
  pipeline.setCloud([&] {
    PointCloud c;
    c.points = testfix::tubeCloud(in->skeleton, 0.06, 1500, 4, 2);
    return c;
  }());
  const DetectionResult second = pipeline.run();
  EXPECT_EQ(second.skeleton, first.skeleton);
  EXPECT_NE(second.surface, first.surface);
}

TEST(Pipeline, ASkeletonChangeKeepsTheCloudItWasGiven) {
  Pipeline pipeline;
  std::shared_ptr<const PipelineInputs> in = stickFigureInputs();
  pipeline.setInputs(in);
  pipeline.setParams(smallParams());
  // The pipeline holds the parts apart: replacing the skeleton keeps the given object's cloud in use, not a copy
  // (a copy would leave this test the only owner).
  Skeleton moved = in->skeleton;
  for (Vec3& node : moved.nodes) node += Vec3(1e-3, 0, 0);
  pipeline.setSkeleton(moved);
  EXPECT_GT(in.use_count(), 1);
  const DetectionResult first = pipeline.run();
  const std::shared_ptr<const PipelineInputs> held = pipeline.inputs();
  EXPECT_EQ(held->cloud.points, in->cloud.points);
  EXPECT_EQ(held->skeleton.nodes, moved.nodes);
  auto fresh = std::make_shared<PipelineInputs>(*in);
  fresh->skeleton = moved;
  EXPECT_EQ(detectSymmetry(*fresh, smallParams()).stats.symmetricPairs, first.stats.symmetricPairs);
  pipeline.setSkeleton(in->skeleton);
  const DetectionResult second = pipeline.run();
  EXPECT_EQ(second.surface->cloudIndex, first.surface->cloudIndex);  // one kd-tree for the one cloud
}

class CancelAt : public ProgressSink {
 public:
  explicit CancelAt(std::string stage) : m_stage(std::move(stage)) {}
  void report(double, std::string_view stage) override {
    if (stage == m_stage) m_cancel = true;
  }
  [[nodiscard]] bool cancelled() const override { return m_cancel; }

 private:
  std::string m_stage;
  std::atomic<bool> m_cancel{false};
};

TEST(Pipeline, CancellationKeepsFinishedStagesAndTheNextRunCompletes) {
  Pipeline pipeline;
  pipeline.setInputs(stickFigureInputs());
  pipeline.setParams(smallParams());
  CancelAt sink("scm");
  const DetectionResult cancelled = pipeline.run(&sink);
  EXPECT_EQ(cancelled.status, Status::Cancelled);
  EXPECT_EQ(cancelled.spectral, nullptr);
  const auto stale = pipeline.staleStages();
  EXPECT_FALSE(stale[static_cast<int>(Stage::Vote)]);
  EXPECT_TRUE(stale[static_cast<int>(Stage::Scm)]);
  const DetectionResult done = pipeline.run();
  EXPECT_EQ(done.status, Status::Ok);
  EXPECT_EQ(done.recomputedStages, 4);  // scm, point map, spectral, regions
}

// Cancelling in any stage that reports progress leaves a pipeline whose next run completes with exactly the
// result of an uninterrupted one (issue 8: "cancel at every stage").
TEST(Pipeline, ACancelInAnyStageLeavesAPipelineThatFinishesTheSameResult) {
  Pipeline reference;
  reference.setInputs(stickFigureInputs());
  reference.setParams(smallParams());
  const DetectionResult expected = reference.run();
  ASSERT_EQ(expected.status, Status::Ok);
  for (const char* stage : {"sampling", "electors", "scm", "point map", "spectral"}) {
    SCOPED_TRACE(stage);
    Pipeline pipeline;
    pipeline.setInputs(stickFigureInputs());
    pipeline.setParams(smallParams());
    CancelAtStage sink(stage);
    const DetectionResult cancelled = pipeline.run(&sink);
    EXPECT_EQ(cancelled.status, Status::Cancelled);
    EXPECT_EQ(cancelled.regions, nullptr);
    const DetectionResult done = pipeline.run();
    ASSERT_EQ(done.status, Status::Ok);
    EXPECT_EQ(done.sampling->samples, expected.sampling->samples);
    EXPECT_EQ(done.stats.symmetricPairs, expected.stats.symmetricPairs);
    EXPECT_EQ(done.scm->matrix.nonZeros(), expected.scm->matrix.nonZeros());
    EXPECT_EQ(done.pointMap->partnerPoint, expected.pointMap->partnerPoint);
    EXPECT_EQ(done.spectral->labels, expected.spectral->labels);
  }
}

// An input too large for the memory is refused with a message naming it, before the arrays are allocated (the
// stick figure's 8,624 points and 600 samples about 19 MB of linear arrays, its ~230 refined nodes 1.3 MB of N²
// arrays, the 600 samples 14 MB more with the dense reference).
TEST(Pipeline, AMemoryLimitRefusesWhatWouldNotFit) {
  Pipeline pipeline;
  pipeline.setInputs(stickFigureInputs());
  pipeline.setParams(smallParams());
  pipeline.setMemoryLimit(256 * 1024);
  try {
    (void)pipeline.run();
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("stick.ply: 8624 points: ", 0), 0u) << message;
    EXPECT_NE(message.find("256 kB available"), std::string::npos) << message;
  }
  Params dense = smallParams();
  dense.scm.dense = true;
  dense.spectral.dense = true;
  pipeline.setParams(dense);
  pipeline.setMemoryLimit(24 * 1024 * 1024);
  try {
    (void)pipeline.run();
    FAIL() << "no error";
  } catch (const ParameterError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("sampling.count: 600 samples with the dense reference", 0), 0u)
        << error.what();
  }
  // The N² arrays named when they are the largest part.
  const MemoryEstimate skeletonHeavy = estimateDetectionMemory(5000, 2000, Params{}, 10000);
  try {
    checkDetectionMemory(skeletonHeavy, 64 * 1024 * 1024, 5000, true, 2000, "big.cg", 10000, "c.ply");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("big.cg: the skeleton has 5000 nodes", 0), 0u) << error.what();
  }
  // The samples named when they are (every point of a large cloud a sample).
  try {
    checkDetectionMemory(estimateDetectionMemory(200, 1000000, Params{}, 1000000), 512 * 1024 * 1024, 200, true,
                         1000000, "s.cg", 1000000, "c.ply");
    FAIL() << "no error";
  } catch (const ParameterError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("sampling.count: 1000000 samples: ", 0), 0u) << error.what();
  }
  // The eigenpairs named when the sparse eigensolver's subspace is the largest part (500 of 2,000 samples: 76 MB
  // peak in `symskel detect` on the elephant), and not counted for the dense reference, whose M² term covers it.
  Params manyEigenpairs;
  manyEigenpairs.spectral.eigenpairs = 500;
  const MemoryEstimate eigen = estimateDetectionMemory(200, 2000, manyEigenpairs, 10000);
  EXPECT_GT(eigen.spectralBytes, 40u * 1024 * 1024);
  EXPECT_GT(eigen.spectralBytes, estimateDetectionMemory(200, 2000, Params{}, 10000).spectralBytes * 20);
  try {
    checkDetectionMemory(eigen, 40 * 1024 * 1024, 200, true, 2000, "s.cg", 10000, "c.ply");
    FAIL() << "no error";
  } catch (const ParameterError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("spectral.eigenpairs: the detection needs about ", 0), 0u)
        << error.what();
  }
  manyEigenpairs.spectral.dense = true;
  EXPECT_EQ(estimateDetectionMemory(200, 2000, manyEigenpairs, 10000).spectralBytes, 0u);
  // The limit raised, the same pipeline runs.
  pipeline.setMemoryLimit(64 * 1024 * 1024);
  EXPECT_EQ(pipeline.run().status, Status::Ok);
}

// A skeleton 300 times denser than the figure's (1,800 nodes, as voxel thinning gives) is decimated to the
// spacing h and detects the same mirror symmetry as the coarse one.
TEST(Pipeline, AnOverDenseSkeletonIsDecimatedAndDetectsTheSameSymmetry) {
  auto in = stickFigureInputs();
  in->skeleton = testfix::densified(in->skeleton, 300);
  Pipeline pipeline;
  pipeline.setInputs(in);
  pipeline.setParams(smallParams());
  pipeline.setMemoryLimit(64 * 1024 * 1024);
  const DetectionResult r = pipeline.run();
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_GT(r.skeleton->refined.droppedNodes, 1500);
  EXPECT_EQ(r.stats.terminals, 5u);
  EXPECT_EQ(r.stats.junctions, 2u);
  EXPECT_GT(r.stats.symmetricPairs, 10u);
  EXPECT_GE(mirroredShare(r), 0.9);
}

TEST(Pipeline, BadInputsAreRejectedWithTheirNames) {
  auto in = stickFigureInputs();
  in->cloud.points.resize(5);
  EXPECT_THROW((void)detectSymmetry(*in, Params{}), InputError);

  in = stickFigureInputs();
  for (auto& p : in->cloud.points) p = Vec3(1, 1, 1);
  EXPECT_THROW((void)detectSymmetry(*in, Params{}), InputError);

  in = stickFigureInputs();
  in->skeleton.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  in->skeleton.edges = {{0, 1}, {1, 2}};
  try {
    (void)detectSymmetry(*in, Params{});
    FAIL() << "a path skeleton was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("stick.cg"), std::string::npos) << message;
    EXPECT_NE(message.find("§4.7"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace symskel::core
