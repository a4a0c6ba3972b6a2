// `symskel bench`: how the detection's cost grows with the number of samples (per-stage times, peak memory, the
// SCM's non-zeros), the sparse path against the dense reference the paper used (time ratio and agreement), skeleton
// extraction at scale, and the stage cache (time from a threshold change to updated results). Tables go to stdout
// and optionally to CSV and Markdown files; one line per run goes to stderr.
#include "command.h"
#include "command_support.h"
#include "console.h"
#include "report_text.h"

#include "symskel/core/error.h"
#include "symskel/core/evaluation.h"
#include "symskel/core/memory.h"
#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/output.h"
#include "symskel/io/skeleton_io.h"
#include "symskel/testing/synthetic_shapes.h"

#include <Eigen/Core>

#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace symskel::cli {
namespace {

namespace fs = std::filesystem;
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

// --- configuration ------------------------------------------------------------------------------------------

enum class Part { Detect, Dense, Extract, Cache };

struct BenchConfig {
  std::vector<std::string> shapes = {"humanoid", "quadruped", "elephant"};
  std::vector<int> samples = {2000, 10000, 50000, 100000};
  std::vector<int> denseSamples = {2000, 10000};
  std::vector<int> extractPoints = {10000, 50000, 100000};
  std::set<Part> parts = {Part::Detect, Part::Dense, Part::Extract, Part::Cache};
  double pointsPerSample = 2;  ///< a cloud has max(its own points, this × samples) points
  double denseLimitSeconds = 300;
  double memoryLimitMiB = 8192;   ///< a detection predicted to grow the memory by more than this is skipped
  double timeLimitSeconds = 900;  ///< a detection predicted to take longer than this is skipped
  int repeat = 1;
  int cacheRuns = 3;  ///< runs per parameter change of --run cache (the median is reported)
  std::uint64_t seed = 1;
  fs::path data = "../shared/data";        ///< the TOSCA shapes: DATA/tosca_sym/NAME.off
  fs::path samplesDir = bundledSamples();  ///< the bundled elephant (elephant.obj + elephant.tgf)
  fs::path cacheCloud = samplesDir / "elephant.obj";
  fs::path cacheSkeleton = samplesDir / "elephant.tgf";
  core::Params params;
  bool quiet = false;
};

std::vector<int> parseCounts(const std::string& text, const std::string& option, int minimum) {
  std::vector<int> counts;
  for (const std::string& item : splitList(text)) {
    std::size_t used = 0;
    long long value = -1;
    try {
      value = std::stoll(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    // "10K" and "1M" read as thousands and millions.
    if (used + 1 == item.size() && (item.back() == 'K' || item.back() == 'k')) value *= 1000, ++used;
    if (used + 1 == item.size() && item.back() == 'M') value *= 1000000, ++used;
    if (used != item.size() || value < minimum || value > 100000000)
      throw UsageError("--" + option + ": '" + item + "' is not a count from " + std::to_string(minimum) +
                       " to 100M (e.g. 2000 or 10K)");
    counts.push_back(static_cast<int>(value));
  }
  if (counts.empty()) throw UsageError("--" + option + " needs at least one count");
  return counts;
}

double parsePositive(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value > 0) || !std::isfinite(value))
    throw UsageError("--" + option + ": '" + text + "' is not a positive number");
  return value;
}

std::vector<std::string> parseShapes(const std::string& text) {
  std::vector<std::string> shapes;
  const auto add = [&](const std::string& name) {
    if (std::find(shapes.begin(), shapes.end(), name) == shapes.end()) shapes.push_back(name);
  };
  for (const std::string& item : splitList(text)) {
    if (item == "synthetic" || item == "all") add("humanoid"), add("quadruped");
    if (item == "elephant" || item == "all") add("elephant");
    if (item == "tosca" || item == "all")
      for (const std::string& name : toscaShapes()) add(name);
    if (item == "humanoid" || item == "quadruped") add(item);
    const bool known = item == "synthetic" || item == "all" || item == "elephant" || item == "tosca" ||
                       item == "humanoid" || item == "quadruped";
    if (!known) {
      if (std::find(toscaShapes().begin(), toscaShapes().end(), item) == toscaShapes().end())
        throw UsageError("--shapes: unknown shape '" + item +
                         "'; expected humanoid, quadruped, elephant, cat0, horse0, david0, michael0, synthetic, "
                         "tosca or all");
      add(item);
    }
  }
  if (shapes.empty()) throw UsageError("--shapes needs at least one shape");
  return shapes;
}

std::set<Part> parseParts(const std::string& text) {
  std::set<Part> parts;
  for (const std::string& item : splitList(text)) {
    if (item == "detect")
      parts.insert(Part::Detect);
    else if (item == "dense")
      parts.insert(Part::Dense);
    else if (item == "extract")
      parts.insert(Part::Extract);
    else if (item == "cache")
      parts.insert(Part::Cache);
    else if (item == "all")
      parts = {Part::Detect, Part::Dense, Part::Extract, Part::Cache};
    else
      throw UsageError("--run: unknown benchmark '" + item + "'; expected detect, dense, extract, cache or all");
  }
  if (parts.empty()) throw UsageError("--run needs at least one benchmark");
  return parts;
}

// --- shapes -------------------------------------------------------------------------------------------------

/// A detection input at one size: the cloud, its skeleton, and a point → node map when the source has one.
struct BenchInput {
  std::string shape;
  core::PipelineInputs inputs;
  std::string skeletonSource;  ///< "generator", "TGF", "extracted"
};

/// Builds the inputs of every shape at a requested cloud size, caching what does not depend on the size
/// (a TOSCA shape's extracted skeleton).
class ShapeSource {
 public:
  explicit ShapeSource(const BenchConfig& config) : m_config(config) {}

  BenchInput make(const std::string& shape, int samples) {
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

 private:
  const io::TriangleMesh& nativeMesh(const fs::path& path) {
    auto it = m_meshes.find(path.string());
    if (it == m_meshes.end()) {
      if (!fs::exists(path)) throw InputError(path.string() + ": not found (the shared data folder is set by --data)");
      it = m_meshes.emplace(path.string(), io::readTriangleMesh(path)).first;
    }
    return it->second;
  }

  const core::SkeletonExtraction& extracted(const fs::path& path, const io::TriangleMesh& mesh) {
    auto it = m_skeletons.find(path.string());
    if (it == m_skeletons.end()) {
      core::SkeletonExtraction extraction =
          std::move(extractWithProgress(mesh.vertices, path.string(), m_config.params, true).extraction);
      it = m_skeletons.emplace(path.string(), std::move(extraction)).first;
    }
    return it->second;
  }

  const BenchConfig& m_config;
  std::map<std::string, io::TriangleMesh> m_meshes;
  std::map<std::string, core::SkeletonExtraction> m_skeletons;
};

// --- measurements -------------------------------------------------------------------------------------------

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

/// One detection measured (medians over the repeats; memory: the largest peak).
struct DetectRun {
  std::string shape;
  std::string skeletonSource;
  int requestedSamples = 0;
  std::size_t points = 0;
  core::StageTimings timings;
  double wallMs = 0;
  double peakMiB = 0;
  double growthMiB = -1;
  core::DetectionResult last;    ///< the result of the last repeat
  double predictedMiB = -1;      ///< skipped runs: the predicted memory growth
  double predictedSeconds = -1;  ///< skipped runs: the predicted time
};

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

/// Adjusted Rand index of two labelings over the samples both label (≥ 0): 1 = the same partition.
double adjustedRand(const std::vector<int>& a, std::vector<int> b) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i] < 0) b[i] = -1;  // core::adjustedRandIndex skips the items b leaves unlabelled
  }
  b.resize(a.size(), -1);
  return core::adjustedRandIndex(a, b);
}

/// The sparse path against the dense reference on the same input.
struct DenseComparison {
  std::string shape;
  int samples = 0;
  DetectRun sparse;
  core::StageTimings dense;
  double densePeakMiB = -1;
  bool estimated = false;  ///< dense times extrapolated (O(M²) SCM, O(M³) spectral), not run
  bool samePairs = false;
  double pointMapAgreement = -1;  ///< share of samples with the same counterpart point
  double embeddingError = -1;     ///< max |SFD_sparse − SFD_dense| over sample pairs / max SFD_sparse
  double clusterAgreement = -1;   ///< adjusted Rand index of the cluster labels
  int sparseClusters = 0;
  int denseClusters = 0;
  std::size_t sparseRegions = 0;
  std::size_t denseRegions = 0;
};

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

struct ExtractRun {
  int points = 0;
  int nodes = 0;
  int iterations = 0;
  double seconds = 0;
  double peakMiB = 0;
  double growthMiB = -1;
};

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

struct CacheRun {
  std::string change;
  double ms = 0;
  int recomputed = 0;
};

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

// --- tables -------------------------------------------------------------------------------------------------

/// A table of strings printed aligned on stdout, as CSV and as Markdown.
struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  ///< printed under the table
};

/// A figure of a table, "-" for one not measured (negative).
std::string figure(double value, int digits) { return value < 0 ? "-" : fixed(value, digits); }

std::string scientific(double value) {
  if (value < 0) return "-";
  std::ostringstream out;
  out << std::scientific << std::setprecision(1) << value;
  return out.str();
}

std::string ms(double value) { return figure(value, value < 10 ? 2 : value < 1000 ? 1 : 0); }

void printTable(std::ostream& out, const Table& table) {
  std::vector<std::size_t> width(table.header.size(), 0);
  const auto measure = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) width[c] = std::max(width[c], row[c].size());
  };
  measure(table.header);
  for (const auto& row : table.rows) measure(row);
  out << table.title << '\n';
  const auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c > 0) out << "  ";
      // Text columns (the first two) left-aligned, figures right-aligned.
      if (c < 2)
        out << std::left << std::setw(static_cast<int>(width[c])) << row[c];
      else
        out << std::right << std::setw(static_cast<int>(width[c])) << row[c];
    }
    out << std::left << '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
  for (const std::string& note : table.notes) out << "  " << note << '\n';
  out << '\n';
}

void writeCsv(std::ostream& out, const Table& table) {
  const auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c > 0 ? "," : "") << csvField(row[c]);
    out << '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
}

void writeMarkdown(std::ostream& out, const Table& table) {
  out << "### " << table.title << "\n\n";
  const auto line = [&](const std::vector<std::string>& row) {
    out << '|';
    for (const std::string& cell : row) out << ' ' << cell << " |";
    out << '\n';
  };
  line(table.header);
  out << '|';
  for (std::size_t c = 0; c < table.header.size(); ++c) out << (c < 2 ? "---|" : "---:|");
  out << '\n';
  for (const auto& row : table.rows) line(row);
  out << '\n';
  for (const std::string& note : table.notes) out << note << "\n\n";
}

Table detectTable(const std::vector<DetectRun>& runs) {
  Table table;
  table.title = "Detection: time per stage (ms), memory and SCM size against samples";
  table.header = {"shape",      "skeleton",    "points",       "samples",    "nodes",        "electors",
                  "preprocess", "electors_ms", "vote",         "scm",        "point_map",    "spectral",
                  "regions",    "total",       "peak_rss_mib", "growth_mib", "scm_nonzeros", "clusters"};
  for (const DetectRun& run : runs) {
    if (run.predictedMiB >= 0) {
      std::vector<std::string> row = {run.shape, run.skeletonSource, "-", std::to_string(run.requestedSamples)};
      row.resize(table.header.size(), "-");
      row[13] = "~" + figure(run.predictedSeconds * 1000, 0) + " (skipped)";
      row[15] = "~" + figure(run.predictedMiB, 0) + " (skipped)";
      table.rows.push_back(std::move(row));
      continue;
    }
    const core::DetectionStats& s = run.last.stats;
    const core::StageTimings& t = run.timings;
    table.rows.push_back({run.shape, run.skeletonSource, std::to_string(run.points), std::to_string(s.samples),
                          std::to_string(s.nodes), std::to_string(s.afterSupport), ms(t.preprocess), ms(t.electors),
                          ms(t.vote), ms(t.scm), ms(t.pointMap), ms(t.spectral), ms(t.regions), ms(t.total),
                          figure(run.peakMiB, 0), figure(run.growthMiB, 0), std::to_string(s.scmNonZeros),
                          std::to_string(s.clusterCount)});
  }
  table.notes = {
      "preprocess: skeleton refinement, geodesics, farthest point sampling, surface map, node features; "
      "peak_rss_mib: the process's peak resident memory during the run; growth_mib: that peak minus the "
      "resident memory before it (the run's own memory; the inputs are allocated before); skipped: the time or "
      "the memory growth predicted from the previous size (time: SCM and spectral ∝ K², K = min(M, "
      "scm.max_samples), the other stages ∝ M²; memory ∝ max(K², M)) is above --time-limit or --memory-limit"};
  return table;
}

Table denseTable(const std::vector<DenseComparison>& comparisons) {
  Table table;
  table.title = "Sparse path against the dense reference (dense SCM + dense symmetric eigensolver)";
  table.header = {
      "shape",          "run",          "samples",      "sparse_scm",  "dense_scm",     "sparse_spectral",
      "dense_spectral", "sparse_total", "dense_total",  "speedup",     "same_pairs",    "point_map_agree_pct",
      "sfe_dist_err",   "cluster_ari",  "clusters_s/d", "regions_s/d", "dense_peak_mib"};
  for (const DenseComparison& c : comparisons) {
    const bool measured = !c.estimated;
    table.rows.push_back(
        {c.shape, measured ? "measured" : "estimated", std::to_string(c.samples), ms(c.sparse.timings.scm),
         ms(c.dense.scm), ms(c.sparse.timings.spectral), ms(c.dense.spectral), ms(c.sparse.timings.total),
         ms(c.dense.total), figure(c.dense.total / std::max(1e-9, c.sparse.timings.total), 1),
         measured ? (c.samePairs ? "yes" : "NO") : "-", measured ? figure(100 * c.pointMapAgreement, 2) : "-",
         measured ? scientific(c.embeddingError) : "-", measured ? figure(c.clusterAgreement, 3) : "-",
         measured ? std::to_string(c.sparseClusters) + "/" + std::to_string(c.denseClusters) : "-",
         measured ? std::to_string(c.sparseRegions) + "/" + std::to_string(c.denseRegions) : "-",
         figure(c.densePeakMiB, 0)});
  }
  table.notes = {
      "times in ms; speedup = dense_total / sparse_total; point_map_agree_pct: % of samples whose "
      "counterpart is the same point; sfe_dist_err: largest difference of the two embeddings' sample-to-sample "
      "distances, relative to the largest (0: isometric); cluster_ari: adjusted Rand index of the cluster labels "
      "(1 = the same partition; k-means can end in another of nearly tied optima on isometric embeddings); estimated: "
      "not run, the dense SCM scaled by M² and the dense spectral stage by M³ from "
      "the measured run above it (the run would exceed --dense-limit)"};
  return table;
}

Table extractTable(const std::vector<ExtractRun>& runs) {
  Table table;
  table.title = "Skeleton extraction (Cao et al. 2010) of the seeded synthetic quadruped";
  table.header = {"shape", "skeleton", "points", "nodes", "iterations", "time_s", "peak_rss_mib", "growth_mib"};
  for (const ExtractRun& run : runs) {
    table.rows.push_back({"quadruped", "extracted", std::to_string(run.points), std::to_string(run.nodes),
                          std::to_string(run.iterations), figure(run.seconds, 2), figure(run.peakMiB, 0),
                          figure(run.growthMiB, 0)});
  }
  return table;
}

Table cacheTable(const std::vector<CacheRun>& runs, const BenchConfig& config) {
  Table table;
  table.title = "Stage cache: time from a parameter change to updated results (" + config.cacheCloud.string() + ")";
  table.header = {"change", "", "time_ms", "recomputed_stages"};
  table.notes = {
      "recomputed_stages: how many of the pipeline's cached stages the run computed; the others came "
      "from the cache"};
  for (const CacheRun& run : runs) table.rows.push_back({run.change, "", ms(run.ms), std::to_string(run.recomputed)});
  return table;
}

// --- the command --------------------------------------------------------------------------------------------

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  double one = -1, five = -1, fifteen = -1;
  in >> one >> five >> fifteen;
  if (one < 0) return "unknown";
  std::ostringstream out;
  out << one << " " << five << " " << fifteen;
  return out.str();
}

BenchConfig parseConfig(const ParsedOptions& options) {
  BenchConfig config;
  if (options.has("quick")) {
    config.shapes = {"humanoid"};
    config.samples = {300, 600};
    config.denseSamples = {300};
    config.extractPoints = {1500};
    config.cacheRuns = 1;
  }
  if (const auto value = options.optionalValue("shapes")) config.shapes = parseShapes(*value);
  if (const auto value = options.optionalValue("samples")) config.samples = parseCounts(*value, "samples", 10);
  if (const auto value = options.optionalValue("dense-samples"))
    config.denseSamples = parseCounts(*value, "dense-samples", 10);
  if (const auto value = options.optionalValue("extract-points"))
    config.extractPoints = parseCounts(*value, "extract-points", 100);
  if (const auto value = options.optionalValue("run")) config.parts = parseParts(*value);
  if (const auto value = options.optionalValue("repeat")) config.repeat = parseCounts(*value, "repeat", 1).front();
  constexpr int kMostRepeats = 1000;
  if (config.repeat > kMostRepeats) {
    throw UsageError("--repeat: " + std::to_string(config.repeat) + " runs of each measurement, at most " +
                     std::to_string(kMostRepeats));
  }
  if (const auto value = options.optionalValue("seed")) config.seed = parseCounts(*value, "seed", 0).front();
  if (const auto value = options.optionalValue("points-per-sample"))
    config.pointsPerSample = parsePositive(*value, "points-per-sample");
  if (const auto value = options.optionalValue("dense-limit"))
    config.denseLimitSeconds = parsePositive(*value, "dense-limit");
  if (const auto value = options.optionalValue("time-limit"))
    config.timeLimitSeconds = parsePositive(*value, "time-limit");
  if (const auto value = options.optionalValue("memory-limit"))
    config.memoryLimitMiB = parsePositive(*value, "memory-limit");
  config.data = options.valueOr("data", config.data.string());
  config.samplesDir = options.valueOr("samples-dir", config.samplesDir.string());
  config.cacheCloud = options.valueOr("cache-cloud", (config.samplesDir / "elephant.obj").string());
  config.cacheSkeleton = options.valueOr("cache-skeleton", (config.samplesDir / "elephant.tgf").string());
  config.params = resolveParams(options);
  config.quiet = options.has("quiet");
  return config;
}

/// One CSV per table, in the order of the tables: the first at --csv, the others beside it with the table's name
/// appended (FILE-dense.csv, FILE-extract.csv, FILE-cache.csv).
std::vector<fs::path> csvPaths(const std::string& csv, const BenchConfig& config) {
  const fs::path base(csv);
  const std::vector<std::string> suffixes = {"", "-dense", "-extract", "-cache"};
  std::vector<fs::path> paths;
  for (const Part part : {Part::Detect, Part::Dense, Part::Extract, Part::Cache}) {
    if (config.parts.count(part) == 0) continue;
    const std::string suffix = suffixes[static_cast<std::size_t>(part)];
    paths.push_back(paths.empty() ? base
                                  : base.parent_path() / (base.stem().string() + suffix + base.extension().string()));
  }
  return paths;
}

int runBench(const ParsedOptions& options) {
  const BenchConfig config = parseConfig(options);
  const std::optional<std::string> csvPath = options.optionalValue("csv");
  const std::optional<std::string> markdownPath = options.optionalValue("markdown");
  if (csvPath) {
    for (const fs::path& path : csvPaths(*csvPath, config)) checkOutputPath(path.string(), {}, "csv");
  }
  if (markdownPath) checkOutputPath(*markdownPath, {}, "markdown");
  const auto log = [&](const std::string& line) {
    if (!config.quiet) std::cerr << "bench: " << terminalSafe(line) << std::endl;
  };
  const std::string loadBefore = loadAverage();
  log("load average " + loadBefore);

  ShapeSource source(config);
  std::vector<Table> tables;
  if (config.parts.count(Part::Detect) > 0) {
    std::vector<DetectRun> runs;
    for (const std::string& shape : config.shapes) {
      std::vector<int> sizes = config.samples;
      std::sort(sizes.begin(), sizes.end());
      std::optional<std::size_t> previousRun;  // index into `runs`, which moves as it grows
      for (int samples : sizes) {
        // The SCM has O(K²/N) entries (N skeleton nodes, K = min(M, scm.max_samples) the samples it spans) and
        // dominates the memory and, with the spectral analysis, the time; the other stages grow with M, at most
        // as M² (the sampling of a cloud of 2M points), and so does what the spectral stage does for the samples
        // beyond K (their labels and embedding rows). Predicted from the previous size, a run that would take more
        // than --time-limit or --memory-limit from a machine others share is skipped.
        if (previousRun) {
          const DetectRun& previous = runs[*previousRun];
          const double ratio = static_cast<double>(samples) / static_cast<double>(previous.last.stats.samples);
          const double spanRatio =
              static_cast<double>(core::scmSpan(static_cast<std::size_t>(samples), config.params.scm)) /
              static_cast<double>(core::scmSpan(previous.last.stats.samples, config.params.scm));
          const double predicted = std::max(0.0, previous.growthMiB) * std::max(spanRatio * spanRatio, ratio);
          // Per stage: with --repeat the stage times are medians of their own, and their sum is not the total's.
          const core::StageTimings& t = previous.timings;
          const double others = t.preprocess + t.electors + t.vote + t.pointMap + t.regions;
          const double seconds = (t.scm * spanRatio * spanRatio + t.spectral * std::max(spanRatio * spanRatio, ratio) +
                                  others * ratio * ratio) /
                                 1000;
          if (predicted > config.memoryLimitMiB || seconds > config.timeLimitSeconds) {
            DetectRun skipped;
            skipped.shape = shape;
            skipped.skeletonSource = previous.skeletonSource;
            skipped.requestedSamples = samples;
            skipped.predictedMiB = predicted;
            skipped.predictedSeconds = seconds;
            runs.push_back(std::move(skipped));
            log("detect " + shape + " " + std::to_string(samples) + " samples: skipped, predicted " +
                figure(seconds, 0) + " s and " + figure(predicted, 0) + " MiB (--time-limit, --memory-limit)");
            break;
          }
        }
        const BenchInput input = source.make(shape, samples);
        core::Params params = config.params;
        params.sampling.sampleCount = samples;
        runs.push_back(measureDetection(input, params, samples, config.repeat));
        const DetectRun& run = runs.back();
        previousRun = runs.size() - 1;
        const core::StageTimings& t = run.timings;
        log("detect " + shape + " " + std::to_string(run.last.stats.samples) + " samples: " + ms(t.total) +
            " ms (preprocess " + ms(t.preprocess) + ", SCM " + ms(t.scm) + ", point map " + ms(t.pointMap) +
            ", spectral " + ms(t.spectral) + "), peak " + figure(run.peakMiB, 0) + " MiB, SCM " +
            std::to_string(run.last.stats.scmNonZeros) + " non-zeros");
      }
    }
    tables.push_back(detectTable(runs));
  }
  if (config.parts.count(Part::Dense) > 0) {
    std::vector<DenseComparison> comparisons;
    std::vector<int> sizes = config.denseSamples;
    std::sort(sizes.begin(), sizes.end());
    for (const std::string& shape : config.shapes) {
      const DenseComparison* smaller = nullptr;
      const std::size_t first = comparisons.size();
      for (int samples : sizes) {
        const BenchInput input = source.make(shape, samples);
        comparisons.push_back(
            compareDense(input, config.params, samples, config.repeat, smaller, config.denseLimitSeconds));
        // Pointers into `comparisons` move when it grows; re-take the latest measured one.
        smaller = nullptr;
        for (std::size_t k = comparisons.size(); k > first; --k)
          if (!comparisons[k - 1].estimated) {
            smaller = &comparisons[k - 1];
            break;
          }
        const DenseComparison& c = comparisons.back();
        log("dense " + shape + " " + std::to_string(c.samples) + " samples: sparse " + ms(c.sparse.timings.total) +
            " ms, dense " + ms(c.dense.total) + " ms" + (c.estimated ? " (estimated)" : ""));
      }
    }
    tables.push_back(denseTable(comparisons));
  }
  if (config.parts.count(Part::Extract) > 0) {
    std::vector<ExtractRun> runs;
    for (int points : config.extractPoints) {
      runs.push_back(measureExtraction(points, config));
      log("extract " + std::to_string(runs.back().points) + " points: " + figure(runs.back().seconds, 2) + " s");
    }
    tables.push_back(extractTable(runs));
  }
  if (config.parts.count(Part::Cache) > 0) {
    tables.push_back(cacheTable(measureCache(config), config));
    log("stage cache measured");
  }

  const std::string machine = "Release build, load average before " + loadBefore + ", after " + loadAverage() +
                              (config.repeat > 1 ? ", medians of " + std::to_string(config.repeat) + " runs" : "");
  for (const Table& table : tables) printTable(std::cout, table);
  std::cout << machine << '\n';
  if (csvPath) {
    const std::vector<fs::path> paths = csvPaths(*csvPath, config);
    for (std::size_t k = 0; k < paths.size(); ++k) {
      io::writeFileAtomically(paths[k], [&](std::ostream& out) { writeCsv(out, tables[k]); });
    }
  }
  if (markdownPath) {
    io::writeFileAtomically(*markdownPath, [&](std::ostream& out) {
      out << "## symskel bench\n\n" << machine << ".\n\n";
      for (const Table& table : tables) writeMarkdown(out, table);
    });
  }
  return kExitOk;
}

}  // namespace

Command benchCommand() {
  Command command;
  command.name = "bench";
  command.summary = "benchmarks: time and memory per stage against samples, dense reference, extraction, cache";
  command.description =
      "Measures the detection on the shapes at each sample count: the time of each stage (preprocess, electors,\n"
      "vote, SCM, point map, spectral, regions, total), the peak resident memory and its growth during the run,\n"
      "and the SCM's non-zeros (--run detect). A shape's cloud has max(its own points, --points-per-sample ×\n"
      "samples) points: the synthetic shapes are generated that large, meshes are resampled on their faces.\n"
      "The elephant uses its TGF skeleton, TOSCA shapes a skeleton extracted once from their vertices.\n"
      "--run dense runs the sparse path and the dense reference (scm.dense + spectral.dense: the paper's dense SCM\n"
      "and dense symmetric eigensolver) on the same input and prints the speed-up and their agreement (symmetric\n"
      "node pairs, point map, clusters); a dense run predicted to exceed --dense-limit is estimated, not run.\n"
      "--run extract times skeleton extraction of the seeded synthetic quadruped; --run cache the time from a\n"
      "parameter change to updated results with the pipeline's stage cache on the bundled sample.\n"
      "Tables go to stdout (and --csv, --markdown), one line per run to stderr.";
  command.options = {
      {"run", "LIST", "comma-separated: detect, dense, extract, cache, all (default: all)"},
      {"shapes", "LIST",
       "humanoid, quadruped, elephant, cat0, horse0, david0, michael0, synthetic, tosca, all (default: "
       "humanoid,quadruped,elephant)"},
      {"samples", "LIST", "sample counts of --run detect (default: 2000,10000,50000,100000; 10K = 10000)"},
      {"dense-samples", "LIST", "sample counts of --run dense (default: 2000,10000)"},
      {"dense-limit", "SECONDS", "estimate instead of running a dense detection predicted to take longer (300)"},
      {"time-limit", "SECONDS", "skip a detection whose time, predicted from the previous size, exceeds this (900)"},
      {"memory-limit", "MIB",
       "skip a detection whose memory growth, predicted from the previous size, exceeds this (8192)"},
      {"extract-points", "LIST", "cloud sizes of --run extract (default: 10000,50000,100000)"},
      {"points-per-sample", "F", "a cloud has at least F × samples points (default: 2)"},
      {"repeat", "N", "measure each run N times and report the median (default: 1)"},
      {"seed", "N", "seed of the synthetic shapes and of mesh resampling (default: 1)"},
      {"data", "DIR", "the test data folder of the TOSCA shapes: tosca_sym/NAME.off (default: ../shared/data)"},
      {"samples-dir", "DIR",
       "the bundled samples: elephant.obj + elephant.tgf (default: resources/samples in a checkout, else "
       "share/symskel/samples beside the executable's folder)"},
      {"cache-cloud", "FILE", "cloud of --run cache (default: resources/samples/elephant.obj)"},
      {"cache-skeleton", "FILE", "skeleton of --run cache (default: resources/samples/elephant.tgf)"},
      {"csv", "FILE", "write the detection table as CSV; the other tables beside it as FILE-dense.csv, ..."},
      {"markdown", "FILE", "write every table as Markdown"},
      {"params", "FILE.json", "parameter file (\"name\": value, optional \"preset\")"},
      {"preset", "default|paper", "base parameters (default: default)"},
      {"set", "NAME=VALUE", "set one parameter, e.g. scm.sigma=0.3", false, true},
      {"quick", "", "a small configuration (humanoid, 300 and 600 samples, dense at 300, extraction of 1500 points)"},
      {"quiet", "", "no progress lines on stderr"},
  };
  command.run = runBench;
  return command;
}

}  // namespace symskel::cli
