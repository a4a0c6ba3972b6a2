// `symskel detect`: the whole detection (Algorithm 1) on a cloud and its skeleton, written as a result JSON and
// optionally a labelled PLY, with a one-screen summary on stdout.
#include "command.h"
#include "command_support.h"
#include "console.h"
#include "progress_line.h"
#include "symskel/io/labelled_cloud.h"

#include "symskel/core/error.h"
#include "symskel/core/memory.h"
#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/memory_limit.h"
#include "symskel/io/output.h"
#include "symskel/io/result_io.h"
#include "symskel/io/skeleton_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace symskel::cli {
namespace {

namespace fs = std::filesystem;

struct DetectInputs {
  std::string cloudPath;
  std::string skeletonPath;
  std::optional<std::string> mapPath;
  std::optional<std::string> paramsPath;
  std::string outPath;
  std::optional<std::string> labelsPath;
  [[nodiscard]] std::vector<fs::path> inputFiles() const {
    std::vector<fs::path> files = {cloudPath};
    if (!skeletonPath.empty()) files.emplace_back(skeletonPath);
    if (mapPath) files.emplace_back(*mapPath);
    if (paramsPath) files.emplace_back(*paramsPath);
    return files;
  }
};

/// Renumbers a point → input-node map after the skeleton was reduced to the nodes `keptNodes` (new → old).
std::vector<int> restrictSurfaceMap(const std::vector<int>& map, const std::vector<int>& keptNodes, int oldCount) {
  std::vector<int> newIndex(static_cast<std::size_t>(oldCount), -1);
  for (std::size_t k = 0; k < keptNodes.size(); ++k)
    newIndex[static_cast<std::size_t>(keptNodes[k])] = static_cast<int>(k);
  std::vector<int> restricted(map.size(), -1);
  for (std::size_t p = 0; p < map.size(); ++p) {
    if (map[p] >= 0 && map[p] < oldCount) restricted[p] = newIndex[static_cast<std::size_t>(map[p])];
  }
  return restricted;
}

int componentCount(const core::Skeleton& skeleton) {
  for (const auto& [a, b] : skeleton.edges) {
    if (a < 0 || b < 0 || a >= skeleton.nodeCount() || b >= skeleton.nodeCount()) return 1;
  }
  std::vector<int> component;
  return core::connectedComponents(skeleton, component);
}

std::string milliseconds(double value) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(value < 10 ? 1 : 0) << value;
  return out.str();
}

struct InputSummary {
  std::size_t points = 0;
  bool normals = false;
  int skeletonNodes = 0;
  std::size_t skeletonEdges = 0;
  int keptNodes = -1;     ///< nodes of the largest component, -1 without --largest-component
  std::string choice;     ///< the extraction's candidates (describeChoice), empty for a given skeleton
  std::size_t faces = 0;  ///< the mesh's triangles the extraction was given (0: a point cloud, or a given skeleton)
};

void printSummary(std::ostream& out, const DetectInputs& files, const InputSummary& input,
                  const core::DetectionResult& result) {
  const core::DetectionStats& s = result.stats;
  const core::StageTimings& t = result.timings;
  std::size_t selfRegions = 0;
  std::size_t pairRegions = 0;
  if (result.regions) {
    for (const core::Region& region : result.regions->regions) {
      (region.kind == core::RegionKind::Self ? selfRegions : pairRegions) += 1;
    }
  }
  out << "cloud        " << shownName(files.cloudPath) << ": " << input.points << " points"
      << (input.normals ? " with normals" : "") << '\n';
  out << "skeleton     "
      << (files.skeletonPath.empty()
              ? (input.faces > 0 ? "extracted (with the mesh's " + std::to_string(input.faces) + " triangles)"
                                 : std::string("extracted from the points"))
              : shownName(files.skeletonPath))
      << ": " << input.skeletonNodes << " nodes, " << input.skeletonEdges << " edges";
  if (input.keptNodes >= 0) out << " (largest component: " << input.keptNodes << " nodes)";
  out << '\n';
  if (!input.choice.empty()) out << "candidates   " << input.choice << '\n';
  out << "surface map  "
      << (files.mapPath                ? shownName(*files.mapPath)
          : files.skeletonPath.empty() ? std::string("the extraction's point -> node map")
                                       : std::string("nearest refined node"))
      << '\n';
  out << "refined      " << s.nodes << " nodes";
  if (result.skeleton) {
    out << " (spacing " << std::setprecision(4) << result.skeleton->refined.spacing;
    const int dropped = result.skeleton->refined.droppedNodes;
    if (dropped > 0) out << "; " << dropped << " input nodes closer than that dropped";
    out << ")";
  }
  out << "; " << s.terminals << " terminals, " << s.junctions << " junctions, " << s.branches << " branches\n";
  out << "samples      " << s.samples << '\n';
  out << "filters      " << s.candidatePairs << " candidates -> " << s.afterSimilarity << " similarity -> "
      << s.afterBranch << " branch -> " << s.afterProfile << " profile -> " << s.afterSupport << " support\n";
  out << "electors     " << s.afterSupport << " (" << s.electorPairs << " distinct node pairs)\n";
  out << "voting       " << s.symmetricPairs << " symmetric node pairs, " << s.axisNodes << " axis nodes\n";
  out << "SCM          " << s.scmNonZeros << " non-zeros, " << s.scmCoveredSamples << " of " << s.scmSamples
      << " samples covered";
  if (s.scmSamples < s.samples) out << " (the first " << s.scmSamples << " of " << s.samples << ", scm.max_samples)";
  out << '\n';
  out << "clusters     " << s.clusterCount;
  if (s.spectralClusters != s.clusterCount) out << " orbits (" << s.spectralClusters << " spectral clusters merged)";
  out << '\n';
  out << "regions      " << s.regions << " (" << selfRegions << " self-symmetric, " << pairRegions / 2 << " pairs of "
      << "mutually symmetric regions)\n";
  out << "point map    " << s.mappedSamples << " of " << s.samples << " samples mapped\n";
  if (result.confidence) {
    const core::MapConfidence& c = *result.confidence;
    out << "confidence   " << std::fixed << std::setprecision(2) << c.score << " estimated rate at 5%"
        << (c.poor ? " (POOR)" : "") << "; neighbour distortion " << c.distortion << ", involution " << c.involution
        << " x the sample spacing" << std::defaultfloat << '\n';
  }
  out << "time (ms)    preprocess " << milliseconds(t.preprocess) << ", electors " << milliseconds(t.electors)
      << ", vote " << milliseconds(t.vote) << ", SCM " << milliseconds(t.scm) << ", point map "
      << milliseconds(t.pointMap) << ", spectral " << milliseconds(t.spectral) << ", regions "
      << milliseconds(t.regions) << "; total " << milliseconds(t.total) << '\n';
  out << "wrote        " << shownName(files.outPath);
  if (files.labelsPath) out << ", " << shownName(*files.labelsPath);
  out << '\n';
}

int runDetect(const ParsedOptions& options) {
  DetectInputs files;
  files.cloudPath = options.value("cloud");
  files.skeletonPath = options.valueOr("skeleton", "");
  files.mapPath = options.optionalValue("map");
  files.paramsPath = options.optionalValue("params");
  files.outPath = options.value("out");
  files.labelsPath = options.optionalValue("labels");
  const bool quiet = options.has("quiet");
  const bool keepLargest = options.has("largest-component");
  if (files.skeletonPath.empty() && files.mapPath) throw UsageError("--map needs the --skeleton it belongs to");

  const std::vector<fs::path> protectedInputs = files.inputFiles();
  checkOutputPath(files.outPath, protectedInputs, "out");
  if (files.labelsPath) {
    checkOutputPath(*files.labelsPath, protectedInputs, "labels");
    if (sameFile(files.outPath, *files.labelsPath))
      throw UsageError("--out and --labels name the same file " + files.outPath);
    std::string extension = fs::path(*files.labelsPath).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension != ".ply" && !io::outputTarget(*files.labelsPath).nullDevice) {
      throw UsageError("--labels " + *files.labelsPath +
                       ": the labelled cloud is a PLY (per-point label, region, partner); name it .ply");
    }
  }

  const core::Params params = resolveParams(options);
  io::CloudReadOptions readOptions;
  readOptions.meshMode = parseMeshMode(options.valueOr("mesh-mode", "vertices"));
  readOptions.memoryLimit = io::availableMemory();

  auto inputs = std::make_shared<core::PipelineInputs>();
  std::string skeletonChoice;
  std::optional<core::SkeletonChoice> keptChoice;  // the candidates, for the result JSON (without the extraction)
  inputs->cloudName = files.cloudPath;
  inputs->skeletonName = files.skeletonPath;
  std::vector<std::array<int, 3>> triangles;  // a mesh's faces: the level-set skeleton's geodesics run on them
  inputs->cloud = io::readPointCloud(files.cloudPath, readOptions, files.skeletonPath.empty() ? &triangles : nullptr);
  if (files.skeletonPath.empty()) {
    // The detection on the whole cloud comes after the extraction; what of it grows with the cloud is checked
    // first, so that a cloud too large for the memory is refused before seconds of extraction, not after.
    const std::size_t samples =
        std::min<std::size_t>(static_cast<std::size_t>(std::max(params.sampling.sampleCount, 0)), inputs->cloud.size());
    core::checkDetectionMemory(core::estimateDetectionMemory(0, samples, params, inputs->cloud.size()),
                               io::availableMemory(), 0, false, samples, files.cloudPath, inputs->cloud.size(),
                               files.cloudPath);
    core::checkSampleWork(inputs->cloud.size(), params);  // settings the detection refuses by the sample count
    // No skeleton given: extract candidates (Cao et al. 2010's contraction with several seeds, and the level-set
    // skeleton, on a mesh's edges where the file has faces) and keep the one whose map is most trusted
    // (skeleton_choice.h); its point -> node map serves the SDF and the SCM.
    core::SkeletonChoice choice = extractWithProgress(inputs->cloud, files.cloudPath, params, quiet, &triangles);
    if (choice.status == core::Status::Cancelled) {
      std::cerr << "symskel: cancelled; nothing written\n";
      return kExitCancelled;
    }
    skeletonChoice = describeChoice(choice);
    inputs->skeleton = std::move(choice.extraction.skeleton);
    inputs->surfaceMap = std::move(choice.extraction.pointToNode);
    choice.extraction = core::SkeletonExtraction{};
    keptChoice = std::move(choice);
    inputs->skeletonName = files.cloudPath + " (extracted skeleton)";
  } else {
    inputs->skeleton = io::readSkeleton(files.skeletonPath);
  }

  InputSummary summary;
  summary.points = inputs->cloud.size();
  summary.normals = inputs->cloud.hasNormals();
  summary.skeletonNodes = inputs->skeleton.nodeCount();
  summary.skeletonEdges = inputs->skeleton.edges.size();
  summary.choice = skeletonChoice;
  summary.faces = triangles.size();
  if (files.mapPath) {
    inputs->surfaceMap = io::readSurfaceMap(*files.mapPath, inputs->cloud.size(), inputs->skeleton.nodeCount());
  }
  if (keepLargest) {
    std::vector<int> keptNodes;
    core::Skeleton largest = core::largestComponent(inputs->skeleton, &keptNodes);
    if (!inputs->surfaceMap.empty()) {
      inputs->surfaceMap = restrictSurfaceMap(inputs->surfaceMap, keptNodes, inputs->skeleton.nodeCount());
    }
    inputs->skeleton = std::move(largest);
    summary.keptNodes = inputs->skeleton.nodeCount();
  }
  if (files.mapPath) {
    // A map that sends the cloud to a few of the nodes (another skeleton's, or a broken one) gives every sample one
    // node's neighbourhood: the detection runs to a map that looks trustworthy and is not (every point to node 3:
    // confidence 1.00, 4 regions of the elephant's 6). Measured on the nodes kept; a point reaches one node, so a
    // skeleton of more nodes than points is measured against the points.
    std::vector<char> used(static_cast<std::size_t>(inputs->skeleton.nodeCount()), 0);
    for (const int node : inputs->surfaceMap) {
      if (node >= 0) used[static_cast<std::size_t>(node)] = 1;
    }
    const auto reached = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
    const std::size_t reachable = std::min(used.size(), inputs->cloud.size());
    if (!options.has("any-skeleton") && reachable >= 4 && 4 * reached < reachable) {
      throw InputError(*files.mapPath + ": it maps the cloud's points to only " + std::to_string(reached) + " of the " +
                       std::to_string(used.size()) +
                       " skeleton nodes (expected most nodes to receive points: is it the map of another skeleton?); "
                       "--any-skeleton runs anyway");
    }
  }

  // Several components are reported by the pipeline, with the flag that repairs them; so are nodes that all lie at
  // one point, which no flag runs (its message, not this one's "--any-skeleton runs anyway").
  if (!options.has("any-skeleton") && core::skeletonHasLength(inputs->skeleton, inputs->cloud.points) &&
      (keepLargest || componentCount(inputs->skeleton) <= 1) &&
      core::skeletonForeignToCloud(inputs->skeleton, inputs->cloud.points)) {
    // Another shape's skeleton, or one in other units, runs to a plausible-looking result that means nothing.
    const core::BoundingBox cloudBox = core::boundingBox(inputs->cloud.points);
    const core::BoundingBox nodeBox = core::boundingBox(inputs->skeleton.nodes);
    const double diagonal = std::max(cloudBox.diagonal(), 1e-300);
    const bool extracted = files.skeletonPath.empty();
    std::ostringstream what;
    what << std::setprecision(3)
         << (extracted ? files.cloudPath + ": the skeleton extracted from it does not fit it"
                       : files.skeletonPath + ": does not fit the cloud " + files.cloudPath)
         << " (its size is " << nodeBox.diagonal() / diagonal << " x the cloud's, its centre "
         << ((nodeBox.min + nodeBox.max) / 2 - (cloudBox.min + cloudBox.max) / 2).norm() / diagonal
         << " cloud diagonals from the cloud's; expected 0.01-2 x and inside the cloud's box): "
         << (extracted ? "is the cloud several separate pieces, or not a surface? --skeleton gives one"
                       : "another shape's skeleton, or other units?")
         << "; --any-skeleton runs anyway";
    throw InputError(what.str());
  }

  core::Pipeline pipeline;
  pipeline.setInputs(inputs);
  pipeline.setParams(params);
  pipeline.setMemoryLimit(io::availableMemory());
  ProgressLine progress(std::cerr, !quiet, stderrIsTerminal());
  core::DetectionResult result;
  try {
    result = pipeline.run(&progress);
  } catch (const InputError& error) {
    progress.finish();
    const std::string message = error.what();
    const int components = keepLargest ? 1 : componentCount(inputs->skeleton);
    if (components <= 1 || message.find("--largest-component") != std::string::npos) throw;
    printError(message);
    printHint("the skeleton " + files.skeletonPath + " has " + std::to_string(components) +
              " connected components; --largest-component keeps the largest one");
    return kExitInput;
  }
  // Ctrl-C from here on removes what is being written and ends the run (io::OutputGroup), not a flag.
  if (progress.release() || result.status == core::Status::Cancelled) {
    std::cerr << "symskel: cancelled; nothing written\n";
    return kExitCancelled;
  }

  io::ResultSource source{
      files.cloudPath, files.skeletonPath, files.mapPath.value_or(""), inputs->cloud.size(), {}, {}};
  // All outputs or none, as one commit: the labels first, the result JSON (naming them and this run) last, so
  // that a concurrent run or a kill never pairs a result with another run's labels unnoticed (io::OutputGroup).
  io::OutputGroup outputs;
  if (files.labelsPath) {
    source.labelsPath = *files.labelsPath;
    source.run = io::newRunId();
    io::PointAttributes attributes = io::labelledAttributes(inputs->cloud, result);
    attributes.comment = "symskel run " + source.run;
    io::writePointCloudPly(*files.labelsPath, inputs->cloud, attributes, protectedInputs, &outputs);
  }
  io::writeResultJson(files.outPath, result, source, protectedInputs, keptChoice ? &*keptChoice : nullptr, &outputs);
  outputs.commit();

  if (!quiet) printSummary(summaryStream({files.outPath, files.labelsPath}), files, summary, result);
  if (!quiet && result.confidence && result.confidence->poor) {
    printWarning(core::confidenceWarning(*result.confidence, files.skeletonPath.empty(), triangles.empty()));
  }
  return kExitOk;
}

}  // namespace

Command detectCommand() {
  Command command;
  command.name = "detect";
  command.summary = "detect intrinsic symmetry on a point cloud with its curve skeleton";
  command.description =
      "Runs the detection of Jiang et al. 2013 (refine the skeleton, select symmetry electors, vote for\n"
      "symmetric node pairs, build the symmetry correspondence matrix, cluster it spectrally, extract regions)\n"
      "and writes the result JSON (--out) and optionally a labelled PLY (--labels: per point label, region,\n"
      "partner, coloured by region). Parameters: the preset, then --params, then each --set in order;\n"
      "`symskel params` lists the names. A summary goes to stdout, progress to stderr.";
  command.options = {
      {"cloud", "FILE", "point cloud or mesh: .ply .xyz .pts .txt .csv .pcd .off .obj .stl", true},
      {"skeleton", "FILE",
       "curve skeleton: .cg .obj .ply .polylines.txt .swc .tgf .skeleton, or Kinect joints .csv .json; without it\n"
       "a skeleton is extracted first (see `symskel skeletonize`)"},
      {"map", "MAP.txt", "the extraction's point -> skeleton node map (one 0-based node per line, -1 none)"},
      {"params", "FILE.json", "parameter file (\"name\": value, optional \"preset\")"},
      {"preset", "default|paper", "base parameters: SymSkel's defaults or the paper as printed (default: default)"},
      {"set", "NAME=VALUE", "set one parameter, e.g. similarity.threshold=0.05", false, true},
      {"largest-component", "", "keep only the largest connected component of the skeleton"},
      {"any-skeleton", "",
       "run with a --skeleton that does not fit the cloud (its size or place), or a --map that reaches under a "
       "quarter of its nodes (refused otherwise)"},
      {"mesh-mode", "vertices|sample", "meshes: use the vertices (default) or area-weighted samples"},
      {"out", "RESULT.json", "the result file to write ('-': standard output, the summary then on stderr)", true},
      {"labels", "OUT.ply", "also write the cloud labelled and coloured by region"},
      {"quiet", "", "print neither progress nor summary (errors still go to stderr)"},
  };
  command.run = runDetect;
  return command;
}

}  // namespace symskel::cli
