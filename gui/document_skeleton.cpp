// Document: extracting a skeleton, editing it and saving it.
#include "document.h"

#include "file_path.h"

#include "background.h"
#include "undo_commands.h"

#include "symskel/core/error.h"
#include "symskel/core/skeleton_choice.h"
#include "symskel/core/skeleton_edit.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/io/memory_limit.h"
#include "symskel/io/skeleton_io.h"

#include <QFileInfo>
#include <QUndoStack>

#include <chrono>
#include <exception>
#include <filesystem>
#include <string>
#include <utility>

namespace symskel::gui {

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

}  // namespace symskel::gui
