// `symskel bench`: how the detection's cost grows with the number of samples (per-stage times, peak memory, the
// SCM's non-zeros), the sparse path against the dense reference the paper used (time ratio and agreement), skeleton
// extraction at scale, and the stage cache (time from a threshold change to updated results). Tables go to stdout
// and optionally to CSV and Markdown files; one line per run goes to stderr.
#include "bench_runs.h"
#include "command.h"
#include "command_support.h"
#include "console.h"
#include "report_text.h"

#include "symskel/core/error.h"
#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"
#include "symskel/io/output.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace symskel::cli {
namespace {

using namespace bench;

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
