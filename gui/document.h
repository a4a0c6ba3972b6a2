// The studio's one Document (docs/design.md §7): it owns the inputs (cloud, skeleton, surface map), the parameters, the
// latest detection result and the selection shared by every view. Panels are thin views: they read from here,
// call the mutators, and repaint on the change signals. Loads and parameter changes are QUndoStack commands.
// Detection runs on a worker thread (DetectionWorker); a newer request cancels an older one in flight.
#pragma once

#include "symskel/core/completion.h"
#include "symskel/core/evaluation.h"
#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/types.h"
#include "symskel/io/completed_cloud.h"
#include "symskel/io/symmetry_truth.h"

#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QSet>
#include <QString>
#include <QStringList>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

class QUndoStack;

namespace symskel::gui {

class DetectionWorker;

/// Which node pairs the 3D view draws: the survivors of one step of the cascade (Fig. 3) or the result.
enum class PairLayer { None, Similarity, Branch, Profile, Electors, ElectorPairs, Symmetric };

enum class LogLevel { Info, Warning, Error };

/// A ground-truth symmetric map of the loaded cloud (File ▸ Load Ground Truth…), as `symskel eval` reads it.
struct GroundTruth {
  QString path;           ///< the file opened: X.vts (its X.sym.vts is found next to it) or a partner list
  io::SymmetryTruth map;  ///< #points: each point's true partners (0-based), and the files read
  /// The cloud's mesh faces (0-based vertex indices) when the cloud is a mesh's vertices: they give the √area
  /// normalisation and the mesh-geodesic distance. Empty for point formats and sampled meshes.
  std::vector<std::array<int, 3>> triangles;
};

/// The latest scoring of the detection against the ground truth (core::evaluateCorrespondence).
struct Evaluation {
  core::CorrespondenceEvaluation figures;
  core::EvaluationDistance distance = core::EvaluationDistance::Euclidean;
  /// What was scored: figures.sampleError is per sample of `sampling`, detectedPartner its detected partners
  /// (input point indices, -1 for none).
  std::shared_ptr<const core::SamplingStage> sampling;
  std::shared_ptr<const core::PointMapResult> pointMap;
  std::shared_ptr<const core::RegionResult> regions;
  std::shared_ptr<const GroundTruth> truth;
  std::vector<int> detectedPartner;
};

/// What was loaded, and from where (paths are kept for sessions and window titles).
struct Inputs {
  std::shared_ptr<const core::PipelineInputs> data;  ///< null until a cloud is loaded
  QString cloudPath;
  QString skeletonPath;
  QString mapPath;
  bool meshSampled = false;  ///< the cloud was area-sampled from a mesh (io::MeshMode::Sample)
  /// The mesh's faces when the cloud is a mesh file's vertices (null for a point format or a sampled mesh): the
  /// skeleton extraction's level sets run on its edges. They index the points as loaded; a cloud of another size
  /// (points added by completion) does not use them.
  std::shared_ptr<const std::vector<std::array<int, 3>>> faces;
  bool skeletonEdited = false;  ///< edited by hand since it was loaded: sessions store it inline
  /// The cloud's ground truth, null for none; another cloud clears it. Changing only the truth keeps the result.
  std::shared_ptr<const GroundTruth> truth;
  /// #points: 1 for a point made by completion (§4.6: accepted in the Completion panel, or read back from a
  /// completed scan's `synthesized` column), 0 for a scanned one; empty when the cloud has none.
  std::vector<std::uint8_t> synthesized;
  /// Bumped when the part changes, so that the worker's pipeline invalidates only the stages depending on it.
  int cloudVersion = 0;
  int skeletonVersion = 0;
  int mapVersion = 0;
  [[nodiscard]] bool hasCloud() const { return data != nullptr && !data->cloud.empty(); }
  [[nodiscard]] bool hasSkeleton() const { return data != nullptr && data->skeleton.nodeCount() > 0; }
  [[nodiscard]] std::size_t synthesizedCount() const;
};

class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  // ---- inputs -------------------------------------------------------------------------------------------
  /// Reads the file in the background; on success an undoable load replaces the cloud (the skeleton stays),
  /// on failure `loadFailed` carries the reader's one-line message and nothing changes.
  void openCloud(const QString& path, bool sampleMesh = false);
  void openSkeleton(const QString& path);
  /// A per-point skeleton-node map (io::readSurfaceMap) for the loaded cloud and skeleton.
  void openSurfaceMap(const QString& path);
  /// Extracts a skeleton and its point -> node map from the loaded cloud in the background (core::extractSkeleton
  /// with params().extraction; progress and Cancel as for a detection). On success an undoable step replaces the
  /// skeleton and the surface map; on failure `loadFailed` carries the message.
  void extractSkeleton();
  [[nodiscard]] bool isExtracting() const { return m_extracting; }
  /// Hand edits of the input skeleton (§4.7: a wrong skeleton is the main failure cause), each one undoable step
  /// that re-runs the detection. Node indices are input skeleton nodes (inputNodeOf maps a refined node, as
  /// selected in the views). Throw ParameterError for an edit that does not apply (nothing changes).
  void deleteSkeletonNode(int node);
  void deleteSkeletonEdge(int a, int b);
  void addSkeletonEdge(int a, int b);
  void mergeSkeletonNodes(int a, int b);
  void moveSkeletonNode(int node, const core::Vec3& position);
  /// The input skeleton node a refined node of the current result stands for, or -1 (an inserted node, no result).
  [[nodiscard]] int inputNodeOf(int refinedNode) const;
  /// Writes the current (input) skeleton as .cg or .ply; throws symskel::Error.
  void saveSkeleton(const QString& path) const;
  /// Loads a cloud and its skeleton as one undoable step (bundled samples, sessions, the command line).
  void openPair(const QString& cloudPath, const QString& skeletonPath, bool sampleMesh = false);
  [[nodiscard]] const Inputs& inputs() const { return m_inputs; }
  [[nodiscard]] bool isLoading() const { return m_loading > 0; }
  /// Reads a ground-truth symmetric map of the loaded cloud in the background (io::readSymmetryTruth: X.vts with
  /// X.sym.vts next to it, or a per-point partner list). On success an undoable step sets it (the detection
  /// result stays), on failure — another point count, a bad line, no cloud — `loadFailed` carries the one-line
  /// message and nothing changes.
  void openTruth(const QString& path);
  /// Undoable removal of the ground truth.
  void clearTruth();
  [[nodiscard]] bool hasTruth() const { return m_inputs.truth != nullptr; }
  /// The bundled samples as {display name, cloud path, skeleton path} (resources/samples, located at run time).
  struct Sample {
    QString name;
    QString cloudPath;
    QString skeletonPath;
  };
  [[nodiscard]] static std::vector<Sample> bundledSamples();

  // ---- parameters ---------------------------------------------------------------------------------------
  [[nodiscard]] const core::Params& params() const { return m_params; }
  /// Undoable; consecutive changes of the same parameter merge into one undo step (slider drags).
  /// Throws ParameterError for a bad value (nothing changes).
  void setParameter(const QString& name, const core::ParamValue& value);
  /// Undoable replacement of every parameter (presets, parameter files, sessions).
  void setParams(const core::Params& params, const QString& description);
  QUndoStack* undoStack() const { return m_undo; }

  // ---- detection ----------------------------------------------------------------------------------------
  /// Run automatically after every change of inputs or parameters (default on).
  [[nodiscard]] bool autoRun() const { return m_autoRun; }
  void setAutoRun(bool on);
  /// The user's Detect (Run ▸ Detect symmetry, F5): run(), or without a skeleton extract one first and then run,
  /// as `symskel detect` does; says so in the log.
  void detect();
  /// Schedules a detection with the current inputs and parameters (no-op without cloud and skeleton).
  void run();
  /// Cancels the computation in flight; the previous result stays.
  void cancel();
  [[nodiscard]] bool isBusy() const { return m_busy; }
  /// The latest finished result (possibly partial: result().complete false while the later stages run).
  /// Default-constructed (null stages) before the first run.
  [[nodiscard]] const core::DetectionResult& result() const { return m_result; }
  [[nodiscard]] bool hasResult() const { return m_result.votes != nullptr; }
  /// False while the shown result was computed with other parameters than the current ones (a run is pending,
  /// failed or was cancelled).
  [[nodiscard]] bool resultIsCurrent() const { return hasResult() && m_result.params == m_params; }
  /// Increases with every new result (views use it to skip redundant rebuilds).
  [[nodiscard]] int resultSerial() const { return m_resultSerial; }
  /// Blocks (running the event loop) until no load, detection or evaluation is pending; false on timeout. For scripted
  /// mode and tests only.
  bool waitUntilIdle(int timeoutMs);
  [[nodiscard]] QString lastError() const { return m_lastError; }

  // ---- evaluation against the ground truth ----------------------------------------------------------------
  /// Recomputed off the GUI thread whenever a complete result or the truth or the distance changes; null while
  /// there is no truth or no complete result, or when the scoring failed (evaluationError says why). A partial
  /// result keeps the previous scoring until the complete one arrives.
  [[nodiscard]] std::shared_ptr<const Evaluation> evaluation() const { return m_evaluation; }
  [[nodiscard]] bool isEvaluating() const { return m_evaluating; }
  [[nodiscard]] QString evaluationError() const { return m_evaluationError; }
  /// How the error is measured (default Euclidean). MeshGeodesic needs the truth's triangles: without them the
  /// setting is refused with a logged warning.
  [[nodiscard]] core::EvaluationDistance evaluationDistance() const { return m_evaluationDistance; }
  void setEvaluationDistance(core::EvaluationDistance distance);
  /// The normalised error at which the 3D view's error colouring saturates (default 0.1 of the diagonal).
  [[nodiscard]] double errorColourLimit() const { return m_errorColourLimit; }
  void setErrorColourLimit(double limit);

  // ---- completion of the scan (§4.6) -------------------------------------------------------------------------
  /// Appends the new points of `completion` (computed on the cloud of version `cloudVersion`) to the cloud as one
  /// undoable step: core::completedCloud keeps every input point as it is and puts the new ones after them,
  /// flagged in inputs().synthesized. The surface map gives the new points no node (their nearest is used); the
  /// ground truth, which names the points it was read for, is set aside (undo restores both). The detection
  /// re-runs on the completed cloud. Throws ParameterError (nothing changes) if there is nothing to add or the
  /// cloud changed since the completion was computed.
  void acceptCompletion(const core::CompletionResult& completion, int cloudVersion);
  /// Writes the cloud with one `synthesized` flag per point (io::writeFlaggedCloud; by the extension: .ply, .xyz,
  /// .pcd; an .xyz is plain x y z [nx ny nz] unless `xyz` asks for the flag column), or only the synthesized points
  /// (all flagged 1). Atomic, never over an input file; throws symskel::Error
  /// (nothing written) on failure, or when `onlyNew` and no point was synthesized.
  void exportCompletedScan(const QString& path, bool onlyNew, io::XyzLayout xyz = io::XyzLayout::Plain) const;

  // ---- selection, shared by the 3D view and the panels ---------------------------------------------------
  [[nodiscard]] int selectedNode() const { return m_selectedNode; }  ///< refined skeleton node, -1 for none
  void selectNode(int node);
  [[nodiscard]] bool hasSelectedPair() const { return m_selectedPair.a >= 0; }
  [[nodiscard]] core::NodePair selectedPair() const { return m_selectedPair; }  ///< {-1, -1} for none
  void selectPair(core::NodePair pair);
  [[nodiscard]] int selectedRegion() const { return m_selectedRegion; }  ///< region id, -1 for none
  void selectRegion(int region);
  /// Sample indices (into result().sampling->samples) picked in the SFE scatter or the 3D view.
  [[nodiscard]] const std::vector<int>& selectedSamples() const { return m_selectedSamples; }
  void selectSamples(std::vector<int> samples);
  void clearSelection();
  [[nodiscard]] PairLayer shownPairs() const { return m_shownPairs; }
  void showPairs(PairLayer layer);

  // ---- sessions -----------------------------------------------------------------------------------------
  /// Saves a `.symskel` session (JSON: format version, input paths, every parameter, `view`, the Completion
  /// panel's painted `holes`). Atomic. When the cloud holds points added by completion, the completed scan (with
  /// its synthesized flags, io::writeFlaggedCloud) is written beside the session as NAME.completed.ply and the
  /// session names it as its cloud; a file of that name that is not this session's own cloud is never replaced
  /// (NAME.completed-2.ply, … instead). Throws symskel::Error on failure.
  void saveSession(const QString& path, const QJsonObject& view, const std::vector<core::Hole>& holes = {});
  /// The crash-recovery copy of the session: as saveSession (a completed cloud beside it), without marking the
  /// session saved. Throws symskel::Error on failure.
  void autosaveSession(const QString& path, const QJsonObject& view, const std::vector<core::Hole>& holes = {});
  /// What a session gives back besides the inputs and parameters it loads.
  struct OpenedSession {
    QJsonObject view;
    std::vector<core::Hole> holes;  ///< painted holes, indices into the session's cloud (checked on load)
  };
  /// Opens a session: loads its inputs and parameters (one undo step) and returns its `view` and holes.
  /// Throws symskel::Error with the file and what was wrong.
  OpenedSession openSession(const QString& path);
  /// The session as JSON (what saveSession writes). `completedCloud`: the file the completed scan was written to,
  /// named as the session's cloud (empty: the loaded cloud's own file).
  [[nodiscard]] QJsonObject sessionJson(const QJsonObject& view, const std::vector<core::Hole>& holes = {},
                                        const QString& completedCloud = {}) const;
  [[nodiscard]] QString sessionPath() const { return m_sessionPath; }
  /// True when inputs or parameters changed since the last save or open.
  [[nodiscard]] bool isModified() const;

  void log(LogLevel level, const QString& message);

 signals:
  void inputsChanged();
  void paramsChanged();
  /// A new result (partial or complete) replaced the previous one.
  void resultChanged();
  void runStarted();
  /// fraction in [0, 1] of the whole run, and the stage being computed.
  void progress(double fraction, const QString& stage);
  /// ok = false on an error (message) or a cancellation (message says so).
  void runFinished(bool ok, const QString& message);
  void busyChanged(bool busy);
  void loadingChanged(bool loading);
  void loadFailed(const QString& message);
  /// An input was refused, the rest of its load applied: a skeleton clearly of another cloud
  /// (core::skeletonForeignToCloud). The message names both files.
  void inputRefused(const QString& message);
  void selectionChanged();
  void shownPairsChanged();
  /// The ground truth was loaded, replaced or cleared (inputsChanged does not fire for the truth alone).
  void truthChanged();
  /// evaluation(), isEvaluating() or evaluationError() changed.
  void evaluationChanged();
  /// The evaluation distance or the error colour limit changed.
  void evaluationSettingsChanged();
  void logMessage(LogLevel level, const QString& message);
  void modifiedChanged(bool modified);

 private:
  friend class InputsCommand;
  friend class ParamsCommand;

  /// Used by the undo commands: swap state without pushing a command.
  void applyInputs(const Inputs& inputs);
  void applyParams(const core::Params& params, bool run);
  void scheduleRun();
  void applySkeletonEdit(const QString& description, core::Skeleton skeleton, std::vector<int> surfaceMap);
  void onWorkerResult(int request);
  void onWorkerFailed(const QString& message, int request);
  void onWorkerCancelled(int request);
  /// Reads the named files (empty: keep the current part) off the GUI thread, then pushes one InputsCommand
  /// that also applies `params` when given (sessions).
  void loadInBackground(const QString& cloudPath, const QString& skeletonPath, const QString& mapPath, bool sampleMesh,
                        const QString& description, std::optional<core::Params> params = {},
                        const QString& truthPath = {});
  /// Scores the current complete result against the truth in the background (or drops the scoring).
  void scheduleEvaluation();

  Inputs m_inputs;
  core::Params m_params;
  QUndoStack* m_undo = nullptr;
  DetectionWorker* m_worker = nullptr;
  core::DetectionResult m_result;
  core::DetectionResult m_lastComplete;  ///< restored when a run is cancelled after its partial result
  int m_resultSerial = 0;
  int m_request = 0;  ///< serial of the latest detection request
  bool m_autoRun = true;
  bool m_busy = false;
  int m_loading = 0;
  bool m_extracting = false;
  bool m_runAfterExtraction = false;
  int m_submitted = -1;  ///< serial of the last request given to the worker  ///< Detect was asked for without a
                         ///< skeleton: run once it is extracted
  std::shared_ptr<std::atomic<bool>> m_extractionCancel;
  QString m_lastError;
  int m_selectedNode = -1;
  core::NodePair m_selectedPair{-1, -1};
  int m_selectedRegion = -1;
  std::vector<int> m_selectedSamples;
  PairLayer m_shownPairs = PairLayer::Symmetric;
  std::shared_ptr<const Evaluation> m_evaluation;
  bool m_evaluating = false;
  int m_evaluationRequest = 0;  ///< serial of the latest scoring; older ones are dropped when they finish
  std::shared_ptr<const Evaluation> m_evaluationRequested;  ///< what the latest scoring scores (no figures)
  QString m_evaluationError;
  core::EvaluationDistance m_evaluationDistance = core::EvaluationDistance::Euclidean;
  double m_errorColourLimit = 0.1;
  QString m_sessionPath;
  QSet<QString> m_ownCompletedScans;  ///< completed scans written (or declared) for sessions: theirs to rewrite
  /// Writes the session (and the completed scan beside it when there is one); returns the completed scan's path.
  QString writeSessionFiles(const QString& path, const QJsonObject& view, const std::vector<core::Hole>& holes);
  int m_maxCloudVersion = 0;      ///< the largest cloud version applied: a completion takes the next (never reused)
  QElapsedTimer m_progressClock;  ///< since the run started or the last progress update passed on
};

/// Node pairs of `layer` in `result` (empty when that stage is not available).
[[nodiscard]] std::vector<core::NodePair> pairsOfLayer(const core::DetectionResult& result, PairLayer layer);

}  // namespace symskel::gui
