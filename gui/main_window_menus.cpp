// The main window: its menus, tool bars and the skeleton menu's hand repairs.
#include "main_window.h"

#include "main_window_files.h"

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

#include "symskel/io/result_io.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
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
namespace symskel::gui {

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

}  // namespace symskel::gui
