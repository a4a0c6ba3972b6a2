// `symskel eval`: scores a detection (the result JSON of `symskel detect`) against a ground-truth symmetric map:
// the correspondence-rate curve, coverage and orbit consistency, as a summary, a report JSON, a CSV and a plot.
#include "command.h"
#include "command_support.h"
#include "console.h"
#include "report_text.h"

#include "symskel/core/error.h"
#include "symskel/core/evaluated_detection.h"
#include "symskel/core/evaluation.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/curve_plot.h"
#include "symskel/io/output.h"
#include "symskel/io/result_io.h"
#include "symskel/io/symmetry_truth.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

namespace symskel::cli {
namespace {

namespace fs = std::filesystem;
using OrderedJson = nlohmann::ordered_json;

struct EvalFiles {
  std::string cloudPath;
  std::string resultPath;
  std::string truthPath;
  std::optional<std::string> truthSymPath;
  std::optional<std::string> partsPath;
  std::optional<std::string> outPath;
  std::optional<std::string> plotPath;  ///< the PNG; the SVG goes next to it
  std::optional<std::string> svgPath;
  std::optional<std::string> csvPath;
  [[nodiscard]] std::vector<fs::path> inputFiles() const {
    std::vector<fs::path> files = {cloudPath, resultPath, truthPath};
    if (truthSymPath)
      files.emplace_back(*truthSymPath);
    else if (const auto partner = io::partnerVertexList(truthPath))
      files.push_back(*partner);
    if (partsPath) files.emplace_back(*partsPath);
    return files;
  }
};

/// The detection as core::evaluateCorrespondence takes it (core::evaluatedDetection): the result file's regions
/// and point pairs name input points; each must be one of the samples.
core::EvaluatedDetection detectionOf(const io::StoredResult& stored, const std::string& file) {
  const std::size_t m = stored.samples.size();
  std::unordered_map<int, int> sampleOfPoint;
  for (std::size_t s = 0; s < m; ++s) sampleOfPoint.emplace(stored.samples[s], static_cast<int>(s));
  const auto sampleOf = [&](int point, const std::string& key) {
    const auto it = sampleOfPoint.find(point);
    if (it == sampleOfPoint.end()) {
      throw InputError(file + ": key '" + key + "': point " + std::to_string(point) + " is not one of the samples");
    }
    return it->second;
  };
  std::vector<int> partner(m, -1);
  for (const auto& [point, other] : stored.pointPairs) {
    partner[static_cast<std::size_t>(sampleOf(point, "point_pairs"))] = other;
  }
  std::vector<core::Region> regions = stored.regions;
  for (core::Region& region : regions) {
    if (region.id < 0)
      throw InputError(file + ": key 'regions.id': expected an id >= 0, found " + std::to_string(region.id));
    for (int& point : region.samples) point = sampleOf(point, "regions.samples");
  }
  return core::evaluatedDetection(stored.samples, partner, regions);
}

core::EvaluationDistance parseDistance(const std::string& text) {
  if (text == "euclidean") return core::EvaluationDistance::Euclidean;
  if (text == "geodesic") return core::EvaluationDistance::MeshGeodesic;
  throw UsageError("--distance expects 'euclidean' or 'geodesic', got '" + text + "'");
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : " + ") + shownName(item);
  return text;
}

OrderedJson rateJson(const core::RateCurve& curve) {
  return {{"length", curve.normaliser}, {"rate_at_5pct", curve.atReport}, {"rate_at_10pct", curve.atSecond}};
}

OrderedJson partsJson(const std::optional<core::PartEvaluation>& parts) {
  if (!parts) return {};
  return {{"labelled_samples", parts->labelledSamples},
          {"parts", parts->partCount},
          {"orbits", parts->orbitCount},
          {"cluster_ari", parts->hasRegions ? OrderedJson(parts->clusterAri) : OrderedJson()},
          {"region_ari", parts->hasRegions ? OrderedJson(parts->regionAri) : OrderedJson()}};
}

OrderedJson reportJson(const EvalFiles& files, const io::SymmetryTruth& truth, std::size_t points,
                       std::size_t triangles, const std::string& distance, const core::CorrespondenceEvaluation& e,
                       const std::optional<core::PartEvaluation>& parts) {
  std::size_t pointsWithTruth = 0;
  for (const auto& partners : truth.partners) pointsWithTruth += partners.empty() ? 0 : 1;
  OrderedJson curve = {{"epsilon", e.thresholds}, {"rate_diagonal", e.diagonal.rate}};
  if (e.hasArea) curve["rate_sqrt_area"] = e.sqrtArea.rate;
  return {
      {"format", "symskel-evaluation"},
      {"version", 1},
      {"source",
       {{"cloud", files.cloudPath},
        {"result", files.resultPath},
        {"truth", truth.files},
        {"parts", files.partsPath ? OrderedJson(*files.partsPath) : OrderedJson()}}},
      {"points", points},
      {"triangles", triangles},
      {"truth_pairs", truth.pairCount},
      {"points_with_truth", pointsWithTruth},
      {"distance", distance},
      {"samples", e.sampleCount},
      {"evaluated", e.evaluatedCount},
      {"mapped", e.mappedCount},
      {"coverage", e.coverage},
      {"orbit_consistency", e.hasRegions ? OrderedJson(e.orbitConsistency) : OrderedJson()},
      {"region_consistency", e.hasRegions ? OrderedJson(e.regionConsistency) : OrderedJson()},
      {"unassigned", e.unassignedCount},
      {"diagonal", rateJson(e.diagonal)},
      {"sqrt_area", e.hasArea ? rateJson(e.sqrtArea) : OrderedJson()},
      {"parts", partsJson(parts)},
      {"curve", std::move(curve)},
  };
}

io::CurvePlot curvePlot(const core::CorrespondenceEvaluation& e, const std::string& title,
                        const std::string& distance) {
  io::CurvePlot plot;
  plot.title = title;
  plot.xName = "epsilon";
  plot.xLabel = "ε: " + distance + " error / normalising length";
  plot.yLabel = "correspondence rate";
  plot.x = e.thresholds;
  plot.series.push_back({"rate_diagonal", "ε / bounding-box diagonal", e.diagonal.rate, {31, 119, 180}});
  if (e.hasArea) plot.series.push_back({"rate_sqrt_area", "ε / √area", e.sqrtArea.rate, {255, 127, 14}});
  plot.markerX = 0.05;
  plot.markerLabel = "5%";
  return plot;
}

void printSummary(std::ostream& out, const EvalFiles& files, const io::TriangleMesh& mesh,
                  const io::SymmetryTruth& truth, const std::string& distance, const core::CorrespondenceEvaluation& e,
                  const std::optional<core::PartEvaluation>& parts, const std::vector<std::string>& written) {
  const auto both = [&](double diagonal, double area) {
    return fixed(diagonal) + " (diagonal)" + (e.hasArea ? ", " + fixed(area) + " (√area)" : "");
  };
  out << "cloud        " << shownName(files.cloudPath) << ": " << mesh.vertices.size() << " points";
  if (!mesh.triangles.empty()) out << ", " << mesh.triangles.size() << " triangles";
  out << '\n';
  std::size_t pointsWithTruth = 0;
  for (const auto& partners : truth.partners) pointsWithTruth += partners.empty() ? 0 : 1;
  out << "truth        " << joined(truth.files) << ": " << truth.pairCount << " pairs, " << pointsWithTruth
      << " points with a true partner\n";
  out << "evaluated    " << e.evaluatedCount << " of " << e.sampleCount << " samples have a true partner\n";
  out << "distance     " << distance << '\n';
  out << "rate @ 5%    " << both(e.diagonal.atReport, e.sqrtArea.atReport) << '\n';
  out << "rate @ 10%   " << both(e.diagonal.atSecond, e.sqrtArea.atSecond) << '\n';
  out << "coverage     " << fixed(e.coverage) << " (" << e.mappedCount << " of " << e.evaluatedCount
      << " with a detected partner)\n";
  if (e.hasRegions) {
    out << "orbits       " << fixed(e.orbitConsistency) << " orbit consistency, " << fixed(e.regionConsistency)
        << " region consistency; " << e.unassignedCount << " samples in no region\n";
  } else {
    out << "orbits       the result has no regions\n";
  }
  if (parts && parts->hasRegions) {
    out << "parts        " << shownName(*files.partsPath) << ": " << parts->partCount << " parts in "
        << parts->orbitCount << " orbits; adjusted Rand index " << fixed(parts->clusterAri) << " (clusters vs orbits), "
        << fixed(parts->regionAri) << " (regions vs parts)\n";
  } else if (parts) {
    out << "parts        the result has no regions to compare with " << shownName(*files.partsPath) << '\n';
  }
  if (!written.empty()) out << "wrote        " << joined(written) << '\n';
}

/// Writes every output or none: if one fails, the ones this run created are removed again.
class OutputSet {
 public:
  template <class Write>
  void write(const std::string& path, Write&& writeFile) {
    std::error_code error;
    const bool existed = fs::exists(path, error);
    try {
      writeFile();
    } catch (...) {
      for (const std::string& created : m_created) fs::remove(created, error);
      throw;
    }
    if (!existed) m_created.push_back(path);
    m_written.push_back(path);
  }
  [[nodiscard]] const std::vector<std::string>& written() const { return m_written; }

 private:
  std::vector<std::string> m_created;
  std::vector<std::string> m_written;
};

int runEval(const ParsedOptions& options) {
  EvalFiles files;
  files.cloudPath = options.value("cloud");
  files.resultPath = options.value("result");
  files.truthPath = options.value("truth");
  files.truthSymPath = options.optionalValue("truth-sym");
  files.partsPath = options.optionalValue("parts");
  files.outPath = options.optionalValue("out");
  files.plotPath = options.optionalValue("plot");
  files.csvPath = options.optionalValue("csv");
  const bool quiet = options.has("quiet");
  const std::string distanceName = options.valueOr("distance", "euclidean");
  core::EvaluationOptions evaluationOptions;
  evaluationOptions.distance = parseDistance(distanceName);

  if (files.plotPath) {
    const fs::path png(*files.plotPath);
    if (png.extension() != ".png")
      throw UsageError("--plot expects a file name ending in .png, got '" + *files.plotPath + "'");
    files.svgPath = fs::path(png).replace_extension(".svg").string();
  }
  const std::vector<fs::path> protectedInputs = files.inputFiles();
  std::vector<std::pair<std::string, std::string>> outputs;  // option, path
  if (files.outPath) outputs.emplace_back("out", *files.outPath);
  if (files.plotPath) outputs.emplace_back("plot", *files.plotPath);
  if (files.svgPath) outputs.emplace_back("plot", *files.svgPath);
  if (files.csvPath) outputs.emplace_back("csv", *files.csvPath);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    checkOutputPath(outputs[i].second, protectedInputs, outputs[i].first);
    for (std::size_t j = 0; j < i; ++j) {
      if (sameFile(outputs[i].second, outputs[j].second)) {
        throw UsageError("--" + outputs[j].first + " and --" + outputs[i].first + " name the same file " +
                         outputs[i].second);
      }
    }
  }

  const io::TriangleMesh mesh = io::readTriangleMesh(files.cloudPath);
  const std::size_t n = mesh.vertices.size();
  const io::StoredResult stored = io::readResultJson(files.resultPath);
  if (stored.source.pointCount != n) {
    throw InputError(files.resultPath + ": the detection ran on " + std::to_string(stored.source.pointCount) +
                     " points, but " + files.cloudPath + " has " + std::to_string(n) +
                     " (evaluate on the cloud the detection read, meshes by their vertices)");
  }
  if (evaluationOptions.distance == core::EvaluationDistance::MeshGeodesic && mesh.triangles.empty()) {
    throw UsageError("--distance geodesic needs a mesh, but " + files.cloudPath + " has no faces");
  }
  const io::SymmetryTruth truth = io::readSymmetryTruth(
      files.truthPath, n, files.truthSymPath ? std::optional<fs::path>(*files.truthSymPath) : std::nullopt);
  const core::EvaluatedDetection detection = detectionOf(stored, files.resultPath);
  core::CorrespondenceEvaluation evaluation;
  try {
    evaluation = core::evaluateCorrespondence(mesh.vertices.points, detection, truth.partners, mesh.triangles,
                                              evaluationOptions);
  } catch (const InputError& error) {
    throw InputError(files.resultPath + ": " + error.what());
  }
  std::optional<core::PartEvaluation> parts;
  if (files.partsPath) {
    const std::vector<int> labels = io::readPartLabels(*files.partsPath, n);
    try {
      parts = core::evaluateParts(detection, labels, truth.partners);
    } catch (const InputError& error) {
      throw InputError(*files.partsPath + ": " + error.what());
    }
  }

  // Each output, written in turn (a failure puts the earlier ones back); the one on standard output ("-") last,
  // since what is printed cannot be taken back.
  std::vector<std::pair<std::string, std::function<void()>>> writes;
  OrderedJson report;
  if (files.outPath) {
    report = reportJson(files, truth, n, mesh.triangles.size(), distanceName, evaluation, parts);
    writes.emplace_back(*files.outPath, [&] {
      io::writeFileAtomically(
          *files.outPath,
          [&](std::ostream& out) {
            out << report.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
          },
          protectedInputs);
    });
  }
  const io::CurvePlot plot =
      curvePlot(evaluation,
                fs::path(files.cloudPath).filename().string() + ": " + std::to_string(evaluation.evaluatedCount) +
                    " samples evaluated, rate at 5% " + fixed(evaluation.diagonal.atReport),
                distanceName);
  if (files.csvPath)
    writes.emplace_back(*files.csvPath, [&] { io::writeCurveCsv(*files.csvPath, plot, protectedInputs); });
  if (files.plotPath) {
    writes.emplace_back(*files.plotPath, [&] { io::writeCurvePng(*files.plotPath, plot, protectedInputs); });
    writes.emplace_back(*files.svgPath, [&] { io::writeCurveSvg(*files.svgPath, plot, protectedInputs); });
  }
  std::stable_partition(writes.begin(), writes.end(), [](const auto& output) { return output.first != "-"; });
  OutputSet written;
  for (const auto& [path, write] : writes) written.write(path, write);
  if (!quiet)
    printSummary(summaryStream({files.outPath, files.plotPath, files.csvPath}), files, mesh, truth, distanceName,
                 evaluation, parts, written.written());
  return kExitOk;
}

}  // namespace

Command evalCommand() {
  Command command;
  command.name = "eval";
  command.summary = "score a detection against a ground-truth symmetric map (correspondence-rate curve)";
  command.description =
      "Scores the result of `symskel detect` on CLOUD against a ground-truth symmetric map. Evaluated points:\n"
      "the detection's samples that have a true partner. For each, the error is the distance from its detected\n"
      "partner to its true partner (the nearest one where the truth lists several), Euclidean or along the mesh\n"
      "edges, normalised by the bounding-box diagonal and, for meshes, by the square root of the surface area.\n"
      "The correspondence rate at ε is the share of evaluated samples with error <= ε (samples without a\n"
      "detected partner count as misses), for ε = 0 to 0.25 in steps of 0.0025 (Kim et al. 2010 / SHREC).\n"
      "Coverage: the share of evaluated samples with a detected partner. Orbit consistency: the share whose true\n"
      "partner lies in the same orbit (cluster); region consistency: in the expected region (the same one for a\n"
      "self-symmetric region, the partner region for a pair). A true partner that is not a sample takes the\n"
      "region of its nearest sample.\n"
      "Ground truth: X.vts (+ X.sym.vts, found next to it; TOSCA/BCICP, 1-based, line i of one is the partner of\n"
      "line i of the other), or a text file with the 0-based partner index of each point, -1 for none.\n"
      "Parts (--parts): the limb of each point with its side (trunk, left arm, right arm, ...); two parts are one\n"
      "orbit when a fifth of one's points have their true partner in the other. Reported: the adjusted Rand\n"
      "index of the samples' clusters against their parts' orbits, and of their regions against their parts.";
  command.options = {
      {"cloud", "FILE", "the cloud or mesh the detection ran on (meshes are read by their vertices)", true},
      {"result", "RESULT.json", "the result of `symskel detect --out`", true},
      {"truth", "TRUTH", "ground truth: X.vts (with X.sym.vts) or a per-point partner list (.txt)", true},
      {"truth-sym", "SYM.vts", "the partner list of a .vts truth, if not X.sym.vts next to it"},
      {"parts", "PARTS.txt",
       "a part label per point (one line each, -1 for none): score the orbits and regions against it by the "
       "adjusted Rand index"},
      {"distance", "euclidean|geodesic",
       "error distance; geodesic: shortest path on the mesh edges (default: euclidean)"},
      {"out", "REPORT.json", "write every figure and the curve as JSON ('-': standard output)"},
      {"plot", "CURVE.png", "plot the curve as CURVE.png and CURVE.svg"},
      {"csv", "CURVE.csv", "write the curve as CSV (epsilon, rate_diagonal[, rate_sqrt_area]; '-': standard output)"},
      {"quiet", "", "print no summary (errors still go to stderr)"},
  };
  command.run = runEval;
  return command;
}

}  // namespace symskel::cli
