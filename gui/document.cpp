#include "document.h"

#include "background.h"
#include "data_folders.h"
#include "detection_worker.h"
#include "session_file.h"
#include "undo_commands.h"

#include "symskel/core/error.h"
#include "symskel/core/evaluated_detection.h"
#include "symskel/core/skeleton_choice.h"
#include "symskel/core/skeleton_edit.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/skeleton_graph.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/completed_cloud.h"
#include "symskel/io/memory_limit.h"
#include "symskel/io/output.h"
#include "symskel/io/skeleton_io.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <string>
#include <utility>

namespace symskel::gui {
namespace {

std::filesystem::path toPath(const QString& path) { return std::filesystem::path(path.toStdString()); }

// What a background load produced: the parts read (null/empty when not asked for), or the reader's message.
struct LoadOutcome {
  std::optional<core::PointCloud> cloud;
  std::vector<std::array<int, 3>> faces;  ///< a mesh file's faces (vertices mode), or empty
  std::vector<std::uint8_t> synthesized;  ///< the cloud file's `synthesized` column (a completed scan), or empty
  std::optional<core::Skeleton> skeleton;
  std::optional<std::vector<int>> map;
  std::shared_ptr<const GroundTruth> truth;
  QString error;
};

/// True if `a` and `b` hold the same cloud, skeleton and map (they may differ in their ground truth).
bool sameExceptTruth(const Inputs& a, const Inputs& b) {
  return a.data == b.data && a.cloudPath == b.cloudPath && a.skeletonPath == b.skeletonPath && a.mapPath == b.mapPath &&
         a.meshSampled == b.meshSampled && a.skeletonEdited == b.skeletonEdited && a.cloudVersion == b.cloudVersion &&
         a.skeletonVersion == b.skeletonVersion && a.mapVersion == b.mapVersion;
}

/// Reads a ground truth for the `pointCount` points of `cloudPath`, with the mesh's faces when the points are
/// its vertices (not for a sampled mesh: its points are not the vertices the faces index).
std::shared_ptr<const GroundTruth> readGroundTruth(const QString& truthPath, std::size_t pointCount,
                                                   const QString& cloudPath, bool sampledMesh) {
  auto truth = std::make_shared<GroundTruth>();
  truth->path = truthPath;
  truth->map = io::readSymmetryTruth(toPath(truthPath), pointCount);
  if (!sampledMesh && !cloudPath.isEmpty()) {
    try {
      io::TriangleMesh mesh = io::readTriangleMesh(toPath(cloudPath));
      if (mesh.vertices.size() == pointCount) truth->triangles = std::move(mesh.triangles);
    } catch (const std::exception&) {
      // The cloud was read before; if its faces cannot be read now, the evaluation goes without √area and
      // geodesics (the panel says so) rather than refusing a valid truth.
    }
  }
  return truth;
}

/// The detection as core::evaluateCorrespondence scores it (core::evaluatedDetection, as `symskel eval` from a result
/// file): the samples, their detected partners, and the regions' ids, counterparts and orbits (clusters).
core::EvaluatedDetection evaluatedDetection(const Evaluation& request) {
  static const std::vector<core::Region> kNoRegions;
  return core::evaluatedDetection(request.sampling->samples, request.pointMap->partnerPoint,
                                  request.regions ? request.regions->regions : kNoRegions);
}

struct EvaluationOutcome {
  std::shared_ptr<const Evaluation> evaluation;
  QString error;
};

QJsonValue toJson(const core::ParamValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b;
  if (const auto* i = std::get_if<long long>(&value)) return static_cast<qint64>(*i);
  if (const auto* d = std::get_if<double>(&value)) return *d;
  return QString::fromStdString(std::get<std::string>(value));
}

}  // namespace

Document::Document(QObject* parent)
    : QObject(parent), m_undo(new QUndoStack(this)), m_worker(new DetectionWorker(this)) {
  connect(m_worker, &DetectionWorker::resultReady, this, &Document::onWorkerResult, Qt::QueuedConnection);
  connect(m_worker, &DetectionWorker::failed, this, &Document::onWorkerFailed, Qt::QueuedConnection);
  connect(m_worker, &DetectionWorker::cancelled, this, &Document::onWorkerCancelled, Qt::QueuedConnection);
  connect(
      m_worker, &DetectionWorker::progress, this,
      [this](double fraction, const QString& stage, int serial) {
        // At most 10 updates a second reach the views: with a QOpenGLWidget in the window every repaint
        // composes the whole window, which on software OpenGL costs tens of milliseconds.
        // A QProgressBar even repaints at once. The clock starts with the run, so that a short run (a filter
        // threshold change: ~30 ms to the counts) shows its result without a single progress repaint first.
        if (serial != m_request || m_progressClock.elapsed() < 150) return;
        m_progressClock.start();
        emit progress(fraction, stage);
      },
      Qt::QueuedConnection);
  connect(m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

Document::~Document() = default;

// ---- inputs ---------------------------------------------------------------------------------------------

void Document::openCloud(const QString& path, bool sampleMesh) {
  loadInBackground(path, {}, {}, sampleMesh, tr("Open cloud %1").arg(QFileInfo(path).fileName()));
}

void Document::openSkeleton(const QString& path) {
  loadInBackground({}, path, {}, false, tr("Open skeleton %1").arg(QFileInfo(path).fileName()));
}

void Document::openSurfaceMap(const QString& path) {
  loadInBackground({}, {}, path, false, tr("Open surface map %1").arg(QFileInfo(path).fileName()));
}

void Document::openTruth(const QString& path) {
  loadInBackground({}, {}, {}, false, tr("Load ground truth %1").arg(QFileInfo(path).fileName()), {}, path);
}

void Document::clearTruth() {
  if (!m_inputs.truth) return;
  Inputs next = m_inputs;
  next.truth.reset();
  m_undo->push(new InputsCommand(this, m_inputs, std::move(next), m_params, m_params, tr("Clear the ground truth")));
}

void Document::openPair(const QString& cloudPath, const QString& skeletonPath, bool sampleMesh) {
  loadInBackground(cloudPath, skeletonPath, {}, sampleMesh,
                   tr("Open %1 and %2").arg(QFileInfo(cloudPath).fileName(), QFileInfo(skeletonPath).fileName()));
}

void Document::loadInBackground(const QString& cloudFile, const QString& skeletonFile, const QString& mapFile,
                                bool sampleMesh, const QString& description, std::optional<core::Params> params,
                                const QString& truthFile) {
  auto absolute = [](const QString& file) { return file.isEmpty() ? file : QFileInfo(file).absoluteFilePath(); };
  const QString cloudPath = absolute(cloudFile);
  const QString skeletonPath = absolute(skeletonFile);
  const QString mapPath = absolute(mapFile);
  const QString truthPath = absolute(truthFile);
  // The map is checked against the cloud and skeleton it will be used with: the ones being loaded, or the current.
  const std::size_t pointCount = m_inputs.hasCloud() ? m_inputs.data->cloud.size() : 0;
  const int nodeCount = m_inputs.hasSkeleton() ? m_inputs.data->skeleton.nodeCount() : 0;
  if (!mapPath.isEmpty() && cloudPath.isEmpty() && (pointCount == 0 || nodeCount == 0)) {
    const QString message = tr("%1: open a cloud and its skeleton before their surface map").arg(mapPath);
    m_lastError = message;
    log(LogLevel::Error, message);
    emit loadFailed(message);
    return;
  }
  if (!truthPath.isEmpty() && cloudPath.isEmpty() && pointCount == 0) {
    const QString message = tr("%1: open a cloud before its ground truth").arg(truthPath);
    m_lastError = message;
    log(LogLevel::Error, message);
    emit loadFailed(message);
    return;
  }
  // The truth's mesh faces come from the cloud file it will be used with.
  const QString truthCloud = cloudPath.isEmpty() ? m_inputs.cloudPath : cloudPath;
  const bool truthCloudSampled = cloudPath.isEmpty() ? m_inputs.meshSampled : sampleMesh;
  const int truthCloudVersion = m_inputs.cloudVersion;
  ++m_loading;
  emit loadingChanged(true);
  log(LogLevel::Info, tr("Loading: %1").arg(description));

  runInBackground(
      this,
      [=]() {
        LoadOutcome outcome;
        try {
          if (!cloudPath.isEmpty()) {
            io::CloudReadOptions options;
            options.meshMode = sampleMesh ? io::MeshMode::Sample : io::MeshMode::Vertices;
            options.memoryLimit = io::availableMemory();
            outcome.cloud = io::readPointCloud(toPath(cloudPath), options, &outcome.faces);
            const QString suffix = QFileInfo(cloudPath).suffix().toLower();
            if (!sampleMesh && (suffix == "ply" || suffix == "xyz" || suffix == "pcd")) {
              try {  // a completed scan written by the studio or `symskel complete` keeps its flags
                outcome.synthesized = io::readSynthesizedFlags(toPath(cloudPath));
              } catch (const std::exception&) {
                outcome.synthesized.clear();  // a format without the column: every point is scanned
              }
              if (outcome.synthesized.size() != outcome.cloud->size() ||
                  std::find(outcome.synthesized.begin(), outcome.synthesized.end(), 1) == outcome.synthesized.end())
                outcome.synthesized.clear();
            }
          }
          if (!skeletonPath.isEmpty()) outcome.skeleton = io::readSkeleton(toPath(skeletonPath));
          if (!mapPath.isEmpty()) {
            const std::size_t points = outcome.cloud ? outcome.cloud->size() : pointCount;
            const int nodes = outcome.skeleton ? outcome.skeleton->nodeCount() : nodeCount;
            outcome.map = io::readSurfaceMap(toPath(mapPath), points, nodes);
          }
          if (!truthPath.isEmpty()) {
            const std::size_t points = outcome.cloud ? outcome.cloud->size() : pointCount;
            outcome.truth = readGroundTruth(truthPath, points, truthCloud, truthCloudSampled);
          }
        } catch (const std::exception& error) {
          outcome.error = QString::fromStdString(error.what());
        }
        return outcome;
      },
      [=, this](LoadOutcome outcome) {
        --m_loading;
        if (!outcome.error.isEmpty()) {
          m_lastError = outcome.error;
          log(LogLevel::Error, outcome.error);
          emit loadFailed(outcome.error);
          emit loadingChanged(isLoading());
          return;
        }
        if (outcome.truth && !outcome.cloud &&
            (m_inputs.cloudPath != truthCloud || m_inputs.cloudVersion != truthCloudVersion)) {
          const QString message = tr("%1: another cloud was opened while it was read; load it again").arg(truthPath);
          m_lastError = message;
          log(LogLevel::Error, message);
          emit loadFailed(message);
          emit loadingChanged(isLoading());
          return;
        }
        // A skeleton clearly of another cloud (elsewhere, or in other units) is refused: it would give a
        // plausible-looking result that means nothing. The rest of the load (a cloud) still comes in, and then
        // drops a previous skeleton that does not fit it either.
        QString refusal;
        if (outcome.skeleton) {
          const std::vector<core::Vec3>* points = outcome.cloud         ? &outcome.cloud->points
                                                  : m_inputs.hasCloud() ? &m_inputs.data->cloud.points
                                                                        : nullptr;
          if (points != nullptr && core::skeletonForeignToCloud(*outcome.skeleton, *points)) {
            refusal = tr("%1 does not fit %2: its position or size differs from the cloud's (another shape, or "
                         "other units?); the skeleton was not loaded")
                          .arg(QFileInfo(skeletonPath).fileName(),
                               QFileInfo(outcome.cloud ? cloudPath : m_inputs.cloudPath).fileName());
            m_lastError = refusal;
            log(LogLevel::Error, refusal);
            outcome.skeleton.reset();
            outcome.map.reset();
            if (!outcome.cloud && !outcome.truth) {
              emit inputRefused(refusal);
              emit loadingChanged(isLoading());
              return;
            }
          }
        }
        Inputs next = m_inputs;
        if (outcome.truth && !outcome.cloud && !outcome.skeleton && !outcome.map) {  // the truth alone
          next.truth = outcome.truth;
          m_undo->push(new InputsCommand(this, m_inputs, std::move(next), m_params, m_params, description));
          QStringList files;
          for (const std::string& file : outcome.truth->map.files)
            files << QFileInfo(QString::fromStdString(file)).fileName();
          log(LogLevel::Info,
              tr("Ground truth %1: %2 pairs").arg(files.join(QStringLiteral(" + "))).arg(outcome.truth->map.pairCount));
          emit loadingChanged(isLoading());
          return;
        }
        auto data =
            next.data ? std::make_shared<core::PipelineInputs>(*next.data) : std::make_shared<core::PipelineInputs>();
        if (outcome.cloud) {
          data->cloud = *outcome.cloud;
          data->cloudName = cloudPath.toStdString();
          next.cloudPath = cloudPath;
          next.meshSampled = sampleMesh;
          next.faces = outcome.faces.empty()
                           ? nullptr
                           : std::make_shared<const std::vector<std::array<int, 3>>>(std::move(outcome.faces));
          next.truth.reset();  // a ground truth belongs to the cloud it was read for
          next.synthesized = outcome.synthesized;
          ++next.cloudVersion;
          // So does a skeleton: another cloud opened alone drops the previous cloud's skeleton (one undo step
          // brings both back), so that no detection runs on the new cloud with the old shape's skeleton. Kept: a
          // skeleton opened before any cloud, or one that did not fit the previous cloud but fits this one (opened
          // for it), and the skeleton when the same file is reopened.
          // A skeleton that does not fit the new cloud goes too, whichever cloud it came with.
          const bool previousCloud = m_inputs.hasCloud() && cloudPath != m_inputs.cloudPath;
          const bool fitsNew =
              data->skeleton.nodeCount() > 0 && core::skeletonFitsCloud(data->skeleton, outcome.cloud->points);
          const bool belongsToPrevious =
              previousCloud && data->skeleton.nodeCount() > 0 &&
              (core::skeletonFitsCloud(data->skeleton, m_inputs.data->cloud.points) || !fitsNew);
          const bool unfit = core::skeletonForeignToCloud(data->skeleton, outcome.cloud->points);
          if (!outcome.skeleton && (belongsToPrevious || unfit)) {
            const QString skeletonName =
                next.skeletonPath.isEmpty() ? tr("(extracted)") : QFileInfo(next.skeletonPath).fileName();
            log(LogLevel::Info, belongsToPrevious
                                    ? tr("Closed the skeleton %1: it belongs to %2 (Edit ▸ Undo brings it back)")
                                          .arg(skeletonName, QFileInfo(m_inputs.cloudPath).fileName())
                                    : tr("Closed the skeleton %1: it does not fit %2 (Edit ▸ Undo brings it back)")
                                          .arg(skeletonName, QFileInfo(cloudPath).fileName()));
            data->skeleton = {};
            data->skeletonName.clear();
            next.skeletonPath.clear();
            next.skeletonEdited = false;
            ++next.skeletonVersion;
          }
        }
        if (outcome.truth) next.truth = outcome.truth;
        if (outcome.skeleton) {
          data->skeleton = *outcome.skeleton;
          data->skeletonName = skeletonPath.toStdString();
          next.skeletonPath = skeletonPath;
          ++next.skeletonVersion;
        }
        if (outcome.map) {
          data->surfaceMap = *outcome.map;
          next.mapPath = mapPath;
          ++next.mapVersion;
        } else if ((outcome.cloud || outcome.skeleton) && !data->surfaceMap.empty()) {
          data->surfaceMap.clear();  // a map belongs to the cloud and skeleton it was made for
          next.mapPath.clear();
          ++next.mapVersion;
        }
        if (!data->cloud.empty() && data->skeleton.nodeCount() > 0 && (outcome.cloud || outcome.skeleton) &&
            !core::skeletonFitsCloud(data->skeleton, data->cloud.points)) {
          log(LogLevel::Warning,
              tr("%1 does not fit %2: its position or size differs from the cloud's (another shape, "
                 "or other units?); the detection runs, but its result means nothing")
                  .arg(QFileInfo(next.skeletonPath).fileName(), QFileInfo(next.cloudPath).fileName()));
        }
        next.data = std::move(data);
        m_undo->push(
            new InputsCommand(this, m_inputs, std::move(next), m_params, params.value_or(m_params), description));
        if (!refusal.isEmpty()) emit inputRefused(refusal);  // after the inputs it leaves, for the view to keep
        emit loadingChanged(isLoading());
      });
}

namespace {

// Cancellation and progress of a skeleton extraction, from the worker thread pool to the Document.
class ExtractionSink final : public core::ProgressSink {
 public:
  ExtractionSink(Document* doc, std::shared_ptr<std::atomic<bool>> cancel) : m_doc(doc), m_cancel(std::move(cancel)) {}
  void report(double fraction, std::string_view stage) override {
    const auto now = std::chrono::steady_clock::now();
    if (now - m_last < std::chrono::milliseconds(150)) return;
    m_last = now;
    // By name, so that Qt alone copies the arguments (no functor built here and run there, background.h).
    QMetaObject::invokeMethod(m_doc, "progress", Qt::QueuedConnection, Q_ARG(double, fraction),
                              Q_ARG(QString, QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()))));
  }
  [[nodiscard]] bool cancelled() const override { return m_cancel->load(); }

 private:
  Document* m_doc;
  std::shared_ptr<std::atomic<bool>> m_cancel;
  std::chrono::steady_clock::time_point m_last{};
};

struct ExtractionOutcome {
  std::optional<core::SkeletonChoice> choice;
  QString error;
};

}  // namespace

void Document::extractSkeleton() {
  if (!m_inputs.hasCloud() || m_extracting) return;
  m_extracting = true;
  m_extractionCancel = std::make_shared<std::atomic<bool>>(false);
  if (!m_busy) {
    m_busy = true;
    emit busyChanged(true);
  }
  log(LogLevel::Info, (m_params.extraction.levelSet
                           ? tr("Extracting a skeleton from %1 (candidates: Laplacian-based contraction, Cao et al. "
                                "2010, and level sets of the average geodesic distance)")
                           : tr("Extracting a skeleton from %1 (Laplacian-based contraction, Cao et al. 2010)"))
                          .arg(QFileInfo(m_inputs.cloudPath).fileName()));
  const auto inputs = m_inputs.data;
  const int cloudVersion = m_inputs.cloudVersion;
  const core::Params params = m_params;
  const auto cancel = m_extractionCancel;
  const auto faces = m_inputs.faces;
  const auto extract = [this, inputs, params, cancel, faces]() {
    ExtractionOutcome outcome;
    try {
      // The candidate whose detection's map is most trusted (skeleton_choice.h).
      ExtractionSink sink(this, cancel);
      outcome.choice = core::chooseSkeleton(inputs->cloud, params, &sink, io::availableMemory(), faces.get());
    } catch (const std::exception& error) {
      outcome.error = QString::fromStdString(inputs->cloudName + ": " + error.what());
    }
    return outcome;
  };
  runInBackground(this, extract, [this, cancel, cloudVersion](ExtractionOutcome outcome) {
    m_extracting = false;
    m_busy = false;
    emit busyChanged(false);
    if (m_inputs.cloudVersion != cloudVersion) {  // another cloud was opened meanwhile: not its skeleton
      m_runAfterExtraction = false;
      log(LogLevel::Warning, tr("The extracted skeleton was dropped: another cloud was opened while it was made"));
      emit runFinished(false, tr("Skeleton extraction superseded"));
      return;
    }
    if (!outcome.error.isEmpty()) {
      m_lastError = outcome.error;
      log(LogLevel::Error, outcome.error);
      m_runAfterExtraction = false;
      emit loadFailed(outcome.error);
      emit runFinished(false, outcome.error);
      return;
    }
    if (cancel->load() || outcome.choice->status == core::Status::Cancelled) {
      m_runAfterExtraction = false;
      log(LogLevel::Warning, tr("Skeleton extraction cancelled"));
      emit runFinished(false, tr("Skeleton extraction cancelled"));
      return;
    }
    core::SkeletonChoice& choice = *outcome.choice;
    core::SkeletonExtraction& extraction = choice.extraction;
    for (const std::string& note : extraction.notes) log(LogLevel::Info, QString::fromStdString(note));
    if (choice.candidates.size() > 1) {
      const bool byConfidence = choice.rule == core::SkeletonChoiceRule::Confidence;
      QStringList scores;
      for (const core::SkeletonCandidate& candidate : choice.candidates) {
        scores << (candidate.error.empty()
                       ? QString::number(byConfidence ? candidate.confidence : candidate.agreement, 'f', 2)
                       : tr("failed"));
      }
      const core::SkeletonCandidate& kept = choice.candidates[static_cast<std::size_t>(choice.chosen)];
      log(LogLevel::Info, tr("Extracted %1 candidate skeletons; %2 of their detections %3; kept %4")
                              .arg(choice.candidates.size())
                              .arg(byConfidence ? tr("confidence") : tr("agreement"))
                              .arg(scores.join(QLatin1Char(' ')))
                              .arg(kept.method == "contraction"  ? tr("contraction seed %1").arg(kept.seed)
                                   : kept.method == "level sets" ? tr("the level-set skeleton")
                                                                 : tr("the mean curvature skeleton")));
      if (!byConfidence && choice.candidatesDisagree()) {
        log(LogLevel::Warning, tr("No two candidate skeletons give agreeing detections (best %1): the extracted "
                                  "skeleton is likely wrong; open a skeleton file instead")
                                   .arg(kept.agreement, 0, 'f', 2));
      }
    }
    Inputs next = m_inputs;
    auto data = std::make_shared<core::PipelineInputs>(*next.data);
    data->skeleton = std::move(extraction.skeleton);
    data->surfaceMap = std::move(extraction.pointToNode);
    data->skeletonName = tr("skeleton extracted from %1").arg(QFileInfo(next.cloudPath).fileName()).toStdString();
    next.skeletonPath.clear();  // not a file: "Save skeleton…" writes one
    next.mapPath.clear();
    ++next.skeletonVersion;
    ++next.mapVersion;
    log(LogLevel::Info, tr("Extracted a skeleton of %1 nodes in %2 contraction iterations")
                            .arg(data->skeleton.nodeCount())
                            .arg(extraction.iterations));
    next.data = std::move(data);
    m_undo->push(new InputsCommand(this, m_inputs, std::move(next), m_params, m_params, tr("Extract skeleton")));
    if (std::exchange(m_runAfterExtraction, false) && !m_autoRun) run();  // with auto-run the new inputs ran it
  });
}

void Document::applySkeletonEdit(const QString& description, core::Skeleton skeleton, std::vector<int> surfaceMap) {
  Inputs next = m_inputs;
  auto data = std::make_shared<core::PipelineInputs>(*next.data);
  data->skeleton = std::move(skeleton);
  data->surfaceMap = std::move(surfaceMap);
  next.data = std::move(data);
  next.skeletonEdited = true;
  ++next.skeletonVersion;
  ++next.mapVersion;
  m_undo->push(new InputsCommand(this, m_inputs, std::move(next), m_params, m_params, description));
}

namespace {

const core::Skeleton& skeletonToEdit(const Inputs& inputs) {
  if (!inputs.hasSkeleton()) throw ParameterError("there is no skeleton to edit");
  return inputs.data->skeleton;
}

}  // namespace

void Document::deleteSkeletonNode(int node) {
  core::EditedSkeleton edit = core::deleteNode(skeletonToEdit(m_inputs), m_inputs.data->surfaceMap, node);
  applySkeletonEdit(tr("Delete skeleton node %1").arg(node), std::move(edit.skeleton), std::move(edit.surfaceMap));
}

void Document::deleteSkeletonEdge(int a, int b) {
  core::EditedSkeleton edit = core::deleteEdge(skeletonToEdit(m_inputs), m_inputs.data->surfaceMap, a, b);
  applySkeletonEdit(tr("Delete skeleton edge %1–%2").arg(a).arg(b), std::move(edit.skeleton),
                    std::move(edit.surfaceMap));
}

void Document::addSkeletonEdge(int a, int b) {
  core::EditedSkeleton edit = core::addEdge(skeletonToEdit(m_inputs), m_inputs.data->surfaceMap, a, b);
  applySkeletonEdit(tr("Add skeleton edge %1–%2").arg(a).arg(b), std::move(edit.skeleton), std::move(edit.surfaceMap));
}

void Document::mergeSkeletonNodes(int a, int b) {
  core::EditedSkeleton edit = core::mergeNodes(skeletonToEdit(m_inputs), m_inputs.data->surfaceMap, a, b);
  applySkeletonEdit(tr("Merge skeleton nodes %1 and %2").arg(a).arg(b), std::move(edit.skeleton),
                    std::move(edit.surfaceMap));
}

void Document::moveSkeletonNode(int node, const core::Vec3& position) {
  core::EditedSkeleton edit = core::moveNode(skeletonToEdit(m_inputs), m_inputs.data->surfaceMap, node, position);
  applySkeletonEdit(tr("Move skeleton node %1").arg(node), std::move(edit.skeleton), std::move(edit.surfaceMap));
}

int Document::inputNodeOf(int refinedNode) const {
  if (!m_result.skeleton || !m_inputs.hasSkeleton()) return -1;
  const std::vector<int>& inputNode = m_result.skeleton->refined.inputNode;
  if (refinedNode < 0 || refinedNode >= static_cast<int>(inputNode.size())) return -1;
  const int node = inputNode[refinedNode];
  return node < m_inputs.data->skeleton.nodeCount() ? node : -1;
}

void Document::saveSkeleton(const QString& path) const {
  if (!m_inputs.hasSkeleton()) throw InputError("there is no skeleton to save");
  std::vector<std::filesystem::path> inputs;
  for (const QString& input : {m_inputs.cloudPath, m_inputs.skeletonPath, m_inputs.mapPath}) {
    if (!input.isEmpty()) inputs.push_back(toPath(input));
  }
  io::writeSkeleton(toPath(path), m_inputs.data->skeleton, inputs);
  if (!m_inputs.data->surfaceMap.empty()) {
    // The map goes next to it, so that the extraction's point -> node map is not lost: SKEL.cg -> SKEL.map.txt.
    const QFileInfo info(path);
    io::writeSurfaceMap(toPath(info.absolutePath() + "/" + info.completeBaseName() + ".map.txt"),
                        m_inputs.data->surfaceMap, inputs);
  }
}

std::vector<Document::Sample> Document::bundledSamples() {
  // <prefix>/share/symskel/samples, in the build tree a link to resources/samples; SYMSKEL_SAMPLES_DIR overrides.
  QStringList folders;
  if (const QByteArray env = qgetenv("SYMSKEL_SAMPLES_DIR"); !env.isEmpty()) folders << QString::fromLocal8Bit(env);
  folders << sharedDataFolder(QStringLiteral("samples"));
  for (const QString& folder : folders) {
    const QDir dir(folder);
    if (!dir.exists("elephant.obj")) continue;
    return {{tr("Elephant (mesh vertices, 25-joint skeleton)"), dir.absoluteFilePath("elephant.obj"),
             dir.absoluteFilePath("elephant.tgf")},
            {tr("Test animation (low-poly humanoid)"), dir.absoluteFilePath("test_animation.off"),
             dir.absoluteFilePath("test_animation.skeleton")}};
  }
  return {};
}

void Document::applyInputs(const Inputs& inputs) {
  m_maxCloudVersion = std::max(m_maxCloudVersion, inputs.cloudVersion);
  const bool truthChangedNow = inputs.truth != m_inputs.truth;
  if (truthChangedNow && (!inputs.truth || inputs.truth->triangles.empty()) &&
      m_evaluationDistance == core::EvaluationDistance::MeshGeodesic) {
    m_evaluationDistance = core::EvaluationDistance::Euclidean;  // no mesh to measure along
    emit evaluationSettingsChanged();
  }
  if (sameExceptTruth(inputs, m_inputs)) {  // only the truth: the result stays, its scoring is redone
    m_inputs = inputs;
    if (truthChangedNow) emit truthChanged();
    scheduleEvaluation();
    return;
  }
  m_inputs = inputs;
  ++m_request;  // results of the previous inputs are stale
  m_result = {};
  m_lastComplete = {};
  ++m_resultSerial;
  m_selectedNode = -1;
  m_selectedPair = {-1, -1};
  m_selectedRegion = -1;
  m_selectedSamples.clear();
  emit inputsChanged();
  if (truthChangedNow) emit truthChanged();
  emit resultChanged();
  emit selectionChanged();
  scheduleEvaluation();
  scheduleRun();
  // A run of the previous inputs that no new run replaced (no skeleton now, or no automatic re-run): stop it, or
  // the Document would stay busy with a result nobody takes.
  if (m_busy && !m_extracting && m_request != m_submitted) {
    m_worker->cancel();
    m_busy = false;
    emit busyChanged(false);
  }
}

// ---- parameters -----------------------------------------------------------------------------------------

void Document::setParameter(const QString& name, const core::ParamValue& value) {
  const core::ParamInfo info = core::findParameter(name.toStdString());
  core::Params next = m_params;
  core::setParameter(next, info, value);
  if (next == m_params) return;
  const QString text = tr("Set %1 = %2").arg(name, QString::fromStdString(core::formatParameterValue(info.get(next))));
  m_undo->push(new ParamsCommand(this, m_params, next, name, text));
}

void Document::setParams(const core::Params& params, const QString& description) {
  if (params == m_params) return;
  m_undo->push(new ParamsCommand(this, m_params, params, {}, description));
}

void Document::applyParams(const core::Params& params, bool run) {
  m_params = params;
  emit paramsChanged();
  if (run) scheduleRun();
}

// ---- detection ------------------------------------------------------------------------------------------

void Document::setAutoRun(bool on) {
  m_autoRun = on;
  if (on && !resultIsCurrent()) scheduleRun();
}

void Document::scheduleRun() {
  if (m_autoRun) run();
}

void Document::detect() {
  if (m_inputs.hasCloud() && !m_inputs.hasSkeleton()) {
    // As `symskel detect` without --skeleton: extract one first; the detection follows the new inputs.
    if (!m_extracting) {
      log(LogLevel::Info, tr("%1 has no skeleton: extracting one first (Run ▸ Extract skeleton), then detecting")
                              .arg(QFileInfo(m_inputs.cloudPath).fileName()));
      extractSkeleton();
    }
    m_runAfterExtraction = true;
    return;
  }
  if (!m_inputs.hasCloud()) {
    log(LogLevel::Warning, tr("Nothing to detect: open a point cloud first (File ▸ Open cloud…, Ctrl+O)"));
    return;
  }
  run();
}

void Document::run() {
  if (!m_inputs.hasCloud() || !m_inputs.hasSkeleton()) return;
  DetectionRequest request;
  request.inputs = m_inputs.data;
  request.cloudVersion = m_inputs.cloudVersion;
  request.skeletonVersion = m_inputs.skeletonVersion;
  request.mapVersion = m_inputs.mapVersion;
  request.params = m_params;
  request.serial = ++m_request;
  const int serial = request.serial;
  m_submitted = serial;
  m_worker->submit(std::move(request));
  m_progressClock.start();
  // A filter threshold change needs a few milliseconds of the worker to give the new counts. Giving it up to
  // 25 ms before this thread goes back to the event loop queues that result ahead of the repaint the change
  // caused (Qt posts repaints at low priority): on software OpenGL a repaint of the window takes several frames
  // of time and starves the worker, which otherwise put the counts several repaints behind the change.
  m_worker->waitForPartial(serial, 25);
  if (!m_busy) {
    m_busy = true;
    emit busyChanged(true);
  }
  emit runStarted();
}

void Document::cancel() {
  if (!m_busy) return;
  if (m_extracting) {  // the extraction's watcher ends the busy state once the contraction has stopped
    m_extractionCancel->store(true);
    return;
  }
  m_worker->cancel();
  ++m_request;               // whatever the cancelled run still delivers is ignored
  if (!m_result.complete) {  // the cancelled run's partial result goes; the last complete one comes back
    m_result = m_lastComplete;
    ++m_resultSerial;
    emit resultChanged();
    scheduleEvaluation();
  }
  m_busy = false;
  emit busyChanged(false);
  const QString message = tr("Cancelled; the previous result is kept");
  log(LogLevel::Warning, message);
  emit runFinished(false, message);
}

void Document::onWorkerResult(int request) {
  const core::DetectionResult result = m_worker->takeResult();  // one per signal, superseded or not
  if (request != m_request) return;                             // superseded
  m_result = result;
  ++m_resultSerial;
  if (result.complete) m_lastComplete = result;
  // A selection that no longer exists in the new result is dropped.
  const int nodes = result.skeleton ? result.skeleton->refined.skeleton.nodeCount() : 0;
  bool selectionChangedNow = false;
  if (m_selectedNode >= nodes || m_selectedPair.b >= nodes) {
    m_selectedNode = -1;
    m_selectedPair = {-1, -1};
    selectionChangedNow = true;
  }
  const int samples = result.sampling ? static_cast<int>(result.sampling->samples.size()) : 0;
  if (!m_selectedSamples.empty() && m_selectedSamples.back() >= samples) {
    m_selectedSamples.clear();
    selectionChangedNow = true;
  }
  emit resultChanged();
  if (selectionChangedNow) emit selectionChanged();
  scheduleEvaluation();
  if (!result.complete) return;
  m_busy = false;
  emit busyChanged(false);
  const core::DetectionStats& s = result.stats;
  const QString message =
      tr("Detection finished: %1 symmetric node pairs, %2 clusters, %3 regions; %4 of %5 stages recomputed in %6 ms")
          .arg(s.symmetricPairs)
          .arg(s.clusterCount)
          .arg(s.regions)
          .arg(result.recomputedStages)
          .arg(core::cacheEntriesUpTo(core::Stage::Regions))
          .arg(QLocale().toString(result.timings.total, 'f', 0));
  log(LogLevel::Info, message);
  if (result.confidence && result.confidence->poor) {
    log(LogLevel::Warning,
        QString::fromStdString(core::confidenceWarning(*result.confidence, m_inputs.skeletonPath.isEmpty(), false)));
  }
  emit runFinished(true, message);
}

void Document::onWorkerFailed(const QString& message, int request) {
  if (request != m_request) return;
  m_lastError = message;
  m_busy = false;
  emit busyChanged(false);
  log(LogLevel::Error, message);
  emit runFinished(false, message);
}

void Document::onWorkerCancelled(int request) {
  // A superseded run reports cancelled too; only a run nobody replaced ends the busy state (Document::cancel
  // already did that for the user's Cancel).
  if (request != m_request) return;
  m_busy = false;
  emit busyChanged(false);
  emit runFinished(false, tr("Cancelled"));
}

// ---- evaluation -------------------------------------------------------------------------------------------

void Document::scheduleEvaluation() {
  const auto truth = m_inputs.truth;
  const auto drop = [this] {
    ++m_evaluationRequest;
    m_evaluationRequested.reset();
    const bool changed = m_evaluation || m_evaluating || !m_evaluationError.isEmpty();
    m_evaluation.reset();
    m_evaluating = false;
    m_evaluationError.clear();
    if (changed) emit evaluationChanged();
  };
  if (truth && hasResult() && !m_result.complete) {
    // The complete result follows; meanwhile the last scoring stays, if it scores against this truth.
    if (!m_evaluationRequested || m_evaluationRequested->truth != truth ||
        m_evaluationRequested->distance != m_evaluationDistance)
      drop();
    return;
  }
  if (!truth || !m_result.sampling || !m_result.pointMap || !m_inputs.hasCloud()) {
    drop();
    return;
  }
  auto request = std::make_shared<Evaluation>();
  request->distance = m_evaluationDistance;
  request->sampling = m_result.sampling;
  request->pointMap = m_result.pointMap;
  request->regions = m_result.regions;
  request->truth = truth;
  const auto same = [&](const std::shared_ptr<const Evaluation>& other) {
    return other && other->distance == request->distance && other->sampling == request->sampling &&
           other->pointMap == request->pointMap && other->regions == request->regions && other->truth == truth;
  };
  if (same(m_evaluationRequested)) return;  // scored already, or being scored
  request->detectedPartner = request->pointMap->partnerPoint;
  m_evaluationRequested = request;
  const int serial = ++m_evaluationRequest;
  const bool wasEvaluating = m_evaluating;
  m_evaluating = true;
  if (!wasEvaluating) emit evaluationChanged();

  const auto inputs = m_inputs.data;
  const auto evaluate = [request, inputs]() {
    EvaluationOutcome outcome;
    try {
      auto done = std::make_shared<Evaluation>(*request);
      core::EvaluationOptions options;
      options.distance = request->distance;
      done->figures = core::evaluateCorrespondence(inputs->cloud.points, evaluatedDetection(*request),
                                                   request->truth->map.partners, request->truth->triangles, options);
      outcome.evaluation = std::move(done);
    } catch (const std::exception& error) {
      outcome.error = QString::fromStdString(request->truth->path.toStdString() + ": " + error.what());
    }
    return outcome;
  };
  runInBackground(this, evaluate, [this, serial](const EvaluationOutcome& outcome) {
    if (serial != m_evaluationRequest) return;  // superseded
    m_evaluating = false;
    m_evaluation = outcome.evaluation;
    m_evaluationError = outcome.error;
    if (!outcome.error.isEmpty()) log(LogLevel::Warning, outcome.error);
    emit evaluationChanged();
  });
}

void Document::setEvaluationDistance(core::EvaluationDistance distance) {
  if (distance == m_evaluationDistance) return;
  if (distance == core::EvaluationDistance::MeshGeodesic && (!m_inputs.truth || m_inputs.truth->triangles.empty())) {
    log(LogLevel::Warning, tr("The mesh-geodesic error needs the faces of a mesh; the cloud has none"));
    emit evaluationSettingsChanged();  // views showing the refused choice go back
    return;
  }
  m_evaluationDistance = distance;
  emit evaluationSettingsChanged();
  scheduleEvaluation();
}

void Document::setErrorColourLimit(double limit) {
  if (!(limit > 0) || !std::isfinite(limit)) throw ParameterError("the error colour limit must be a positive number");
  if (limit == m_errorColourLimit) return;
  m_errorColourLimit = limit;
  emit evaluationSettingsChanged();
}

bool Document::waitUntilIdle(int timeoutMs) {
  QDeadlineTimer deadline(timeoutMs);
  while (m_busy || m_loading > 0 || m_evaluating) {
    if (deadline.hasExpired()) return false;
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 20);
  }
  QCoreApplication::processEvents();
  return true;
}

// ---- completion -------------------------------------------------------------------------------------------

std::size_t Inputs::synthesizedCount() const {
  return static_cast<std::size_t>(std::count(synthesized.begin(), synthesized.end(), std::uint8_t{1}));
}

void Document::acceptCompletion(const core::CompletionResult& completion, int cloudVersion) {
  if (!m_inputs.hasCloud()) throw ParameterError("there is no cloud to complete");
  if (cloudVersion != m_inputs.cloudVersion)
    throw ParameterError("the cloud changed since the completion was computed; preview it again");
  if (completion.points.empty()) throw ParameterError("the completion adds no points");
  Inputs next = m_inputs;
  auto data = std::make_shared<core::PipelineInputs>(*next.data);
  std::vector<std::uint8_t> flags;
  data->cloud = core::completedCloud(m_inputs.data->cloud, completion, &flags);
  if (!m_inputs.synthesized.empty())  // points synthesized before stay flagged
    std::copy(m_inputs.synthesized.begin(), m_inputs.synthesized.end(), flags.begin());
  if (!data->surfaceMap.empty()) {
    data->surfaceMap.resize(data->cloud.size(), -1);  // -1: the nearest refined node (core::transferSurfaceMap)
    ++next.mapVersion;
  }
  next.synthesized = std::move(flags);
  next.faces.reset();  // the mesh's faces index the points as loaded, not the completed cloud
  next.data = std::move(data);
  // A version never applied before: the worker's pipeline must not take this cloud for one it has cached.
  next.cloudVersion = m_maxCloudVersion + 1;
  if (next.truth) {
    next.truth.reset();
    log(LogLevel::Warning, tr("The ground truth names the scanned points only: it is set aside with the completed "
                              "cloud (Undo brings it back)"));
  }
  const auto added = static_cast<int>(completion.points.size());
  const auto holes = static_cast<int>(completion.holes.size());
  m_undo->push(new InputsCommand(this, m_inputs, std::move(next), m_params, m_params,
                                 tr("Complete %n hole(s)", "", holes) + tr(" (+%n point(s))", "", added)));
  log(LogLevel::Info, tr("Completion accepted: %n point(s) added", "", added));
}

void Document::exportCompletedScan(const QString& path, bool onlyNew, io::XyzLayout xyz) const {
  if (!m_inputs.hasCloud()) throw InputError("there is no cloud to export");
  const core::PointCloud& cloud = m_inputs.data->cloud;
  std::vector<std::uint8_t> flags = m_inputs.synthesized;
  flags.resize(cloud.size(), 0);
  std::vector<std::filesystem::path> inputs;
  for (const QString& input : {m_inputs.cloudPath, m_inputs.skeletonPath, m_inputs.mapPath}) {
    if (!input.isEmpty()) inputs.push_back(toPath(input));
  }
  if (!onlyNew) {
    io::writeFlaggedCloud(toPath(path), cloud, flags, inputs, xyz);
    return;
  }
  core::PointCloud added;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (flags[i] == 0) continue;
    added.points.push_back(cloud.points[i]);
    if (cloud.hasNormals()) added.normals.push_back(cloud.normals[i]);
    if (cloud.hasColors()) added.colors.push_back(cloud.colors[i]);
  }
  if (added.empty()) throw InputError("no point was synthesized: accept a completion first (Completion panel)");
  io::writeFlaggedCloud(toPath(path), added, std::vector<std::uint8_t>(added.size(), 1), inputs, xyz);
}

// ---- selection ------------------------------------------------------------------------------------------

void Document::selectNode(int node) {
  if (node == m_selectedNode) return;
  m_selectedNode = node;
  emit selectionChanged();
}

void Document::selectPair(core::NodePair pair) {
  if (pair.a > pair.b) std::swap(pair.a, pair.b);
  if (pair == m_selectedPair) return;
  m_selectedPair = pair;
  emit selectionChanged();
}

void Document::selectRegion(int region) {
  if (region == m_selectedRegion) return;
  m_selectedRegion = region;
  emit selectionChanged();
}

void Document::selectSamples(std::vector<int> samples) {
  std::sort(samples.begin(), samples.end());
  samples.erase(std::unique(samples.begin(), samples.end()), samples.end());
  if (samples == m_selectedSamples) return;
  m_selectedSamples = std::move(samples);
  emit selectionChanged();
}

void Document::clearSelection() {
  m_selectedNode = -1;
  m_selectedPair = {-1, -1};
  m_selectedRegion = -1;
  m_selectedSamples.clear();
  emit selectionChanged();
}

void Document::showPairs(PairLayer layer) {
  if (layer == m_shownPairs) return;
  m_shownPairs = layer;
  emit shownPairsChanged();
}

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
