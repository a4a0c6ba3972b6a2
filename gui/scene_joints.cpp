// SceneView: moving the skeleton's joints with the mouse.
#include "scene_view.h"

#include "scene_view_support.h"
#include "vtk_view.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace symskel::gui {

using namespace scene_support;  // NOLINT(google-build-using-namespace): this view's own helpers

void SceneView::setMovingJoints(bool on) {
  if (on == m_movingJoints) return;
  if (on) {
    setPaintingHoles(false);
    setMeasuring(false);
  }
  m_movingJoints = on;
  m_moveJointsAction->setChecked(on);
  if (m_drag) finishNodeDrag(false);
  m_view->unsetCursor();
  if (on && !m_layerVisible[1]) setLayerVisible(SceneLayer::Skeleton, true);
  m_skeletonSource = nullptr;  // redrawn: the input skeleton with larger joints, or the refined one again
  rebuildFromResult();
  sceneChanged();
  emit statusMessage(on ? tr("Move joints: drag a node of the skeleton; the camera still turns elsewhere") : QString());
}

std::optional<core::Vec3> SceneView::draggedPosition() const {
  if (!m_drag) return std::nullopt;
  return m_drag->skeleton.nodes[static_cast<std::size_t>(m_drag->node)];
}

bool SceneView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == m_view) {
    // The hover tooltip: shown where the mouse rests on the cloud, gone as soon as it moves or leaves.
    if (event->type() == QEvent::MouseMove) {
      auto* mouse = static_cast<QMouseEvent*>(event);
      QToolTip::hideText();
      if (mouse->buttons() == Qt::NoButton) {
        m_hoverPosition = mouse->position();
        m_hoverTimer->start();
      } else {
        m_hoverTimer->stop();
      }
    } else if (event->type() == QEvent::Leave || event->type() == QEvent::MouseButtonPress ||
               event->type() == QEvent::Wheel) {
      m_hoverTimer->stop();
    }
  }
  if (watched == m_view && m_paintingHoles) return handlePaintModeEvent(event);
  if (watched != m_view || !m_movingJoints) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (m_drag) return true;  // other buttons during a drag: no camera motion under the moving node
      return mouse->button() == Qt::LeftButton && beginNodeDrag(mouse->position());
    }
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (m_drag) {
        updateNodeDrag(mouse->position());
        return true;
      }
      if (mouse->buttons() == Qt::NoButton) updateHoverCursor(mouse->position());
      return false;
    }
    case QEvent::MouseButtonRelease:
      if (!m_drag) return false;
      if (static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton) finishNodeDrag(true);
      return true;
    case QEvent::MouseButtonDblClick:
    case QEvent::Wheel:
      return m_drag.has_value();
    case QEvent::ShortcutOverride:
      // Esc is also Edit ▸ Clear selection: during a drag it goes to the view, which cancels the drag.
      if (m_drag && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        event->accept();
        return true;
      }
      return false;
    case QEvent::KeyPress:
      if (m_drag && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        finishNodeDrag(false);
        emit statusMessage(tr("Move cancelled"));
        return true;
      }
      return false;
    default:
      return false;
  }
}

std::optional<core::Vec3> SceneView::dragPlanePoint(const QPointF& widgetPosition) const {
  vtkRenderer* renderer = m_view->renderer();
  const QPointF display = m_view->toDisplay(widgetPosition);
  auto toWorld = [&](double depth) {
    renderer->SetDisplayPoint(display.x(), display.y(), depth);
    renderer->DisplayToWorld();
    const double* world = renderer->GetWorldPoint();
    return core::Vec3(world[0] / world[3], world[1] / world[3], world[2] / world[3]);
  };
  // The ray from the near to the far clipping plane under the mouse (perspective or parallel alike).
  const core::Vec3 nearPoint = toWorld(0.0);
  const core::Vec3 ray = toWorld(1.0) - nearPoint;
  const double along = ray.dot(m_drag->normal);
  if (std::abs(along) < 1e-12 * ray.norm()) return std::nullopt;
  return nearPoint + ((m_drag->start - nearPoint).dot(m_drag->normal) / along) * ray;
}

bool SceneView::beginNodeDrag(const QPointF& widgetPosition) {
  // In the joints mode the drawn skeleton is the input one, so a drawn node is an input node.
  if (m_inputs == nullptr || m_skeleton != &m_inputs->skeleton) return false;
  const int node = nodeAt(m_view->toDisplay(widgetPosition));
  if (node < 0) return false;
  NodeDrag drag;
  drag.node = node;
  drag.start = m_skeleton->nodes[static_cast<std::size_t>(node)];
  m_view->renderer()->GetActiveCamera()->GetDirectionOfProjection(drag.normal.data());
  drag.pressPosition = widgetPosition;
  drag.skeleton = *m_skeleton;
  m_drag = std::move(drag);
  const std::optional<core::Vec3> grab = dragPlanePoint(widgetPosition);
  if (!grab) {
    m_drag.reset();
    return false;
  }
  m_drag->grab = *grab;
  m_skeleton = &m_drag->skeleton;
  m_view->setFocus(Qt::MouseFocusReason);  // for Esc
  m_view->setCursor(Qt::ClosedHandCursor);
  onStartInteraction();
  m_doc->selectNode(node);  // redraws the selection marker, on the draft from now on
  updateLegend();
  sceneChanged();
  return true;
}

void SceneView::updateNodeDrag(const QPointF& widgetPosition) {
  if (!m_drag->moved && (widgetPosition - m_drag->pressPosition).manhattanLength() < VtkView::kClickSlop) return;
  const std::optional<core::Vec3> hit = dragPlanePoint(widgetPosition);
  if (!hit) return;
  m_drag->moved = true;
  const core::Vec3 position = m_drag->start + (*hit - m_drag->grab);
  m_drag->skeleton.nodes[static_cast<std::size_t>(m_drag->node)] = position;
  // The clipping range follows the bounds: a node dragged out of the cloud's box must not vanish.
  for (int axis = 0; axis < 3; ++axis) {
    m_bounds[2 * axis] = std::min(m_bounds[2 * axis], position[axis]);
    m_bounds[2 * axis + 1] = std::max(m_bounds[2 * axis + 1], position[axis]);
  }
  drawSkeleton();
  rebuildSelection();
  sceneChanged();
}

void SceneView::finishNodeDrag(bool commit) {
  const NodeDrag drag = std::move(*m_drag);
  m_drag.reset();
  // The next rebuild draws the skeleton as it now is (m_skeleton pointed into the draft).
  m_skeleton = nullptr;
  m_skeletonSource = nullptr;
  m_view->setCursor(Qt::OpenHandCursor);
  onEndInteraction();
  if (commit && drag.moved) {
    try {
      // The Document's inputsChanged rebuilds the view.
      m_doc->moveSkeletonNode(drag.node, drag.skeleton.nodes[static_cast<std::size_t>(drag.node)]);
      return;
    } catch (const std::exception& error) {
      emit statusMessage(QString::fromStdString(error.what()));
    }
  }
  rebuildFromResult();
  sceneChanged();
}

void SceneView::updateHoverCursor(const QPointF& widgetPosition) {
  if (nodeAt(m_view->toDisplay(widgetPosition)) >= 0) {
    m_view->setCursor(Qt::OpenHandCursor);
  } else {
    m_view->unsetCursor();
  }
}

}  // namespace symskel::gui
