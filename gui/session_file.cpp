#include "session_file.h"

#include "symskel/core/error.h"
#include "symskel/core/skeleton_graph.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QJsonValue>

#include <cmath>
#include <string>

namespace symskel::gui {
namespace {

constexpr const char* kDistanceKeys[] = {"euclidean", "geodesic"};

/// `value` as the type `info` declares; InputError naming the file and parameter otherwise.
core::ParamValue paramValue(const core::ParamInfo& info, const QJsonValue& value, const std::string& file) {
  const auto fail = [&](const char* expected) -> core::ParamValue {
    throw InputError(file + ": params." + info.name + ": expected " + expected);
  };
  switch (info.type) {
    case core::ParamType::Bool:
      return value.isBool() ? core::ParamValue(value.toBool()) : fail("true or false");
    case core::ParamType::Int: {
      // JSON numbers are doubles in Qt: an integer is one without a fraction, within ±2^53 (exact as a double).
      const double v = value.toDouble(0.5);
      return value.isDouble() && v == std::floor(v) && std::abs(v) <= 9007199254740992.0
                 ? core::ParamValue(static_cast<long long>(v))
                 : fail("an integer");
    }
    case core::ParamType::Double:
      return value.isDouble() ? core::ParamValue(value.toDouble()) : fail("a number");
    case core::ParamType::Choice:
      return value.isString() ? core::ParamValue(value.toString().toStdString()) : fail("a choice name");
  }
  return fail("a value");
}

core::Params sessionParams(const QJsonObject& stored, const std::string& file) {
  core::Params params;
  for (auto it = stored.begin(); it != stored.end(); ++it) {
    try {
      const core::ParamInfo info = core::findParameter(it.key().toStdString());
      core::setParameter(params, info, paramValue(info, it.value(), file));
    } catch (const ParameterError& error) {
      throw InputError(file + ": params: " + error.what());
    }
  }
  return params;
}

/// A JSON integer that fits an int, or nothing.
std::optional<int> jsonInt(const QJsonValue& value) {
  const double v = value.toDouble(0.5);
  if (!value.isDouble() || v != std::floor(v) || std::abs(v) > 2147483647.0) return std::nullopt;
  return static_cast<int>(v);
}

/// `inputs.skeleton_inline`: {"nodes": [[x, y, z], ...], "edges": [[a, b], ...], "surface_map": [node, ...]}.
void readInlineSkeleton(const QJsonObject& stored, const std::string& file, SessionFile& session) {
  const std::string where = file + ": inputs.skeleton_inline";
  core::Skeleton parsed;
  for (const QJsonValue& node : stored.value("nodes").toArray()) {
    const QJsonArray xyz = node.toArray();
    if (xyz.size() != 3 || !xyz[0].isDouble() || !xyz[1].isDouble() || !xyz[2].isDouble()) {
      throw InputError(where + ".nodes: expected [x, y, z] entries of numbers");
    }
    parsed.nodes.emplace_back(xyz[0].toDouble(), xyz[1].toDouble(), xyz[2].toDouble());
  }
  for (const QJsonValue& edge : stored.value("edges").toArray()) {
    const QJsonArray ab = edge.toArray();
    const std::optional<int> a = ab.size() == 2 ? jsonInt(ab[0]) : std::nullopt;
    const std::optional<int> b = ab.size() == 2 ? jsonInt(ab[1]) : std::nullopt;
    if (!a || !b) throw InputError(where + ".edges: expected [a, b] entries of node indices");
    parsed.edges.emplace_back(*a, *b);
  }
  core::validateSkeleton(parsed, where);
  for (const QJsonValue& node : stored.value("surface_map").toArray()) {
    const std::optional<int> index = jsonInt(node);
    if (!index || *index < -1 || *index >= parsed.nodeCount()) {
      throw InputError(where + ".surface_map: expected node indices in -1 ... " +
                       std::to_string(parsed.nodeCount() - 1));
    }
    session.inlineMap.push_back(*index);
  }
  session.inlineSkeleton = std::move(parsed);
}

/// `completion.holes`: [{"points": [i, ...]} or {"sphere": [x, y, z, r]}, ...].
std::vector<core::Hole> readHoles(const QJsonValue& value, const std::string& file) {
  const std::string where = file + ": completion.holes";
  if (!value.isArray()) throw InputError(where + ": expected an array of holes");
  std::vector<core::Hole> holes;
  int h = 0;
  for (const QJsonValue& entry : value.toArray()) {
    const std::string at = where + "[" + std::to_string(h++) + "]";
    const QJsonObject hole = entry.toObject();
    if (hole.contains("points")) {
      std::vector<int> indices;
      for (const QJsonValue& point : hole.value("points").toArray()) {
        const std::optional<int> index = jsonInt(point);
        if (!index || *index < 0) throw InputError(at + ".points: expected point indices (0, 1, ...)");
        indices.push_back(*index);
      }
      if (indices.empty()) throw InputError(at + ".points: expected at least one point index");
      holes.push_back(core::Hole::fromIndices(std::move(indices)));
    } else if (hole.contains("sphere")) {
      const QJsonArray sphere = hole.value("sphere").toArray();
      bool ok = sphere.size() == 4;
      for (const QJsonValue& v : sphere) ok = ok && v.isDouble() && std::isfinite(v.toDouble());
      if (!ok || !(sphere[3].toDouble() > 0))
        throw InputError(at + ".sphere: expected [x, y, z, r] with a radius r > 0");
      holes.push_back(
          core::Hole::sphere({sphere[0].toDouble(), sphere[1].toDouble(), sphere[2].toDouble()}, sphere[3].toDouble()));
    } else {
      throw InputError(at + ": expected {\"points\": [...]} or {\"sphere\": [x, y, z, r]}");
    }
  }
  return holes;
}

}  // namespace

QJsonArray sessionHolesJson(const std::vector<core::Hole>& holes) {
  QJsonArray out;
  for (const core::Hole& hole : holes) {
    if (hole.kind == core::Hole::Kind::Indices) {
      if (hole.indices.empty()) continue;  // a hole started but not painted yet
      QJsonArray points;
      for (const int index : hole.indices) points.append(index);
      out.append(QJsonObject{{"points", points}});
    } else {
      out.append(QJsonObject{{"sphere", QJsonArray{hole.centre.x(), hole.centre.y(), hole.centre.z(), hole.radius}}});
    }
  }
  return out;
}

const char* sessionDistanceKey(core::EvaluationDistance distance) { return kDistanceKeys[static_cast<int>(distance)]; }

SessionFile parseSessionFile(const QByteArray& bytes, const QString& path) {
  const std::string file = path.toStdString();
  QJsonParseError parseError{};
  const QJsonDocument json = QJsonDocument::fromJson(bytes, &parseError);
  if (parseError.error != QJsonParseError::NoError) {
    throw InputError(file + ": byte " + std::to_string(parseError.offset) +
                     ": not JSON: " + parseError.errorString().toStdString());
  }
  const QJsonObject root = json.object();
  if (root.value("format").toString() != "symskel-session") {
    throw InputError(file + ": not a SymSkel session (expected \"format\": \"symskel-session\")");
  }
  if (root.value("version").toInt() != kSessionVersion) {
    throw InputError(file + ": session version " + std::to_string(root.value("version").toInt()) +
                     " (this SymSkel reads version " + std::to_string(kSessionVersion) + ")");
  }
  SessionFile session;
  session.params = sessionParams(root.value("params").toObject(), file);

  // Input paths are stored as given; a relative path is relative to the session file.
  const QDir base = QFileInfo(path).absoluteDir();
  const QJsonObject inputs = root.value("inputs").toObject();
  const auto resolve = [&](const char* key) {
    const QString stored = inputs.value(key).toString();
    return stored.isEmpty() ? stored : QDir::cleanPath(base.absoluteFilePath(stored));
  };
  session.cloud = resolve("cloud");
  session.skeleton = resolve("skeleton");
  session.surfaceMap = resolve("surface_map");
  session.groundTruth = resolve("ground_truth");
  session.sampleMesh = inputs.value("sample_mesh").toBool();
  session.extractedSkeleton = inputs.value("extracted_skeleton").toBool();
  session.completedScan = inputs.value("completed_scan").toBool();
  if (inputs.contains("skeleton_inline")) readInlineSkeleton(inputs.value("skeleton_inline").toObject(), file, session);
  const bool hasSkeleton = !session.skeleton.isEmpty() || session.extractedSkeleton || session.inlineSkeleton;
  if (session.cloud.isEmpty() == hasSkeleton) {
    throw InputError(file + ": a session names both a cloud and a skeleton (or an extracted one), or neither");
  }
  if (!session.groundTruth.isEmpty() && session.cloud.isEmpty())
    throw InputError(file + ": inputs.ground_truth: a ground truth needs the session's cloud");

  const QJsonObject evaluation = root.value("evaluation").toObject();
  if (evaluation.contains("distance")) {
    const QString key = evaluation.value("distance").toString();
    if (key == QLatin1String(kDistanceKeys[0])) {
      session.distance = core::EvaluationDistance::Euclidean;
    } else if (key == QLatin1String(kDistanceKeys[1])) {
      session.distance = core::EvaluationDistance::MeshGeodesic;
    } else {
      throw InputError(file + ": evaluation.distance: expected \"euclidean\" or \"geodesic\"");
    }
  }
  if (evaluation.contains("error_colour_limit")) {
    const double limit = evaluation.value("error_colour_limit").toDouble(-1);
    if (!(limit > 0) || !std::isfinite(limit))
      throw InputError(file + ": evaluation.error_colour_limit: expected a positive number");
    session.errorColourLimit = limit;
  }
  if (root.contains("completion")) {
    const QJsonObject completion = root.value("completion").toObject();
    if (completion.contains("holes")) session.holes = readHoles(completion.value("holes"), file);
    if (!session.holes.empty() && session.cloud.isEmpty())
      throw InputError(file + ": completion.holes: holes need the session's cloud");
  }
  session.view = root.value("view").toObject();
  return session;
}

}  // namespace symskel::gui
