// The main window: exports (result, labels, node pairs, completed scan, screenshot), the truth, parameter files.
#include "main_window.h"

#include "file_path.h"
#include "main_window_files.h"

#include "document.h"
#include "file_dialogs.h"
#include "image_files.h"
#include "panels/completion_panel.h"
#include "panels/evaluation_panel.h"
#include "scene_view.h"

#include "symskel/io/labelled_cloud.h"
#include "symskel/io/output.h"
#include "symskel/io/result_io.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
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

}  // namespace symskel::gui
