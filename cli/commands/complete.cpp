// `symskel complete`: fills holes of a scan from their intrinsic symmetric counterparts (paper §4.6) and writes
// the completed scan with a per-point `synthesized` flag, plus an optional JSON report per hole.
#include "command.h"
#include "command_support.h"
#include "console.h"
#include "progress_line.h"

#include "symskel/core/completion.h"
#include "symskel/core/error.h"
#include "symskel/core/hole_finding.h"
#include "symskel/core/memory.h"
#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/core/surface_map.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/completed_cloud.h"
#include "symskel/io/memory_limit.h"
#include "symskel/io/output.h"
#include "symskel/io/parsing.h"
#include "symskel/io/result_io.h"
#include "symskel/io/skeleton_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

namespace symskel::cli {
namespace {

namespace fs = std::filesystem;
using OrderedJson = nlohmann::ordered_json;

/// A --hole as given: the parsed hole and, for indices, the file it came from.
struct HoleArgument {
  std::string text;
  core::Hole hole;
  std::string indexFile;  ///< empty for a sphere
};

/// "sphere:X,Y,Z,R" or "indices:FILE" (the file is read later, with the other inputs).
HoleArgument parseHole(const std::string& text) {
  HoleArgument argument;
  argument.text = text;
  const auto fail = [&](const std::string& what) {
    throw UsageError("--hole '" + text + "': " + what +
                     " (expected sphere:X,Y,Z,R with R > 0, or indices:FILE with one 0-based point index per line)");
  };
  if (text.rfind("indices:", 0) == 0) {
    argument.indexFile = text.substr(8);
    if (argument.indexFile.empty()) fail("no file after 'indices:'");
    argument.hole.kind = core::Hole::Kind::Indices;
    return argument;
  }
  if (text.rfind("sphere:", 0) != 0) fail("unknown kind");
  std::vector<double> numbers;
  std::string rest = text.substr(7);
  std::size_t start = 0;
  while (start <= rest.size()) {
    const std::size_t comma = std::min(rest.find(',', start), rest.size());
    const std::optional<double> value = io::parsing::toDouble(rest.substr(start, comma - start));
    if (!value || !std::isfinite(*value)) fail("'" + rest.substr(start, comma - start) + "' is not a finite number");
    numbers.push_back(*value);
    start = comma + 1;
  }
  if (numbers.size() != 4) fail("expected 4 numbers, found " + std::to_string(numbers.size()));
  if (!(numbers[3] > 0)) fail("the radius must be > 0");
  argument.hole = core::Hole::sphere(core::Vec3(numbers[0], numbers[1], numbers[2]), numbers[3]);
  return argument;
}

/// A found hole as the --hole argument that names it ("sphere:X,Y,Z,R", 6 significant digits).
std::string sphereText(const core::FoundHole& hole) {
  std::ostringstream out;
  out << std::setprecision(6) << "sphere:" << hole.centre.x() << ',' << hole.centre.y() << ',' << hole.centre.z() << ','
      << hole.radius;
  return out.str();
}

/// One 0-based point index per line (or separated by spaces / commas); '#' starts a comment.
std::vector<int> readIndexFile(const std::string& path) {
  const std::string text = io::parsing::readWholeFile(path, io::parsing::textLimits());
  io::parsing::LineReader reader(text, path, {.commas = true, .comment = '#'});
  std::vector<int> indices;
  while (reader.next()) {
    for (std::size_t i = 0; i < reader.size(); ++i) {
      const long long value = reader.integer(i, "a point index");
      if (value < 0) reader.fail("expected a point index >= 0, found " + std::to_string(value));
      if (value > std::numeric_limits<int>::max()) {
        reader.fail("point index " + std::to_string(value) + " is out of range (at most " +
                    std::to_string(std::numeric_limits<int>::max()) + ")");
      }
      indices.push_back(static_cast<int>(value));
    }
  }
  if (indices.empty()) io::parsing::fail(path, "expected at least one point index");
  return indices;
}

std::string noteText(core::CompletionNote note) {
  switch (note) {
    case core::CompletionNote::NoTargetNodes:
      return "no skeleton node lies in or near the hole";
    case core::CompletionNote::NoIntactPartner:
      return "part of the hole is out of reach of every node with an intact symmetric partner";
    case core::CompletionNote::PlaneUndetermined:
      return "a mirror plane was not fixed by the node pairs around it";
    case core::CompletionNote::IcpNoOverlap:
      return "too little overlap with the surface around the hole; ICP skipped";
    case core::CompletionNote::IcpNotImproved:
      return "ICP did not lower the residual; the skeleton transport was kept";
    case core::CompletionNote::NothingMissing:
      return "every transported point in the hole lies on existing surface";
    case core::CompletionNote::PoorFit:
      return "the carried surface does not fit the rim (ICP residual above completion.max_residual spacings): "
             "nothing added; a skeleton file, or the shape's own skeleton, may place it";
  }
  return "";
}

OrderedJson vectorJson(const core::Vec3& v) { return OrderedJson::array({v.x(), v.y(), v.z()}); }

OrderedJson reportJson(const std::vector<HoleArgument>& holes, const core::CompletionResult& completion,
                       const core::Params& params, const std::string& cloudPath, const std::string& skeletonSource,
                       const std::string& resultPath, std::size_t inputPoints, const std::string& outPath,
                       bool onlyNew) {
  OrderedJson report;
  report["format"] = "symskel-completion";
  report["version"] = 1;
  report["source"] = {
      {"cloud", cloudPath}, {"skeleton", skeletonSource}, {"result", resultPath}, {"points", inputPoints}};
  // The completion.* parameters as they were used, by their names in `symskel params`.
  OrderedJson settings = OrderedJson::object();
  for (const core::ParamInfo& info : core::parameterTable()) {
    if (info.name.rfind("completion.", 0) != 0) continue;
    std::visit([&](const auto& value) { settings[info.name] = value; }, info.get(params));
  }
  report["options"] = settings;
  report["output"] = {
      {"file", outPath}, {"only_new", onlyNew}, {"points", (onlyNew ? 0 : inputPoints) + completion.points.size()}};
  report["points_added"] = completion.points.size();
  OrderedJson list = OrderedJson::array();
  for (std::size_t h = 0; h < completion.holes.size(); ++h) {
    const core::HoleCompletion& hole = completion.holes[h];
    OrderedJson entry;
    entry["hole"] = holes[h].text;
    entry["centre"] = vectorJson(hole.centre);
    entry["radius"] = hole.radius;
    entry["spacing"] = hole.spacing;
    OrderedJson pairs = OrderedJson::array();
    for (const core::SourceTarget& pair : hole.pairs) {
      pairs.push_back(
          {{"source", pair.source}, {"target", pair.target}, {"votes", pair.votes}, {"plane_angle", pair.planeAngle}});
    }
    entry["node_pairs"] = pairs;
    entry["transported"] = hole.transported;
    entry["icp"] = {{"iterations", hole.icpIterations},
                    {"correspondences", hole.icpCorrespondences},
                    {"initial_residual", hole.initialResidual},
                    {"residual", hole.icpResidual}};
    entry["icp_residual"] = hole.icpResidual;
    entry["points_added"] = hole.pointsAdded;
    OrderedJson notes = OrderedJson::array();
    for (const core::CompletionNote note : hole.notes) notes.push_back(noteText(note));
    entry["notes"] = notes;
    list.push_back(entry);
  }
  report["holes"] = list;
  return report;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// Fails before any work for an output that would replace an input, exists without --force, or lies in a
/// missing folder.
void checkNewOutput(const std::string& path, const std::vector<fs::path>& inputs, const std::string& option,
                    bool force) {
  checkOutputPath(path, inputs, option);
  std::error_code error;
  if (!force && path != "-" && fs::exists(path, error)) {
    throw OutputError(path + " exists; pass --force to replace it (--" + option + ")");
  }
}

int runComplete(const ParsedOptions& options) {
  const std::string cloudPath = options.value("cloud");
  const std::optional<std::string> skeletonPath = options.optionalValue("skeleton");
  const std::optional<std::string> resultPath = options.optionalValue("result");
  const std::string holesMode = options.valueOr("holes", "");
  if (!holesMode.empty() && holesMode != "auto" && holesMode != "list") {
    throw UsageError("--holes expects 'auto' or 'list', got '" + holesMode + "'");
  }
  const bool listOnly = holesMode == "list";
  if (holesMode.empty() && !options.has("hole")) {
    throw UsageError("missing --hole sphere:X,Y,Z,R|indices:FILE or --holes auto|list (see 'symskel complete --help')");
  }
  if (!listOnly && !options.has("out")) {
    throw UsageError("missing required option --out COMPLETED.ply (see 'symskel complete --help')");
  }
  if (!holesMode.empty() && options.has("result")) {
    throw UsageError("--holes " + holesMode +
                     " needs the point map of a detection run here: give --skeleton or "
                     "nothing, not --result");
  }
  const std::string outPath = options.valueOr("out", "");
  const std::optional<std::string> reportPath = options.optionalValue("report");
  const bool onlyNew = options.has("only-new");
  const bool force = options.has("force");
  const bool quiet = options.has("quiet");

  std::vector<HoleArgument> holes;
  for (const std::string& text : options.values("hole")) holes.push_back(parseHole(text));
  const std::string outExtension = lowerExtension(outPath);
  if (!listOnly && outExtension != ".ply" && outExtension != ".xyz" && outExtension != ".pcd") {
    throw UsageError("--out " + outPath + ": expected a .ply, .xyz or .pcd file name");
  }
  if (reportPath && *reportPath != "-" && lowerExtension(*reportPath) != ".json") {
    throw UsageError("--report " + *reportPath + ": expected a .json file name");
  }
  const core::Params params = resolveParams(options);  // the detection's parameters and completion.*

  std::vector<fs::path> inputs = {cloudPath};
  if (skeletonPath) inputs.emplace_back(*skeletonPath);
  if (resultPath) inputs.emplace_back(*resultPath);
  if (const auto file = options.optionalValue("params")) inputs.emplace_back(*file);
  for (const HoleArgument& hole : holes) {
    if (!hole.indexFile.empty()) inputs.emplace_back(hole.indexFile);
  }
  if (!listOnly) checkNewOutput(outPath, inputs, "out", force);
  if (reportPath && !listOnly) {
    checkNewOutput(*reportPath, inputs, "report", force);
    if (sameFile(outPath, *reportPath)) throw UsageError("--out and --report name the same file " + outPath);
  }

  io::CloudReadOptions readOptions;
  readOptions.meshMode = parseMeshMode(options.valueOr("mesh-mode", "vertices"));
  readOptions.memoryLimit = io::availableMemory();
  const core::PointCloud cloud = io::readPointCloud(cloudPath, readOptions);
  std::vector<core::Hole> coreHoles;
  for (HoleArgument& hole : holes) {
    if (!hole.indexFile.empty()) hole.hole = core::Hole::fromIndices(readIndexFile(hole.indexFile));
    for (const int index : hole.hole.indices) {
      if (static_cast<std::size_t>(index) >= cloud.size()) {
        throw InputError(hole.indexFile + ": point index " + std::to_string(index) + " is out of range (" + cloudPath +
                         " has " + std::to_string(cloud.size()) + " points)");
      }
    }
    coreHoles.push_back(hole.hole);
  }

  // The skeleton and node pairs: from a stored result, or a detection run here up to the vote.
  core::Skeleton storedSkeleton;
  std::vector<int> pointToNode;
  std::vector<core::VotedPair> storedPairs;
  std::vector<int> storedAxis;
  core::DetectionResult detection;
  core::CompletionInputs completionInputs;
  std::string skeletonSource;
  ProgressLine progress(std::cerr, !quiet, stderrIsTerminal());
  if (resultPath) {
    const io::StoredResult stored = io::readResultJson(*resultPath);
    if (stored.source.pointCount != 0 && stored.source.pointCount != cloud.size()) {
      throw InputError(*resultPath + ": the detection ran on " + std::to_string(stored.source.pointCount) +
                       " points, but " + cloudPath + " has " + std::to_string(cloud.size()));
    }
    storedSkeleton = stored.skeleton;
    for (const int k : stored.axisNodes) {
      if (k < 0 || k >= storedSkeleton.nodeCount()) {
        throw InputError(*resultPath + ": key 'axis_nodes': node " + std::to_string(k) + " is out of range for " +
                         std::to_string(storedSkeleton.nodeCount()) + " nodes");
      }
    }
    storedAxis = stored.axisNodes;
    core::validateSkeleton(storedSkeleton, *resultPath + " (skeleton)");
    pointToNode = core::nearestNodeMap(cloud.points, storedSkeleton.nodes);
    for (const auto& [a, b, votes] : stored.symmetricNodePairs) {
      const int i = static_cast<int>(a);
      const int j = static_cast<int>(b);
      if (i < 0 || j < 0 || i >= storedSkeleton.nodeCount() || j >= storedSkeleton.nodeCount()) {
        throw InputError(*resultPath + ": key 'symmetric_node_pairs': node " + std::to_string(std::max(i, j)) +
                         " is out of range for " + std::to_string(storedSkeleton.nodeCount()) + " nodes");
      }
      storedPairs.push_back({core::makePair(i, j), votes});
    }
    completionInputs.cloud = &cloud;
    completionInputs.skeleton = &storedSkeleton;
    completionInputs.pointToNode = &pointToNode;
    completionInputs.symmetricPairs = &storedPairs;
    completionInputs.axisNodes = &storedAxis;
    skeletonSource = *resultPath + " (refined skeleton)";
  } else {
    auto pipelineInputs = std::make_shared<core::PipelineInputs>();
    pipelineInputs->cloud = cloud;
    pipelineInputs->cloudName = cloudPath;
    if (skeletonPath) {
      pipelineInputs->skeleton = io::readSkeleton(*skeletonPath);
      pipelineInputs->skeletonName = *skeletonPath;
      skeletonSource = *skeletonPath;
    } else {
      core::SkeletonChoice choice = extractWithProgress(cloud, cloudPath, params, quiet);
      core::SkeletonExtraction& extraction = choice.extraction;
      if (choice.status == core::Status::Cancelled) {
        std::cerr << "symskel: cancelled; nothing written\n";
        return kExitCancelled;
      }
      pipelineInputs->skeleton = std::move(extraction.skeleton);
      pipelineInputs->surfaceMap = std::move(extraction.pointToNode);
      pipelineInputs->skeletonName = cloudPath + " (extracted skeleton)";
      skeletonSource = "extracted (Cao et al. 2010)";
    }
    core::Pipeline pipeline;
    pipeline.setInputs(pipelineInputs);
    pipeline.setParams(params);
    // The completion's own arrays come after the detection's and grow with the cloud (core::kCompletionBytesPerPoint):
    // they are set aside from the limit first, the detection checked against what remains.
    const std::uint64_t limit = io::availableMemory();
    const std::uint64_t completionBytes = core::kCompletionBytesPerPoint * cloud.size();
    if (limit != 0 && completionBytes >= limit) {
      throw InputError(cloudPath + ": " + std::to_string(cloud.size()) + " points: the completion needs about " +
                       core::formatBytes(completionBytes) +
                       " of memory besides the detection (the carried surface, its ICP and the completed cloud), " +
                       core::availableText(limit) + "; use a subsampled cloud");
    }
    pipeline.setMemoryLimit(limit == 0 ? 0 : limit - completionBytes);
    // Through the point map: its pairs pair the hole's nodes and carry the surface (CompletionOptions).
    // A refusal by the detection's memory check says what was set aside for the completion.
    const auto withReserve = [&](const std::exception& error) {
      const std::string message = error.what();
      return message.find(" of memory, ") == std::string::npos
                 ? message
                 : message + " (after the " + core::formatBytes(completionBytes) + " the completion needs)";
    };
    try {
      detection = pipeline.run(&progress, core::Stage::PointMap);
    } catch (const ParameterError& error) {
      throw ParameterError(withReserve(error));
    } catch (const InputError& error) {
      throw InputError(withReserve(error));
    }
    if (detection.status == core::Status::Cancelled) {
      progress.finish();
      std::cerr << "symskel: cancelled; nothing written\n";
      return kExitCancelled;
    }
    completionInputs = core::completionInputs(cloud, detection);
  }

  // --holes: the holes the symmetry reveals (core/hole_finding.h), after those given.
  if (!holesMode.empty()) {
    const std::vector<core::FoundHole> found = core::findHoles(cloud, detection);
    if (listOnly) {
      progress.finish();
      std::cout << found.size() << (found.size() == 1 ? " hole" : " holes") << " found in " << shownName(cloudPath)
                << " (largest first; after each --hole argument, how many points lack their mirror image):\n";
      for (const core::FoundHole& hole : found) {
        std::cout << "--hole " << sphereText(hole) << "    # " << hole.witnesses.size() << " points\n";
      }
      return kExitOk;
    }
    // The largest first, as many as one completion fills with the holes given (core::kMaxHoles).
    const std::size_t room = core::kMaxHoles > coreHoles.size() ? core::kMaxHoles - coreHoles.size() : 0;
    if (found.size() > room) {
      printWarning(cloudPath + ": " + std::to_string(found.size()) + " holes found; the " + std::to_string(room) +
                   " largest are filled (at most " + std::to_string(core::kMaxHoles) +
                   " a run; --holes list shows them all)");
    }
    for (const core::FoundHole& hole : found) {
      if (holes.size() >= core::kMaxHoles) break;
      HoleArgument argument;
      argument.text = "auto " + sphereText(hole) + " (" + std::to_string(hole.witnesses.size()) + " points)";
      argument.hole = hole.hole();
      holes.push_back(argument);
      coreHoles.push_back(argument.hole);
    }
    if (found.empty() && coreHoles.empty()) {
      progress.finish();
      std::cerr << "symskel: " << shownName(cloudPath)
                << ": no hole found (every part's mirror image is present); nothing written\n";
      return kExitOk;
    }
  }

  const core::CompletionResult completion =
      core::completeHoles(completionInputs, coreHoles, params.completion, &progress);
  // Ctrl-C from here on removes what is being written and ends the run (io::OutputGroup), not a flag.
  if (progress.release() || completion.status == core::Status::Cancelled) {
    std::cerr << "symskel: cancelled; nothing written\n";
    return kExitCancelled;
  }

  std::vector<std::uint8_t> synthesized;
  core::PointCloud output;
  if (onlyNew) {
    output.points = completion.points;
    output.normals = completion.normals;
    if (cloud.hasColors()) {
      for (const int source : completion.sourcePoint) output.colors.push_back(cloud.colors[source]);
    }
    synthesized.assign(output.size(), 1);
  } else {
    output = core::completedCloud(cloud, completion, &synthesized);
  }
  io::OutputGroup outputs;  // all outputs or none, the report (naming the cloud) last
  io::writeFlaggedCloud(outPath, output, synthesized, inputs, io::XyzLayout::Flagged, &outputs);
  if (reportPath) {
    const OrderedJson report = reportJson(holes, completion, params, cloudPath, skeletonSource, resultPath.value_or(""),
                                          cloud.size(), outPath, onlyNew);
    io::writeFileAtomically(
        *reportPath,
        [&](std::ostream& out) { out << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n'; },
        inputs, &outputs);
  }
  outputs.commit();

  if (!quiet) {
    std::ostream& summary = summaryStream({outPath, reportPath});
    summary << "cloud        " << shownName(cloudPath) << ": " << cloud.size() << " points"
            << (cloud.hasNormals() ? " with normals" : "") << '\n';
    summary << "skeleton     " << skeletonSource << '\n';
    for (std::size_t h = 0; h < completion.holes.size(); ++h) {
      const core::HoleCompletion& hole = completion.holes[h];
      summary << "hole " << std::setw(2) << h + 1 << "      " << holes[h].text << ": " << hole.pairs.size()
              << " node pairs, " << hole.transported << " points transported, ICP residual " << std::setprecision(4)
              << hole.icpResidual << " (from " << hole.initialResidual << ", " << hole.icpIterations << " iterations), "
              << hole.pointsAdded << " points added\n";
      for (const core::CompletionNote note : hole.notes) summary << "note         " << noteText(note) << '\n';
    }
    summary << "wrote        " << shownName(outPath) << " (" << output.size() << " points, " << completion.points.size()
            << " synthesized)";
    if (reportPath) summary << ", " << shownName(*reportPath);
    summary << '\n';
  }
  return kExitOk;
}

}  // namespace

Command completeCommand() {
  Command command;
  command.name = "complete";
  command.summary = "fill holes of a scan from their symmetric counterparts (paper section 4.6)";
  command.description =
      "Detects the symmetric skeleton node pairs (or reads them from --result), then for each --hole carries the\n"
      "points of the intact partner nodes over: mirrored about a plane containing the skeleton tangent, moved\n"
      "along the skeleton with rotation-minimising frames, blended over neighbouring nodes, aligned by ICP to the\n"
      "surface around the hole, and kept where they fill missing surface at the cloud's density. The output holds\n"
      "every input point unchanged followed by the new points, with a per-point 'synthesized' flag (PLY property,\n"
      "last XYZ / PCD column). With --result, the result's refined skeleton is used. Detection parameters as in\n"
      "`symskel detect`; completion settings as --set completion.NAME=VALUE (band, minBand, minSourcePoints,\n"
      "window, windowGrowth, determinacy, tangent, blend, icp, icpIterations, icpReject, icpTolerance, keep,\n"
      "smooth, minGap, thinning; see core/completion.h). --holes auto finds the holes itself: points whose mirror\n"
      "image (the reflection the point map fitted at their node) lands where the cloud has no points\n"
      "(core/hole_finding.h); --holes list prints them as --hole arguments to choose from.";
  command.options = {
      {"cloud", "FILE", "the incomplete point cloud or mesh: .ply .xyz .pts .txt .csv .pcd .off .obj .stl", true},
      {"skeleton", "FILE", "its curve skeleton (formats as for detect); without it and --result one is extracted"},
      {"result", "RESULT.json", "a `symskel detect` result for this cloud: skips the detection"},
      {"hole", "sphere:X,Y,Z,R|indices:FILE",
       "a missing region: a ball, or a file of 0-based indices of points bordering or in the hole", false, true},
      {"holes", "auto|list",
       "find the holes from the symmetry (parts whose mirror image is missing): auto fills them all (with any "
       "--hole), list prints each as a --hole argument and writes nothing"},
      {"params", "FILE.json", "detection parameter file"},
      {"preset", "default|paper", "base detection parameters (default: default)"},
      {"set", "NAME=VALUE", "set a detection parameter, or a completion setting completion.NAME", false, true},
      {"mesh-mode", "vertices|sample", "meshes: use the vertices (default) or area-weighted samples"},
      {"out", "COMPLETED.ply",
       "the completed scan: .ply, .xyz or .pcd (never an input; existing needs --force); required but with "
       "--holes list"},
      {"report", "REPORT.json", "per hole: node pairs used, ICP residual, points added ('-': standard output)"},
      {"only-new", "", "write only the synthesized points"},
      {"force", "", "replace existing --out / --report files"},
      {"quiet", "", "print neither progress nor summary (errors still go to stderr)"},
  };
  command.run = runComplete;
  return command;
}

}  // namespace symskel::cli
