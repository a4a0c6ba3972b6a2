// Joint skeletons of depth-camera body trackers (Kinect v1, Kinect v2, Azure Kinect) read from CSV or JSON, and
// their bone graphs built from each SDK's standard hierarchy, so that a human scan with a fitted Kinect skeleton
// runs through detection as in the paper's §4.3 and Fig. 8.
//
// Accepted layouts (blank lines and `#` comments are ignored in CSV; fields are separated by commas and/or
// spaces; joint names are case-insensitive, may carry a prefix `JointType_`, `JointType.`,
// `NUI_SKELETON_POSITION_` or `K4ABT_JOINT_`, and underscores, spaces and hyphens in them are ignored, so that
// `HIP_CENTER`, `HipCenter` and `JointType_HipCenter` are the same joint):
//  - CSV with a header naming the columns in any order: `joint` (or `name`) or `index` (or `id`, 0-based SDK
//    index), `x`, `y`, `z`, and optionally `confidence` (or `confidence_level`, `tracking_state`, `state`).
//    With names the SDK is the one whose names fit every row; with indices it is given by the row count.
//  - CSV without a header: rows `joint,x,y,z[,confidence]` (a name first), or rows `x,y,z[,confidence]` in SDK
//    order, one per joint: 20 rows are Kinect v1, 25 Kinect v2, 32 Azure Kinect.
//  - JSON `{"sdk": "kinect_v2", "joints": {"SpineBase": [x, y, z], ...}}` (named joints, "sdk" optional) or
//    `{"sdk": ..., "joints": [[x, y, z], ...]}` (SDK order; without "sdk" the count gives the SDK). A joint is
//    `[x, y, z]`, `[x, y, z, confidence]`, `{"x": .., "y": .., "z": .., "confidence": ..}`,
//    `{"position": [x, y, z], "confidence": ..}` or null.
//  - JSON of the Azure Kinect body-tracking offline_processor sample: `{"frames": [{"bodies": [{
//    "joint_positions": [[x, y, z] × 32], "joint_confidence": [c × 32] (optional)}]}]}`: the first body of the
//    first frame that has a body is read.
// A joint is untracked when its row or entry is missing, any coordinate is nan (CSV) or null (JSON), or its
// confidence / tracking state is 0 (Kinect v1 and v2 TrackingState: 0 not tracked, 1 inferred, 2 tracked;
// Azure k4abt_joint_confidence_level_t: 0 none, 1 low, 2 medium, 3 high; the words NotTracked, Inferred,
// Tracked, None, Low, Medium, High are accepted too). Untracked joints are dropped and their children attached
// to the nearest tracked ancestor.
// Coordinates are kept as given: the cloud must be in the same frame and units (Kinect v1 and v2 camera space:
// metres; the Azure Kinect sample's JSON: millimetres).
#pragma once

#include "symskel/core/types.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io {

enum class JointSdk {
  KinectV1,     ///< Kinect for Windows SDK 1.x, NUI_SKELETON_POSITION_INDEX: 20 joints
  KinectV2,     ///< Kinect for Windows SDK 2.0, JointType: 25 joints
  AzureKinect,  ///< Azure Kinect Body Tracking SDK, k4abt_joint_id_t: 32 joints
};

/// "kinect_v1", "kinect_v2" or "azure_kinect" (the JSON "sdk" values).
[[nodiscard]] std::string_view sdkId(JointSdk sdk);
/// "Kinect v1", "Kinect v2" or "Azure Kinect" (for messages).
[[nodiscard]] std::string_view sdkTitle(JointSdk sdk);
[[nodiscard]] int jointCount(JointSdk sdk);
/// The SDK's name of joint `joint` (0-based SDK index), e.g. "HIP_CENTER", "SpineBase", "PELVIS".
[[nodiscard]] std::string_view jointName(JointSdk sdk, int joint);
/// The parent of `joint` in the SDK's hierarchy, -1 for the root (the pelvis).
[[nodiscard]] int jointParent(JointSdk sdk, int joint);

struct JointSkeleton {
  JointSdk sdk = JointSdk::KinectV2;
  core::Skeleton skeleton;         ///< the tracked joints in SDK order; one edge (parent, child) per bone
  std::vector<int> jointOfNode;    ///< #nodes: the SDK index of each node's joint
  std::vector<int> droppedJoints;  ///< SDK indices of the untracked joints, ascending
};

/// The bone graph of `positions` (#jointCount(sdk), nothing for an untracked joint): tracked joints become
/// nodes, and each is joined to its nearest tracked ancestor. Throws InputError naming `source` if fewer than
/// 5 joints are tracked or the tracked joints do not form one tree (the root and a child of it untracked).
[[nodiscard]] JointSkeleton buildJointSkeleton(JointSdk sdk, const std::vector<std::optional<core::Vec3>>& positions,
                                               const std::string& source);

/// Reads a joint file in one of the layouts above: JSON if the name ends in .json or the first character is
/// `{`, CSV otherwise. Throws InputError "FILE:LINE: what" for malformed content, unknown or duplicate joints,
/// names of different SDKs, and a joint count that fits no SDK.
[[nodiscard]] JointSkeleton readJointSkeleton(const std::filesystem::path& path);
/// readJointSkeleton on the bytes of a file already in memory, `name` standing for its path.
[[nodiscard]] JointSkeleton parseJointSkeleton(std::string_view text, const std::string& name);

}  // namespace symskel::io
