// What the two joint-file readers (joint_skeleton.cpp: JSON and the public entry points; joint_skeleton_csv.cpp)
// share: a joint row as read, its assembly into a JointSkeleton of one SDK, and the name and value helpers.
// Internal to io: not installed.
#pragma once

#include "symskel/io/joint_skeleton.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io::joint_detail {

/// The most joints of one body: the largest SDK's (Azure Kinect).
inline constexpr std::size_t kMaxJoints = 32;

/// A set of SDKs as a bit mask (bit i: the SDK of number i).
using SdkSet = unsigned;

/// One joint as read, before the SDK is known.
struct JointRow {
  std::string name;                    ///< as written (named layouts), empty otherwise
  int index = -1;                      ///< SDK index: as written (indexed layouts) or the row's rank (positional)
  std::optional<core::Vec3> position;  ///< nothing: untracked
  std::size_t line = 0;
  std::string where;  ///< JSON: the path of the entry ("joints.SpineBase"), empty in CSV
};

enum class Keys { Names, Indices, Order };

/// `token` without one pair of enclosing double quotes.
std::string_view unquoted(std::string_view token);
/// Lower case, without an SDK prefix, without '_', ' ', '-' and '.': "JointType_HipCenter" -> "hipcenter".
std::string normalisedName(std::string_view raw);
/// The SDKs that have a joint of this normalised name.
SdkSet sdksWithJoint(const std::string& normalised);
/// A confidence or tracking state as a number (NotTracked 0 ... High 3), or nothing.
std::optional<double> confidenceOf(std::string_view token);
/// How the confidence column was expected, for messages.
extern const std::string_view kConfidenceExpected;
/// The joints of `rows` (keyed as `keys` says) in the SDK's order, checked for range and duplicates.
JointSkeleton assemble(std::vector<JointRow>& rows, Keys keys, std::optional<JointSdk> declared,
                       const std::string& file, std::size_t endLine);

/// The CSV layouts (joint_skeleton_csv.cpp).
JointSkeleton readCsv(std::string_view text, const std::string& file);

}  // namespace symskel::io::joint_detail
