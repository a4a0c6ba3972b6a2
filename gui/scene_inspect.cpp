// SceneView: inspecting a point (its sample, partner and region) and measuring distances.
#include "scene_view.h"

#include "colour_maps.h"
#include "scene_view_support.h"
#include "vtk_adapter.h"
#include "vtk_view.h"

#include <QApplication>
#include <QLocale>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace symskel::gui {

using namespace scene_support;  // NOLINT(google-build-using-namespace): this view's own helpers

namespace {

constexpr Rgb kInspectedColour{250, 250, 250};
constexpr Rgb kPartnerColour{110, 220, 255};
constexpr Rgb kTruePartnerColour{90, 230, 120};
constexpr Rgb kMeasureColour{255, 214, 0};

}  // namespace

PointInspection SceneView::inspection() const {
  if (m_inputs == nullptr || m_inspected < 0) return {};
  const core::DetectionResult& result = m_doc->result();
  // The nearest-sample map is the result's only while the result belongs to this cloud.
  static const std::vector<int> kNone;
  const bool fits = resultFitsCloud() && m_sampling == result.sampling;
  const auto evaluation = m_doc->evaluation();
  return gui::inspectPoint(m_inspected, m_inputs->cloud, fits ? m_pointToSample : kNone, result, evaluation.get());
}

void SceneView::setInspectedPoint(int point) {
  if (m_inputs == nullptr || point < 0 || static_cast<std::size_t>(point) >= m_inputs->cloud.size()) point = -1;
  if (point == m_inspected) return;
  m_inspected = point;
  updateInspector();
  sceneChanged();
}

void SceneView::setMeasuring(bool on) {
  if (on == m_measuring) return;
  if (on) {
    setMovingJoints(false);
    setPaintingHoles(false);
  }
  m_measuring = on;
  m_measureAction->setChecked(on);
  if (on) {
    m_view->setCursor(Qt::CrossCursor);
  } else {
    m_view->unsetCursor();
    m_measured.clear();
  }
  updateInspector();
  sceneChanged();
  emit statusMessage(on ? tr("Measure: click two points of the cloud; the camera still turns with a drag") : QString());
}

void SceneView::addMeasuredPoint(int point) {
  if (m_inputs == nullptr || point < 0 || static_cast<std::size_t>(point) >= m_inputs->cloud.size()) return;
  if (m_measured.size() == 2) m_measured.clear();
  m_measured.push_back(point);
  updateInspector();
  sceneChanged();
  if (m_measured.size() == 2) {
    const auto& points = m_inputs->cloud.points;
    const double distance =
        (points[static_cast<std::size_t>(m_measured[1])] - points[static_cast<std::size_t>(m_measured[0])]).norm();
    const QLocale locale;
    emit statusMessage(tr("Distance between points %1 and %2: %3 (%4% of the diagonal)")
                           .arg(locale.toString(m_measured[0]), locale.toString(m_measured[1]),
                                locale.toString(distance, 'g', 5),
                                locale.toString(m_cloudDiagonal > 0 ? 100 * distance / m_cloudDiagonal : 0, 'f', 2)));
  }
}

LegendContent SceneView::inspectionContent(const PointInspection& inspection) const {
  LegendContent content;
  if (inspection.point < 0) return content;
  const QLocale locale;
  const double diagonal = m_cloudDiagonal;
  auto percent = [&](double distance) {
    return locale.toString(diagonal > 0 ? 100 * distance / diagonal : 0.0, 'f', 2);
  };
  auto coordinates = [&](const core::Vec3& v) {
    return tr("(%1, %2, %3)")
        .arg(locale.toString(v.x(), 'g', 5), locale.toString(v.y(), 'g', 5), locale.toString(v.z(), 'g', 5));
  };
  content.title = tr("Point %1").arg(locale.toString(inspection.point));
  content.entries.push_back({qColour(kInspectedColour), coordinates(inspection.position), LegendEntry::Shape::Disc});
  const core::DetectionResult& result = m_doc->result();
  if (inspection.region >= 0 && result.regions) {
    const QString kind =
        inspection.regionPartner >= 0
            ? tr("region %1, the mirror of region %2").arg(inspection.region).arg(inspection.regionPartner)
            : tr("region %1, self-symmetric").arg(inspection.region);
    content.entries.push_back(
        {regionColour(result.regions->regions, inspection.region), kind, LegendEntry::Shape::Square});
  } else if (inspection.sample >= 0 && result.regions) {
    content.notes << tr("in no region (its sample is unassigned)");
  }
  if (inspection.sample < 0) {
    content.notes << tr("no detection of this cloud yet: no partner");
    return content;
  }
  if (inspection.partnerPoint >= 0) {
    content.entries.push_back(
        {qColour(kPartnerColour),
         tr("partner point %1 · %2 (%3% of the diagonal)")
             .arg(locale.toString(inspection.partnerPoint), locale.toString(inspection.partnerDistance, 'g', 4),
                  percent(inspection.partnerDistance)),
         LegendEntry::Shape::Disc});
  } else {
    content.notes << tr("no detected partner");
  }
  if (!inspection.truePartners.empty()) {
    QStringList partners;
    for (const int partner : inspection.truePartners) partners << locale.toString(partner);
    const QString error = inspection.error < 0 ? tr("not evaluated")
                          : std::isfinite(inspection.error)
                              ? tr("error %1% of the diagonal").arg(locale.toString(100 * inspection.error, 'f', 2))
                              : tr("no detected partner within reach");
    content.entries.push_back({qColour(kTruePartnerColour),
                               tr("true partner %1 · %2").arg(partners.join(QStringLiteral(", ")), error),
                               LegendEntry::Shape::Disc});
  } else if (m_doc->hasTruth()) {
    content.notes << tr("no true partner in the ground truth");
  }
  if (inspection.samplePoint != inspection.point)
    content.notes << tr("the map is defined on samples: through sample %1 (point %2)")
                         .arg(locale.toString(inspection.sample), locale.toString(inspection.samplePoint));
  else
    content.notes << tr("sample %1").arg(locale.toString(inspection.sample));
  return content;
}

void SceneView::updateInspector() {
  std::vector<core::Vec3> markers;
  std::vector<Rgb> markerColours;
  std::vector<core::Vec3> ends;
  std::vector<Rgb> lineColours;
  LegendContent content;
  if (m_inputs != nullptr) {
    const auto& points = m_inputs->cloud.points;
    auto at = [&](int point) { return points[static_cast<std::size_t>(point)]; };
    if (!m_measured.empty()) {
      content.title = tr("Distance");
      const QLocale locale;
      for (std::size_t i = 0; i < m_measured.size(); ++i) {
        markers.push_back(at(m_measured[i]));
        markerColours.push_back(kMeasureColour);
        const core::Vec3 v = at(m_measured[i]);
        content.entries.push_back(
            {qColour(kMeasureColour),
             tr("%1: point %2 (%3, %4, %5)")
                 .arg(i == 0 ? QStringLiteral("A") : QStringLiteral("B"), locale.toString(m_measured[i]),
                      locale.toString(v.x(), 'g', 5), locale.toString(v.y(), 'g', 5), locale.toString(v.z(), 'g', 5)),
             LegendEntry::Shape::Disc});
      }
      if (m_measured.size() == 2) {
        ends = {at(m_measured[0]), at(m_measured[1])};
        lineColours = {kMeasureColour};
        const double distance = (ends[1] - ends[0]).norm();
        content.entries.push_back(
            {qColour(kMeasureColour),
             tr("A–B %1 (%2% of the diagonal)")
                 .arg(locale.toString(distance, 'g', 5),
                      locale.toString(m_cloudDiagonal > 0 ? 100 * distance / m_cloudDiagonal : 0.0, 'f', 2)),
             LegendEntry::Shape::Line});
      } else {
        content.notes << tr("click the second point");
      }
    } else if (m_inspected >= 0) {
      const PointInspection inspection = this->inspection();
      content = inspectionContent(inspection);
      markers.push_back(inspection.position);
      markerColours.push_back(kInspectedColour);
      const core::Vec3 from = inspection.samplePoint >= 0 ? at(inspection.samplePoint) : inspection.position;
      if (inspection.partnerPoint >= 0) {
        markers.push_back(at(inspection.partnerPoint));
        markerColours.push_back(kPartnerColour);
        ends.insert(ends.end(), {from, at(inspection.partnerPoint)});
        lineColours.push_back(kPartnerColour);
      }
      for (const int partner : inspection.truePartners) {
        if (partner < 0 || static_cast<std::size_t>(partner) >= points.size()) continue;
        markers.push_back(at(partner));
        markerColours.push_back(kTruePartnerColour);
        ends.insert(ends.end(), {from, at(partner)});
        lineColours.push_back(kTruePartnerColour);
      }
    }
  }
  vtkMapper::SafeDownCast(m_inspectMarkersActor->GetMapper())
      ->SetInputDataObject(colouredMarkers(markers, markerColours));
  vtkMapper::SafeDownCast(m_inspectLinesActor->GetMapper())->SetInputDataObject(colouredSegments(ends, lineColours));
  m_inspector->setContent(content);
  m_inspector->setCompact(m_legend->isCompact());
  m_inspector->setVisible(!content.title.isEmpty());
  // The bottom-right corner: the legend has the top-left one, the axes the bottom-left.
  const int margin = m_legend->isCompact() ? 6 : 10;
  m_inspector->move(std::max(0, width() - m_inspector->width() - margin),
                    std::max(0, height() - m_inspector->height() - margin));
  m_inspector->raise();
}

QString SceneView::pointTooltip(int point) const {
  if (m_inputs == nullptr || point < 0 || static_cast<std::size_t>(point) >= m_inputs->cloud.size()) return {};
  const core::DetectionResult& result = m_doc->result();
  static const std::vector<int> kNone;
  const bool fits = resultFitsCloud() && m_sampling == result.sampling;
  const auto evaluation = m_doc->evaluation();
  const LegendContent content = inspectionContent(
      gui::inspectPoint(point, m_inputs->cloud, fits ? m_pointToSample : kNone, result, evaluation.get()));
  QStringList lines{QStringLiteral("<b>%1</b>").arg(content.title.toHtmlEscaped())};
  for (const auto& entry : content.entries)
    lines << QStringLiteral("<span style='color:%1'>●</span> %2").arg(entry.colour.name(), entry.text.toHtmlEscaped());
  for (const auto& note : content.notes) lines << QStringLiteral("<i>%1</i>").arg(note.toHtmlEscaped());
  return lines.join(QStringLiteral("<br>"));
}

void SceneView::showHoverTooltip() {
  if (!m_view->underMouse() || m_paintingHoles || m_movingJoints || QApplication::mouseButtons() != Qt::NoButton)
    return;
  const QString text = pointTooltip(cloudPointAt(m_hoverPosition));
  if (text.isEmpty()) {
    QToolTip::hideText();
    return;
  }
  QToolTip::showText(m_view->mapToGlobal(m_hoverPosition.toPoint()), text, m_view);
}

}  // namespace symskel::gui
