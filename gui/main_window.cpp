#include "main_window.h"

#include "file_path.h"
#include "main_window_files.h"

#include "document.h"
#include "file_dialogs.h"
#include "panels/clusters_panel.h"
#include "panels/completion_panel.h"
#include "panels/data_panel.h"
#include "panels/evaluation_panel.h"
#include "panels/filters_panel.h"
#include "panels/log_panel.h"
#include "panels/vote_matrix_panel.h"
#include "scene_view.h"

#include "symskel/core/error.h"
#include "symskel/version.h"

#include "progress_indicator.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

#include <exception>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <ostream>

// Q_INIT_RESOURCE must be called from the global namespace.
static void initStudioResources() { Q_INIT_RESOURCE(studio); }

namespace symskel::gui {
namespace {

constexpr int kMaxRecentFiles = 10;
constexpr int kAutosaveIntervalMs = 30'000;

}  // namespace

MainWindow::MainWindow(Document* doc, QString autosavePath, QWidget* parent)
    : QMainWindow(parent), m_doc(doc), m_autosavePath(std::move(autosavePath)) {
  initStudioResources();
  setObjectName("SymSkelStudio");
  setWindowIcon(QIcon(":/icons/symskel.svg"));
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);
  // The right-hand panels run the window's full height and the Log spans the Filters and the 3D view: spanning
  // the whole width, it was held to the vote matrix's minimum height and could hardly be dragged taller.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

  m_scene = new SceneView(doc, this);
  setCentralWidget(m_scene);
  createDocks();
  createMenus();

  m_status = new QLabel;
  m_progress = new ProgressIndicator;
  m_progress->setRange(0, 1000);
  m_progress->setMaximumWidth(340);  // room for "Skeleton extraction: 100 %"
  m_progress->setVisible(false);
  statusBar()->addWidget(m_status, 1);
  statusBar()->addPermanentWidget(m_progress);
  connect(m_scene, &SceneView::statusMessage, m_status, &QLabel::setText);

  connect(doc, &Document::busyChanged, m_progress, &QWidget::setVisible);
  connect(doc, &Document::progress, this, [this](double fraction, const QString& stage) {
    m_progress->setValue(static_cast<int>(fraction * 1000));
    m_progress->setFormat(ProgressIndicator::stageTitle(stage) + QStringLiteral(" %p%"));
  });
  connect(doc, &Document::runFinished, this, [this](bool, const QString& message) { m_status->setText(message); });
  connect(doc, &Document::loadFailed, this, [this](const QString& message) {
    m_status->setText(message);
    if (m_interactive) showError(tr("Cannot open the file"), message);
  });
  connect(doc, &Document::inputRefused, this, [this](const QString& message) {
    m_status->setText(message);
    if (m_interactive) showError(tr("Skeleton not loaded"), message);
  });
  connect(doc, &Document::inputsChanged, this, [this] {
    const Inputs& in = m_doc->inputs();
    for (const QString& path : {in.cloudPath, in.skeletonPath}) {
      if (!path.isEmpty()) addRecentFile(path);
    }
    if (in.hasCloud() && !in.hasSkeleton()) {
      m_status->setText(
          tr("No skeleton yet: ▶ Detect (F5) extracts one from the cloud (Run ▸ Extract skeleton), or "
             "open the cloud's skeleton (File ▸ Open skeleton…, Ctrl+K)."));
    } else if (!in.hasCloud() && in.hasSkeleton()) {
      m_status->setText(tr("Open the point cloud of this skeleton (File ▸ Open cloud…, Ctrl+O)."));
    }
    updateTitle();
  });
  connect(doc, &Document::modifiedChanged, this, &MainWindow::updateTitle);

  if (!m_autosavePath.isEmpty()) {
    m_autosaveTimer = new QTimer(this);
    m_autosaveTimer->setInterval(kAutosaveIntervalMs);
    connect(m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
    m_autosaveTimer->start();
    // A change is saved for recovery soon after it happens, not only every 30 s.
    auto* soon = new QTimer(this);
    soon->setSingleShot(true);
    soon->setInterval(2000);
    connect(soon, &QTimer::timeout, this, &MainWindow::autosave);
    connect(doc, &Document::paramsChanged, soon, qOverload<>(&QTimer::start));
    connect(doc, &Document::inputsChanged, soon, qOverload<>(&QTimer::start));
    connect(doc, &Document::truthChanged, soon, qOverload<>(&QTimer::start));
  }

  QSettings settings;
  resize(1500, 950);
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  rebuildRecentMenu();
  updateTitle();
  m_status->setText(tr("Open a cloud and its skeleton, drop files here, or pick a bundled sample (File ▸ Samples)."));
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
  auto dock = [this](QWidget* panel, const QString& title, const char* name, Qt::DockWidgetArea area) {
    auto* widget = new QDockWidget(title, this);
    widget->setObjectName(QString::fromLatin1(name));
    widget->setWidget(panel);
    widget->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                        QDockWidget::DockWidgetFloatable);
    addDockWidget(area, widget);
    return widget;
  };
  m_data = new DataPanel(m_doc);
  m_filters = new FiltersPanel(m_doc);
  m_votes = new VoteMatrixPanel(m_doc);
  m_clusters = new ClustersPanel(m_doc);
  m_log = new LogPanel(m_doc);
  m_evaluation = new EvaluationPanel(m_doc);
  m_completion = new CompletionPanel(m_doc);
  QDockWidget* data = dock(m_data, tr("Data"), "dock.data", Qt::LeftDockWidgetArea);
  QDockWidget* filters = dock(m_filters, tr("Filters"), "dock.filters", Qt::LeftDockWidgetArea);
  QDockWidget* votes = dock(m_votes, tr("Vote matrix"), "dock.votes", Qt::RightDockWidgetArea);
  QDockWidget* clusters = dock(m_clusters, tr("Clusters"), "dock.clusters", Qt::RightDockWidgetArea);
  QDockWidget* log = dock(m_log, tr("Log"), "dock.log", Qt::BottomDockWidgetArea);
  QDockWidget* evaluation = dock(m_evaluation, tr("Evaluation"), "dock.evaluation", Qt::RightDockWidgetArea);
  QDockWidget* completion = dock(m_completion, tr("Completion"), "dock.completion", Qt::RightDockWidgetArea);
  tabifyDockWidget(data, filters);
  filters->raise();
  tabifyDockWidget(votes, clusters);
  tabifyDockWidget(clusters, evaluation);
  tabifyDockWidget(evaluation, completion);
  votes->raise();
  resizeDocks({filters, votes}, {380, 460}, Qt::Horizontal);
  resizeDocks({log}, {200}, Qt::Vertical);

  connect(m_data, &DataPanel::openCloudRequested, this, [this] {
    const QString path = chooseOpenFile(this, tr("Open a point cloud or mesh"), kCloudFilter, inputFolder());
    if (!path.isEmpty()) m_doc->openCloud(path);
  });
  connect(m_data, &DataPanel::openSkeletonRequested, this, [this] {
    const QString path = chooseOpenFile(this, tr("Open a skeleton"), kSkeletonFilter, inputFolder());
    if (!path.isEmpty()) m_doc->openSkeleton(path);
  });
  connect(m_data, &DataPanel::saveSkeletonRequested, this, [this] {
    const QString path = chooseSaveFile(tr("Save the skeleton"), tr("Skeletons (*.cg *.ply)"), "cg", "skeleton");
    if (path.isEmpty()) return;
    try {
      m_doc->saveSkeleton(path);
      m_doc->log(LogLevel::Info, tr("Skeleton written: %1").arg(path));
    } catch (const std::exception& error) {
      showError(tr("Cannot save the skeleton"), QString::fromStdString(error.what()));
    }
  });
  connect(m_evaluation, &EvaluationPanel::loadTruthRequested, this, &MainWindow::loadTruth);
  connect(m_evaluation, &EvaluationPanel::colourByErrorRequested, this,
          [this] { m_scene->setColourMode(ColourMode::Error); });
  // A new ground truth is what the Evaluation panel shows: bring it forward.
  connect(m_doc, &Document::truthChanged, this, [this] {
    if (m_doc->hasTruth()) showEvaluationPanel();
  });
  m_completion->setPaintAction(m_scene->paintHoleAction());
  m_scene->setBrushRadius(m_completion->brushRadius());
  connect(m_completion, &CompletionPanel::brushRadiusChanged, m_scene, &SceneView::setBrushRadius);
  connect(m_completion, &CompletionPanel::overlayChanged, m_scene, &SceneView::setCompletionOverlay);
  connect(m_scene, &SceneView::holePainted, m_completion, &CompletionPanel::paintPoints);
  connect(m_completion, &CompletionPanel::completionAccepted, this, [this] {
    m_scene->setPaintingHoles(false);
    m_scene->setColourMode(ColourMode::Synthesized);
  });
  // Painting holes is the Completion panel's job: bring it forward.
  connect(m_scene->paintHoleAction(), &QAction::toggled, this, [this](bool on) {
    if (on) showCompletionPanel();
  });
  connect(m_data, &DataPanel::openSurfaceMapRequested, this, [this] {
    const QString path = chooseOpenFile(this, tr("Open a surface map"), tr("All files (*)"), inputFolder());
    if (!path.isEmpty()) m_doc->openSurfaceMap(path);
  });
}

void MainWindow::openFiles(const QStringList& paths) {
  QString cloud;
  QString skeleton;
  QString truth;
  for (const QString& path : paths) {
    switch (kindOf(path)) {
      case FileKind::Session:
        openSessionFrom(path);
        return;
      case FileKind::Skeleton:
        skeleton = path;
        break;
      case FileKind::SurfaceMap:
        m_doc->openSurfaceMap(path);
        break;
      case FileKind::Truth:
        truth = path;
        break;
      case FileKind::Cloud:
        // Two clouds dropped together: the second PLY/OBJ is taken as the skeleton (both formats hold either).
        if (cloud.isEmpty()) {
          cloud = path;
        } else {
          skeleton = path;
        }
        break;
    }
  }
  if (!cloud.isEmpty() && !skeleton.isEmpty()) {
    m_doc->openPair(cloud, skeleton);
  } else if (!cloud.isEmpty()) {
    m_doc->openCloud(cloud);
  } else if (!skeleton.isEmpty()) {
    m_doc->openSkeleton(skeleton);
  }
  if (truth.isEmpty()) return;
  if (!m_doc->isLoading()) {
    m_doc->openTruth(truth);
    return;
  }
  // A truth names the points of the cloud: with a cloud in the same drop it is read once the cloud is in (not at
  // all if the cloud fails to load).
  auto* once = new QObject(this);
  connect(
      m_doc, &Document::inputsChanged, once,
      [this, truth, once] {
        m_doc->openTruth(truth);
        once->deleteLater();
      },
      Qt::SingleShotConnection);
  connect(m_doc, &Document::loadFailed, once, &QObject::deleteLater);
}

bool MainWindow::saveSessionTo(const QString& path) {
  try {
    m_doc->saveSession(path, m_scene->viewState(), m_completion->holes());
    m_completion->markSaved();
    addRecentFile(path);
    updateTitle();
    return true;
  } catch (const std::exception& error) {
    showError(tr("Cannot save the session"), QString::fromStdString(error.what()));
    return false;
  }
}

bool MainWindow::openSessionFrom(const QString& path) {
  try {
    const Document::OpenedSession session = m_doc->openSession(path);
    // The camera and the painted holes apply once the inputs are in (a new cloud resets the camera and drops the
    // holes of the previous one first).
    auto apply = [this, session] {
      m_scene->setViewState(session.view);
      if (!session.holes.empty()) {
        m_completion->restoreHoles(session.holes);
        showCompletionPanel();
      }
    };
    auto* once = new QObject(this);
    connect(m_doc, &Document::inputsChanged, once, [apply, once] {
      apply();
      once->deleteLater();
    });
    // A session whose inputs fail to load leaves its camera and holes behind (not on the next cloud opened).
    connect(m_doc, &Document::loadFailed, once, [once] { once->deleteLater(); });
    if (!m_doc->isLoading()) {
      apply();
      once->deleteLater();
    }
    addRecentFile(path);
    return true;
  } catch (const std::exception& error) {
    m_lastSessionError = QString::fromStdString(error.what());
    m_doc->log(LogLevel::Error, m_lastSessionError);
    if (m_interactive) showError(tr("Cannot open the session"), m_lastSessionError);
    return false;
  }
}

QImage MainWindow::grabWindow() { return grab().toImage(); }

bool MainWindow::offerRecovery(bool ask) {
  if (m_autosavePath.isEmpty() || !QFileInfo::exists(m_autosavePath)) return false;
  if (ask && QMessageBox::question(this, tr("Recover the last session?"),
                                   tr("SymSkel Studio did not close normally last time. Restore the session it "
                                      "autosaved (inputs, parameters and view)?")) != QMessageBox::Yes) {
    QFile::remove(m_autosavePath);
    return false;
  }
  const bool ok = openSessionFrom(m_autosavePath);
  if (ok) m_doc->log(LogLevel::Info, tr("Recovered the autosaved session %1").arg(m_autosavePath));
  return ok;
}

void MainWindow::autosave() {
  if (m_autosavePath.isEmpty() || !m_doc->inputs().hasCloud()) return;
  try {
    QDir().mkpath(QFileInfo(m_autosavePath).absolutePath());
    m_doc->autosaveSession(m_autosavePath, m_scene->viewState(), m_completion->holes());
  } catch (const std::exception& error) {
    m_doc->log(LogLevel::Warning, tr("Autosave failed: %1").arg(QString::fromStdString(error.what())));
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  const bool unsavedHoles = m_completion->hasUnsavedWork();
  if (m_interactive && m_doc->inputs().hasCloud() && (m_doc->isModified() || unsavedHoles)) {
    const QString what =
        !m_doc->isModified()
            ? tr("The painted holes or the completion preview are not saved. Save the session before closing?")
        : m_doc->inputs().synthesizedCount() > 0
            ? tr("The session has unsaved changes, among them %n point(s) added by completion. Save it "
                 "(with the completed scan beside it) before closing?",
                 "", static_cast<int>(m_doc->inputs().synthesizedCount()))
            : tr("The session has unsaved changes. Save it before closing?");
    const auto answer = QMessageBox::question(this, tr("Unsaved session"), what,
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel) {
      event->ignore();
      return;
    }
    if (answer == QMessageBox::Save) {
      const QString path = m_doc->sessionPath().isEmpty()
                               ? chooseSaveFile(tr("Save session"), kSessionFilter, "symskel", "session")
                               : m_doc->sessionPath();
      if (path.isEmpty() || !saveSessionTo(path)) {
        event->ignore();
        return;
      }
    }
  }
  m_doc->cancel();
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  if (!m_autosavePath.isEmpty()) QFile::remove(m_autosavePath);  // a normal exit leaves nothing to recover
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls()) {
    if (url.isLocalFile()) paths << url.toLocalFile();
  }
  if (!paths.isEmpty()) {
    openFiles(paths);
    event->acceptProposedAction();
  }
}

void MainWindow::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentFiles) recent.removeLast();
  settings.setValue("recentFiles", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  m_recentMenu->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent) {
    m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] { openFiles({path}); })->setToolTip(path);
  }
  m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::updateTitle() {
  const Inputs& in = m_doc->inputs();
  QString name =
      m_doc->sessionPath().isEmpty() ? QFileInfo(in.cloudPath).fileName() : QFileInfo(m_doc->sessionPath()).fileName();
  if (name.isEmpty()) name = tr("untitled");
  setWindowTitle(tr("%1%2 — SymSkel Studio").arg(name, m_doc->isModified() ? QStringLiteral("*") : QString()));
}

void MainWindow::showError(const QString& title, const QString& message) {
  m_doc->log(LogLevel::Error, message);
  if (m_interactive) QMessageBox::warning(this, title, message);
}

QString MainWindow::chooseSaveFile(const QString& title, const QString& filters, const QString& suffix,
                                   const QString& what, QString* selectedFilter) {
  return gui::chooseSaveFile(this, title, filters, suffix,
                             suggestedFileName(m_doc->inputs().cloudPath, what.isEmpty() ? suffix : what, suffix),
                             inputFolder(), selectedFilter);
}

QString MainWindow::inputFolder() const {
  return m_doc->inputs().cloudPath.isEmpty() ? QString() : QFileInfo(m_doc->inputs().cloudPath).absolutePath();
}

QString MainWindow::aboutText() {
  return tr("<h3>SymSkel Studio %1</h3><p>Git revision %2</p>"
            "<p>Intrinsic symmetry of imperfect point clouds through their curve skeletons.</p>"
            "<p>Implements %3.</p>"
            "<p>Bundled sample shapes (File ▸ Samples), for research and academic use with attribution: the elephant "
            "from libigl-tutorial-data and alecjacobson/common-3d-test-models; the test animation humanoid from "
            "taiya/cloudcontr (Cao, Tagliasacchi, Olson, Zhang, Cohen-Or, <i>Point Cloud Skeletons via "
            "Laplacian-Based Contraction</i>, SMI 2010). Cite these sources in any publication that uses the "
            "shapes.</p>")
      .arg(QString::fromUtf8(symskel::version()).toHtmlEscaped(),
           QString::fromUtf8(symskel::gitRevision()).toHtmlEscaped(),
           QString::fromUtf8(symskel::paperReference()).toHtmlEscaped());
}

void MainWindow::about() { QMessageBox::about(this, tr("About SymSkel Studio"), aboutText()); }

}  // namespace symskel::gui
