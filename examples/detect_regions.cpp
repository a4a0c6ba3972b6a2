// Detects the intrinsic symmetry of a point cloud with its curve skeleton and prints each region with the input
// points it holds, then the map's confidence.
//   detect_regions CLOUD SKELETON        e.g. detect_regions elephant.obj elephant.tgf
#include <symskel/core/pipeline.h>
#include <symskel/io/cloud_io.h>
#include <symskel/io/skeleton_io.h>

#include <cstddef>
#include <exception>
#include <iostream>

namespace core = symskel::core;
namespace io = symskel::io;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: detect_regions CLOUD SKELETON\n";
    return 2;
  }
  try {
    core::PipelineInputs inputs;
    inputs.cloud = io::readPointCloud(argv[1]);
    inputs.skeleton = io::readSkeleton(argv[2]);
    const core::DetectionResult result = core::detectSymmetry(inputs, core::Params{});

    // A region lists sample indices; the sampling stage knows the input point of each sample.
    const std::vector<int>& pointOfSample = result.sampling->samples;
    for (const core::Region& region : result.regions->regions) {
      std::cout << "region " << region.id << ": ";
      if (region.kind == core::RegionKind::Self) {
        std::cout << "self-symmetric";
      } else {
        std::cout << "mirror of region " << region.partner;
      }
      std::cout << ", " << region.samples.size() << " samples, points";
      for (std::size_t k = 0; k < region.samples.size() && k < 8; ++k) {
        std::cout << ' ' << pointOfSample[static_cast<std::size_t>(region.samples[k])];
      }
      std::cout << (region.samples.size() > 8 ? " ...\n" : "\n");
    }
    std::cout << "confidence: estimated rate " << result.confidence->score
              << (result.confidence->poor ? " (poor)\n" : "\n");
  } catch (const std::exception& error) {
    std::cerr << "detect_regions: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
