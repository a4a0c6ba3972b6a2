// Extracts a curve skeleton of a point cloud (several candidates, the one whose symmetry map is most confident
// kept) and writes it as a .cg or .ply file, with each point's node.
//   extract_skeleton CLOUD OUT.cg        e.g. extract_skeleton elephant.obj elephant.cg
#include <symskel/core/skeleton_choice.h>
#include <symskel/io/cloud_io.h>
#include <symskel/io/skeleton_io.h>

#include <algorithm>
#include <exception>
#include <iostream>

namespace core = symskel::core;
namespace io = symskel::io;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: extract_skeleton CLOUD OUT.cg\n";
    return 2;
  }
  try {
    const core::PointCloud cloud = io::readPointCloud(argv[1]);
    const core::SkeletonChoice choice = core::chooseSkeleton(cloud, core::Params{});
    const core::SkeletonExtraction& kept = choice.extraction;
    io::writeSkeleton(argv[2], kept.skeleton);

    const core::SkeletonCandidate& candidate = choice.candidates[static_cast<std::size_t>(choice.chosen)];
    const auto unmapped = std::count(kept.pointToNode.begin(), kept.pointToNode.end(), -1);
    std::cout << "kept " << candidate.method << " skeleton of " << choice.candidates.size() << ": "
              << kept.skeleton.nodeCount() << " nodes, " << kept.skeleton.edges.size() << " edges, "
              << candidate.terminals << " terminals, confidence " << candidate.confidence << '\n'
              << cloud.size() - static_cast<std::size_t>(unmapped) << " of " << cloud.size()
              << " points mapped to a node\n";
    for (const std::string& note : kept.notes) std::cout << "note: " << note << '\n';
    std::cout << "wrote " << argv[2] << '\n';
  } catch (const std::exception& error) {
    std::cerr << "extract_skeleton: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
