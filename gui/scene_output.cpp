// SceneView: screenshots, the saved view state and the visible picture.
#include "scene_view.h"

#include "scene_view_support.h"
#include "vtk_view.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <QPainter>

#include <algorithm>
#include <cstring>

namespace symskel::gui {

using namespace scene_support;  // NOLINT(google-build-using-namespace): this view's own helpers

QImage SceneView::screenshot() {
  if (m_thinned && !m_interacting) showFullDetail();  // an exported picture shows the whole cloud
  m_view->scheduleRender();
  return grab().toImage();
}

bool SceneView::saveScreenshot(const QString& pngPath) { return screenshot().save(pngPath, "PNG"); }

QImage SceneView::renderImage(int scale, bool transparent) {
  if (m_thinned && !m_interacting) showFullDetail();  // an exported picture shows the whole cloud
  scale = std::clamp(scale, 1, 4);
  vtkRenderer* base = m_view->renderer();
  const bool axes = m_axesWidget->GetEnabled() != 0;
  if (scale > 1 && axes) m_axesWidget->SetEnabled(0);
  // Points and lines are sized in pixels: scaled with the picture, so that it looks as on screen.
  std::vector<std::pair<vtkProperty*, std::array<float, 2>>> sizes;
  for (vtkActor* actor :
       {m_cloudActor.GetPointer(), m_bonesActor.GetPointer(), m_pairsActor.GetPointer(), m_mapActor.GetPointer(),
        m_selectedPairActor.GetPointer(), m_regionPairsActor.GetPointer(), m_selectedSamplesActor.GetPointer(),
        m_paintedActor.GetPointer(), m_previewActor.GetPointer(), m_completionPairsActor.GetPointer(),
        m_completionNodesActor.GetPointer(), m_inspectLinesActor.GetPointer(), m_inspectMarkersActor.GetPointer()}) {
    vtkProperty* property = actor->GetProperty();
    sizes.push_back({property, {property->GetPointSize(), property->GetLineWidth()}});
    property->SetPointSize(property->GetPointSize() * static_cast<float>(scale));
    property->SetLineWidth(property->GetLineWidth() * static_cast<float>(scale));
  }
  auto capture = [&]() {
    auto filter = vtkSmartPointer<vtkWindowToImageFilter>::New();
    filter->SetInput(m_view->renderWindow());
    filter->SetScale(scale, scale);
    filter->SetInputBufferTypeToRGB();
    filter->ReadFrontBufferOff();
    filter->ShouldRerenderOn();
    filter->Update();
    vtkImageData* data = filter->GetOutput();
    int dims[3] = {0, 0, 0};
    data->GetDimensions(dims);
    QImage image(dims[0], dims[1], QImage::Format_RGB888);
    const auto* pixels = static_cast<const unsigned char*>(data->GetScalarPointer());
    for (int y = 0; y < dims[1]; ++y)  // VTK's rows run bottom to top
      std::memcpy(image.scanLine(dims[1] - 1 - y), pixels + static_cast<std::size_t>(y) * dims[0] * 3,
                  static_cast<std::size_t>(dims[0]) * 3);
    return image.convertToFormat(QImage::Format_ARGB32);
  };
  QImage image;
  if (transparent) {
    const bool gradient = base->GetGradientBackground();
    double background[3];
    base->GetBackground(background);
    base->GradientBackgroundOff();
    base->SetBackground(0, 0, 0);
    const QImage onBlack = capture();
    base->SetBackground(1, 1, 1);
    const QImage onWhite = capture();
    base->SetBackground(background);
    base->SetGradientBackground(gradient);
    image = QImage(onBlack.size(), QImage::Format_ARGB32);
    for (int y = 0; y < image.height(); ++y) {
      const auto* black = reinterpret_cast<const QRgb*>(onBlack.constScanLine(y));
      const auto* white = reinterpret_cast<const QRgb*>(onWhite.constScanLine(y));
      auto* out = reinterpret_cast<QRgb*>(image.scanLine(y));
      for (int x = 0; x < image.width(); ++x) {
        // On black c·a, on white c·a + (1 − a): the difference is 1 − a.
        const int difference = (qRed(white[x]) - qRed(black[x]) + qGreen(white[x]) - qGreen(black[x]) +
                                qBlue(white[x]) - qBlue(black[x])) /
                               3;
        const int alpha = std::clamp(255 - difference, 0, 255);
        auto unmix = [&](int c) { return alpha == 0 ? 0 : std::clamp(c * 255 / alpha, 0, 255); };
        out[x] = qRgba(unmix(qRed(black[x])), unmix(qGreen(black[x])), unmix(qBlue(black[x])), alpha);
      }
    }
  } else {
    image = capture();
  }
  for (const auto& [property, size] : sizes) {
    property->SetPointSize(size[0]);
    property->SetLineWidth(size[1]);
  }
  if (scale > 1 && axes) m_axesWidget->SetEnabled(1);
  m_view->scheduleRender();
  // The overlays Qt draws: the legend and the point card, at the same scale.
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.scale(scale * m_view->devicePixelRatioF(), scale * m_view->devicePixelRatioF());
  for (QWidget* overlay : {static_cast<QWidget*>(m_legend), static_cast<QWidget*>(m_inspector)})
    if (overlay->isVisible()) overlay->render(&painter, overlay->pos(), QRegion(), QWidget::DrawChildren);
  return image;
}

QJsonObject SceneView::viewState() const {
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  const QJsonObject cameraJson{
      {"position", toJson(camera->GetPosition())},   {"focalPoint", toJson(camera->GetFocalPoint())},
      {"viewUp", toJson(camera->GetViewUp())},       {"parallel", camera->GetParallelProjection() != 0},
      {"parallelScale", camera->GetParallelScale()}, {"viewAngle", camera->GetViewAngle()}};
  QJsonObject layers;
  for (std::size_t i = 0; i < kLayers.size(); ++i) layers[QString::fromLatin1(kLayerKeys[i])] = m_layerVisible[i];
  const auto mode = static_cast<std::size_t>(std::find(kColourModes.begin(), kColourModes.end(), m_colourMode) -
                                             kColourModes.begin());
  return {{"camera", m_pendingCamera ? *m_pendingCamera : cameraJson},
          {"colourMode", QString::fromLatin1(kColourModeKeys[mode])},
          {"layers", layers},
          {"pointSize", m_pointSize},
          {"background", m_background.name()},
          {"gradient", m_gradient}};
}

void SceneView::setViewState(const QJsonObject& state) {
  if (state.contains("colourMode")) {
    const QString key = state["colourMode"].toString();
    for (std::size_t i = 0; i < kColourModes.size(); ++i)
      if (key == QLatin1String(kColourModeKeys[i])) setColourMode(kColourModes[i]);
  }
  const QJsonObject layers = state["layers"].toObject();
  for (std::size_t i = 0; i < kLayers.size(); ++i) {
    const QString key = QString::fromLatin1(kLayerKeys[i]);
    if (layers.contains(key)) setLayerVisible(kLayers[i], layers[key].toBool());
  }
  if (state.contains("pointSize")) setPointSize(state["pointSize"].toDouble());
  if (state.contains("background")) {
    const QColor colour(state["background"].toString());
    if (colour.isValid()) setBackgroundColour(colour);
  }
  if (state.contains("gradient")) setGradientBackground(state["gradient"].toBool());
  if (state.contains("camera")) {
    const QJsonObject cameraJson = state["camera"].toObject();
    if (m_doc->isLoading() || m_inputs == nullptr) {
      // The inputs arrive after the session's view: the camera waits for them (a load resets the camera).
      m_pendingCamera = cameraJson;
    } else {
      double position[3];
      double focal[3];
      double up[3];
      if (fromJson(cameraJson["position"], position) && fromJson(cameraJson["focalPoint"], focal) &&
          fromJson(cameraJson["viewUp"], up)) {
        vtkCamera* camera = m_view->renderer()->GetActiveCamera();
        camera->SetPosition(position);
        camera->SetFocalPoint(focal);
        camera->SetViewUp(up);
        camera->SetParallelProjection(cameraJson["parallel"].toBool());
        m_parallelAction->setChecked(cameraJson["parallel"].toBool());
        if (cameraJson["parallelScale"].toDouble() > 0)
          camera->SetParallelScale(cameraJson["parallelScale"].toDouble());
        if (cameraJson["viewAngle"].toDouble() > 0) camera->SetViewAngle(cameraJson["viewAngle"].toDouble());
        camera->OrthogonalizeViewUp();
      }
    }
  }
  sceneChanged();
}

QPointF SceneView::widgetPosition(const core::Vec3& world) const {
  vtkRenderer* renderer = m_view->renderer();
  renderer->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
  renderer->WorldToDisplay();
  const double* display = renderer->GetDisplayPoint();
  const double ratio = m_view->devicePixelRatioF();
  return {display[0] / ratio, m_view->height() - 1 - display[1] / ratio};
}

void SceneView::pickAt(const QPointF& widgetPosition) { pick(m_view->toDisplay(widgetPosition).toPoint()); }

void SceneView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // Below about 720 × 520 the full-size legend would hide a good part of the shape.
  m_legend->setCompact(width() < 720 || height() < 520);
  m_legend->move(m_legend->isCompact() ? 6 : 10, m_legend->isCompact() ? 6 : 10);
  if (m_pointSize <= 0) applyPointSize();
  updateLegend();
  updateInspector();
}

}  // namespace symskel::gui
