// Cuts a hole into a point cloud (the points within R of point INDEX), fills it from its symmetric counterpart
// (paper §4.6) and writes the completed cloud as PLY with a `synthesized` flag; prints how much of the removed
// surface the new points cover.
// R is a share of the bounding-box diagonal.
//   complete_hole CLOUD SKELETON INDEX R OUT.ply      e.g. complete_hole elephant.obj elephant.tgf 100 0.06 out.ply
#include <symskel/core/completion.h>
#include <symskel/core/error.h>
#include <symskel/core/pipeline.h>
#include <symskel/io/cloud_io.h>
#include <symskel/io/output.h>
#include <symskel/io/skeleton_io.h>

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace core = symskel::core;
namespace io = symskel::io;

int main(int argc, char** argv) {
  if (argc != 6) {
    std::cerr << "usage: complete_hole CLOUD SKELETON INDEX R OUT.ply\n";
    return 2;
  }
  try {
    const core::PointCloud full = io::readPointCloud(argv[1]);
    const std::size_t index = std::stoul(argv[3]);
    if (index >= full.size()) throw symskel::InputError(std::string(argv[3]) + ": no such point");
    const core::Vec3 centre = full.points[index];
    const double radius = full.points.empty() ? 0 : std::stod(argv[4]) * core::boundingBox(full.points).diagonal();

    // The scan with its hole: every point farther than `radius` from the centre.
    core::PipelineInputs inputs;
    std::vector<core::Vec3> removed;
    for (const core::Vec3& p : full.points) ((p - centre).norm() > radius ? inputs.cloud.points : removed).push_back(p);
    inputs.skeleton = io::readSkeleton(argv[2]);
    const core::DetectionResult detection = core::detectSymmetry(inputs, core::Params{});

    const core::Hole hole = core::Hole::sphere(centre, radius);
    const core::CompletionResult completion =
        core::completeHoles(core::completionInputs(inputs.cloud, detection), {hole}, core::Params{}.completion);
    std::vector<std::uint8_t> synthesized;
    const core::PointCloud completed = core::completedCloud(inputs.cloud, completion, &synthesized);
    io::PointAttributes attributes;
    attributes.synthesized = synthesized;
    io::writePointCloudPly(argv[5], completed, attributes);

    // Coverage: the share of the removed points with a new point within twice the hole's point spacing.
    const core::HoleCompletion& filled = completion.holes.front();
    std::size_t covered = 0;
    for (const core::Vec3& p : removed) {
      for (const core::Vec3& q : completion.points) {
        if ((p - q).norm() <= 2 * filled.spacing) {
          ++covered;
          break;
        }
      }
    }
    std::cout << "removed " << removed.size() << " points, added " << filled.pointsAdded << "; coverage "
              << (removed.empty() ? 0.0 : static_cast<double>(covered) / static_cast<double>(removed.size()))
              << "; wrote " << argv[5] << '\n';
  } catch (const std::exception& error) {
    std::cerr << "complete_hole: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
