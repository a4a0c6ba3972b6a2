// `symskel bench`: the inputs of each shape at a size, and the measurements (time per stage, peak memory, the dense
// reference's agreement, the extraction, the stage cache).
#include "bench_runs.h"
#include "command.h"
#include "command_support.h"

#include "symskel/core/error.h"
#include "symskel/core/evaluation.h"
#include "symskel/core/memory.h"
#include "symskel/io/skeleton_io.h"
#include "symskel/testing/synthetic_shapes.h"

#include <Eigen/Core>

#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <utility>

namespace symskel::cli::bench {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// --- memory -------------------------------------------------------------------------------------------------

/// A field of /proc/self/status in MiB ("VmRSS", "VmHWM"); negative where there is no such file (not Linux).
double statusMiB(std::string_view field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field, 0) == 0 && line.size() > field.size() && line[field.size()] == ':') {
      std::istringstream value(line.substr(field.size() + 1));
      double kib = 0;
      value >> kib;
      return kib / 1024.0;
    }
  }
  return -1;
}

/// Peak resident memory of one measured run. Linux resets the high-water mark VmHWM when "5" is written to
/// /proc/self/clear_refs, so each run gets its own peak and its growth over the resident size before it; where
/// that fails the peak is getrusage's ru_maxrss (the whole process so far) and the growth is unknown.
class MemoryProbe {
 public:
  MemoryProbe() {
    // Hand the memory freed by earlier runs back to the system first, so that it does not count as this run's.
    malloc_trim(0);
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";
    clear.flush();
    m_reset = clear.good();
    m_before = statusMiB("VmRSS");
  }
  [[nodiscard]] double peakMiB() const {
    const double hwm = m_reset ? statusMiB("VmHWM") : -1;
    if (hwm >= 0) return hwm;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
  }
  /// Peak minus the resident size at construction; negative when not measurable.
  [[nodiscard]] double growthMiB() const {
    const double hwm = m_reset ? statusMiB("VmHWM") : -1;
    return hwm >= 0 && m_before >= 0 ? std::max(0.0, hwm - m_before) : -1;
  }

 private:
  bool m_reset = false;
  double m_before = -1;
};

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

/// Adjusted Rand index of two labelings over the samples both label (≥ 0): 1 = the same partition.
double adjustedRand(const std::vector<int>& a, std::vector<int> b) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i] < 0) b[i] = -1;  // core::adjustedRandIndex skips the items b leaves unlabelled
  }
  b.resize(a.size(), -1);
  return core::adjustedRandIndex(a, b);
}

/// Max over sample pairs of the difference of their SFE distances, relative to the largest: 0 for isometric
/// embeddings (the eigenvectors' signs and the bases of repeated eigenvalues are arbitrary).
double distanceError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return 1;
  double largest = 0;
  double error = 0;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = i + 1; j < a.rows(); ++j) {
      const double da = (a.row(i) - a.row(j)).norm();
      largest = std::max(largest, da);
      error = std::max(error, std::abs(da - (b.row(i) - b.row(j)).norm()));
    }
  return largest > 0 ? error / largest : error;
}

bool sameSymmetricPairs(const core::DetectionResult& x, const core::DetectionResult& y) {
  if (!x.votes || !y.votes) return false;
  const auto& a = x.votes->symmetricPairs;
  const auto& b = y.votes->symmetricPairs;
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!(a[k].pair == b[k].pair)) return false;
  return x.votes->axisNodes == y.votes->axisNodes;
}

}  // namespace

DetectRun measureDetection(const BenchInput& input, const core::Params& params, int requestedSamples, int repeat) {
  DetectRun run;
  run.shape = input.shape;
  run.skeletonSource = input.skeletonSource;
  run.requestedSamples = requestedSamples;
  run.points = input.inputs.cloud.size();
  std::map<std::string, std::vector<double>> times;
  for (int r = 0; r < repeat; ++r) {
    const MemoryProbe memory;
    const Clock::time_point start = Clock::now();
    core::DetectionResult result = core::detectSymmetry(input.inputs, params);
    times["wall"].push_back(millisecondsSince(start));
    run.peakMiB = std::max(run.peakMiB, memory.peakMiB());
    run.growthMiB = std::max(run.growthMiB, memory.growthMiB());
    const core::StageTimings& t = result.timings;
    times["preprocess"].push_back(t.preprocess);
    times["electors"].push_back(t.electors);
    times["vote"].push_back(t.vote);
    times["scm"].push_back(t.scm);
    times["pointMap"].push_back(t.pointMap);
    times["spectral"].push_back(t.spectral);
    times["regions"].push_back(t.regions);
    times["total"].push_back(t.total);
    run.last = std::move(result);
  }
  run.timings.preprocess = median(times["preprocess"]);
  run.timings.electors = median(times["electors"]);
  run.timings.vote = median(times["vote"]);
  run.timings.scm = median(times["scm"]);
  run.timings.pointMap = median(times["pointMap"]);
  run.timings.spectral = median(times["spectral"]);
  run.timings.regions = median(times["regions"]);
  run.timings.total = median(times["total"]);
  run.wallMs = median(times["wall"]);
  return run;
}

DenseComparison compareDense(const BenchInput& input, const core::Params& params, int samples, int repeat,
                             const DenseComparison* smaller, double limitSeconds) {
  DenseComparison out;
  out.shape = input.shape;
  core::Params sparseParams = params;
  sparseParams.sampling.sampleCount = samples;
  out.sparse = measureDetection(input, sparseParams, samples, repeat);
  out.samples = static_cast<int>(out.sparse.last.stats.samples);
  out.sparseClusters = out.sparse.last.stats.clusterCount;
  out.sparseRegions = out.sparse.last.stats.regions;

  const core::StageTimings& t = out.sparse.timings;
  // Beyond core::kMaxDenseSamples the pipeline refuses the dense reference: its time is only predicted.
  const bool refused = static_cast<std::size_t>(out.samples) > core::kMaxDenseSamples;
  if (refused && smaller == nullptr) {
    throw UsageError("the dense reference covers at most " + std::to_string(core::kMaxDenseSamples) +
                     " samples; its time at " + std::to_string(out.samples) +
                     " is predicted from a smaller count given first (e.g. 2000," + std::to_string(out.samples) + ")");
  }
  if (smaller != nullptr && (!smaller->estimated || refused)) {
    // Predict the dense run from a measured smaller one: the dense SCM visits M² point pairs, the dense
    // eigensolver costs O(M³); the other stages are those of the sparse run at this size.
    const double ratio = static_cast<double>(out.samples) / static_cast<double>(smaller->samples);
    core::StageTimings predicted = t;
    predicted.scm = smaller->dense.scm * ratio * ratio;
    predicted.spectral = smaller->dense.spectral * ratio * ratio * ratio;
    predicted.total = t.total - t.scm - t.spectral + predicted.scm + predicted.spectral;
    if (refused || predicted.total > 1000 * limitSeconds) {
      out.dense = predicted;
      out.estimated = true;
      return out;
    }
  }
  core::Params denseParams = sparseParams;
  denseParams.scm.dense = true;
  denseParams.spectral.dense = true;
  const DetectRun dense = measureDetection(input, denseParams, samples, 1);
  out.dense = dense.timings;
  out.densePeakMiB = dense.peakMiB;
  out.denseClusters = dense.last.stats.clusterCount;
  out.denseRegions = dense.last.stats.regions;
  out.samePairs = sameSymmetricPairs(out.sparse.last, dense.last);
  const core::DetectionResult& s = out.sparse.last;
  const core::DetectionResult& d = dense.last;
  if (s.pointMap && d.pointMap && !s.pointMap->partnerPoint.empty()) {
    const auto& ps = s.pointMap->partnerPoint;
    const auto& pd = d.pointMap->partnerPoint;
    std::size_t same = 0;
    for (std::size_t i = 0; i < ps.size() && i < pd.size(); ++i) same += ps[i] == pd[i] ? 1 : 0;
    out.pointMapAgreement = static_cast<double>(same) / static_cast<double>(ps.size());
  }
  if (s.spectral && d.spectral) {
    out.clusterAgreement = adjustedRand(s.spectral->labels, d.spectral->labels);
    out.embeddingError = distanceError(s.spectral->embedding, d.spectral->embedding);
  }
  return out;
}

ExtractRun measureExtraction(int points, const BenchConfig& config) {
  testing::SyntheticOptions options;
  options.points = points;
  options.seed = config.seed;
  const testing::SyntheticShape shape = testing::makeQuadruped(options);
  ExtractRun run;
  run.points = static_cast<int>(shape.cloud.size());
  std::vector<double> seconds;
  for (int r = 0; r < config.repeat; ++r) {
    const MemoryProbe memory;
    const Clock::time_point start = Clock::now();
    const core::SkeletonExtraction extraction = core::extractSkeleton(shape.cloud.points, config.params.extraction);
    seconds.push_back(millisecondsSince(start) / 1000.0);
    run.peakMiB = std::max(run.peakMiB, memory.peakMiB());
    run.growthMiB = std::max(run.growthMiB, memory.growthMiB());
    run.nodes = extraction.skeleton.nodeCount();
    run.iterations = extraction.iterations;
  }
  run.seconds = median(seconds);
  return run;
}

/// Live tuning: a pipeline brought up to date once, then one parameter changed back and forth; each run's
/// time from the change to the updated results and the number of stages it recomputed.
std::vector<CacheRun> measureCache(const BenchConfig& config) {
  for (const fs::path& path : {config.cacheCloud, config.cacheSkeleton})
    if (!fs::exists(path))
      throw InputError(path.string() +
                       ": not found (the stage-cache sample is set by --cache-cloud and "
                       "--cache-skeleton)");
  core::Pipeline pipeline;
  pipeline.setCloud(io::readPointCloud(config.cacheCloud), config.cacheCloud.string());
  pipeline.setSkeleton(io::readSkeleton(config.cacheSkeleton), config.cacheSkeleton.string());
  pipeline.setParams(config.params);
  std::vector<CacheRun> runs;
  {
    const Clock::time_point start = Clock::now();
    const core::DetectionResult result = pipeline.run();
    runs.push_back({"first run (nothing cached)", millisecondsSince(start), result.recomputedStages});
  }
  {
    std::vector<double> times;
    int recomputed = 0;
    for (int r = 0; r < std::max(config.cacheRuns, config.repeat); ++r) {
      const Clock::time_point start = Clock::now();
      recomputed = pipeline.run().recomputedStages;
      times.push_back(millisecondsSince(start));
    }
    runs.push_back({"no change", median(times), recomputed});
  }
  for (const std::string name :
       {"similarity.threshold", "profile.threshold", "vote.threshold", "scm.sigma", "spectral.t"}) {
    const core::ParamInfo info = core::findParameter(name);
    const double original = std::get<double>(info.get(config.params));
    std::vector<double> times;
    int recomputed = 0;
    for (int r = 0; r < std::max(config.cacheRuns, config.repeat); ++r) {
      core::Params changed = pipeline.params();
      core::setParameter(changed, info, core::ParamValue{r % 2 == 0 ? original * 1.1 : original});
      const Clock::time_point start = Clock::now();
      pipeline.setParams(changed);
      recomputed = pipeline.run().recomputedStages;
      times.push_back(millisecondsSince(start));
    }
    pipeline.setParams(config.params);
    (void)pipeline.run();
    std::ostringstream label;
    label << name << " " << original << " <-> " << original * 1.1;
    runs.push_back({label.str(), median(times), recomputed});
  }
  return runs;
}

BenchInput ShapeSource::make(const std::string& shape, int samples) {
  const int wanted = static_cast<int>(std::ceil(m_config.pointsPerSample * samples));
  BenchInput input;
  input.shape = shape;
  input.inputs.cloudName = shape;
  input.inputs.skeletonName = shape + " skeleton";
  if (shape == "humanoid" || shape == "quadruped") {
    testing::SyntheticOptions options;
    options.points = std::max(options.points, wanted);
    options.seed = m_config.seed;
    testing::SyntheticShape synthetic =
        shape == "humanoid" ? testing::makeHumanoid(options) : testing::makeQuadruped(options);
    input.inputs.cloud = std::move(synthetic.cloud);
    input.inputs.skeleton = std::move(synthetic.skeleton);
    input.inputs.surfaceMap = std::move(synthetic.surfaceMap);
    input.skeletonSource = "generator";
    return input;
  }
  const fs::path mesh =
      shape == "elephant" ? m_config.samplesDir / "elephant.obj" : m_config.data / "tosca_sym" / (shape + ".off");
  input.inputs.cloudName = mesh.string();
  const io::TriangleMesh& native = nativeMesh(mesh);
  const bool resample = wanted > static_cast<int>(native.vertices.size()) && !native.triangles.empty();
  if (resample) {
    io::CloudReadOptions read;
    read.meshMode = io::MeshMode::Sample;
    read.meshSamples = wanted;
    read.seed = m_config.seed;
    input.inputs.cloud = io::readPointCloud(mesh, read);
  } else {
    input.inputs.cloud = native.vertices;
  }
  if (shape == "elephant") {
    const fs::path tgf = m_config.samplesDir / "elephant.tgf";
    input.inputs.skeleton = io::readSkeleton(tgf);
    input.inputs.skeletonName = tgf.string();
    input.skeletonSource = "TGF";
  } else {
    const core::SkeletonExtraction& extraction = extracted(mesh, native);
    input.inputs.skeleton = extraction.skeleton;
    // The extraction's map is per vertex; a resampled cloud is mapped to the nearest refined node instead.
    if (!resample) input.inputs.surfaceMap = extraction.pointToNode;
    input.skeletonSource = "extracted";
  }
  return input;
}

const io::TriangleMesh& ShapeSource::nativeMesh(const fs::path& path) {
  auto it = m_meshes.find(path.string());
  if (it == m_meshes.end()) {
    if (!fs::exists(path)) throw InputError(path.string() + ": not found (the shared data folder is set by --data)");
    it = m_meshes.emplace(path.string(), io::readTriangleMesh(path)).first;
  }
  return it->second;
}

const core::SkeletonExtraction& ShapeSource::extracted(const fs::path& path, const io::TriangleMesh& mesh) {
  auto it = m_skeletons.find(path.string());
  if (it == m_skeletons.end()) {
    core::SkeletonExtraction extraction =
        std::move(extractWithProgress(mesh.vertices, path.string(), m_config.params, true).extraction);
    it = m_skeletons.emplace(path.string(), std::move(extraction)).first;
  }
  return it->second;
}

}  // namespace symskel::cli::bench
