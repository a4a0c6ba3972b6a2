#include "main_window.h"

#include "file_path.h"

#include "document.h"
#include "file_dialogs.h"
#include "image_files.h"
#include "panels/clusters_panel.h"
#include "panels/completion_panel.h"
#include "panels/data_panel.h"
#include "panels/evaluation_panel.h"
#include "panels/filters_panel.h"
#include "panels/log_panel.h"
#include "panels/plot_widgets.h"
#include "panels/vote_matrix_panel.h"
#include "scene_view.h"

#include "symskel/core/error.h"
#include "symskel/io/labelled_cloud.h"
#include "symskel/io/output.h"
#include "symskel/io/result_io.h"
#include "symskel/version.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QJsonDocument>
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
#include "progress_indicator.h"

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

enum class FileKind { Cloud, Skeleton, SurfaceMap, Truth, Session };

// Formats only a skeleton reader accepts; OBJ and PLY hold clouds (or meshes) unless opened as skeletons.
FileKind kindOf(const QString& path) {
  const QString name = QFileInfo(path).fileName().toLower();
  if (name.endsWith(".symskel")) return FileKind::Session;
  for (const char* suffix :
       {".cg", ".tgf", ".swc", ".skeleton", ".skel", ".polylines.txt", ".joints.csv", ".joints.json"}) {
    if (name.endsWith(QLatin1String(suffix))) return FileKind::Skeleton;
  }
  if (name.endsWith(".map") || name.endsWith(".map.txt")) return FileKind::SurfaceMap;
  if (name.endsWith(".vts")) return FileKind::Truth;  // TOSCA/BCICP ground truth (X.vts, X.sym.vts)
  return FileKind::Cloud;
}

const QString kCloudFilter = QObject::tr(
    "Point clouds and meshes (*.ply *.xyz *.pts *.txt *.csv *.pcd *.off *.noff *.coff *.obj *.stl);;All files (*)");
const QString kSkeletonFilter = QObject::tr(
    "Skeletons (*.cg *.obj *.ply *.txt *.polylines.txt *.swc *.tgf *.skeleton *.skel *.csv *.json);;All files (*)");
const QString kSessionFilter = QObject::tr("SymSkel sessions (*.symskel)");
const QString kTruthFilter = QObject::tr("Ground-truth symmetric maps (*.vts *.txt);;All files (*)");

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

void MainWindow::createMenus() {
  // File
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(QIcon(":/icons/open-cloud.svg"), tr("Open &cloud…"), QKeySequence::Open, this, [this] {
    const QString path = chooseOpenFile(this, tr("Open a point cloud or mesh"), kCloudFilter, inputFolder());
    if (!path.isEmpty()) m_doc->openCloud(path);
  });
  file->addAction(tr("Open mesh, &sampled…"), this, [this] {
    const QString path = chooseOpenFile(this, tr("Open a mesh and sample its surface"), kCloudFilter, inputFolder());
    if (!path.isEmpty()) m_doc->openCloud(path, true);
  });
  file->addAction(QIcon(":/icons/open-skeleton.svg"), tr("Open s&keleton…"), QKeySequence(tr("Ctrl+K")), this, [this] {
    const QString path = chooseOpenFile(this, tr("Open a skeleton"), kSkeletonFilter, inputFolder());
    if (!path.isEmpty()) m_doc->openSkeleton(path);
  });
  file->addAction(tr("Open surface &map…"), this, [this] {
    const QString path = chooseOpenFile(this, tr("Open a surface map"), tr("All files (*)"), inputFolder());
    if (!path.isEmpty()) m_doc->openSurfaceMap(path);
  });
  m_loadTruthAction = file->addAction(tr("Load &Ground Truth…"), this, &MainWindow::loadTruth);
  m_loadTruthAction->setStatusTip(
      tr("Score the detection against a ground-truth symmetric map of the cloud (X.vts + X.sym.vts, or a partner "
         "list)"));
  QMenu* samples = file->addMenu(tr("Sa&mples"));
  for (const Document::Sample& sample : Document::bundledSamples()) {
    samples->addAction(sample.name, this, [this, sample] { m_doc->openPair(sample.cloudPath, sample.skeletonPath); });
  }
  samples->setEnabled(!samples->isEmpty());
  m_recentMenu = file->addMenu(tr("&Recent files"));
  file->addSeparator();
  file->addAction(tr("Open s&ession…"), QKeySequence(tr("Ctrl+Shift+O")), this, [this] {
    const QString path = chooseOpenFile(this, tr("Open a session"), kSessionFilter, inputFolder());
    if (!path.isEmpty()) openSessionFrom(path);
  });
  file->addAction(QIcon(":/icons/save.svg"), tr("&Save session"), QKeySequence::Save, this, [this] {
    const QString path = m_doc->sessionPath().isEmpty()
                             ? chooseSaveFile(tr("Save session"), kSessionFilter, "symskel", "session")
                             : m_doc->sessionPath();
    if (!path.isEmpty()) saveSessionTo(path);
  });
  file->addAction(tr("Save session &as…"), QKeySequence::SaveAs, this, [this] {
    const QString path = chooseSaveFile(tr("Save session"), kSessionFilter, "symskel", "session");
    if (!path.isEmpty()) saveSessionTo(path);
  });
  file->addSeparator();
  QMenu* exportMenu = file->addMenu(QIcon(":/icons/export.svg"), tr("&Export"));
  exportMenu->addAction(tr("Result &JSON…"), this, &MainWindow::exportResultJson);
  exportMenu->addAction(tr("&Labelled cloud (PLY)…"), this, &MainWindow::exportLabelledPly);
  exportMenu->addAction(tr("Symmetric node &pairs (CSV)…"), this, &MainWindow::exportNodePairsCsv);
  exportMenu->addAction(tr("&Correspondence-rate curve (PNG/SVG)…"), this, [this] {
    if (!m_evaluation->curve()->data()) {
      showError(tr("Nothing to export"), tr("Load a ground truth and run the detection first."));
      return;
    }
    const QString path = chooseSaveFile(tr("Export the correspondence-rate curve"),
                                        tr("PNG images (*.png);;SVG drawings (*.svg)"), "png", "rate_curve");
    if (!path.isEmpty() && !m_evaluation->curve()->exportTo(path, QSize(640, 420)))
      showError(tr("Export failed"), tr("%1: cannot write").arg(path));
  });
  // Plain XYZ (x y z [nx ny nz], what every tool reads) unless the flagged layout is chosen explicitly.
  const QString flaggedXyz = tr("XYZ text with a synthesized column (*.xyz)");
  const QString scanFilters = tr("PLY clouds, with a synthesized flag per point (*.ply)") + QStringLiteral(";;") +
                              tr("XYZ text, plain x y z (*.xyz)") + QStringLiteral(";;") + flaggedXyz +
                              QStringLiteral(";;") + tr("PCD clouds, with a synthesized field (*.pcd)");
  exportMenu->addAction(tr("Co&mpleted scan (PLY/XYZ/PCD)…"), this, [this, scanFilters, flaggedXyz] {
    QString filter;
    const QString path = chooseSaveFile(tr("Export the completed scan"), scanFilters, "ply", "completed", &filter);
    if (!path.isEmpty())
      exportCompletedScan(path, false, filter == flaggedXyz ? io::XyzLayout::Flagged : io::XyzLayout::Plain);
  });
  exportMenu->addAction(tr("Completed scan, &new points only…"), this, [this, scanFilters, flaggedXyz] {
    QString filter;
    const QString path =
        chooseSaveFile(tr("Export only the points made by completion"), scanFilters, "ply", "new_points", &filter);
    if (!path.isEmpty())
      exportCompletedScan(path, true, filter == flaggedXyz ? io::XyzLayout::Flagged : io::XyzLayout::Plain);
  });
  exportMenu->addSeparator();
  exportMenu->addAction(tr("3D view &screenshot (PNG)…"), QKeySequence(tr("Ctrl+P")), this,
                        &MainWindow::exportScreenshot);
  exportMenu->addAction(tr("&Window screenshot (PNG)…"), this, [this] {
    const QString path =
        chooseSaveFile(tr("Save a screenshot of the window"), tr("PNG images (*.png)"), "png", "window");
    if (path.isEmpty()) return;
    try {
      writeImageFile(path, grabWindow());
    } catch (const std::exception& error) {
      showError(tr("Export failed"), QString::fromStdString(error.what()));
    }
  });
  exportMenu->addAction(tr("&Vote matrix (PNG/SVG)…"), this, [this] {
    const QString path =
        chooseSaveFile(tr("Export the vote matrix"), tr("PNG images (*.png);;SVG drawings (*.svg)"), "png", "votes");
    if (!path.isEmpty() && !m_votes->exportImage(path))
      showError(tr("Export failed"), tr("%1: cannot write").arg(path));
  });
  exportMenu->addAction(tr("SFE s&catter (PNG/SVG)…"), this, [this] {
    const QString path =
        chooseSaveFile(tr("Export the SFE scatter"), tr("PNG images (*.png);;SVG drawings (*.svg)"), "png", "sfe");
    if (!path.isEmpty() && !m_clusters->exportScatter(path))
      showError(tr("Export failed"), tr("%1: cannot write").arg(path));
  });
  exportMenu->addAction(tr("&Eigenvalue plot (PNG/SVG)…"), this, [this] {
    const QString path = chooseSaveFile(tr("Export the eigenvalue plot"),
                                        tr("PNG images (*.png);;SVG drawings (*.svg)"), "png", "spectrum");
    if (!path.isEmpty() && !m_clusters->exportEigenvalues(path)) {
      showError(tr("Export failed"), tr("%1: cannot write").arg(path));
    }
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  // Edit
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = m_doc->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setIcon(QIcon(":/icons/undo.svg"));
  QAction* redo = m_doc->undoStack()->createRedoAction(this, tr("&Redo"));
  // The platform's redo keys (Ctrl+Shift+Z on Linux), and Ctrl+Y as well; a key listed twice would be ambiguous.
  QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
  for (const QKeySequence& key : {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)}) {
    if (!redoKeys.contains(key)) redoKeys << key;
  }
  redo->setShortcuts(redoKeys);
  redo->setIcon(QIcon(":/icons/redo.svg"));
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("&Clear selection"), QKeySequence(Qt::Key_Escape), m_doc, &Document::clearSelection);
  edit->addSeparator();
  QMenu* presets = edit->addMenu(tr("Parameter &preset"));
  presets->addAction(tr("SymSkel defaults (measured)"), this,
                     [this] { m_doc->setParams(core::presetParams("default"), tr("Preset: SymSkel defaults")); });
  presets->addAction(tr("The paper as printed"), this,
                     [this] { m_doc->setParams(core::presetParams("paper"), tr("Preset: the paper as printed")); });
  edit->addAction(tr("&Load parameters…"), this, &MainWindow::loadParameters);
  edit->addAction(tr("&Save parameters…"), this, &MainWindow::saveParameters);

  // View: the 3D view's own actions, then the docks.
  m_viewMenu = menuBar()->addMenu(tr("&View"));
  m_viewMenu->addActions(m_scene->viewActions());
  m_viewMenu->addSeparator();
  QMenu* layers = m_viewMenu->addMenu(tr("&Layers"));
  layers->addActions(m_scene->layerActions());
  QMenu* colours = m_viewMenu->addMenu(tr("&Colour points by"));
  colours->addActions(m_scene->colourModeActions());
  m_viewMenu->addAction(m_scene->measureAction());
  m_viewMenu->addSeparator();
  QMenu* panels = m_viewMenu->addMenu(tr("&Panels"));
  for (QDockWidget* dock : findChildren<QDockWidget*>()) panels->addAction(dock->toggleViewAction());

  // Run
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  QAction* runNow = run->addAction(QIcon(":/icons/run.svg"), tr("&Detect symmetry"), QKeySequence(Qt::Key_F5), m_doc,
                                   &Document::detect);
  QAction* cancel =
      run->addAction(QIcon(":/icons/cancel.svg"), tr("&Cancel"), QKeySequence(tr("Ctrl+.")), m_doc, &Document::cancel);
  cancel->setEnabled(false);
  connect(m_doc, &Document::busyChanged, cancel, &QAction::setEnabled);
  run->addAction(tr("E&xtract skeleton"), QKeySequence(tr("Ctrl+E")), m_doc, &Document::extractSkeleton);
  QAction* autoRun = run->addAction(tr("&Automatic re-run"));
  autoRun->setCheckable(true);
  autoRun->setChecked(m_doc->autoRun());
  autoRun->setToolTip(tr("Re-run the detection after every change of inputs or parameters"));
  connect(autoRun, &QAction::toggled, m_doc, &Document::setAutoRun);

  createSkeletonMenu();

  // Help
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About SymSkel Studio"), this, &MainWindow::about)->setObjectName("action.about");
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName("toolbar.main");
  tools->addAction(file->actions().at(0));
  tools->addAction(file->actions().at(2));
  tools->addSeparator();
  tools->addAction(undo);
  tools->addAction(redo);
  tools->addSeparator();
  tools->addAction(runNow);
  tools->addAction(cancel);
  QToolBar* viewTools = addToolBar(tr("View"));
  viewTools->setObjectName("toolbar.view");
  viewTools->addActions(m_scene->viewActions());
  viewTools->addSeparator();
  viewTools->addAction(m_scene->moveJointsAction());
  viewTools->addAction(m_scene->paintHoleAction());
  viewTools->addAction(m_scene->measureAction());
}

int MainWindow::selectedInputNode() {
  const int node = m_doc->inputNodeOf(m_doc->selectedNode());
  if (node < 0) {
    m_status->setText(tr("Select a node of the input skeleton first (click a joint in the 3D view)"));
  }
  return node;
}

void MainWindow::createSkeletonMenu() {
  // Hand repairs of the input skeleton (§4.7): select a node in the 3D view, mark it, select another.
  QMenu* skeleton = menuBar()->addMenu(tr("S&keleton"));
  auto guarded = [this](const std::function<void()>& edit) {
    try {
      edit();
    } catch (const std::exception& error) {
      showError(tr("Cannot edit the skeleton"), QString::fromStdString(error.what()));
    }
  };
  skeleton->addAction(tr("&Mark selected node"), QKeySequence(tr("M")), this, [this] {
    m_markedNode = selectedInputNode();
    if (m_markedNode >= 0) m_status->setText(tr("Marked skeleton node %1; now select another node").arg(m_markedNode));
  });
  skeleton->addAction(tr("&Delete selected node"), QKeySequence(Qt::Key_Delete), this, [this, guarded] {
    const int node = selectedInputNode();
    if (node >= 0) guarded([&] { m_doc->deleteSkeletonNode(node); });
    m_markedNode = -1;
  });
  auto withMarked = [this, guarded](const std::function<void(int, int)>& edit) {
    const int node = selectedInputNode();
    if (node < 0) return;
    if (m_markedNode < 0) {
      m_status->setText(tr("Mark a node first (Skeleton ▸ Mark selected node), then select the other one"));
      return;
    }
    guarded([&] { edit(m_markedNode, node); });
    m_markedNode = -1;
  };
  skeleton->addAction(tr("&Add edge: marked – selected"), this,
                      [this, withMarked] { withMarked([this](int a, int b) { m_doc->addSkeletonEdge(a, b); }); });
  skeleton->addAction(tr("D&elete edge: marked – selected"), this,
                      [this, withMarked] { withMarked([this](int a, int b) { m_doc->deleteSkeletonEdge(a, b); }); });
  skeleton->addAction(tr("Me&rge selected into marked"), this,
                      [this, withMarked] { withMarked([this](int a, int b) { m_doc->mergeSkeletonNodes(a, b); }); });
  skeleton->addAction(tr("Mo&ve selected node…"), this, [this, guarded] {
    const int node = selectedInputNode();
    if (node < 0) return;
    const core::Vec3 at = m_doc->inputs().data->skeleton.nodes[node];
    bool ok = false;
    const QString text =
        QInputDialog::getText(this, tr("Move skeleton node %1").arg(node), tr("New position x y z:"), QLineEdit::Normal,
                              QStringLiteral("%1 %2 %3").arg(at.x()).arg(at.y()).arg(at.z()), &ok);
    if (!ok) return;
    const QStringList parts = text.simplified().split(' ');
    bool okX = false, okY = false, okZ = false;
    if (parts.size() == 3) {
      const core::Vec3 position(parts[0].toDouble(&okX), parts[1].toDouble(&okY), parts[2].toDouble(&okZ));
      if (okX && okY && okZ) {
        guarded([&] { m_doc->moveSkeletonNode(node, position); });
        return;
      }
    }
    showError(tr("Cannot edit the skeleton"), tr("%1: expected three numbers, x y z").arg(text));
  });
  skeleton->addAction(m_scene->moveJointsAction());
  skeleton->addSeparator();
  skeleton->addAction(tr("E&xtract skeleton from the cloud"), m_doc, &Document::extractSkeleton);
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

namespace {

std::vector<std::filesystem::path> protectedInputs(const Inputs& in) {
  std::vector<std::filesystem::path> inputs;
  for (const QString& path : {in.cloudPath, in.skeletonPath, in.mapPath}) {
    if (!path.isEmpty()) inputs.push_back(toPath(path));
  }
  return inputs;
}

}  // namespace

void MainWindow::exportResultJson() {
  if (!m_doc->hasResult() || !m_doc->result().complete) {
    showError(tr("Nothing to export"), tr("Run the detection first."));
    return;
  }
  const QString path = chooseSaveFile(tr("Export the result"), tr("SymSkel results (*.json)"), "json", "result");
  if (path.isEmpty()) return;
  const Inputs& in = m_doc->inputs();
  io::ResultSource source{in.cloudPath.toStdString(),
                          in.skeletonPath.toStdString(),
                          in.mapPath.toStdString(),
                          in.data->cloud.size(),
                          {},
                          {}};
  try {
    io::writeResultJson(toPath(path), m_doc->result(), source, protectedInputs(in));
    m_doc->log(LogLevel::Info, tr("Result written: %1").arg(path));
  } catch (const std::exception& error) {
    showError(tr("Export failed"), QString::fromStdString(error.what()));
  }
}

void MainWindow::exportLabelledPly() {
  if (!m_doc->hasResult() || !m_doc->result().complete) {
    showError(tr("Nothing to export"), tr("Run the detection first."));
    return;
  }
  const QString path = chooseSaveFile(tr("Export the labelled cloud"), tr("PLY clouds (*.ply)"), "ply", "labelled");
  if (path.isEmpty()) return;
  const Inputs& in = m_doc->inputs();
  try {
    io::writePointCloudPly(toPath(path), in.data->cloud, io::labelledAttributes(in.data->cloud, m_doc->result()),
                           protectedInputs(in));
    m_doc->log(LogLevel::Info, tr("Labelled cloud written: %1").arg(path));
  } catch (const std::exception& error) {
    showError(tr("Export failed"), QString::fromStdString(error.what()));
  }
}

void MainWindow::exportNodePairsCsv() {
  const core::DetectionResult& r = m_doc->result();
  if (!r.votes || !r.skeleton) {
    showError(tr("Nothing to export"), tr("Run the detection first."));
    return;
  }
  const QString path = chooseSaveFile(tr("Export the symmetric node pairs"), tr("CSV tables (*.csv)"), "csv", "pairs");
  if (path.isEmpty()) return;
  try {
    io::writeFileAtomically(
        toPath(path),
        [&](std::ostream& out) {
          const auto& nodes = r.skeleton->refined.skeleton.nodes;
          out << "node_a,node_b,votes,xa,ya,za,xb,yb,zb\n" << std::setprecision(9);
          for (const core::VotedPair& voted : r.votes->symmetricPairs) {
            const core::Vec3& a = nodes[voted.pair.a];
            const core::Vec3& b = nodes[voted.pair.b];
            out << voted.pair.a << ',' << voted.pair.b << ',' << voted.votes << ',' << a.x() << ',' << a.y() << ','
                << a.z() << ',' << b.x() << ',' << b.y() << ',' << b.z() << '\n';
          }
        },
        protectedInputs(m_doc->inputs()));
    m_doc->log(LogLevel::Info, tr("Node pairs written: %1").arg(path));
  } catch (const std::exception& error) {
    showError(tr("Export failed"), QString::fromStdString(error.what()));
  }
}

void MainWindow::loadTruth() {
  if (!m_doc->inputs().hasCloud()) {
    showError(tr("Cannot load a ground truth"), tr("Open the cloud first: a ground truth names its points."));
    return;
  }
  const QString path = chooseOpenFile(this, tr("Load a ground-truth symmetric map"), kTruthFilter, inputFolder());
  if (!path.isEmpty()) m_doc->openTruth(path);
}

void MainWindow::showEvaluationPanel() {
  if (auto* dock = m_evaluation->parentWidget(); dock != nullptr) {
    dock->show();
    dock->raise();
  }
}

void MainWindow::showCompletionPanel() {
  if (auto* dock = m_completion->parentWidget(); dock != nullptr) {
    dock->show();
    dock->raise();
  }
}

bool MainWindow::exportCompletedScan(const QString& path, bool onlyNew, io::XyzLayout xyz) {
  if (!m_doc->inputs().hasCloud()) {
    showError(tr("Nothing to export"), tr("Open a cloud and complete it first (Completion panel)."));
    return false;
  }
  try {
    m_doc->exportCompletedScan(path, onlyNew, xyz);
    const Inputs& in = m_doc->inputs();
    const std::size_t added = in.synthesizedCount();
    m_doc->log(LogLevel::Info, onlyNew ? tr("New points written: %1 (%2 points)").arg(path).arg(added)
                                       : tr("Completed scan written: %1 (%2 points, %3 synthesized)")
                                             .arg(path)
                                             .arg(in.data->cloud.size())
                                             .arg(added));
    return true;
  } catch (const std::exception& error) {
    showError(tr("Export failed"), QString::fromStdString(error.what()));
    return false;
  }
}

void MainWindow::exportScreenshot() {
  // Scale and background first (remembered), then the file.
  QSettings settings;
  QDialog options(this);
  options.setWindowTitle(tr("3D view screenshot"));
  auto* form = new QFormLayout(&options);
  auto* scale = new QComboBox(&options);
  for (int s = 1; s <= 4; ++s) {
    const QSize size = m_scene->size() * m_scene->devicePixelRatioF() * s;
    scale->addItem(tr("%1× (%2 × %3 pixels)").arg(s).arg(size.width()).arg(size.height()), s);
  }
  scale->setCurrentIndex(std::clamp(settings.value("screenshot/scale", 1).toInt(), 1, 4) - 1);
  auto* transparent = new QCheckBox(tr("Transparent background"), &options);
  transparent->setChecked(settings.value("screenshot/transparent", false).toBool());
  transparent->setToolTip(tr("The shape on an empty background (PNG with alpha), for figures and slides"));
  form->addRow(tr("Size"), scale);
  form->addRow(QString(), transparent);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &options);
  connect(buttons, &QDialogButtonBox::accepted, &options, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &options, &QDialog::reject);
  form->addRow(buttons);
  if (options.exec() != QDialog::Accepted) return;
  settings.setValue("screenshot/scale", scale->currentData().toInt());
  settings.setValue("screenshot/transparent", transparent->isChecked());
  const QString path = chooseSaveFile(tr("Save a screenshot of the 3D view"), tr("PNG images (*.png)"), "png", "view");
  if (path.isEmpty()) return;
  try {
    writeImageFile(path, m_scene->renderImage(scale->currentData().toInt(), transparent->isChecked()));
  } catch (const std::exception& error) {
    showError(tr("Export failed"), QString::fromStdString(error.what()));
  }
}

void MainWindow::loadParameters() {
  const QString path = chooseOpenFile(this, tr("Load parameters"), tr("Parameter files (*.json)"), inputFolder());
  if (path.isEmpty()) return;
  try {
    m_doc->setParams(io::readParamsJson(toPath(path), m_doc->params()),
                     tr("Load parameters %1").arg(QFileInfo(path).fileName()));
  } catch (const std::exception& error) {
    showError(tr("Cannot load the parameters"), QString::fromStdString(error.what()));
  }
}

void MainWindow::saveParameters() {
  const QString path = chooseSaveFile(tr("Save parameters"), tr("Parameter files (*.json)"), "json", "params");
  if (path.isEmpty()) return;
  try {
    io::writeParamsJson(toPath(path), m_doc->params(), protectedInputs(m_doc->inputs()));
  } catch (const std::exception& error) {
    showError(tr("Cannot save the parameters"), QString::fromStdString(error.what()));
  }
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
