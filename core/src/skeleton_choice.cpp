#include "symskel/core/skeleton_choice.h"

#include "symskel/core/error.h"
#include "symskel/core/memory.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/core/skeleton_levelset.h"
#include "symskel/core/skeleton_mcf.h"

#include <algorithm>
#include <string>
#include <string_view>

namespace symskel::core {

namespace {

constexpr std::string_view kStage = "skeleton choice";

// Scales the progress of one part of the choice into its slot; `stage`, when given, replaces the part's stage
// names (the candidates' detections report as one stage).
class PartSink : public ProgressSink {
 public:
  PartSink(ProgressSink* outer, double begin, double end, std::string_view stage = {})
      : m_outer(outer), m_begin(begin), m_end(end), m_stage(stage) {}
  void report(double fraction, std::string_view stage) override {
    if (m_outer != nullptr) m_outer->report(m_begin + fraction * (m_end - m_begin), m_stage.empty() ? stage : m_stage);
  }
  [[nodiscard]] bool cancelled() const override { return isCancelled(m_outer); }

 private:
  ProgressSink* m_outer;
  double m_begin;
  double m_end;
  std::string_view m_stage;
};

// Each cloud point's partner under a detection's point map (-1: the point is no sample or has no partner).
std::vector<int> partnerOfPoint(std::size_t points, const DetectionResult& detection) {
  std::vector<int> partner(points, -1);
  const auto& samples = detection.sampling->samples;
  const auto& partners = detection.pointMap->partnerPoint;
  for (std::size_t s = 0; s < samples.size(); ++s) partner[samples[s]] = partners[s];
  return partner;
}

SkeletonCandidate candidateOf(const Skeleton& skeleton, std::uint64_t seed) {
  const SkeletonTopology topology = analyseTopology(skeleton);
  SkeletonCandidate candidate;
  candidate.seed = seed;
  candidate.nodes = skeleton.nodeCount();
  candidate.terminals = static_cast<int>(topology.terminals.size());
  candidate.junctions = static_cast<int>(topology.junctions.size());
  candidate.agreement = 1.0;
  return candidate;
}

}  // namespace

Eigen::MatrixXd pointMapAgreement(const std::vector<Vec3>& points,
                                  const std::vector<const DetectionResult*>& detections, double radius) {
  const auto count = static_cast<Eigen::Index>(detections.size());
  Eigen::MatrixXd agreement = Eigen::MatrixXd::Identity(count, count);
  std::vector<std::vector<int>> partners;
  for (const DetectionResult* detection : detections) partners.push_back(partnerOfPoint(points.size(), *detection));
  const double radiusSquared = radius * radius;
  for (Eigen::Index a = 0; a < count; ++a) {
    const auto& samples = detections[a]->sampling->samples;
    for (Eigen::Index b = 0; b < count; ++b) {
      if (a == b) continue;
      std::size_t mapped = 0;
      std::size_t agreeing = 0;
      for (const int sample : samples) {
        const int mine = partners[a][sample];
        if (mine < 0) continue;
        ++mapped;
        const int theirs = partners[b][sample];
        if (theirs >= 0 && (points[mine] - points[theirs]).squaredNorm() <= radiusSquared) ++agreeing;
      }
      agreement(a, b) = mapped == 0 ? 0.0 : static_cast<double>(agreeing) / static_cast<double>(mapped);
    }
  }
  return agreement;
}

SkeletonChoice chooseSkeleton(const PointCloud& cloud, const Params& params, ProgressSink* sink,
                              std::uint64_t memoryLimit, const std::vector<std::array<int, 3>>* triangles) {
  const SkeletonExtractionOptions& options = params.extraction;
  if (options.agreementRadius <= 0) throw ParameterError("skeleton.agreement_radius: expected a positive value");
  // The extraction's memory, before any of it: it is not the detection's, which the pipeline checks later.
  const std::size_t contracted = options.maxPoints > 0
                                     ? std::min<std::size_t>(cloud.size(), static_cast<std::size_t>(options.maxPoints))
                                     : cloud.size();
  const std::uint64_t need = estimateExtractionMemory(cloud.size(), contracted);
  if (memoryLimit != 0 && need > memoryLimit) {
    throw InputError("skeleton extraction: contracting " + std::to_string(contracted) + " of its " +
                     std::to_string(cloud.size()) + " points needs about " + formatBytes(need) + " of memory, " +
                     availableText(memoryLimit) + "; give a skeleton (--skeleton) or a lower skeleton.max_points");
  }
  const bool choosing = options.candidates + (options.levelSet ? 1 : 0) > 1;
  PartSink extractionSink(sink, 0.0, choosing ? 0.4 : 1.0);
  if (!choosing) {
    SkeletonChoice single;
    single.extraction = extractSkeleton(cloud.points, options, &extractionSink);
    single.status = single.extraction.status;
    single.candidates.push_back(candidateOf(single.extraction.skeleton, options.seed));
    return single;
  }
  // Above skeleton.max_points the candidates are extracted from, and detected on, the subset extractSkeleton would
  // use (its first candidate is extractSkeleton's result): nine detections of the whole of a 10M-point cloud would
  // cost minutes and each candidate's full point map gigabytes. Only the kept one is extended to every point.
  const std::vector<int> subset = extractionSubset(cloud.points, options);
  PointCloud chosenPoints;
  for (const int i : subset) chosenPoints.points.push_back(cloud.points[i]);
  const PointCloud& working = subset.empty() ? cloud : chosenPoints;
  SkeletonExtractionOptions all = options;
  all.maxPoints = 0;
  std::vector<SkeletonExtraction> extractions =
      extractSkeletons(working.points, all, options.candidates, &extractionSink);
  // A mesh's faces serve only when the candidates are detected on every vertex.
  const bool mesh = triangles != nullptr && !triangles->empty() && subset.empty();
  std::vector<std::string> methods(extractions.size(), "contraction");
  // The other extractors' refusals (a cloud too small for the level sets' options, a mesh that is not closed) cost
  // their candidate, not the choice: a note says why.
  std::vector<std::string> refusals;
  if (options.levelSet && extractions.front().status != Status::Cancelled) {
    try {
      extractions.push_back(extractLevelSetSkeleton(working.points, options.levelSetOptions, &extractionSink,
                                                    mesh ? triangles : nullptr));
      methods.emplace_back("level sets");
      if (extractions.back().status == Status::Cancelled) extractions.front().status = Status::Cancelled;
    } catch (const Error& error) {
      refusals.push_back(std::string(error.what()) + "; no level-set candidate");
    }
  }
  if (options.meanCurvature && mesh && extractions.front().status != Status::Cancelled && !isCancelled(sink)) {
    try {
      extractions.push_back(extractMeanCurvatureSkeleton(working.points, *triangles));
      methods.emplace_back("mean curvature flow");
    } catch (const Error& error) {
      refusals.push_back(std::string(error.what()) + "; no mean-curvature candidate");
    }
  }
  SkeletonChoice choice;
  choice.rule = options.choice;
  const auto cancelled = [&choice] {
    choice.status = Status::Cancelled;
    choice.extraction = SkeletonExtraction{};
    choice.extraction.status = Status::Cancelled;
    return choice;
  };
  if (extractions.front().status == Status::Cancelled) return cancelled();
  for (std::size_t k = 0; k < extractions.size(); ++k) {
    const bool contraction = methods[k] == "contraction";
    choice.candidates.push_back(candidateOf(extractions[k].skeleton, contraction ? options.seed + k : 0));
    choice.candidates.back().method = methods[k];
  }

  // Detect with each candidate on one pipeline: the cloud and so the farthest point samples stay the same. Only
  // what the agreement reads is kept of each detection (the samples, shared, and the point map).
  // The choice reads each candidate's confidence only: it detects with at most kChoiceSamples samples, so that a
  // large sampling.count costs one full detection (the caller's, with the kept skeleton), not one per candidate
  // (20 candidates of all 6,034 elephant points as samples: 20.6 s).
  Params choiceParams = params;
  choiceParams.sampling.sampleCount = std::min(choiceParams.sampling.sampleCount, kChoiceSamples);
  Pipeline pipeline;
  pipeline.setCloud(working);
  pipeline.setParams(choiceParams);
  pipeline.setMemoryLimit(memoryLimit);
  std::vector<DetectionResult> maps;
  std::vector<std::size_t> mapped;  // the candidate of each entry of `maps`
  std::vector<double> ranks;        // and its map's unclipped estimated rate (MapConfidence::linearScore)
  for (std::size_t k = 0; k < extractions.size(); ++k) {
    const double share = 0.6 / static_cast<double>(extractions.size());
    PartSink detectionSink(sink, 0.4 + share * static_cast<double>(k), 0.4 + share * static_cast<double>(k + 1),
                           kStage);
    pipeline.setSkeleton(extractions[k].skeleton);
    pipeline.setSurfaceMap(extractions[k].pointToNode);
    DetectionResult detection;
    try {
      // The choice reads the map's confidence only: the spectral analysis and the regions, most of a detection's
      // time, are left to the kept skeleton's detection.
      detection = pipeline.run(&detectionSink, Stage::PointMap);
    } catch (const Error& error) {
      // A skeleton the detection refuses (no junction for the Branch filter, too few nodes, a parameter it
      // cannot run with) is no candidate; the others still are.
      choice.candidates[k].error = error.what();
      choice.candidates[k].agreement = -1;
      choice.candidates[k].confidence = -1;
      continue;
    }
    if (detection.status == Status::Cancelled) return cancelled();
    choice.candidates[k].symmetricPairs = detection.stats.symmetricPairs;
    choice.candidates[k].confidence = detection.confidence ? detection.confidence->score : 0.0;
    ranks.push_back(detection.confidence ? detection.confidence->linearScore : -1e300);
    DetectionResult map;
    map.sampling = detection.sampling;
    map.pointMap = detection.pointMap;
    maps.push_back(std::move(map));
    mapped.push_back(k);
  }

  // The extraction does not depend on the detection: if no candidate could be detected, the first is kept (and a
  // detection with it reports why).
  std::size_t best = 0;
  if (!maps.empty()) {
    std::vector<const DetectionResult*> detected;
    for (const DetectionResult& map : maps) detected.push_back(&map);
    const double radius = options.agreementRadius * principalDiagonal(working.points);
    const Eigen::MatrixXd agreement = pointMapAgreement(working.points, detected, radius);
    const auto count = static_cast<Eigen::Index>(detected.size());
    double bestAgreement = -1;
    for (Eigen::Index a = 0; a < count; ++a) {
      // A lone detected candidate agrees with nobody: 0, so that the caller's warning about disagreeing
      // candidates applies.
      const double mean = count == 1 ? 0.0 : (agreement.row(a).sum() - 1.0) / static_cast<double>(count - 1);
      choice.candidates[mapped[a]].agreement = mean;
      if (mean > bestAgreement) bestAgreement = mean, best = mapped[a];
    }
    if (options.choice == SkeletonChoiceRule::Confidence) {
      // The unclipped line ranks maps whose estimates both clip to 0 (or to 1); ties go to the earlier candidate.
      std::size_t top = 0;
      for (std::size_t m = 1; m < mapped.size(); ++m) {
        if (ranks[m] > ranks[top]) top = m;
      }
      best = mapped[top];
    }
  }
  choice.chosen = static_cast<int>(best);
  if (maps.empty()) {
    extractions[best].notes.push_back("no candidate skeleton could be detected with (" +
                                      choice.candidates.front().error + "); kept the first");
  }
  for (const std::string& refusal : refusals) extractions[best].notes.push_back(refusal);
  choice.extraction = subset.empty() ? std::move(extractions[best])
                                     : extendToAllPoints(std::move(extractions[best]), cloud.points, subset);
  report(sink, 1.0, kStage);
  return choice;
}

}  // namespace symskel::core
