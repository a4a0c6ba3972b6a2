// Paper §4.3 / Fig. 8: a human scan with a fitted Kinect skeleton. A cloud of limbs around the Kinect v1 T-pose of
// tests/data/joints (mirror-symmetric in x by construction) runs through the whole detection with the joint
// skeleton, and the symmetric node pairs it finds are the mirror pairs.
#include "symskel/core/pipeline.h"
#include "symskel/io/joint_skeleton.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace symskel {
namespace {

// Points on a cylinder of `radius` around every bone, about `perMetre` per metre of bone, plus a ball at the head.
core::PointCloud limbCloud(const core::Skeleton& skeleton, double radius, double perMetre, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  core::PointCloud cloud;
  for (const auto& [a, b] : skeleton.edges) {
    const core::Vec3 from = skeleton.nodes[a];
    const core::Vec3 axis = skeleton.nodes[b] - from;
    const core::Vec3 along = axis.normalized();
    const core::Vec3 side = along.unitOrthogonal();
    const core::Vec3 up = along.cross(side);
    const int count = static_cast<int>(axis.norm() * perMetre);
    for (int i = 0; i < count; ++i) {
      const double angle = 2 * M_PI * unit(rng);
      cloud.points.push_back(from + unit(rng) * axis + radius * (std::cos(angle) * side + std::sin(angle) * up));
    }
  }
  return cloud;
}

TEST(KinectSkeleton, ATPoseScanPairsItsLeftAndRightLimbs) {
  const io::JointSkeleton joints = io::readJointSkeleton(SYMSKEL_TEST_DATA "/joints/kinect_v1_tpose.joints.csv");
  ASSERT_EQ(joints.skeleton.nodeCount(), 20);
  core::PipelineInputs inputs;
  inputs.skeleton = joints.skeleton;
  inputs.cloud = limbCloud(joints.skeleton, 0.04, 8000, 3);
  const core::DetectionResult result = core::detectSymmetry(inputs, core::Params{});
  ASSERT_EQ(result.status, core::Status::Ok);
  const auto& nodes = result.skeleton->refined.skeleton.nodes;
  const double h = result.skeleton->refined.spacing;
  ASSERT_GE(result.votes->symmetricPairs.size(), 10u);
  std::size_t mirrored = 0;
  for (const core::VotedPair& voted : result.votes->symmetricPairs) {
    const core::Vec3 a = nodes[voted.pair.a];
    const core::Vec3 b = nodes[voted.pair.b];
    mirrored += (a - core::Vec3(-b.x(), b.y(), b.z())).norm() < 3 * h ? 1 : 0;
  }
  EXPECT_GE(static_cast<double>(mirrored), 0.9 * static_cast<double>(result.votes->symmetricPairs.size()));
  std::size_t pairRegions = 0;
  for (const core::Region& region : result.regions->regions) pairRegions += region.kind == core::RegionKind::Pair;
  EXPECT_GE(pairRegions, 4u);  // at least arms and legs, left and right
}

}  // namespace
}  // namespace symskel
