#include "panels/completion_panel.h"

#include "document.h"
#include "panels/scrolling_panel.h"
#include "parameter_editor.h"

#include "symskel/core/hole_finding.h"
#include "symskel/core/progress.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>
#include <exception>
#include <iterator>
#include <string_view>
#include <utility>

namespace symskel::gui {
namespace {

// Progress and cancellation of a preview, from the thread pool to the panel (queued; at most ~7 updates a second).
class PreviewSink final : public core::ProgressSink {
 public:
  PreviewSink(QProgressBar* bar, std::shared_ptr<std::atomic<bool>> cancel) : m_bar(bar), m_cancel(std::move(cancel)) {}
  void report(double fraction, std::string_view) override {
    const auto now = std::chrono::steady_clock::now();
    if (now - m_last < std::chrono::milliseconds(150)) return;
    m_last = now;
    // By name, so that Qt alone copies the argument (background.h).
    QMetaObject::invokeMethod(m_bar, "setValue", Qt::QueuedConnection, Q_ARG(int, static_cast<int>(fraction * 1000)));
  }
  [[nodiscard]] bool cancelled() const override { return m_cancel->load(); }

 private:
  QProgressBar* m_bar;
  std::shared_ptr<std::atomic<bool>> m_cancel;
  std::chrono::steady_clock::time_point m_last{};
};

QString number(double value) { return QLocale().toString(value, 'g', 3); }

QToolButton* actionButton(QAction* action, const char* name) {
  auto* button = new QToolButton;
  button->setDefaultAction(action);
  button->setObjectName(QString::fromLatin1(name));
  button->setToolButtonStyle(Qt::ToolButtonTextOnly);
  return button;
}

}  // namespace

CompletionPanel::CompletionPanel(Document* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  QVBoxLayout* layout = scrollingContent(this);

  auto* holesBox = new QGroupBox(tr("Holes"));
  auto* holes = new QVBoxLayout(holesBox);
  auto* brushRow = new QHBoxLayout;
  m_paint = new QToolButton;
  m_paint->setObjectName("completion.paint");
  m_paint->setToolButtonStyle(Qt::ToolButtonTextOnly);
  brushRow->addWidget(m_paint);
  auto* brushLabel = new QLabel(tr("Brush radius"));
  m_brush = new QDoubleSpinBox;
  m_brush->setObjectName("completion.brush");
  m_brush->setRange(0.2, 20.0);
  m_brush->setSingleStep(0.5);
  m_brush->setDecimals(1);
  m_brush->setSuffix(tr(" % of the diagonal"));
  m_brush->setValue(3.0);
  const QString brushTip = tr("The brush paints the points within this distance of the point under the cursor");
  m_brush->setToolTip(brushTip);
  brushLabel->setToolTip(brushTip);
  connect(m_brush, &QDoubleSpinBox::valueChanged, this,
          [this](double percent) { emit brushRadiusChanged(percent / 100.0); });
  brushRow->addWidget(brushLabel);
  brushRow->addWidget(m_brush, 1);
  holes->addLayout(brushRow);
  auto* hint =
      new QLabel(tr("Paint the points around a hole (or on it) in the 3D view: drag with the brush, "
                    "Shift+drag erases, Ctrl+drag selects the points in a rectangle. Each hole is "
                    "filled from its symmetric counterpart."));
  hint->setWordWrap(true);
  hint->setStyleSheet(QStringLiteral("color: palette(mid);"));
  holes->addWidget(hint);
  m_list = new QListWidget;
  m_list->setObjectName("completion.holes");
  m_list->setMaximumHeight(130);
  connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row < static_cast<int>(m_holes.size())) m_current = row;
  });
  holes->addWidget(m_list);
  auto* holeButtons = new QHBoxLayout;
  m_new = new QPushButton(tr("New Hole"));
  m_new->setObjectName("completion.new");
  m_new->setToolTip(tr("The next stroke paints another hole"));
  m_clear = new QPushButton(tr("Clear"));
  m_clear->setObjectName("completion.clear");
  m_clear->setToolTip(tr("Unpaint the selected hole"));
  m_remove = new QPushButton(tr("Remove"));
  m_remove->setObjectName("completion.remove");
  m_remove->setToolTip(tr("Remove the selected hole from the list"));
  m_find = new QPushButton(tr("Find Holes"));
  m_find->setObjectName("completion.find");
  m_find->setToolTip(
      tr("Find the holes from the symmetry: the parts whose mirror image is missing (remove those you do not want)"));
  connect(m_new, &QPushButton::clicked, this, &CompletionPanel::newHole);
  connect(m_find, &QPushButton::clicked, this, &CompletionPanel::findHoles);
  connect(m_clear, &QPushButton::clicked, this, &CompletionPanel::clearCurrentHole);
  connect(m_remove, &QPushButton::clicked, this, [this] { removeHole(m_current); });
  holeButtons->addWidget(m_find);
  holeButtons->addWidget(m_new);
  holeButtons->addWidget(m_clear);
  holeButtons->addWidget(m_remove);
  holeButtons->addStretch(1);
  holes->addLayout(holeButtons);
  layout->addWidget(holesBox);

  // The main completion.* parameters (the rest: parameter files and sessions); a change applies at the next Preview.
  auto* settingsBox = new QGroupBox(tr("Settings (§4.6)"));
  auto* settings = new QFormLayout(settingsBox);
  settings->addRow(tr("Blend σ"), new ParameterEditor(doc, QStringLiteral("completion.blend"), settingsBox));
  settings->addRow(tr("Plane window"), new ParameterEditor(doc, QStringLiteral("completion.window"), settingsBox));
  settings->addRow(tr("ICP"), new ParameterEditor(doc, QStringLiteral("completion.icp"), settingsBox));
  settings->addRow(tr("Keep distance"), new ParameterEditor(doc, QStringLiteral("completion.keep"), settingsBox));
  settings->addRow(tr("Thinning"), new ParameterEditor(doc, QStringLiteral("completion.thinning"), settingsBox));
  layout->addWidget(settingsBox);

  auto* fillBox = new QGroupBox(tr("Completion"));
  auto* fill = new QVBoxLayout(fillBox);
  m_previewAction = new QAction(tr("Preview"), this);
  m_previewAction->setToolTip(tr("Fill the holes from their symmetric counterparts (§4.6) and show the new points"));
  m_cancelAction = new QAction(tr("Cancel"), this);
  m_cancelAction->setToolTip(tr("Stop the preview being computed"));
  m_acceptAction = new QAction(tr("Accept"), this);
  m_acceptAction->setToolTip(tr("Add the new points to the cloud (undoable); the scanned points stay as they are"));
  m_discardAction = new QAction(tr("Discard"), this);
  m_discardAction->setToolTip(tr("Drop the preview"));
  connect(m_previewAction, &QAction::triggered, this, &CompletionPanel::preview);
  connect(m_cancelAction, &QAction::triggered, this, &CompletionPanel::cancel);
  connect(m_acceptAction, &QAction::triggered, this, &CompletionPanel::accept);
  connect(m_discardAction, &QAction::triggered, this, &CompletionPanel::discard);
  auto* runButtons = new QHBoxLayout;
  runButtons->addWidget(actionButton(m_previewAction, "completion.preview"));
  runButtons->addWidget(actionButton(m_cancelAction, "completion.cancel"));
  runButtons->addWidget(actionButton(m_acceptAction, "completion.accept"));
  runButtons->addWidget(actionButton(m_discardAction, "completion.discard"));
  runButtons->addStretch(1);
  fill->addLayout(runButtons);
  m_progress = new QProgressBar;
  m_progress->setObjectName("completion.progress");
  m_progress->setRange(0, 1000);
  m_progress->setVisible(false);
  fill->addWidget(m_progress);
  m_statusLabel = new QLabel;
  m_statusLabel->setObjectName("completion.status");
  m_statusLabel->setWordWrap(true);
  fill->addWidget(m_statusLabel);
  m_figures = new QLabel;
  m_figures->setObjectName("completion.figures");
  m_figures->setWordWrap(true);
  m_figures->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_figures->setTextFormat(Qt::RichText);
  fill->addWidget(m_figures);
  layout->addWidget(fillBox);
  layout->addStretch(1);

  m_watcher = new QFutureWatcher<void>(this);
  connect(m_watcher, &QFutureWatcher<void>::finished, this, &CompletionPanel::onFinished);
  connect(doc, &Document::inputsChanged, this, &CompletionPanel::onInputsChanged);
  connect(doc, &Document::resultChanged, this, &CompletionPanel::onResultChanged);
  connect(doc, &Document::busyChanged, this, &CompletionPanel::onResultChanged);
  m_cloudVersion = doc->inputs().cloudVersion;
  refresh();
}

CompletionPanel::~CompletionPanel() {
  // The job reads data it shares (shared_ptr) and posts progress to the bar: let it end before the bar goes.
  if (m_cancelFlag) m_cancelFlag->store(true);
  m_watcher->waitForFinished();
}

void CompletionPanel::setPaintAction(QAction* paint) { m_paint->setDefaultAction(paint); }

// ---- holes --------------------------------------------------------------------------------------------------

void CompletionPanel::paintPoints(const std::vector<int>& points, bool erase) {
  if (points.empty()) return;
  if (erase) {
    if (m_current < 0 || m_holes[static_cast<std::size_t>(m_current)].kind != core::Hole::Kind::Indices) return;
    std::vector<int>& indices = m_holes[static_cast<std::size_t>(m_current)].indices;
    std::vector<int> kept;
    std::set_difference(indices.begin(), indices.end(), points.begin(), points.end(), std::back_inserter(kept));
    if (kept.size() == indices.size()) return;
    indices = std::move(kept);
  } else {
    if (m_current < 0 || m_holes[static_cast<std::size_t>(m_current)].kind != core::Hole::Kind::Indices) {
      m_holes.push_back(core::Hole::fromIndices({}));
      m_current = static_cast<int>(m_holes.size()) - 1;
    }
    std::vector<int>& indices = m_holes[static_cast<std::size_t>(m_current)].indices;
    std::vector<int> merged;
    std::set_union(indices.begin(), indices.end(), points.begin(), points.end(), std::back_inserter(merged));
    if (merged.size() == indices.size()) return;
    indices = std::move(merged);
  }
  m_cloudVersion = m_doc->inputs().cloudVersion;
  dropPreview();
  refresh();
  emitOverlay();
}

void CompletionPanel::newHole() {
  if (m_current >= 0 && m_holes[static_cast<std::size_t>(m_current)].kind == core::Hole::Kind::Indices &&
      m_holes[static_cast<std::size_t>(m_current)].indices.empty())
    return;  // the current one is still empty: paint it first
  m_holes.push_back(core::Hole::fromIndices({}));
  m_current = static_cast<int>(m_holes.size()) - 1;
  refresh();
}

int CompletionPanel::findHoles() {
  QString problem = resultProblem();
  const core::DetectionResult& r = m_doc->result();
  if (problem.isEmpty() && !r.pointMap) problem = tr("Finding holes needs the detection's point map: run it first.");
  std::vector<core::FoundHole> found;
  if (problem.isEmpty()) {
    try {
      found = core::findHoles(m_doc->inputs().data->cloud, r);
    } catch (const std::exception& error) {
      problem = QString::fromStdString(error.what());
    }
  }
  for (const core::FoundHole& hole : found) addSphereHole(hole.centre, hole.radius);
  if (!problem.isEmpty()) {
    m_status = problem;
  } else if (found.empty()) {
    m_status = tr("No hole found: every part's mirror image is present.");
  } else {
    QStringList sizes;
    for (const core::FoundHole& hole : found)
      sizes << QLocale().toString(static_cast<qlonglong>(hole.witnesses.size()));
    m_status = tr("Found %n hole(s), largest first (%1 points without their mirror image); remove those you do not "
                  "want, then Preview.",
                  "", static_cast<int>(found.size()))
                   .arg(sizes.join(", "));
  }
  refresh();
  return static_cast<int>(found.size());
}

void CompletionPanel::addSphereHole(const core::Vec3& centre, double radius) {
  m_holes.push_back(core::Hole::sphere(centre, radius));
  m_current = static_cast<int>(m_holes.size()) - 1;
  m_cloudVersion = m_doc->inputs().cloudVersion;
  dropPreview();
  refresh();
  emitOverlay();
}

void CompletionPanel::clearCurrentHole() {
  if (m_current < 0) return;
  core::Hole& hole = m_holes[static_cast<std::size_t>(m_current)];
  if (hole.kind == core::Hole::Kind::Sphere) {
    removeHole(m_current);
    return;
  }
  hole.indices.clear();
  dropPreview();
  refresh();
  emitOverlay();
}

void CompletionPanel::removeHole(int hole) {
  if (hole < 0 || hole >= static_cast<int>(m_holes.size())) return;
  m_holes.erase(m_holes.begin() + hole);
  m_current = std::min(m_current, static_cast<int>(m_holes.size()) - 1);
  dropPreview();
  refresh();
  emitOverlay();
}

namespace {

/// The holes that hold something (an empty painted hole is not work to keep).
std::vector<core::Hole> nonEmpty(const std::vector<core::Hole>& holes) {
  std::vector<core::Hole> out;
  for (const core::Hole& hole : holes)
    if (hole.kind == core::Hole::Kind::Sphere || !hole.indices.empty()) out.push_back(hole);
  return out;
}

bool sameHoles(const std::vector<core::Hole>& a, const std::vector<core::Hole>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const core::Hole& x, const core::Hole& y) {
    return x.kind == y.kind && x.indices == y.indices && x.centre == y.centre && x.radius == y.radius;
  });
}

}  // namespace

void CompletionPanel::restoreHoles(std::vector<core::Hole> holes) {
  const std::size_t points = m_doc->inputs().hasCloud() ? m_doc->inputs().data->cloud.size() : 0;
  std::vector<core::Hole> kept;
  for (core::Hole& hole : holes) {
    const bool fits = hole.kind == core::Hole::Kind::Sphere ||
                      std::all_of(hole.indices.begin(), hole.indices.end(),
                                  [&](int i) { return i >= 0 && static_cast<std::size_t>(i) < points; });
    if (!fits) {
      m_doc->log(LogLevel::Warning, tr("A painted hole of the session names points the cloud does not have (it has "
                                       "%n point(s)): the hole is left out",
                                       "", static_cast<int>(points)));
      continue;
    }
    if (hole.kind == core::Hole::Kind::Indices) {
      std::sort(hole.indices.begin(), hole.indices.end());
      hole.indices.erase(std::unique(hole.indices.begin(), hole.indices.end()), hole.indices.end());
    }
    kept.push_back(std::move(hole));
  }
  dropPreview();
  m_holes = std::move(kept);
  m_current = static_cast<int>(m_holes.size()) - 1;
  m_cloudVersion = m_doc->inputs().cloudVersion;
  m_savedHoles = nonEmpty(m_holes);
  refresh();
  emitOverlay();
}

bool CompletionPanel::hasUnsavedWork() const {
  return (m_preview && !m_preview->points.empty()) || !sameHoles(nonEmpty(m_holes), m_savedHoles);
}

void CompletionPanel::markSaved() { m_savedHoles = nonEmpty(m_holes); }

double CompletionPanel::brushRadius() const { return m_brush->value() / 100.0; }

void CompletionPanel::setBrushRadius(double fractionOfDiagonal) { m_brush->setValue(fractionOfDiagonal * 100.0); }

// ---- preview ------------------------------------------------------------------------------------------------

QString CompletionPanel::resultProblem() const {
  const Inputs& in = m_doc->inputs();
  if (!in.hasCloud()) return tr("Open a cloud and its skeleton first.");
  const core::DetectionResult& r = m_doc->result();
  if (!m_doc->resultIsCurrent() || !r.complete || !r.skeleton || !r.surface || !r.votes ||
      r.surface->pointToNode.size() != in.data->cloud.size())
    return tr("The completion needs the detection's symmetric node pairs of this cloud: run the detection first.");
  if (r.votes->symmetricPairs.empty())
    return tr("The detection found no symmetric node pairs: nothing to complete the holes from.");
  return {};
}

void CompletionPanel::preview() {
  if (m_running) return;
  const bool anyHole = std::any_of(m_holes.begin(), m_holes.end(), [](const core::Hole& hole) {
    return hole.kind == core::Hole::Kind::Sphere || !hole.indices.empty();
  });
  if (!anyHole) {
    m_status = tr("Paint a hole first (Paint, then drag over the points around the hole).");
    refresh();
    return;
  }
  const QString problem = resultProblem();
  if (problem.isEmpty()) {
    startPreview();
    return;
  }
  if (!m_doc->inputs().hasSkeleton() || !m_doc->inputs().hasCloud()) {
    m_status = problem;
    refresh();
    return;
  }
  // The detection runs (or is started) and the preview follows its result (onResultChanged).
  m_waitingForDetection = true;
  if (!m_doc->isBusy()) m_doc->run();
  m_status = tr("Waiting for the detection to finish; the preview follows.");
  refresh();
}

void CompletionPanel::startPreview() {
  m_waitingForDetection = false;
  std::vector<core::Hole> holes;
  for (const core::Hole& hole : m_holes)
    if (hole.kind == core::Hole::Kind::Sphere || !hole.indices.empty()) holes.push_back(hole);
  m_cancelFlag = std::make_shared<std::atomic<bool>>(false);
  m_running = true;
  m_previewCloudVersion = m_doc->inputs().cloudVersion;
  m_progress->setValue(0);
  m_status = tr("Filling %n hole(s)…", "", static_cast<int>(holes.size()));
  refresh();
  const auto data = m_doc->inputs().data;
  const core::DetectionResult detection = m_doc->result();  // shares the stages: cheap
  auto sink = std::make_shared<PreviewSink>(m_progress, m_cancelFlag);
  const core::CompletionOptions options = m_doc->params().completion;  // completion.* (sessions, parameter files)
  m_job = BackgroundJob<Outcome>([data, detection, holes = std::move(holes), sink, options]() {
    Outcome outcome;
    try {
      const core::CompletionInputs inputs = core::completionInputs(data->cloud, detection);
      outcome.result = core::completeHoles(inputs, holes, options, sink.get());
    } catch (const std::exception& error) {
      outcome.error = QString::fromStdString(error.what());
    }
    return outcome;
  });
  m_watcher->setFuture(m_job.future());
}

void CompletionPanel::cancel() {
  if (m_waitingForDetection) {
    m_waitingForDetection = false;
    m_status = tr("Cancelled");
    refresh();
    return;
  }
  if (!m_running) return;
  m_cancelFlag->store(true);
  // The job stops at its next check; whatever it returns is dropped (onFinished).
  m_running = false;
  m_status = tr("Cancelled; no points were added");
  refresh();
}

void CompletionPanel::onFinished() {
  if (!m_job.valid()) return;
  const Outcome outcome = m_job.take();
  const bool cancelled = m_cancelFlag && m_cancelFlag->load();
  m_running = false;
  if (cancelled || m_previewCloudVersion != m_doc->inputs().cloudVersion) {
    refresh();  // cancelled, or the cloud was replaced meanwhile: the outcome belongs to nothing shown
    return;
  }
  if (!outcome.error.isEmpty()) {
    m_status = tr("The completion failed: %1").arg(outcome.error);
    m_doc->log(LogLevel::Error, m_status);
    refresh();
    return;
  }
  m_preview = outcome.result;
  const core::DetectionResult& r = m_doc->result();
  m_previewSources.clear();
  m_previewTargets.clear();
  if (r.skeleton) {
    const auto& nodes = r.skeleton->refined.skeleton.nodes;
    for (const core::HoleCompletion& hole : m_preview->holes) {
      for (const core::SourceTarget& pair : hole.pairs) {
        if (pair.source < 0 || pair.target < 0 || pair.source >= static_cast<int>(nodes.size()) ||
            pair.target >= static_cast<int>(nodes.size()))
          continue;
        m_previewSources.push_back(nodes[static_cast<std::size_t>(pair.source)]);
        m_previewTargets.push_back(nodes[static_cast<std::size_t>(pair.target)]);
      }
    }
  }
  const std::size_t added = m_preview->points.size();
  m_status = added > 0
                 ? tr("Preview: %n new point(s) in orange. Accept adds them to the cloud.", "", static_cast<int>(added))
                 : tr("The completion found nothing to add (see the notes below).");
  m_doc->log(LogLevel::Info, tr("Completion preview: %n new point(s)", "", static_cast<int>(added)));
  refresh();
  emitOverlay();
}

bool CompletionPanel::accept() {
  if (!m_preview || m_preview->points.empty()) {
    m_status = tr("Nothing to accept: preview first.");
    refresh();
    return false;
  }
  try {
    // The figures stay on show for the completed cloud; the holes, the preview and its pairs go with the cloud
    // they were made on (onInputsChanged, from the Document's change), so the new points are seen unhidden.
    const QString figures = m_figures->text();
    m_doc->acceptCompletion(*m_preview, m_previewCloudVersion);
    const std::size_t added = m_doc->inputs().synthesizedCount();
    m_acceptedFigures = figures;
    m_status = tr("The cloud holds %n synthesized point(s) now (Edit ▸ Undo takes them out again).", "",
                  static_cast<int>(added));
    refresh();
    emitOverlay();
    emit completionAccepted();
    return true;
  } catch (const std::exception& error) {
    m_status = QString::fromStdString(error.what());
    refresh();
    return false;
  }
}

void CompletionPanel::discard() {
  if (!m_preview) return;
  dropPreview();
  m_status = tr("Preview discarded");
  refresh();
  emitOverlay();
}

void CompletionPanel::dropPreview() {
  if (m_running) {
    m_cancelFlag->store(true);
    m_running = false;
  }
  m_waitingForDetection = false;
  m_preview.reset();
  m_previewSources.clear();
  m_previewTargets.clear();
  m_acceptedFigures.clear();
  m_status.clear();
}

void CompletionPanel::onInputsChanged() {
  const int version = m_doc->inputs().cloudVersion;
  if (version == m_cloudVersion) {
    refresh();
    return;
  }
  // Another cloud (or the completed one): the painted indices and the preview belong to the previous one.
  m_cloudVersion = version;
  m_holes.clear();
  m_savedHoles.clear();
  m_current = -1;
  dropPreview();
  refresh();
  emitOverlay();
}

void CompletionPanel::onResultChanged() {
  // The complete result of the current parameters arrives (resultChanged comes before busyChanged); a run that
  // failed or was cancelled ends the wait with the reason.
  if (m_waitingForDetection && m_doc->resultIsCurrent() && m_doc->result().complete) {
    const QString problem = resultProblem();
    if (problem.isEmpty()) {
      startPreview();
    } else {
      m_waitingForDetection = false;
      m_status = problem;
    }
  } else if (m_waitingForDetection && !m_doc->isBusy()) {
    m_waitingForDetection = false;
    m_status = resultProblem();
  }
  refresh();
}

// ---- display ------------------------------------------------------------------------------------------------

QString CompletionPanel::noteText(core::CompletionNote note) {
  switch (note) {
    case core::CompletionNote::NoTargetNodes:
      return tr("No skeleton node lies in or near this hole: paint closer to the skeleton, or a larger region.");
    case core::CompletionNote::NoIntactPartner:
      return tr(
          "Some skeleton nodes near the hole have no symmetric partner with enough points: that part stays "
          "open.");
    case core::CompletionNote::PlaneUndetermined:
      return tr(
          "The symmetric pairs did not fix the mirror plane; a default orientation was used: check the new "
          "points.");
    case core::CompletionNote::IcpNoOverlap:
      return tr("Too little surface around the hole overlaps the copied points: the alignment (ICP) was skipped.");
    case core::CompletionNote::IcpNotImproved:
      return tr("The alignment (ICP) did not improve the fit; the skeleton's transport was kept.");
    case core::CompletionNote::NothingMissing:
      return tr("Every copied point lies on existing surface: nothing seems to be missing here.");
    case core::CompletionNote::PoorFit:
      return tr(
          "The copied surface does not fit the rim of the hole (its residual is above completion.max_residual): "
          "nothing was added. A better skeleton may place it.");
  }
  return {};
}

QString CompletionPanel::describeHole(std::size_t hole) const {
  const core::Hole& h = m_holes[hole];
  if (h.kind == core::Hole::Kind::Sphere) {
    return tr("Hole %1 · sphere at (%2, %3, %4), radius %5")
        .arg(hole + 1)
        .arg(number(h.centre.x()), number(h.centre.y()), number(h.centre.z()), number(h.radius));
  }
  return tr("Hole %1 · %n painted point(s)", "", static_cast<int>(h.indices.size())).arg(hole + 1);
}

QString CompletionPanel::statusText() const { return m_statusLabel->text(); }

QString CompletionPanel::figuresText() const { return m_figures->text(); }

void CompletionPanel::refresh() {
  const QSignalBlocker blocker(m_list);
  m_list->clear();
  for (std::size_t h = 0; h < m_holes.size(); ++h) m_list->addItem(describeHole(h));
  if (m_current >= 0) m_list->setCurrentRow(m_current);
  const bool hasCloud = m_doc->inputs().hasCloud();
  m_new->setEnabled(hasCloud);
  m_clear->setEnabled(m_current >= 0);
  m_remove->setEnabled(m_current >= 0);
  m_previewAction->setEnabled(hasCloud && !m_running && !m_waitingForDetection && !m_holes.empty());
  m_cancelAction->setEnabled(m_running || m_waitingForDetection);
  m_acceptAction->setEnabled(m_preview && !m_preview->points.empty() && !m_running);
  m_discardAction->setEnabled(m_preview.has_value() && !m_running);
  m_progress->setVisible(m_running);

  QString status = m_status;
  if (status.isEmpty()) {
    if (!hasCloud) {
      status = tr("Open a cloud and its skeleton first.");
    } else if (m_holes.empty()) {
      status = tr("Paint a hole: Paint, then drag over the points around it.");
    } else if (const QString problem = resultProblem(); !problem.isEmpty() && !m_doc->isBusy()) {
      status = problem;
    } else {
      status = tr("Preview fills the holes from their symmetric counterparts.");
    }
  }
  m_statusLabel->setText(status);

  QString figures;
  if (m_preview) {
    const QLocale locale;
    for (std::size_t h = 0; h < m_preview->holes.size(); ++h) {
      const core::HoleCompletion& hole = m_preview->holes[h];
      QStringList pairs;
      for (const core::SourceTarget& pair : hole.pairs) {
        if (pairs.size() == 6) {
          pairs << QStringLiteral("…");
          break;
        }
        pairs << QStringLiteral("%1 → %2").arg(pair.source).arg(pair.target);
      }
      figures += QStringLiteral("<p><b>") + tr("Hole %1").arg(h + 1) + QStringLiteral("</b><br>");
      figures += tr("%n point(s) added", "", static_cast<int>(hole.pointsAdded)) + QStringLiteral("<br>");
      figures += tr("%n node pair(s) used", "", static_cast<int>(hole.pairs.size()));
      if (!pairs.isEmpty()) figures += QStringLiteral(" (") + pairs.join(QStringLiteral(", ")) + QStringLiteral(")");
      figures += QStringLiteral("<br>");
      if (hole.icpIterations > 0) {
        figures += tr("ICP residual %1 → %2 (%3 × the point spacing), %n iteration(s)", "", hole.icpIterations)
                       .arg(number(hole.initialResidual), number(hole.icpResidual),
                            number(hole.spacing > 0 ? hole.icpResidual / hole.spacing : 0.0));
      } else {
        figures += tr("Residual %1 (no ICP)").arg(number(hole.icpResidual));
      }
      for (const core::CompletionNote note : hole.notes)
        figures += QStringLiteral("<br><i>") + noteText(note).toHtmlEscaped() + QStringLiteral("</i>");
      figures += QStringLiteral("</p>");
    }
  }
  if (!m_preview) figures = m_acceptedFigures;
  m_figures->setText(figures);
  m_figures->setVisible(!figures.isEmpty());
}

void CompletionPanel::emitOverlay() {
  CompletionOverlay overlay;
  for (const core::Hole& hole : m_holes)
    if (hole.kind == core::Hole::Kind::Indices)
      overlay.paintedPoints.insert(overlay.paintedPoints.end(), hole.indices.begin(), hole.indices.end());
  if (m_preview) overlay.preview = m_preview->points;
  overlay.sources = m_previewSources;
  overlay.targets = m_previewTargets;
  emit overlayChanged(overlay);
}

}  // namespace symskel::gui
