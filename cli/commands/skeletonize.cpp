// `symskel skeletonize`: a curve skeleton and its point -> node map for a cloud that has none (Cao et al. 2010,
// Laplacian-based contraction), for `symskel detect --skeleton ... --map ...` or any other tool.
#include "command.h"
#include "command_support.h"
#include "console.h"

#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/memory_limit.h"
#include "symskel/io/output.h"
#include "symskel/io/skeleton_io.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <vector>

namespace symskel::cli {
namespace {

namespace fs = std::filesystem;

int runSkeletonize(const ParsedOptions& options) {
  const std::string cloudPath = options.value("cloud");
  const std::string outPath = options.value("out");
  const auto mapPath = options.optionalValue("map");
  const bool quiet = options.has("quiet");
  std::vector<fs::path> inputs = {cloudPath};
  if (const auto params = options.optionalValue("params")) inputs.emplace_back(*params);
  checkOutputPath(outPath, inputs, "out");
  if (const std::string problem = io::skeletonWriteProblem(outPath); !problem.empty())
    throw UsageError("--out " + outPath + ": " + problem);
  if (mapPath) {
    checkOutputPath(*mapPath, inputs, "map");
    if (sameFile(outPath, *mapPath)) throw UsageError("--out and --map name the same file " + outPath);
  }
  const core::Params params = resolveParams(options);
  io::CloudReadOptions readOptions;
  readOptions.meshMode = parseMeshMode(options.valueOr("mesh-mode", "vertices"));
  readOptions.memoryLimit = io::availableMemory();
  std::vector<std::array<int, 3>> triangles;  // a mesh's faces serve the level-set candidate
  const core::PointCloud cloud = io::readPointCloud(cloudPath, readOptions, &triangles);

  const auto start = std::chrono::steady_clock::now();
  const core::SkeletonChoice choice = extractWithProgress(cloud, cloudPath, params, quiet, &triangles);
  const core::SkeletonExtraction& extraction = choice.extraction;
  if (choice.status == core::Status::Cancelled) {
    std::cerr << "symskel: cancelled; nothing written\n";
    return kExitCancelled;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  io::OutputGroup outputs;  // both or neither
  if (mapPath) io::writeSurfaceMap(*mapPath, extraction.pointToNode, inputs, &outputs);
  io::writeSkeleton(outPath, extraction.skeleton, inputs, &outputs);
  outputs.commit();

  if (!quiet) {
    std::ostream& summary = summaryStream({outPath, mapPath});
    const core::SkeletonTopology topology = core::analyseTopology(extraction.skeleton);
    summary << "cloud        " << shownName(cloudPath) << ": " << cloud.size() << " points\n";
    summary << "contraction  " << extraction.iterations << " iterations, area ratio " << extraction.areaRatio << '\n';
    summary << "skeleton     " << extraction.skeleton.nodeCount() << " nodes, " << extraction.skeleton.edges.size()
            << " edges, " << topology.terminals.size() << " terminal nodes, " << topology.junctions.size()
            << " junctions\n";
    if (const std::string line = describeChoice(choice); !line.empty()) summary << "candidates   " << line << '\n';
    for (const std::string& note : extraction.notes) summary << "note         " << note << '\n';
    summary << "time         " << seconds << " s\n";
    summary << "wrote        " << shownName(outPath);
    if (mapPath) summary << ", " << shownName(*mapPath);
    summary << '\n';
  }
  return kExitOk;
}

}  // namespace

Command skeletonizeCommand() {
  Command command;
  command.name = "skeletonize";
  command.summary = "extract a curve skeleton and its point -> node map from a point cloud";
  command.description =
      "Laplacian-based contraction (Cao, Tagliasacchi, Olson, Zhang, Su, SMI 2010): contracts the cloud to a thin\n"
      "shape, samples it with balls, collapses the ball graph to a 1D curve skeleton and re-centres the nodes.\n"
      "Writes the skeleton (--out: .cg or .ply) and optionally the map of each point to its node (--map), which\n"
      "`symskel detect --skeleton SKEL --map MAP` uses for the SDF and the SCM. The skeleton.* parameters of\n"
      "`symskel params` tune it.";
  command.options = {
      {"cloud", "FILE", "point cloud or mesh: .ply .xyz .pts .txt .csv .pcd .off .obj .stl", true},
      {"out", "SKEL.cg", "the skeleton to write (.cg or .ply)", true},
      {"map", "MAP.txt",
       "also write each point's skeleton node (one 0-based node per line, -1 none; '-': standard output)"},
      {"params", "FILE.json", "parameter file (\"name\": value, optional \"preset\")"},
      {"preset", "default|paper", "base parameters (default: default)"},
      {"set", "NAME=VALUE", "set one parameter, e.g. skeleton.sample_radius=0.03", false, true},
      {"mesh-mode", "vertices|sample", "meshes: use the vertices (default) or area-weighted samples"},
      {"quiet", "", "print neither progress nor summary (errors still go to stderr)"},
  };
  command.run = runSkeletonize;
  return command;
}

}  // namespace symskel::cli
