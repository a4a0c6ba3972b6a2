// Document: the evaluation against a ground truth, and accepting and exporting a completion.
#include "document.h"

#include "file_path.h"

#include "background.h"
#include "undo_commands.h"

#include "symskel/core/error.h"
#include "symskel/core/evaluated_detection.h"
#include "symskel/io/completed_cloud.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <utility>

namespace symskel::gui {
namespace {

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

}  // namespace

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

}  // namespace symskel::gui
