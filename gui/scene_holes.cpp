// SceneView: painting the holes to complete.
#include "scene_view.h"

#include "scene_view_support.h"
#include "vtk_adapter.h"
#include "vtk_view.h"

#include "symskel/core/point_index.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <QMouseEvent>
#include <QRubberBand>

#include <algorithm>
#include <cstring>
#include <memory>

namespace symskel::gui {

using namespace scene_support;  // NOLINT(google-build-using-namespace): this view's own helpers

void SceneView::setPaintingHoles(bool on) {
  if (on == m_paintingHoles) return;
  if (on) {
    setMovingJoints(false);
    setMeasuring(false);
  }
  m_paintingHoles = on;
  m_paintHoleAction->setChecked(on);
  m_stroking = false;
  if (m_rubberBand != nullptr) m_rubberBand->hide();
  if (on) {
    m_view->setCursor(Qt::CrossCursor);
  } else {
    m_view->unsetCursor();
  }
  updateLegend();
  sceneChanged();
  emit statusMessage(on ? tr("Paint hole: drag over the points around the hole (Shift erases, Ctrl+drag selects a "
                             "rectangle); the camera still turns with the other buttons")
                        : QString());
}

void SceneView::setBrushRadius(double fractionOfDiagonal) {
  m_brushRadius = std::clamp(fractionOfDiagonal, 0.001, 0.5);
}

std::vector<int> SceneView::pointsUnderBrush(const QPointF& widgetPosition) const {
  // The front-most point under the cursor (as a click picks; a cloud point even while the subset is drawn), then
  // every point within the radius of it: a ball on the surface, not a cylinder through the shape.
  const int picked = cloudPointAt(widgetPosition);
  if (picked < 0) return {};
  const auto centre = static_cast<std::size_t>(picked);
  const auto& points = m_inputs->cloud.points;
  if (!m_pointIndex) m_pointIndex = std::make_unique<core::PointIndex>(points);
  std::vector<int> inside = m_pointIndex->withinRadius(points[centre], m_brushRadius * m_cloudDiagonal);
  std::sort(inside.begin(), inside.end());
  return inside;
}

std::vector<int> SceneView::pointsInRectangle(const QRectF& widgetRectangle) const {
  if (m_inputs == nullptr || m_inputs->cloud.empty()) return {};
  vtkRenderer* renderer = m_view->renderer();
  const QRectF rectangle = widgetRectangle.normalized();
  std::vector<int> inside;
  const auto& points = m_inputs->cloud.points;
  // One composite matrix instead of WorldToDisplay per point (clouds of a million points).
  vtkMatrix4x4* matrix =
      renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
  const double ratio = m_view->devicePixelRatioF();
  const int* size = renderer->GetSize();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const core::Vec3& p = points[i];
    double view[4];
    for (int r = 0; r < 4; ++r)
      view[r] = matrix->GetElement(r, 0) * p.x() + matrix->GetElement(r, 1) * p.y() + matrix->GetElement(r, 2) * p.z() +
                matrix->GetElement(r, 3);
    if (view[3] <= 0) continue;
    const double x = (view[0] / view[3] + 1) / 2 * size[0] / ratio;
    const double y = m_view->height() - 1 - (view[1] / view[3] + 1) / 2 * size[1] / ratio;
    if (rectangle.contains(x, y)) inside.push_back(static_cast<int>(i));
  }
  return inside;
}

bool SceneView::paintAt(const QPointF& widgetPosition, bool erase) {
  std::vector<int> points = pointsUnderBrush(widgetPosition);
  if (points.empty()) return false;
  emit holePainted(points, erase);
  return true;
}

void SceneView::paintRectangle(const QRectF& widgetRectangle, bool erase) {
  std::vector<int> points = pointsInRectangle(widgetRectangle);
  if (!points.empty()) emit holePainted(points, erase);
}

bool SceneView::handlePaintModeEvent(QEvent* event) {
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton)
        return m_stroking || (m_rubberBand != nullptr && m_rubberBand->isVisible());
      m_strokeErases = (mouse->modifiers() & Qt::ShiftModifier) != 0;
      if ((mouse->modifiers() & Qt::ControlModifier) != 0) {
        if (m_rubberBand == nullptr) m_rubberBand = new QRubberBand(QRubberBand::Rectangle, m_view);
        m_bandOrigin = mouse->position();
        m_rubberBand->setGeometry(QRect(m_bandOrigin.toPoint(), QSize()));
        m_rubberBand->show();
        return true;
      }
      m_stroking = true;
      m_lastStroke = mouse->position();
      paintAt(mouse->position(), m_strokeErases);
      return true;
    }
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (m_rubberBand != nullptr && m_rubberBand->isVisible()) {
        m_rubberBand->setGeometry(QRectF(m_bandOrigin, mouse->position()).normalized().toRect());
        return true;
      }
      if (!m_stroking) return false;
      // A dab every few pixels: each one picks and searches the cloud.
      if ((mouse->position() - m_lastStroke).manhattanLength() >= 3) {
        m_lastStroke = mouse->position();
        paintAt(mouse->position(), m_strokeErases);
      }
      return true;
    }
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) return false;
      if (m_rubberBand != nullptr && m_rubberBand->isVisible()) {
        m_rubberBand->hide();
        paintRectangle(QRectF(m_bandOrigin, mouse->position()), m_strokeErases);
        return true;
      }
      const bool was = m_stroking;
      m_stroking = false;
      return was;
    }
    case QEvent::MouseButtonDblClick:
      return static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton;
    default:
      return false;
  }
}

void SceneView::setCompletionOverlay(CompletionOverlay overlay) {
  const bool backdrop = completionBackdrop();
  m_completion = std::move(overlay);
  if (completionBackdrop() != backdrop) recolourCloud();
  rebuildCompletionOverlay();
  updateLegend();
  sceneChanged();
}

void SceneView::rebuildCompletionOverlay() {
  std::vector<core::Vec3> painted;
  if (m_inputs != nullptr) {
    const auto& points = m_inputs->cloud.points;
    for (const int i : m_completion.paintedPoints)
      if (i >= 0 && static_cast<std::size_t>(i) < points.size()) painted.push_back(points[static_cast<std::size_t>(i)]);
  }
  vtkMapper::SafeDownCast(m_paintedActor->GetMapper())->SetInputDataObject(markerPolyData(painted, kPaintedColour));
  vtkMapper::SafeDownCast(m_previewActor->GetMapper())
      ->SetInputDataObject(markerPolyData(m_completion.preview, kPreviewColour));
  // The pairs as a little skeleton of their own: node 2k is the source, 2k + 1 the target of pair k.
  core::Skeleton ends;
  std::vector<core::NodePair> pairs;
  const std::size_t n = std::min(m_completion.sources.size(), m_completion.targets.size());
  for (std::size_t k = 0; k < n; ++k) {
    ends.nodes.push_back(m_completion.sources[k]);
    ends.nodes.push_back(m_completion.targets[k]);
    pairs.push_back({static_cast<int>(2 * k), static_cast<int>(2 * k + 1)});
  }
  vtkMapper::SafeDownCast(m_completionPairsActor->GetMapper())
      ->SetInputDataObject(nodePairLines(ends, pairs, pairs.size(), kSourceColour));
  auto nodes = markerPolyData(ends.nodes, kSourceColour);
  auto* colours = vtkUnsignedCharArray::SafeDownCast(nodes->GetPointData()->GetScalars());
  for (std::size_t k = 0; k < n; ++k)
    std::memcpy(colours->GetPointer(static_cast<vtkIdType>(3 * (2 * k + 1))), kTargetColour.data(), 3);
  vtkMapper::SafeDownCast(m_completionNodesActor->GetMapper())->SetInputDataObject(nodes);
}

}  // namespace symskel::gui
