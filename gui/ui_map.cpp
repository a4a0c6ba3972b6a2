#include "ui_map.h"

#include "document.h"
#include "main_window.h"
#include "panels/completion_panel.h"
#include "scene_view.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QSaveFile>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTimer>
#include <QToolButton>
#include <QToolTip>
#include <QWidget>

#include <vector>

namespace symskel::gui {
namespace {

QJsonArray rectOf(const QWidget* widget) {
  const QPoint topLeft = widget->mapToGlobal(QPoint(0, 0));
  return QJsonArray{topLeft.x(), topLeft.y(), widget->width(), widget->height()};
}

/// SYMSKEL_STUDIO_UI_PROBES="x,y,z;x,y,z;...": world points whose screen positions the map gives.
std::vector<core::Vec3> probePoints() {
  std::vector<core::Vec3> points;
  for (const QString& probe : qEnvironmentVariable("SYMSKEL_STUDIO_UI_PROBES").split(';', Qt::SkipEmptyParts)) {
    const QStringList xyz = probe.split(',');
    if (xyz.size() == 3) points.emplace_back(xyz[0].toDouble(), xyz[1].toDouble(), xyz[2].toDouble());
  }
  return points;
}

QJsonObject snapshot(MainWindow* window, Document* doc, const std::vector<core::Vec3>& probes) {
  QJsonObject widgets;
  QJsonObject handles;  // the handle of every named slider, where a drag starts
  for (QSlider* slider : window->findChildren<QSlider*>()) {
    if (slider->objectName().isEmpty() || !slider->isVisible()) continue;
    QStyleOptionSlider option;
    option.initFrom(slider);
    option.orientation = slider->orientation();
    option.minimum = slider->minimum();
    option.maximum = slider->maximum();
    option.sliderPosition = slider->sliderPosition();
    option.sliderValue = slider->value();
    const QRect handle = slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider);
    const QPoint topLeft = slider->mapToGlobal(handle.topLeft());
    handles.insert(slider->objectName(), QJsonArray{topLeft.x(), topLeft.y(), handle.width(), handle.height()});
  }
  for (const QWidget* widget : window->findChildren<QWidget*>()) {
    if (widget->objectName().isEmpty() || !widget->isVisible()) continue;
    widgets.insert(widget->objectName(), rectOf(widget));
  }
  widgets.insert(QStringLiteral("view.3d"), rectOf(window->scene()));
  for (const QToolButton* button : window->findChildren<QToolButton*>())  // toolbar buttons, by their text
    if (button->isVisible() && button->defaultAction() != nullptr && !button->defaultAction()->iconText().isEmpty())
      widgets.insert(QStringLiteral("button:") + button->defaultAction()->iconText(), rectOf(button));
  for (const QDockWidget* dock : window->findChildren<QDockWidget*>())
    if (dock->isVisible()) widgets.insert(dock->objectName() + QStringLiteral(".content"), rectOf(dock->widget()));

  const Inputs& in = doc->inputs();
  QJsonObject state;
  state.insert("title", window->windowTitle());
  state.insert("busy", doc->isBusy() || doc->isLoading());
  state.insert("cloud", in.cloudPath);
  state.insert("points", in.hasCloud() ? static_cast<double>(in.data->cloud.size()) : 0.0);
  state.insert("synthesized", static_cast<double>(in.synthesizedCount()));
  state.insert("skeleton_nodes", in.hasSkeleton() ? in.data->skeleton.nodeCount() : 0);
  state.insert("skeleton_path", in.skeletonPath);
  state.insert("result_current", doc->hasResult() && doc->resultIsCurrent() && doc->result().complete);
  state.insert("regions", doc->hasResult() && doc->result().regions
                              ? static_cast<double>(doc->result().regions->regions.size())
                              : -1.0);
  state.insert("selected_region", doc->selectedRegion());
  state.insert("session", doc->sessionPath());
  state.insert("modified", doc->isModified());
  SceneView* scene = window->scene();
  state.insert("inspected_point", scene->inspectedPoint());
  state.insert("card_title", scene->inspectorCard().title);
  state.insert("measured", static_cast<int>(scene->measuredPoints().size()));
  state.insert("colour_mode", scene->colourModeName());
  state.insert("legend_title", scene->legend().title);
  state.insert("legend_notes", QJsonArray::fromStringList(scene->legend().notes));
  state.insert("legend_warnings", QJsonArray::fromStringList(scene->legend().warnings));
  state.insert("painting", scene->isPaintingHoles());
  state.insert("tooltip", QToolTip::isVisible() ? QToolTip::text() : QString());
  CompletionPanel* completion = window->completionPanel();
  state.insert("holes", static_cast<int>(completion->holes().size()));
  int painted = 0;
  for (const core::Hole& hole : completion->holes()) painted += static_cast<int>(hole.indices.size());
  state.insert("painted_points", painted);
  state.insert("unsaved_holes", completion->hasUnsavedWork());
  state.insert("preview_points",
               completion->previewResult() ? static_cast<double>(completion->previewResult()->points.size()) : 0.0);
  state.insert("status", window->statusBar()->findChild<QLabel*>() != nullptr
                             ? window->statusBar()->findChild<QLabel*>()->text()
                             : QString());
  QJsonArray topLevels;  // dialogs and message boxes, by title
  for (const QWidget* top : QApplication::topLevelWidgets())
    if (top != window && top->isVisible() && !top->windowTitle().isEmpty())
      topLevels.append(QJsonObject{{"title", top->windowTitle()}, {"rect", rectOf(top)}});
  state.insert("windows", topLevels);
  QJsonArray probed;
  const QPoint view = scene->mapToGlobal(QPoint(0, 0));
  for (const core::Vec3& probe : probes) {
    const QPointF at = scene->widgetPosition(probe);
    probed.append(QJsonArray{view.x() + at.x(), view.y() + at.y()});
  }
  state.insert("probes", probed);
  return QJsonObject{{"widgets", widgets}, {"sliders", handles}, {"state", state}};
}

}  // namespace

void startUiMap(const QString& path, MainWindow* window, Document* doc) {
  if (path.isEmpty()) return;
  auto* timer = new QTimer(window);
  timer->setInterval(200);
  QObject::connect(timer, &QTimer::timeout, window, [path, window, doc, probes = probePoints()] {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) return;
    file.write(QJsonDocument(snapshot(window, doc, probes)).toJson(QJsonDocument::Compact));
    file.commit();
  });
  timer->start();
}

}  // namespace symskel::gui
