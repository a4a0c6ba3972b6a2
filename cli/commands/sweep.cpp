// `symskel sweep`: the paper's robustness experiments — Gaussian noise (Fig. 10), partial scans from a few virtual
// views (Fig. 9) and re-posed shapes (Fig. 7) — on seeded synthetic shapes and the TOSCA shapes. Every run is
// detected as `symskel detect` detects (core::detectSymmetry, with the given or an extracted skeleton) and scored
// as `symskel eval` scores (core::evaluateCorrespondence); the figures go to a table (CSV + Markdown) and plots.
#include "command.h"
#include "command_support.h"
#include "console.h"
#include "progress_line.h"
#include "report_text.h"
#include "sweep_runs.h"

#include "symskel/core/error.h"
#include "symskel/core/evaluated_detection.h"
#include "symskel/core/evaluation.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/skeleton_choice.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/io/curve_plot.h"
#include "symskel/io/output.h"
#include "symskel/io/symmetry_truth.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace symskel::cli {
namespace {

using namespace sweep;  // NOLINT(google-build-using-namespace): the command's own parts

/// The progress of one run, shown as a share of the whole sweep; Ctrl-C cancels through the line.
class RunProgress : public core::ProgressSink {
 public:
  RunProgress(ProgressLine& line, std::string label, double start, double span)
      : m_line(line), m_label(std::move(label)), m_start(start), m_span(span) {}
  void report(double fraction, std::string_view /*stage*/) override {
    m_line.report(m_start + m_span * std::clamp(fraction, 0.0, 1.0), m_label);
  }
  [[nodiscard]] bool cancelled() const override { return m_line.cancelled(); }

 private:
  ProgressLine& m_line;
  std::string m_label;
  double m_start;
  double m_span;
};

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// Detects and scores one run. Returns false if cancelled. Refusals of the detection or the scoring
/// (InputError: e.g. a scan too sparse to extract a skeleton from) are recorded in the run, not thrown.
bool executeRun(const SweepConfig& config, const RunInput& input, const std::string& label, RunRecord& record,
                core::ProgressSink* sink) {
  const ShapeSpec& shape = config.shapes[record.spec.shape];
  record.extracted = !shape.synthetic() || config.extractSynthetic || !input.skeleton;
  record.points = input.points.size();
  try {
    auto inputs = std::make_shared<core::PipelineInputs>();
    inputs->cloud.points = input.points;
    inputs->cloudName = label;
    if (record.extracted) {
      const auto start = std::chrono::steady_clock::now();
      core::PointCloud cloud;
      cloud.points = input.points;
      core::SkeletonChoice choice =
          core::chooseSkeleton(cloud, config.params, sink, 0, config.faces ? &input.triangles : nullptr);
      record.extractMs = millisecondsSince(start);
      if (choice.status == core::Status::Cancelled) return false;
      core::SkeletonExtraction& extraction = choice.extraction;
      inputs->skeleton = std::move(extraction.skeleton);
      inputs->surfaceMap = std::move(extraction.pointToNode);
      inputs->skeletonName = label + " (extracted skeleton)";
    } else {
      inputs->skeleton = *input.skeleton;
      inputs->skeletonName = label + " (the generator's skeleton)";
    }
    const auto start = std::chrono::steady_clock::now();
    const core::DetectionResult result = core::detectSymmetry(*inputs, config.params, sink);
    record.detectMs = millisecondsSince(start);
    if (result.status == core::Status::Cancelled) return false;
    const core::EvaluatedDetection detection = core::evaluatedDetection(result);
    const core::CorrespondenceEvaluation evaluation =
        core::evaluateCorrespondence(input.scored.empty() ? input.points : input.scored, detection, input.truth, {});
    record.samples = evaluation.sampleCount;
    record.evaluated = evaluation.evaluatedCount;
    record.rate5 = evaluation.diagonal.atReport;
    record.rate10 = evaluation.diagonal.atSecond;
    record.coverage = evaluation.coverage;
    record.orbit = evaluation.hasRegions ? evaluation.orbitConsistency : 0.0;
    record.curve = evaluation.diagonal.rate;
    if (result.regions) {
      record.regions = static_cast<int>(result.regions->regions.size());
      record.clusters = result.regions->clusterCount;
      record.spectralClusters = result.stats.spectralClusters;
    }
    if (!input.parts.empty()) {
      const core::PartEvaluation parts = core::evaluateParts(detection, input.parts, input.truth);
      record.hasParts = parts.hasRegions;
      record.clusterAri = parts.clusterAri;
      record.regionAri = parts.regionAri;
    }
    if (result.confidence) {
      record.distortion = result.confidence->distortion;
      record.involution = result.confidence->involution;
      record.confidence = result.confidence->score;
      record.poor = result.confidence->poor;
    }
  } catch (const InputError& error) {
    record.error = oneLine(error.what());
  }
  return true;
}

std::string runLabel(const SweepConfig& config, const RunSpec& spec) {
  return config.shapes[spec.shape].name + " " + levelLabel(spec.experiment, spec.level) + ", seed " +
         std::to_string(spec.seed);
}

int runSweep(const ParsedOptions& options) {
  const SweepConfig config = parseConfig(options);
  const auto sweepStart = std::chrono::steady_clock::now();
  const std::vector<RunSpec> runs = planRuns(config);
  if (runs.empty()) {
    throw UsageError("nothing to run: the pose experiment covers the synthetic shapes only (TOSCA has one pose)");
  }
  std::vector<fs::path> protectedInputs;
  std::map<std::size_t, BaseShape> toscaBases;
  for (std::size_t s = 0; s < config.shapes.size(); ++s) {
    if (config.shapes[s].synthetic()) continue;
    protectedInputs.push_back(config.shapes[s].mesh);
    protectedInputs.push_back(config.shapes[s].truth);
    if (const auto partner = io::partnerVertexList(config.shapes[s].truth)) protectedInputs.push_back(*partner);
    toscaBases.emplace(s, toscaBase(config.shapes[s]));
  }

  const bool interactive = stderrIsTerminal();
  ProgressLine progress(std::cerr, !config.quiet && interactive, interactive);
  std::vector<RunRecord> records;
  records.reserve(runs.size());
  std::vector<double> thresholds;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSpec& spec = runs[i];
    const std::string label = runLabel(config, spec);
    const std::string counter = "[" + std::to_string(i + 1) + "/" + std::to_string(runs.size()) + "] ";
    RunProgress sink(progress, counter + label, static_cast<double>(i) / static_cast<double>(runs.size()),
                     1.0 / static_cast<double>(runs.size()));
    sink.report(0, "");
    const ShapeSpec& shape = config.shapes[spec.shape];
    const RunInput input = perturb(
        shape.synthetic() ? syntheticBase(shape.name, config, spec) : toscaBases.at(spec.shape), spec, config.jitter);
    RunRecord record;
    record.spec = spec;
    if (!executeRun(config, input, label, record, &sink) || progress.cancelled()) {
      progress.finish();
      std::cerr << "symskel: cancelled; nothing written\n";
      return kExitCancelled;
    }
    if (thresholds.empty() && record.error.empty()) {
      core::EvaluationOptions defaults;
      for (std::size_t k = 0; k < record.curve.size(); ++k) thresholds.push_back(defaults.thresholdStep * k);
    }
    progress.finish();
    if (!config.quiet) {
      std::cerr << "symskel: " << counter << terminalSafe(label) << ": ";
      if (record.error.empty()) {
        std::cerr << "rate@5% " << fixed(record.rate5) << ", coverage " << fixed(record.coverage) << ", "
                  << record.points << " points, " << fixed((record.extractMs + record.detectMs) / 1000, 1) << " s\n";
      } else {
        std::cerr << "failed: " << oneLine(terminalSafe(record.error)) << '\n';
      }
    }
    records.push_back(std::move(record));
  }
  const double wallSeconds = millisecondsSince(sweepStart) / 1000;
  if (progress.release()) {  // Ctrl-C after the last run: honoured; one while writing ends the run (io's handler)
    std::cerr << "symskel: cancelled; nothing written\n";
    return kExitCancelled;
  }

  const std::vector<Group> groups = groupRuns(records);
  std::error_code error;
  fs::create_directory(config.outDir, error);
  if (error && !fs::is_directory(config.outDir)) {
    throw OutputError("cannot create --out " + config.outDir.string() + ": " + error.message());
  }
  const fs::path plotDir = config.outDir / "plots";
  std::ostringstream markdown;
  writeMarkdown(markdown, config, groups, wallSeconds);
  io::OutputGroup outputs;  // the three tables all new or none
  io::writeFileAtomically(
      config.outDir / "runs.csv", [&](std::ostream& out) { writeRunsCsv(out, config, records); }, protectedInputs,
      &outputs);
  io::writeFileAtomically(
      config.outDir / "summary.csv", [&](std::ostream& out) { writeSummaryCsv(out, config, groups); }, protectedInputs,
      &outputs);
  io::writeFileAtomically(
      config.outDir / "sweep.md", [&](std::ostream& out) { out << markdown.str(); }, protectedInputs, &outputs);
  outputs.commit();
  std::size_t plotCount = 0;
  if (thresholds.size() >= 2) {  // at least one run was scored
    fs::create_directory(plotDir, error);
    if (error && !fs::is_directory(plotDir)) {
      throw OutputError("cannot create " + plotDir.string() + ": " + error.message());
    }
    for (const auto& [name, plot] : makePlots(config, groups, thresholds)) {
      io::writeCurvePng(plotDir / (name + ".png"), plot, protectedInputs);
      io::writeCurveSvg(plotDir / (name + ".svg"), plot, protectedInputs);
      io::writeCurveCsv(plotDir / (name + ".csv"), plot, protectedInputs);
      ++plotCount;
    }
  }
  if (!config.quiet) {
    std::cout << terminalSafe(markdown.str() + "\nwrote " + shownName((config.outDir / "runs.csv").string()) + ", " +
                              shownName((config.outDir / "summary.csv").string()) + ", " +
                              shownName((config.outDir / "sweep.md").string()) + " and " + std::to_string(plotCount) +
                              " plots in " + shownName(plotDir.string()) + " (PNG, SVG, CSV); " +
                              std::to_string(records.size()) + " runs in " + fixed(wallSeconds, 0) + " s\n");
  }
  return kExitOk;
}

}  // namespace

Command sweepCommand() {
  Command command;
  command.name = "sweep";
  command.summary = "robustness sweep: accuracy against noise, missing data and pose (paper Figs. 7, 9, 10)";
  command.description =
      "Reproduces the paper's robustness experiments and scores them with `symskel eval`'s protocol:\n"
      "Gaussian noise of 0, 0.2, 0.5 and 1.0 × the mean point spacing (Fig. 10), partial scans from 5, 3, 2\n"
      "and 1 virtual views (Fig. 9) and re-posed shapes (Fig. 7: the symmetric rest pose and seeded asymmetric\n"
      "poses; synthetic shapes only, TOSCA has one pose per shape). Shapes: the seeded synthetic humanoid and\n"
      "quadruped (detected with their own skeleton, or with --skeleton extract an extracted one) and the TOSCA\n"
      "shapes cat0, horse0, david0, michael0 with their ground truth (always with an extracted skeleton);\n"
      "--shapes real takes every TOSCA and FAUST shape with its truth. The motions experiment detects each shape\n"
      "under --seeds random rigid motions and reports per shape the mean, the worst and the spread.\n"
      "Each run detects as `symskel detect` does and records the rate at 5% and 10% of the bounding-box diagonal,\n"
      "coverage, orbit consistency and time. Writes DIR/runs.csv (one row per run), DIR/summary.csv and\n"
      "DIR/sweep.md (mean over seeds per shape, experiment and level) and DIR/plots/ (per shape and experiment\n"
      "the correspondence-rate curves, per experiment the rate at 5% against the level; PNG, SVG and CSV).\n"
      "The Markdown tables also go to stdout, one line per run to stderr.";
  command.options = {
      {"out", "DIR", "the folder to write (created; an existing non-empty one needs --force)", true},
      {"force", "", "write into an existing non-empty --out folder, replacing the sweep's files there"},
      {"shapes", "LIST",
       "humanoid, quadruped, cat0, horse0, david0, michael0, another NAME in --tosca or --faust, synthetic, tosca, "
       "faust (every FAUST shape), real (every TOSCA and FAUST shape with its truth), all (the synthetic shapes and "
       "those of tosca that --tosca holds; default: all)"},
      {"tosca", "DIR",
       "the TOSCA folder: NAME.off and corres/NAME.vts + NAME.sym.vts (default: ../shared/data/tosca_sym)"},
      {"faust", "DIR", "the FAUST folder, laid out as the TOSCA one (default: ../shared/data/faust_sym)"},
      {"experiments", "LIST",
       "comma-separated: noise, views, poses, motions (default: noise, views, poses; motions: each shape under "
       "--seeds rigid motions)"},
      {"noise", "LIST", "noise levels, × the mean point spacing (default: 0,0.2,0.5,1)"},
      {"views", "LIST", "virtual view counts (default: 5,3,2,1)"},
      {"seeds", "N", "seeds 1..N per level: sampling and pose of the synthetic shapes, noise, scanners (default: 3)"},
      {"poses", "N", "asymmetric poses besides the rest pose, synthetic shapes only (default: 4)"},
      {"points", "N", "points of a complete synthetic shape (default: 6000)"},
      {"skeleton", "given|extract", "synthetic shapes: the generator's skeleton or an extracted one (default: given)"},
      {"faces", "", "TOSCA and FAUST: give the extraction the mesh's faces (complete inputs; default: vertices only)"},
      {"jitter", "SIGMA",
       "motions: Gaussian jitter after each motion, SIGMA × the diagonal (e.g. 1e-5: far below any scanner's noise; "
       "default: 0)"},
      {"params", "FILE.json", "parameter file (\"name\": value, optional \"preset\")"},
      {"preset", "default|paper", "base parameters (default: default)"},
      {"set", "NAME=VALUE", "set one parameter, e.g. similarity.threshold=0.05", false, true},
      {"quick", "", "a small configuration (1 seed, 1 pose, 3000 points) for tests; explicit options override it"},
      {"quiet", "", "print neither progress nor tables (errors still go to stderr)"},
  };
  command.run = runSweep;
  return command;
}

}  // namespace symskel::cli
