// Document: saving and opening sessions, and the node pairs of each layer.
#include "document.h"

#include "file_path.h"

#include "background.h"
#include "session_file.h"

#include "symskel/core/error.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/io/completed_cloud.h"
#include "symskel/io/output.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <filesystem>
#include <string>

namespace symskel::gui {
namespace {

QJsonValue toJson(const core::ParamValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b;
  if (const auto* i = std::get_if<long long>(&value)) return static_cast<qint64>(*i);
  if (const auto* d = std::get_if<double>(&value)) return *d;
  return QString::fromStdString(std::get<std::string>(value));
}

}  // namespace

// ---- sessions -------------------------------------------------------------------------------------------

QJsonObject Document::sessionJson(const QJsonObject& view, const std::vector<core::Hole>& holes,
                                  const QString& completedCloud) const {
  QJsonObject params;
  for (const core::ParamInfo& info : core::parameterTable()) {
    params.insert(QString::fromStdString(info.name), toJson(info.get(m_params)));
  }
  const bool completed = !completedCloud.isEmpty();
  QJsonObject inputs;
  inputs.insert("cloud", completed ? completedCloud : m_inputs.cloudPath);
  inputs.insert("skeleton", m_inputs.skeletonPath);
  // A surface map file names the scanned points only: the completed cloud's map goes inline with the skeleton.
  const bool mapInline = completed && !m_inputs.mapPath.isEmpty();
  inputs.insert("surface_map", mapInline ? QString() : m_inputs.mapPath);
  inputs.insert("sample_mesh", !completed && m_inputs.meshSampled);
  inputs.insert("ground_truth", m_inputs.truth ? m_inputs.truth->path : QString());
  if (completed) inputs.insert("completed_scan", true);  // the cloud is this session's own file (rewritten)
  // A completed cloud keeps the skeleton it was completed with: extracted again from the completed points (or
  // matched to them through a file's map) it would be another one.
  if (m_inputs.hasSkeleton() &&
      (m_inputs.skeletonEdited || mapInline || (completed && m_inputs.skeletonPath.isEmpty()))) {
    // Edited by hand: the session holds the skeleton itself (and its map), not a file that no longer matches.
    QJsonArray nodes;
    for (const core::Vec3& node : m_inputs.data->skeleton.nodes) nodes.append(QJsonArray{node.x(), node.y(), node.z()});
    QJsonArray edges;
    for (const auto& [a, b] : m_inputs.data->skeleton.edges) edges.append(QJsonArray{a, b});
    QJsonArray map;
    for (const int node : m_inputs.data->surfaceMap) map.append(node);
    inputs.insert("skeleton_inline", QJsonObject{{"nodes", nodes}, {"edges", edges}, {"surface_map", map}});
  } else {
    // A skeleton extracted here and not saved: the session extracts it again (deterministic for its seed).
    inputs.insert("extracted_skeleton", m_inputs.hasSkeleton() && m_inputs.skeletonPath.isEmpty());
  }
  QJsonObject session;
  session.insert("format", "symskel-session");
  session.insert("version", kSessionVersion);
  session.insert("inputs", inputs);
  session.insert("params", params);
  session.insert("evaluation", QJsonObject{{"distance", QString::fromLatin1(sessionDistanceKey(m_evaluationDistance))},
                                           {"error_colour_limit", m_errorColourLimit}});
  if (const QJsonArray stored = sessionHolesJson(holes); !stored.isEmpty())
    session.insert("completion", QJsonObject{{"holes", stored}});
  session.insert("view", view);
  return session;
}

QString Document::writeSessionFiles(const QString& path, const QJsonObject& view,
                                    const std::vector<core::Hole>& holes) {
  std::vector<std::filesystem::path> inputs;
  for (const QString& input : {m_inputs.cloudPath, m_inputs.skeletonPath, m_inputs.mapPath}) {
    if (!input.isEmpty()) inputs.push_back(toPath(input));
  }
  if (m_inputs.truth)
    for (const std::string& file : m_inputs.truth->map.files) inputs.emplace_back(file);
  QString completed;
  if (m_inputs.synthesizedCount() > 0) {
    // NAME.completed.ply beside the session; the session's own completed cloud (reopened, completed further) is
    // rewritten, a file of another origin is left alone.
    const QFileInfo session(path);
    const QString stem = session.absoluteDir().filePath(session.completeBaseName() + QStringLiteral(".completed"));
    // Ours: a completed scan this Document wrote, or the one an opened session declared as its own. Any other
    // file of that name is the user's, an input cloud among them, and is never replaced.
    for (int n = 1; n < 1000 && completed.isEmpty(); ++n) {
      const QString candidate = n == 1 ? stem + QStringLiteral(".ply") : stem + QStringLiteral("-%1.ply").arg(n);
      if (!QFileInfo::exists(candidate) || m_ownCompletedScans.contains(QFileInfo(candidate).absoluteFilePath()))
        completed = QFileInfo(candidate).absoluteFilePath();
    }
    if (completed.isEmpty()) throw OutputError(path.toStdString() + ": no free name for the completed scan beside it");
    std::vector<std::filesystem::path> others;
    for (const auto& input : inputs)
      if (QFileInfo(QString::fromStdString(input.string())).absoluteFilePath() != completed) others.push_back(input);
    m_ownCompletedScans.insert(completed);
    std::vector<std::uint8_t> flags = m_inputs.synthesized;
    flags.resize(m_inputs.data->cloud.size(), 0);
    io::writeFlaggedCloud(toPath(completed), m_inputs.data->cloud, flags, others);
    inputs.push_back(toPath(completed));
  }
  const QByteArray bytes = QJsonDocument(sessionJson(view, holes, completed)).toJson(QJsonDocument::Indented);
  io::writeFileAtomically(
      toPath(path), [&](std::ostream& out) { out.write(bytes.constData(), bytes.size()); }, inputs);
  return completed;
}

void Document::saveSession(const QString& path, const QJsonObject& view, const std::vector<core::Hole>& holes) {
  const QString completed = writeSessionFiles(path, view, holes);
  if (!completed.isEmpty()) {
    log(LogLevel::Info, tr("The completed scan (%n synthesized point(s)) is saved with the session: %1", "",
                           static_cast<int>(m_inputs.synthesizedCount()))
                            .arg(completed));
  }
  m_sessionPath = path;
  m_undo->setClean();
  log(LogLevel::Info, tr("Session saved: %1").arg(path));
}

void Document::autosaveSession(const QString& path, const QJsonObject& view, const std::vector<core::Hole>& holes) {
  writeSessionFiles(path, view, holes);
}

Document::OpenedSession Document::openSession(const QString& path) {
  const std::string file = path.toStdString();
  QFile in(path);
  if (!in.open(QIODevice::ReadOnly)) throw InputError(file + ": cannot open the session file");
  const SessionFile session = parseSessionFile(in.readAll(), path);
  for (const QString& input : {session.cloud, session.skeleton, session.surfaceMap, session.groundTruth}) {
    if (!input.isEmpty() && !QFileInfo::exists(input)) {
      throw InputError(file + ": the session's input " + input.toStdString() + " does not exist");
    }
  }
  const QString previousSession = m_sessionPath;
  m_sessionPath = path;
  setErrorColourLimit(session.errorColourLimit.value_or(m_errorColourLimit));
  // What applies once the inputs are in hangs on `context`: a load that fails takes all of it away (it must not
  // act on the next cloud opened), and the session is not the open one then.
  auto* context = new QObject(this);
  connect(this, &Document::loadFailed, context, [this, context, path, previousSession] {
    if (m_sessionPath == path) m_sessionPath = previousSession;
    context->deleteLater();
  });
  if (session.distance && !session.groundTruth.isEmpty()) {
    // Applied once the truth (with its faces) is in; Euclidean needs nothing.
    connect(
        this, &Document::truthChanged, context, [this, d = *session.distance] { setEvaluationDistance(d); },
        Qt::SingleShotConnection);
  }
  const QString title = tr("Open session %1").arg(QFileInfo(path).fileName());
  if (session.cloud.isEmpty()) {
    delete context;
    setParams(session.params, title);
    return {session.view, {}};
  }
  if (session.completedScan) m_ownCompletedScans.insert(QFileInfo(session.cloud).absoluteFilePath());
  if (session.inlineSkeleton) {
    connect(
        this, &Document::inputsChanged, context,
        [this, stored = *session.inlineSkeleton, inlineMap = session.inlineMap] {
          if (!inlineMap.empty() && inlineMap.size() != m_inputs.data->cloud.size()) {
            log(LogLevel::Warning, tr("The session's skeleton map does not fit the cloud; nearest nodes are used"));
            applySkeletonEdit(tr("Edited skeleton of the session"), stored, {});
          } else {
            applySkeletonEdit(tr("Edited skeleton of the session"), stored, inlineMap);
          }
        },
        Qt::SingleShotConnection);
  } else if (session.extractedSkeleton && session.skeleton.isEmpty()) {
    connect(
        this, &Document::inputsChanged, context, [this] { extractSkeleton(); }, Qt::SingleShotConnection);
  }
  // Once its inputs are in (and an edited skeleton applied, connected above), the session is what is saved.
  connect(
      this, &Document::inputsChanged, context,
      [this, context] {
        // After the push that emitted the signal (a command is on the stack only once its redo has run).
        QTimer::singleShot(0, this, [this] { m_undo->setClean(); });
        context->deleteLater();  // the hooks above are single-shot and have run
      },
      Qt::SingleShotConnection);
  loadInBackground(session.cloud, session.skeleton, session.surfaceMap, session.sampleMesh, title, session.params,
                   session.groundTruth);
  return {session.view, session.holes};
}

bool Document::isModified() const { return !m_undo->isClean(); }

void Document::log(LogLevel level, const QString& message) { emit logMessage(level, message); }

// ---- pairs per layer ------------------------------------------------------------------------------------

std::vector<core::NodePair> pairsOfLayer(const core::DetectionResult& result, PairLayer layer) {
  switch (layer) {
    case PairLayer::None:
      return {};
    case PairLayer::Similarity:
      return result.similarity ? result.similarity->pairs : std::vector<core::NodePair>{};
    case PairLayer::Branch:
      return result.branch ? result.branch->pairs : std::vector<core::NodePair>{};
    case PairLayer::Profile:
      return result.profile ? result.profile->pairs : std::vector<core::NodePair>{};
    case PairLayer::Electors:
      return result.electors ? result.electors->survivors : std::vector<core::NodePair>{};
    case PairLayer::ElectorPairs: {
      if (!result.electors) return {};
      std::vector<core::NodePair> pairs;
      for (const core::Elector& elector : result.electors->electors) {
        pairs.insert(pairs.end(), elector.pairs.begin(), elector.pairs.end());
      }
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      return pairs;
    }
    case PairLayer::Symmetric: {
      if (!result.votes) return {};
      std::vector<core::NodePair> pairs;
      for (const core::VotedPair& voted : result.votes->symmetricPairs) pairs.push_back(voted.pair);
      return pairs;
    }
  }
  return {};
}

}  // namespace symskel::gui
