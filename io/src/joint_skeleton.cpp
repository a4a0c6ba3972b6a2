#include "symskel/io/joint_skeleton.h"

#include "symskel/core/error.h"
#include "symskel/io/parsing.h"

#include "joint_rows.h"
#include "json_support.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <span>
#include <variant>

namespace symskel::io {

namespace joint_detail {

using parsing::excerpt;
using parsing::fail;
using parsing::failAtLine;
using parsing::LineReader;
using Json = nlohmann::json;

/// A JSON value for a message, quoted as excerpt() quotes text: 'VALUE' (cut, never serialised whole).
std::string quotedJson(const Json& value) {
  std::string quoted(1, '\'');  // built in place: GCC 12 warns falsely on "'" + std::string
  quoted += json_support::excerpt(value);
  quoted += '\'';
  return quoted;
}

struct JointInfo {
  std::string_view name;
  int parent = -1;
};

// NUI_SKELETON_POSITION_INDEX and the bone hierarchy of NuiSkeletonCalculateBoneOrientations (Kinect for
// Windows SDK 1.8).
constexpr std::array<JointInfo, 20> kKinectV1{{
    {"HIP_CENTER", -1}, {"SPINE", 0},       {"SHOULDER_CENTER", 1}, {"HEAD", 2},           {"SHOULDER_LEFT", 2},
    {"ELBOW_LEFT", 4},  {"WRIST_LEFT", 5},  {"HAND_LEFT", 6},       {"SHOULDER_RIGHT", 2}, {"ELBOW_RIGHT", 8},
    {"WRIST_RIGHT", 9}, {"HAND_RIGHT", 10}, {"HIP_LEFT", 0},        {"KNEE_LEFT", 12},     {"ANKLE_LEFT", 13},
    {"FOOT_LEFT", 14},  {"HIP_RIGHT", 0},   {"KNEE_RIGHT", 16},     {"ANKLE_RIGHT", 17},   {"FOOT_RIGHT", 18},
}};

// JointType and the bones drawn by the SDK 2.0 BodyBasics sample (the thumb hangs from the wrist, the hand tip
// from the hand). SpineShoulder (20) comes after the limbs in the enum but is the parent of the neck and
// shoulders.
constexpr std::array<JointInfo, 25> kKinectV2{{
    {"SpineBase", -1},    {"SpineMid", 0},    {"Neck", 20},      {"Head", 2},           {"ShoulderLeft", 20},
    {"ElbowLeft", 4},     {"WristLeft", 5},   {"HandLeft", 6},   {"ShoulderRight", 20}, {"ElbowRight", 8},
    {"WristRight", 9},    {"HandRight", 10},  {"HipLeft", 0},    {"KneeLeft", 12},      {"AnkleLeft", 13},
    {"FootLeft", 14},     {"HipRight", 0},    {"KneeRight", 16}, {"AnkleRight", 17},    {"FootRight", 18},
    {"SpineShoulder", 1}, {"HandTipLeft", 7}, {"ThumbLeft", 6},  {"HandTipRight", 11},  {"ThumbRight", 10},
}};

// k4abt_joint_id_t and the joint hierarchy table of the Azure Kinect Body Tracking SDK documentation.
constexpr std::array<JointInfo, 32> kAzureKinect{{
    {"PELVIS", -1},       {"SPINE_NAVEL", 0},    {"SPINE_CHEST", 1},     {"NECK", 2},         {"CLAVICLE_LEFT", 2},
    {"SHOULDER_LEFT", 4}, {"ELBOW_LEFT", 5},     {"WRIST_LEFT", 6},      {"HAND_LEFT", 7},    {"HANDTIP_LEFT", 8},
    {"THUMB_LEFT", 7},    {"CLAVICLE_RIGHT", 2}, {"SHOULDER_RIGHT", 11}, {"ELBOW_RIGHT", 12}, {"WRIST_RIGHT", 13},
    {"HAND_RIGHT", 14},   {"HANDTIP_RIGHT", 15}, {"THUMB_RIGHT", 14},    {"HIP_LEFT", 0},     {"KNEE_LEFT", 18},
    {"ANKLE_LEFT", 19},   {"FOOT_LEFT", 20},     {"HIP_RIGHT", 0},       {"KNEE_RIGHT", 22},  {"ANKLE_RIGHT", 23},
    {"FOOT_RIGHT", 24},   {"HEAD", 3},           {"NOSE", 26},           {"EYE_LEFT", 26},    {"EAR_LEFT", 26},
    {"EYE_RIGHT", 26},    {"EAR_RIGHT", 26},
}};

constexpr std::array<JointSdk, 3> kSdks{JointSdk::KinectV1, JointSdk::KinectV2, JointSdk::AzureKinect};
static_assert(kMaxJoints == kAzureKinect.size());
constexpr int kMinTrackedJoints = 5;

std::span<const JointInfo> jointTable(JointSdk sdk) {
  switch (sdk) {
    case JointSdk::KinectV1:
      return kKinectV1;
    case JointSdk::KinectV2:
      return kKinectV2;
    case JointSdk::AzureKinect:
      return kAzureKinect;
  }
  return {};
}

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::string_view unquoted(std::string_view token) {
  if (token.size() >= 2 && token.front() == '"' && token.back() == '"') return token.substr(1, token.size() - 2);
  return token;
}

/// Lower case, without an SDK prefix, without '_', ' ', '-' and '.': "JointType_HipCenter" -> "hipcenter".
std::string normalisedName(std::string_view raw) {
  std::string name = lowercase(unquoted(raw));
  for (const std::string_view prefix : {"nui_skeleton_position_", "k4abt_joint_", "jointtype_", "jointtype."}) {
    if (name.starts_with(prefix)) {
      name.erase(0, prefix.size());
      break;
    }
  }
  std::erase_if(name, [](char c) { return c == '_' || c == ' ' || c == '-' || c == '.'; });
  return name;
}

int findJoint(JointSdk sdk, const std::string& normalised) {
  const std::span<const JointInfo> table = jointTable(sdk);
  for (std::size_t j = 0; j < table.size(); ++j) {
    if (normalisedName(table[j].name) == normalised) return static_cast<int>(j);
  }
  return -1;
}

constexpr SdkSet kAllSdks = 0b111;

SdkSet sdkBit(JointSdk sdk) { return 1u << static_cast<unsigned>(sdk); }

SdkSet sdksWithJoint(const std::string& normalised) {
  SdkSet set = 0;
  for (const JointSdk sdk : kSdks) {
    if (findJoint(sdk, normalised) >= 0) set |= sdkBit(sdk);
  }
  return set;
}

std::string sdkList(SdkSet set) {
  std::string out;
  for (const JointSdk sdk : kSdks) {
    if ((set & sdkBit(sdk)) == 0) continue;
    if (!out.empty()) out += " and ";
    out += sdkTitle(sdk);
  }
  return out;
}

std::optional<JointSdk> sdkOfCount(std::size_t count) {
  for (const JointSdk sdk : kSdks) {
    if (static_cast<std::size_t>(jointCount(sdk)) == count) return sdk;
  }
  return std::nullopt;
}

/// A confidence level or tracking state: a number >= 0, or one of the SDKs' words for one. 0 = not tracked.
std::optional<double> confidenceOf(std::string_view token) {
  if (const std::optional<double> value = parsing::toDouble(token)) {
    if (std::isfinite(*value) && *value >= 0) return value;
    return std::nullopt;
  }
  const std::string word = normalisedName(token);
  if (word == "nottracked" || word == "none") return 0.0;
  if (word == "inferred" || word == "low") return 1.0;
  if (word == "tracked" || word == "medium") return 2.0;
  if (word == "high") return 3.0;
  return std::nullopt;
}

const std::string_view kConfidenceExpected =
    "a confidence or tracking state (a number >= 0, or NotTracked, Inferred, Tracked, None, Low, Medium, High)";

[[noreturn]] void failAtRow(const std::string& file, const JointRow& row, const std::string& what) {
  failAtLine(file, row.line, row.where.empty() ? what : row.where + ": " + what);
}

/// The SDK whose joint names fit every row (or `declared`); fails at the first row that fits none.
JointSdk sdkOfNames(const std::vector<JointRow>& rows, std::optional<JointSdk> declared, const std::string& file,
                    std::size_t endLine) {
  SdkSet candidates = declared ? sdkBit(*declared) : kAllSdks;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const JointRow& row = rows[r];
    const SdkSet fits = sdksWithJoint(normalisedName(row.name));
    if (fits == 0) {
      failAtRow(file, row,
                "unknown joint " + excerpt(row.name) +
                    ": expected a Kinect v1, Kinect v2 or Azure Kinect joint name (e.g. HIP_CENTER, SpineBase, "
                    "PELVIS)");
    }
    if ((candidates & fits) == 0) {
      if (declared) {
        failAtRow(file, row,
                  "joint " + excerpt(row.name) + " belongs to " + sdkList(fits) +
                      ", but the file declares \"sdk\": \"" + std::string(sdkId(*declared)) + "\"");
      }
      std::string example;
      for (std::size_t e = 0; e < r && example.empty(); ++e) {
        if ((sdksWithJoint(normalisedName(rows[e].name)) & fits) == 0) {
          example = " (e.g. " + excerpt(rows[e].name) + " on line " + std::to_string(rows[e].line) + ")";
        }
      }
      failAtRow(file, row,
                "joint " + excerpt(row.name) + " belongs to " + sdkList(fits) +
                    ", but the joints before it belong to " + sdkList(candidates) + example +
                    ": expected the names of one SDK");
    }
    candidates &= fits;
  }
  if (std::has_single_bit(candidates)) return kSdks[std::countr_zero(candidates)];
  // Every SDK's root has a name of its own, so several candidates remain only without the root.
  failAtLine(file, endLine,
             "cannot tell the SDK from the joint names: they fit " + sdkList(candidates) +
                 "; expected the root joint among them (HIP_CENTER, SpineBase or PELVIS)");
}

/// The joints of `rows` (keyed as `keys` says) in the SDK's order, checked for range and duplicates.
JointSkeleton assemble(std::vector<JointRow>& rows, Keys keys, std::optional<JointSdk> declared,
                       const std::string& file, std::size_t endLine) {
  if (rows.empty()) failAtLine(file, endLine, "expected joint rows, found none");
  JointSdk sdk{};
  if (keys == Keys::Names) {
    sdk = sdkOfNames(rows, declared, file, endLine);
    for (JointRow& row : rows) row.index = findJoint(sdk, normalisedName(row.name));
  } else if (declared) {
    sdk = *declared;
    if (keys == Keys::Order && rows.size() != static_cast<std::size_t>(jointCount(sdk))) {
      failAtLine(file, endLine,
                 "expected " + std::to_string(jointCount(sdk)) + " " + std::string(sdkTitle(sdk)) +
                     " joints in SDK order, found " + std::to_string(rows.size()));
    }
  } else {
    const std::optional<JointSdk> byCount = sdkOfCount(rows.size());
    if (!byCount) {
      failAtLine(file, endLine,
                 "expected 20 (Kinect v1), 25 (Kinect v2) or 32 (Azure Kinect) joints" +
                     std::string(keys == Keys::Order ? " in SDK order" : " (untracked ones with confidence 0)") +
                     ", found " + std::to_string(rows.size()));
    }
    sdk = *byCount;
  }
  const int count = jointCount(sdk);
  std::vector<std::optional<core::Vec3>> positions(count);
  std::vector<std::size_t> firstLine(count, 0);
  for (const JointRow& row : rows) {
    if (row.index < 0 || row.index >= count) {
      failAtRow(file, row,
                "joint index " + std::to_string(row.index) + " is out of range: expected 0 ... " +
                    std::to_string(count - 1) + " for the " + std::string(sdkTitle(sdk)) + "'s " +
                    std::to_string(count) + " joints");
    }
    if (firstLine[row.index] != 0) {
      failAtRow(file, row,
                "joint " + std::string(jointName(sdk, row.index)) + " is given twice (first on line " +
                    std::to_string(firstLine[row.index]) + ")");
    }
    firstLine[row.index] = row.line;
    positions[row.index] = row.position;
  }
  return buildJointSkeleton(sdk, positions, file);
}

// ---- JSON --------------------------------------------------------------------------------------------------

using JsonStep = std::variant<std::string, std::size_t>;
using JsonPath = std::vector<JsonStep>;

std::string pathText(const JsonPath& path) {
  std::string out;
  for (const JsonStep& step : path) {
    if (const auto* key = std::get_if<std::string>(&step)) {
      if (!out.empty()) out += '.';
      // A key of the file is user text: one that the excerpt would cut or escape is shown as the excerpt.
      const std::string quoted = quotedExcerpt(*key);
      out += quoted.size() == key->size() + 2 && quoted.compare(1, key->size(), *key) == 0 ? *key : quoted;
    } else {
      out += '[';
      out += std::to_string(std::get<std::size_t>(step));
      out += ']';
    }
  }
  return out;
}

/// Where values lie in a JSON text that nlohmann has accepted: nlohmann keeps no positions, and a user needs
/// the line of a bad joint. Walks only along the path asked for; values beside it are skipped by bracket depth.
class JsonLocator {
 public:
  explicit JsonLocator(std::string_view text) : m_text(text) {
    if (m_text.starts_with("\xEF\xBB\xBF")) m_text.remove_prefix(3);  // a UTF-8 byte-order mark (no newline in it)
  }

  struct Member {
    std::string key;  ///< raw, as written (empty for array elements)
    std::size_t offset = 0;
  };

  /// The members (object) or elements (array) of the value at `offset`, in file order, duplicates included.
  [[nodiscard]] std::vector<Member> children(std::size_t offset) const {
    std::vector<Member> out;
    if (offset >= m_text.size() || (m_text[offset] != '{' && m_text[offset] != '[')) return out;
    const char open = m_text[offset];
    std::size_t pos = skipSpace(offset + 1);
    while (pos < m_text.size() && m_text[pos] != (open == '{' ? '}' : ']')) {
      const std::size_t before = pos;
      Member member;
      if (open == '{') {
        const std::size_t end = skipString(pos);
        member.key = std::string(m_text.substr(pos + 1, end - pos - 2));
        pos = skipSpace(skipSpace(end) + 1);  // past ':'
      }
      member.offset = pos;
      out.push_back(std::move(member));
      pos = skipSpace(skipValue(pos));
      if (pos < m_text.size() && m_text[pos] == ',') pos = skipSpace(pos + 1);
      if (pos == before) break;  // not JSON the parser accepted: no progress, no endless loop
    }
    return out;
  }

  /// Offset of the value at `path` (the last of duplicate keys, as nlohmann keeps it).
  [[nodiscard]] std::size_t offset(const JsonPath& path) const {
    std::size_t pos = skipSpace(0);
    for (const JsonStep& step : path) {
      const std::vector<Member> members = children(pos);
      if (const auto* key = std::get_if<std::string>(&step)) {
        const auto it = std::find_if(members.rbegin(), members.rend(), [&](const Member& m) { return m.key == *key; });
        if (it == members.rend()) return pos;
        pos = it->offset;
      } else {
        const std::size_t index = std::get<std::size_t>(step);
        if (index >= members.size()) return pos;
        pos = members[index].offset;
      }
    }
    return pos;
  }

  [[nodiscard]] std::size_t lineAt(std::size_t offset) const { return json_support::lineAt(m_text, offset); }
  [[nodiscard]] std::size_t line(const JsonPath& path) const { return lineAt(offset(path)); }

 private:
  [[nodiscard]] std::size_t skipSpace(std::size_t pos) const {
    while (pos < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[pos]))) ++pos;
    return pos;
  }

  /// `pos` at a '"': the offset after the closing quote.
  [[nodiscard]] std::size_t skipString(std::size_t pos) const {
    for (++pos; pos < m_text.size() && m_text[pos] != '"'; ++pos) {
      if (m_text[pos] == '\\') ++pos;
    }
    return std::min(pos + 1, m_text.size());
  }

  [[nodiscard]] std::size_t skipValue(std::size_t pos) const {
    if (pos >= m_text.size()) return pos;
    if (m_text[pos] == '"') return skipString(pos);
    if (m_text[pos] != '{' && m_text[pos] != '[') {
      while (pos < m_text.size() && m_text[pos] != ',' && m_text[pos] != '}' && m_text[pos] != ']' &&
             !std::isspace(static_cast<unsigned char>(m_text[pos]))) {
        ++pos;
      }
      return pos;
    }
    std::size_t depth = 0;
    while (pos < m_text.size()) {
      const char c = m_text[pos];
      if (c == '"') {
        pos = skipString(pos);
        continue;
      }
      if (c == '{' || c == '[') ++depth;
      if ((c == '}' || c == ']') && --depth == 0) return pos + 1;
      ++pos;
    }
    return pos;
  }

  std::string_view m_text;
};

class JsonJointReader {
 public:
  JsonJointReader(std::string_view text, std::string file) : m_text(text), m_file(std::move(file)), m_locator(text) {}

  JointSkeleton read() {
    if (const auto deep = json_support::tooDeepAt(m_text)) {
      failAtLine(m_file, m_locator.lineAt(*deep), json_support::tooDeepMessage());
    }
    try {
      m_doc = Json::parse(m_text);
    } catch (const Json::parse_error& e) {
      failAtLine(m_file, m_locator.lineAt(e.byte == 0 ? 0 : e.byte - 1), parsing::jsonErrorText(e.what()));
    } catch (const Json::exception& e) {  // e.g. a number beyond the range of a double
      fail(m_file, parsing::jsonErrorText(e.what()));
    }
    if (!m_doc.is_object()) failAt({}, "expected a JSON object with \"joints\" or \"frames\", found " + kind(m_doc));
    std::optional<JointSdk> declared;
    if (m_doc.contains("sdk")) declared = declaredSdk();
    if (m_doc.contains("frames")) {
      if (declared && *declared != JointSdk::AzureKinect) {
        failAt({"sdk"}, "the Azure Kinect sample's \"frames\" hold Azure Kinect joints, but \"sdk\" is \"" +
                            std::string(sdkId(*declared)) + "\"");
      }
      return readAzureSample();
    }
    if (!m_doc.contains("joints")) {
      failAt({}, "expected a \"joints\" object or array (or the Azure Kinect sample's \"frames\"), found neither");
    }
    const Json& joints = m_doc["joints"];
    const JsonPath path{std::string("joints")};
    std::vector<JointRow> rows;
    Keys keys = Keys::Order;
    if (joints.is_object()) {
      keys = Keys::Names;
      for (const JsonLocator::Member& member : m_locator.children(m_locator.offset(path))) {
        JsonPath at = path;
        at.emplace_back(member.key);
        JointRow& row = rows.emplace_back();
        row.name = member.key;
        row.line = m_locator.lineAt(member.offset);
        row.where = pathText(at);
        const auto it = joints.find(member.key);
        if (it != joints.end()) row.position = jointValue(*it, at, "joint " + excerpt(member.key));
      }
    } else if (joints.is_array()) {
      rows = orderedRows(joints, path, nullptr, {});
    } else {
      failAt(path, "expected an object of named joints or an array of joints in SDK order, found " + kind(joints));
    }
    return assemble(rows, keys, declared, m_file, m_locator.line(path));
  }

 private:
  [[noreturn]] void failAt(const JsonPath& path, const std::string& what) const {
    failAtLine(m_file, m_locator.line(path), path.empty() ? what : pathText(path) + ": " + what);
  }

  static std::string kind(const Json& value) { return std::string(value.type_name()) + " " + quotedJson(value); }

  JointSdk declaredSdk() const {
    const Json& value = m_doc["sdk"];
    const std::string given = value.is_string() ? normalisedName(value.get<std::string>()) : std::string();
    for (const JointSdk sdk : kSdks) {
      if (!given.empty() && normalisedName(sdkId(sdk)) == given) return sdk;
    }
    failAt({"sdk"}, "expected \"kinect_v1\", \"kinect_v2\" or \"azure_kinect\", found " + quotedJson(value));
  }

  /// A joint entry: null, [x, y, z], [x, y, z, confidence], {"x", "y", "z"} or {"position"}, with an optional
  /// "confidence". Nothing if untracked.
  std::optional<core::Vec3> jointValue(const Json& value, const JsonPath& path, const std::string& what,
                                       const Json* confidence = nullptr) const {
    constexpr std::string_view kExpected =
        "[x, y, z], [x, y, z, confidence], {\"x\": .., \"y\": .., \"z\": ..}, {\"position\": [x, y, z]} or null";
    if (value.is_null()) return std::nullopt;
    std::array<const Json*, 3> xyz{};
    if (value.is_array() && (value.size() == 3 || value.size() == 4)) {
      for (int c = 0; c < 3; ++c) xyz[c] = &value[c];
      if (value.size() == 4) confidence = &value[3];
    } else if (value.is_object() && value.contains("position")) {
      const Json& position = value["position"];
      if (!position.is_array() || position.size() != 3) {
        failAt(path, "expected \"position\": [x, y, z] for " + what + ", found " + quotedJson(position));
      }
      for (int c = 0; c < 3; ++c) xyz[c] = &position[c];
    } else if (value.is_object() && value.contains("x") && value.contains("y") && value.contains("z")) {
      xyz = {&value["x"], &value["y"], &value["z"]};
    } else {
      failAt(path, "expected " + std::string(kExpected) + " for " + what + ", found " + kind(value));
    }
    if (value.is_object()) {
      for (const char* key : {"confidence", "confidence_level", "tracking_state"}) {
        if (value.contains(key)) confidence = &value[key];
      }
    }
    core::Vec3 p;
    bool tracked = true;
    for (int c = 0; c < 3; ++c) {
      const std::string axis(1, static_cast<char>('x' + c));
      if (xyz[c]->is_null()) {
        tracked = false;
        continue;
      }
      if (!xyz[c]->is_number()) {
        failAt(path, "expected a number for the " + axis + " of " + what + ", found " + quotedJson(*xyz[c]));
      }
      p[c] = xyz[c]->get<double>();
      if (!std::isfinite(p[c])) failAt(path, "expected a finite number for the " + axis + " of " + what);
    }
    if (confidence != nullptr) {
      std::optional<double> level;
      if (confidence->is_number()) level = confidenceOf(confidence->dump());
      if (confidence->is_string()) level = confidenceOf(confidence->get<std::string>());
      if (!level) {
        failAt(path,
               "expected " + std::string(kConfidenceExpected) + " for " + what + ", found " + quotedJson(*confidence));
      }
      if (*level == 0) tracked = false;
    }
    if (!tracked) return std::nullopt;
    return p;
  }

  /// Rows from an array of joints in SDK order; `confidences`, if given, is a parallel array.
  std::vector<JointRow> orderedRows(const Json& array, const JsonPath& path, const Json* confidences,
                                    const JsonPath& confidencePath) const {
    if (array.size() > kMaxJoints) {
      failAt(path, "expected at most " + std::to_string(kMaxJoints) + " joints (one body), found " +
                       std::to_string(array.size()));
    }
    if (confidences != nullptr && (!confidences->is_array() || confidences->size() != array.size())) {
      failAt(confidencePath, "expected an array of " + std::to_string(array.size()) +
                                 " confidence levels, one per joint, found " + kind(*confidences));
    }
    const std::vector<JsonLocator::Member> members = m_locator.children(m_locator.offset(path));
    std::vector<JointRow> rows(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
      JsonPath at = path;
      at.emplace_back(i);
      rows[i].index = static_cast<int>(i);
      rows[i].line = i < members.size() ? m_locator.lineAt(members[i].offset) : m_locator.line(path);
      rows[i].where = pathText(at);
      rows[i].position =
          jointValue(array[i], at, "joint " + std::to_string(i), confidences != nullptr ? &(*confidences)[i] : nullptr);
    }
    return rows;
  }

  /// The Azure Kinect offline_processor sample: the first body of the first frame that has one.
  JointSkeleton readAzureSample() {
    const Json& frames = m_doc["frames"];
    const JsonPath framesPath{std::string("frames")};
    if (!frames.is_array()) failAt(framesPath, "expected an array of frames, found " + kind(frames));
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const Json& frame = frames[f];
      const JsonPath bodiesPath{std::string("frames"), f, std::string("bodies")};
      if (!frame.is_object() || !frame.contains("bodies")) {
        failAt({std::string("frames"), f}, "expected a frame object with \"bodies\", found " + kind(frame));
      }
      const Json& bodies = frame["bodies"];
      if (!bodies.is_array()) failAt(bodiesPath, "expected an array of bodies, found " + kind(bodies));
      if (bodies.empty()) continue;
      JsonPath bodyPath = bodiesPath;
      bodyPath.emplace_back(std::size_t{0});
      const Json& body = bodies[0];
      if (!body.is_object() || !body.contains("joint_positions") || !body["joint_positions"].is_array()) {
        failAt(bodyPath, "expected a body object with a \"joint_positions\" array, found " + kind(body));
      }
      JsonPath positionsPath = bodyPath;
      positionsPath.emplace_back(std::string("joint_positions"));
      JsonPath confidencePath = bodyPath;
      confidencePath.emplace_back(std::string("joint_confidence"));
      const Json* confidences = body.contains("joint_confidence") ? &body["joint_confidence"] : nullptr;
      std::vector<JointRow> rows = orderedRows(body["joint_positions"], positionsPath, confidences, confidencePath);
      return assemble(rows, Keys::Order, JointSdk::AzureKinect, m_file, m_locator.line(positionsPath));
    }
    failAt(framesPath,
           "expected a frame with at least one body, found none in " + std::to_string(frames.size()) + " frames");
  }

  std::string_view m_text;
  std::string m_file;
  JsonLocator m_locator;
  Json m_doc;
};

std::string joinedNames(JointSdk sdk, const std::vector<int>& joints) {
  std::string out;
  for (const int j : joints) {
    if (!out.empty()) out += ", ";
    out += jointName(sdk, j);
  }
  return out;
}

}  // namespace joint_detail

using namespace joint_detail;

std::string_view sdkId(JointSdk sdk) {
  switch (sdk) {
    case JointSdk::KinectV1:
      return "kinect_v1";
    case JointSdk::KinectV2:
      return "kinect_v2";
    case JointSdk::AzureKinect:
      return "azure_kinect";
  }
  return {};
}

std::string_view sdkTitle(JointSdk sdk) {
  switch (sdk) {
    case JointSdk::KinectV1:
      return "Kinect v1";
    case JointSdk::KinectV2:
      return "Kinect v2";
    case JointSdk::AzureKinect:
      return "Azure Kinect";
  }
  return {};
}

int jointCount(JointSdk sdk) { return static_cast<int>(jointTable(sdk).size()); }

std::string_view jointName(JointSdk sdk, int joint) { return jointTable(sdk)[joint].name; }

int jointParent(JointSdk sdk, int joint) { return jointTable(sdk)[joint].parent; }

JointSkeleton buildJointSkeleton(JointSdk sdk, const std::vector<std::optional<core::Vec3>>& positions,
                                 const std::string& source) {
  const int count = jointCount(sdk);
  if (positions.size() != static_cast<std::size_t>(count)) {
    fail(source, "expected " + std::to_string(count) + " " + std::string(sdkTitle(sdk)) + " joints, found " +
                     std::to_string(positions.size()));
  }
  JointSkeleton result;
  result.sdk = sdk;
  std::vector<int> nodeOfJoint(count, -1);
  for (int j = 0; j < count; ++j) {
    if (positions[j]) {
      nodeOfJoint[j] = result.skeleton.nodeCount();
      result.skeleton.nodes.push_back(*positions[j]);
      result.jointOfNode.push_back(j);
    } else {
      result.droppedJoints.push_back(j);
    }
  }
  if (result.skeleton.nodeCount() < kMinTrackedJoints) {
    fail(source, "only " + std::to_string(result.skeleton.nodeCount()) + " of the " + std::to_string(count) + " " +
                     std::string(sdkTitle(sdk)) + " joints are tracked, expected at least " +
                     std::to_string(kMinTrackedJoints));
  }
  std::vector<int> tops;  // tracked joints without a tracked ancestor: one per piece of the graph
  for (const int j : result.jointOfNode) {
    int ancestor = jointParent(sdk, j);
    while (ancestor >= 0 && nodeOfJoint[ancestor] < 0) ancestor = jointParent(sdk, ancestor);
    if (ancestor < 0) {
      tops.push_back(j);
    } else {
      result.skeleton.edges.emplace_back(nodeOfJoint[ancestor], nodeOfJoint[j]);
    }
  }
  if (tops.size() > 1) {
    std::vector<int> untracked;
    for (int a = jointParent(sdk, tops[0]); a >= 0; a = jointParent(sdk, a)) untracked.push_back(a);
    std::reverse(untracked.begin(), untracked.end());
    fail(source,
         "the tracked joints fall apart into " + std::to_string(tops.size()) + " pieces: " + joinedNames(sdk, tops) +
             " have no tracked ancestor to join (untracked: " + joinedNames(sdk, untracked) + "); expected the " +
             std::string(sdkTitle(sdk)) + "'s root joint " + std::string(jointName(sdk, 0)) + " tracked");
  }
  return result;
}

JointSkeleton readJointSkeleton(const std::filesystem::path& path) {
  parsing::ReadLimits limits;
  limits.maxBytes = parsing::kMaxJointFileBytes;
  limits.kind = "joint skeleton";
  limits.text = true;
  return parseJointSkeleton(parsing::readWholeFile(path, limits), path.string());
}

JointSkeleton parseJointSkeleton(std::string_view text, const std::string& name) {
  if (text.empty()) parsing::fail(name, "the file is empty");
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const bool json = lowercase(std::filesystem::path(name).filename().string()).ends_with(".json") ||
                    (first != std::string_view::npos && text[first] == '{');
  if (json) return JsonJointReader(text, name).read();
  return readCsv(text, name);
}

}  // namespace symskel::io
