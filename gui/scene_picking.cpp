// SceneView: picking points and nodes under the mouse, and the level of detail while the camera moves.
#include "scene_view.h"

#include "scene_view_support.h"
#include "vtk_adapter.h"
#include "vtk_view.h"

#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkPointPicker.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <QElapsedTimer>
#include <QLocale>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace symskel::gui {

using namespace scene_support;  // NOLINT(google-build-using-namespace): this view's own helpers

int SceneView::nodeAt(const QPointF& displayPosition) const {
  if (m_skeleton == nullptr || !m_layerVisible[1]) return -1;
  auto picker = vtkSmartPointer<vtkPointPicker>::New();
  picker->SetTolerance(0.008);
  picker->PickFromListOn();
  for (const auto& actor : m_nodeActors) picker->AddPickList(actor);
  if (picker->Pick(displayPosition.x(), displayPosition.y(), 0, m_overlay) == 0 || picker->GetPointId() < 0) return -1;
  const auto id = static_cast<std::size_t>(picker->GetPointId());
  for (std::size_t i = 0; i < m_nodeActors.size(); ++i)
    if (picker->GetActor() == m_nodeActors[i] && id < m_nodeIds[i].size()) return m_nodeIds[i][id];
  return -1;
}

void SceneView::pick(const QPoint& displayPosition) {
  const QPointF widget = m_view->fromDisplay(QPointF(displayPosition));
  if (m_measuring) {
    if (const int point = cloudPointAt(widget); point >= 0) addMeasuredPoint(point);
    return;
  }
  if (const int node = nodeAt(displayPosition); node >= 0) {
    m_doc->selectNode(node);
    setInspectedPoint(-1);
    return;
  }
  const int point = cloudPointAt(widget);
  if (point < 0) {
    m_doc->clearSelection();
    setInspectedPoint(-1);
    return;
  }
  const auto p = static_cast<std::size_t>(point);
  const core::DetectionResult& result = m_doc->result();
  if (m_colourMode == ColourMode::Error && isColourModeAvailable(ColourMode::Error)) describeError(p);
  if (p < m_pointToSample.size() && result.regions &&
      result.regions->regionOfSample.size() == m_sampling->samples.size()) {
    m_doc->selectRegion(result.regions->regionOfSample[static_cast<std::size_t>(m_pointToSample[p])]);
  } else if (resultFitsCloud() && m_skeletonSource == result.skeleton) {
    m_doc->selectNode(result.surface->pointToNode[p]);
  } else {
    m_doc->clearSelection();
  }
  setInspectedPoint(point);
}

int SceneView::cloudPointAt(const QPointF& widgetPosition) const {
  if (m_inputs == nullptr || m_inputs->cloud.empty() || !m_layerVisible[0]) return -1;
  const QPointF display = m_view->toDisplay(widgetPosition);
  // The cell picker returns the front-most vertex within the tolerance (a point picker takes the one nearest
  // the ray, which may lie on the far side of the shape).
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.004);
  picker->PickFromListOn();
  picker->AddPickList(m_cloudActor);
  if (picker->Pick(display.x(), display.y(), 0, m_view->renderer()) == 0 || picker->GetPointId() < 0) return -1;
  const auto id = static_cast<std::size_t>(picker->GetPointId());
  // While the camera moves or a run is under way (setThinned) the mapper draws the subset: its ids are subset
  // positions.
  if (m_cloudMapper->GetInput() == m_cloudSubset.GetPointer() && !m_interactionSubset.empty())
    return id < m_interactionSubset.size() ? m_interactionSubset[id] : -1;
  return id < m_inputs->cloud.size() ? static_cast<int>(id) : -1;
}

QColor SceneView::pointColour(std::size_t point) const {
  if (!m_cloudFull) return {};
  auto* array = vtkUnsignedCharArray::SafeDownCast(m_cloudFull->GetPointData()->GetArray(kColourArray));
  if (array == nullptr || point >= static_cast<std::size_t>(array->GetNumberOfTuples())) return {};
  const std::uint8_t* rgb = array->GetPointer(static_cast<vtkIdType>(3 * point));
  return {rgb[0], rgb[1], rgb[2]};
}

void SceneView::describeError(std::size_t point) {
  if (point >= m_pointToSample.size()) return;
  const auto evaluation = m_doc->evaluation();
  const auto s = static_cast<std::size_t>(m_pointToSample[point]);
  const int samplePoint = m_sampling->samples[s];
  const QLocale locale;
  QStringList truePartners;
  const auto& partners = evaluation->truth->map.partners;
  if (samplePoint >= 0 && static_cast<std::size_t>(samplePoint) < partners.size())
    for (const int partner : partners[static_cast<std::size_t>(samplePoint)]) truePartners << QString::number(partner);
  const int detected = evaluation->detectedPartner[s];
  const double error = evaluation->figures.sampleError[s];
  QString message;
  if (error < 0) {
    message = tr("Sample %1 (point %2): no true partner, not evaluated").arg(s).arg(samplePoint);
  } else if (detected < 0) {
    message = tr("Sample %1 (point %2): no detected partner; true partner %3")
                  .arg(s)
                  .arg(samplePoint)
                  .arg(truePartners.join(QStringLiteral(", ")));
  } else {
    message = tr("Sample %1 (point %2): detected partner %3, true partner %4, error %5 of the diagonal")
                  .arg(s)
                  .arg(samplePoint)
                  .arg(detected)
                  .arg(truePartners.join(QStringLiteral(", ")),
                       std::isfinite(error) ? locale.toString(error, 'f', 4) : QStringLiteral("∞"));
  }
  emit statusMessage(message);
}

void SceneView::onStartInteraction() {
  m_interacting = true;
  setThinned(true);
  restartFrameTiming();
}

void SceneView::restartFrameTiming() {
  m_thinnedFrameMs = 0;
  m_thinnedFrames = 0;
  m_skipNextFrameTime = true;  // the first frame uploads the subset's buffers anew
}

void SceneView::setThinned(bool thinned) {
  if (!m_cloudSubset) thinned = false;
  if (thinned == m_thinned) return;
  m_thinned = thinned;
  if (thinned) {
    // On llvmpipe, 1M points: 230–330 ms per still frame, 60 ms with the 200K subset as flat squares, slightly
    // larger so that the thinned cloud still looks closed.
    m_cloudMapper->SetInputData(m_cloudSubset);
  } else {
    m_cloudMapper->SetInputData(m_cloudFull);
  }
  applyPointSize();
}

void SceneView::showFullDetail() {
  m_fullDetailTimer->stop();
  if (!m_thinned) return;
  setThinned(false);
  m_view->scheduleRender();
}

SceneView::FrameTimes SceneView::measureFrameTimes(int frames) {
  FrameTimes out;
  out.frames = std::max(frames, 1);
  out.points = m_inputs != nullptr ? m_inputs->cloud.size() : 0;

  const auto frame = [this] {
    QElapsedTimer timer;
    timer.start();
    (void)m_view->grabImage();
    return static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  };
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  onStartInteraction();
  for (int i = 0; i < out.frames; ++i) {
    camera->Azimuth(360.0 / out.frames);
    const double ms = frame();
    out.rotatingMeanMs += ms / out.frames;
    out.rotatingMaxMs = std::max(out.rotatingMaxMs, ms);
    if (i >= out.frames / 2) out.rotatingSettledMeanMs += ms / (out.frames - out.frames / 2);
  }
  out.pointsWhileRotating = m_cloudSubset ? std::min(m_interactionBudget, m_interactionSubset.size()) : out.points;
  onEndInteraction();
  for (int i = 0; i < out.frames; ++i) {
    const double ms = frame();
    out.stillMeanMs += ms / out.frames;
    out.stillMaxMs = std::max(out.stillMaxMs, ms);
  }
  return out;
}

void SceneView::onEndInteraction() {
  m_interacting = false;
  if (!m_thinned) return;
  if (m_doc->isBusy()) return;  // a run is under way: the full cloud comes after it (m_fullDetailTimer)
  setThinned(false);
  m_view->scheduleRender();
}

void SceneView::onEndRender() {
  if (!m_thinned || !m_interacting || !m_renderClock.isValid()) return;
  // The drawing itself: a renderer (llvmpipe, or a GPU) may still be working on the frame's commands.
  m_view->renderWindow()->WaitForCompletion();
  if (m_skipNextFrameTime) {
    m_skipNextFrameTime = false;
    return;
  }
  m_thinnedFrameMs += static_cast<double>(m_renderClock.nsecsElapsed()) * 1e-6;
  constexpr int kFramesPerDecision = 4;
  if (++m_thinnedFrames < kFramesPerDecision) return;
  const double mean = m_thinnedFrameMs / m_thinnedFrames;
  m_thinnedFrameMs = 0;
  m_thinnedFrames = 0;
  // Fewer points when the frames are slow, more (up to the subset) when they are well within the target: scaled by
  // target / mean (the frames' fixed cost makes that a cautious step), at most halved or doubled at a time.
  std::size_t budget = m_interactionBudget;
  if (mean > kInteractiveFrameMs || mean < 0.7 * kInteractiveFrameMs) {
    const double factor = std::clamp(0.9 * kInteractiveFrameMs / std::max(mean, 1e-3), 0.5, 2.0);
    budget = static_cast<std::size_t>(static_cast<double>(budget) * factor);
  }
  budget = std::clamp(budget, kMinInteractionPoints, kInteractionPoints);
  if (budget == m_interactionBudget) return;
  m_interactionBudget = budget;
  if (m_cloudSubset) drawFirstPoints(m_cloudSubset, m_interactionBudget);
  restartFrameTiming();
}

void SceneView::onStartRender() {
  m_renderClock.start();
  // One clipping range for both layers, from everything in the scene (the overlay shares the camera).
  std::array<double, 6> bounds = m_bounds;
  if (bounds[0] <= bounds[1]) m_view->renderer()->ResetCameraClippingRange(bounds.data());
}

}  // namespace symskel::gui
