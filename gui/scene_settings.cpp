// SceneView: view settings (point size, background, layers, colour mode) and the camera's standard views.
#include "scene_view.h"

#include "scene_view_support.h"
#include "vtk_view.h"

#include <Eigen/Geometry>

#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace symskel::gui {

using namespace scene_support;  // NOLINT(google-build-using-namespace): this view's own helpers

void SceneView::setColourMode(ColourMode mode) {
  const auto index =
      static_cast<qsizetype>(std::find(kColourModes.begin(), kColourModes.end(), mode) - kColourModes.begin());
  m_colourModeActions[index]->setChecked(true);
  if (mode == m_colourMode) return;
  m_colourMode = mode;
  recolourCloud();
  updateLegend();
  sceneChanged();
  emit colourModeChanged(mode);
}

QString SceneView::colourModeName() const {
  const auto index =
      static_cast<qsizetype>(std::find(kColourModes.begin(), kColourModes.end(), m_colourMode) - kColourModes.begin());
  return m_colourModeActions[index]->text();
}

bool SceneView::isLayerVisible(SceneLayer layer) const { return m_layerVisible[static_cast<std::size_t>(layer)]; }

void SceneView::setLayerVisible(SceneLayer layer, bool visible) {
  const auto index = static_cast<std::size_t>(layer);
  m_layerActions[static_cast<qsizetype>(index)]->setChecked(visible);
  m_layerVisible[index] = visible;
  switch (layer) {
    case SceneLayer::Cloud:
      m_cloudActor->SetVisibility(visible);
      break;
    case SceneLayer::Skeleton:
      m_bonesActor->SetVisibility(visible);
      for (auto& actor : m_nodeActors) actor->SetVisibility(visible);
      break;
    case SceneLayer::NodePairs:
      m_pairsActor->SetVisibility(visible);
      break;
    case SceneLayer::PointMap:
      m_mapActor->SetVisibility(visible);
      break;
    case SceneLayer::Legend:
      break;
    case SceneLayer::Axes:
      m_axesWidget->SetEnabled(visible ? 1 : 0);
      m_axesWidget->InteractiveOff();
      break;
  }
  updateLegend();
  sceneChanged();
}

double SceneView::pointSize() const {
  return m_pointSize > 0 ? m_pointSize : autoPointSize(m_inputs != nullptr ? m_inputs->cloud.size() : 0, size());
}

void SceneView::setPointSize(double pixels) {
  m_pointSize = std::max(0.0, pixels);
  applyPointSize();
  sceneChanged();
}

void SceneView::applyPointSize() {
  // Shaded spheres only where they show: below 3 px they look like squares and cost a third more per frame.
  const double size = pointSize();
  m_cloudActor->GetProperty()->SetPointSize(static_cast<float>(m_thinned ? size * 1.6 : size));
  m_cloudActor->GetProperty()->SetRenderPointsAsSpheres(!m_thinned && size >= 3);
  m_paintedActor->GetProperty()->SetPointSize(static_cast<float>(size + 2));
  m_previewActor->GetProperty()->SetPointSize(static_cast<float>(size + 1.5));
}

void SceneView::setBackgroundColour(const QColor& colour) {
  m_background = colour;
  applyBackground();
  sceneChanged();
}

void SceneView::setGradientBackground(bool on) {
  m_gradient = on;
  m_gradientAction->setChecked(on);
  applyBackground();
  sceneChanged();
}

void SceneView::applyBackground() {
  vtkRenderer* base = m_view->renderer();
  const QColor bottom = m_background;
  const QColor top = m_background.darker(200);
  base->SetBackground(bottom.redF(), bottom.greenF(), bottom.blueF());
  base->SetBackground2(top.redF(), top.greenF(), top.blueF());
  base->SetGradientBackground(m_gradient);
  // The axis letters stay readable on a light background (the default one is dark).
  const double ink = m_background.lightnessF() > 0.6 ? 0.1 : 0.95;
  for (vtkCaptionActor2D* caption :
       {m_axes->GetXAxisCaptionActor2D(), m_axes->GetYAxisCaptionActor2D(), m_axes->GetZAxisCaptionActor2D()}) {
    caption->GetCaptionTextProperty()->SetColor(ink, ink, ink);
  }
}

bool SceneView::isParallelProjection() const {
  return m_view->renderer()->GetActiveCamera()->GetParallelProjection() != 0;
}

void SceneView::setParallelProjection(bool on) {
  m_parallelAction->setChecked(on);
  m_view->renderer()->GetActiveCamera()->SetParallelProjection(on);
  sceneChanged();
}

void SceneView::updateBounds() {
  core::BoundingBox box;
  bool any = false;
  auto include = [&](const std::vector<core::Vec3>& points) {
    if (points.empty()) return;
    const core::BoundingBox b = core::boundingBox(points);
    box = any ? core::BoundingBox{box.min.cwiseMin(b.min), box.max.cwiseMax(b.max)} : b;
    any = true;
  };
  if (m_inputs != nullptr) include(m_inputs->cloud.points);
  m_cloudDiagonal = any ? box.diagonal() : 0;
  // A skeleton of another shape, or in other units: the detection still runs, so the view says why its result
  // means nothing.
  m_skeletonMismatch =
      m_inputs != nullptr && m_skeleton != nullptr && !core::skeletonFitsCloud(*m_skeleton, m_inputs->cloud.points);
  if (m_skeleton != nullptr) include(m_skeleton->nodes);
  m_bounds = any ? std::array<double, 6>{box.min.x(), box.max.x(), box.min.y(), box.max.y(), box.min.z(), box.max.z()}
                 : std::array<double, 6>{1, -1, 1, -1, 1, -1};
}

void SceneView::fitView() {
  if (m_bounds[0] > m_bounds[1]) return;
  // Fits the bounding box's corners as the camera sees them, in width and height: fitting the box's sphere
  // (vtkRenderer::ResetCamera) leaves a compact shape small, and any fixed zoom after it cuts off an elongated
  // one seen from the side.
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  camera->OrthogonalizeViewUp();
  Eigen::Vector3d direction;
  Eigen::Vector3d up;
  camera->GetDirectionOfProjection(direction.data());
  camera->GetViewUp(up.data());
  const Eigen::Vector3d right = direction.cross(up).normalized();
  const Eigen::Vector3d centre((m_bounds[0] + m_bounds[1]) / 2, (m_bounds[2] + m_bounds[3]) / 2,
                               (m_bounds[4] + m_bounds[5]) / 2);
  const double aspect = m_view->height() > 0 ? double(m_view->width()) / m_view->height() : 1.0;
  const double tanHalfAngle = std::tan(camera->GetViewAngle() * std::numbers::pi / 360);
  constexpr double kMargin = 1.08;
  double halfHeight = 1e-9;  // of the view at the focal point, parallel projection
  double distance = 1e-9;    // from the focal point, perspective
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p(m_bounds[corner & 1], m_bounds[2 + ((corner >> 1) & 1)], m_bounds[4 + ((corner >> 2) & 1)]);
    const Eigen::Vector3d v = p - centre;
    const double extent = kMargin * std::max(std::abs(v.dot(up)), std::abs(v.dot(right)) / aspect);
    halfHeight = std::max(halfHeight, extent);
    distance = std::max(distance, extent / tanHalfAngle - v.dot(direction));
  }
  camera->SetFocalPoint(centre.data());
  const Eigen::Vector3d position = centre - distance * direction;
  camera->SetPosition(position.data());
  camera->SetParallelScale(halfHeight);
  std::array<double, 6> bounds = m_bounds;
  m_view->renderer()->ResetCameraClippingRange(bounds.data());
  sceneChanged();
}

void SceneView::resetCamera() {
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  // Three-quarter view, y up (the convention of the bundled samples and most mesh formats).
  camera->SetPosition(0.55, 0.4, 1.0);
  camera->SetViewUp(0, 1, 0);
  m_cameraFitted = m_bounds[0] <= m_bounds[1];
  fitView();
}

void SceneView::setStandardView(StandardView view) {
  // Direction, then view up: y stays up where it can, as in the default view.
  static constexpr std::array<std::array<double, 6>, 6> kViews{{
      {1, 0, 0, 0, 1, 0},
      {-1, 0, 0, 0, 1, 0},
      {0, 1, 0, 0, 0, -1},
      {0, -1, 0, 0, 0, 1},
      {0, 0, 1, 0, 1, 0},
      {0, 0, -1, 0, 1, 0},
  }};
  const auto& v = kViews[static_cast<std::size_t>(view)];
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(-v[0], -v[1], -v[2]);
  camera->SetViewUp(v[3], v[4], v[5]);
  fitView();
}

}  // namespace symskel::gui
