// Document: the studio's inputs, parameters, detection and selection. Its other parts: document_skeleton.cpp
// (extraction and edits), document_evaluation.cpp (evaluation, completion), document_session.cpp (sessions).
#include "document.h"

#include "file_path.h"

#include "background.h"
#include "data_folders.h"
#include "detection_worker.h"
#include "undo_commands.h"

#include "symskel/core/skeleton_extraction.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/completed_cloud.h"
#include "symskel/io/memory_limit.h"
#include "symskel/io/skeleton_io.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QUndoStack>

#include <algorithm>
#include <exception>
#include <string>
#include <utility>

namespace symskel::gui {
namespace {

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

}  // namespace symskel::gui
