// `symskel bench`'s parts (bench.cpp: the command line and the order of the runs; bench_measure.cpp: the inputs
// and the measurements; bench_report.cpp: the tables): the types they share, internal to the command.
#pragma once

#include "command_support.h"

#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/io/cloud_io.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace symskel::cli::bench {

namespace fs = std::filesystem;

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

  [[nodiscard]] BenchInput make(const std::string& shape, int samples);

 private:
  const io::TriangleMesh& nativeMesh(const fs::path& path);
  const core::SkeletonExtraction& extracted(const fs::path& path, const io::TriangleMesh& mesh);

  const BenchConfig& m_config;
  std::map<std::string, io::TriangleMesh> m_meshes;
  std::map<std::string, core::SkeletonExtraction> m_skeletons;
};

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

struct ExtractRun {
  int points = 0;
  int nodes = 0;
  int iterations = 0;
  double seconds = 0;
  double peakMiB = 0;
  double growthMiB = -1;
};

struct CacheRun {
  std::string change;
  double ms = 0;
  int recomputed = 0;
};

[[nodiscard]] DetectRun measureDetection(const BenchInput& input, const core::Params& params, int requestedSamples,
                                         int repeat);
/// The sparse run and the dense reference; `smaller`, a comparison at fewer samples, predicts a dense run that
/// would take longer than `limitSeconds` or that the pipeline refuses (then not run).
[[nodiscard]] DenseComparison compareDense(const BenchInput& input, const core::Params& params, int samples, int repeat,
                                           const DenseComparison* smaller, double limitSeconds);
[[nodiscard]] ExtractRun measureExtraction(int points, const BenchConfig& config);
[[nodiscard]] std::vector<CacheRun> measureCache(const BenchConfig& config);

/// A table of strings printed aligned on stdout, as CSV and as Markdown.
struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  ///< printed under the table
};

/// A figure of a table, "-" for one not measured (negative).
[[nodiscard]] std::string figure(double value, int digits);
/// Milliseconds with the digits their size deserves ("-" for none).
[[nodiscard]] std::string ms(double value);

void printTable(std::ostream& out, const Table& table);
void writeCsv(std::ostream& out, const Table& table);
void writeMarkdown(std::ostream& out, const Table& table);
[[nodiscard]] Table detectTable(const std::vector<DetectRun>& runs);
[[nodiscard]] Table denseTable(const std::vector<DenseComparison>& comparisons);
[[nodiscard]] Table extractTable(const std::vector<ExtractRun>& runs);
[[nodiscard]] Table cacheTable(const std::vector<CacheRun>& runs, const BenchConfig& config);

}  // namespace symskel::cli::bench
