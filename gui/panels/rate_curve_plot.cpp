// RateCurvePlot (plot_widgets.h): the correspondence-rate curve of the Evaluation panel.
#include "panels/plot_widgets.h"

#include "colour_maps.h"
#include "panels/plot_drawing.h"

#include <Eigen/Eigenvalues>
#include <QFile>
#include <QFontInfo>
#include <QImage>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QSvgGenerator>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <tuple>

namespace symskel::gui {

using namespace plot;  // NOLINT(google-build-using-namespace): the plots' drawing vocabulary

// ---- RateCurvePlot ------------------------------------------------------------------------------------------

struct RateCurvePlot::Layout {
  QFont tick;
  QFont title;
  QRectF legend;
  Axes axes;
  std::vector<LegendEntry> entries;
};

RateCurvePlot::RateCurvePlot(QWidget* parent) : PlotWidget(parent) {
  setMouseTracking(true);
  setWindowTitle(tr("Correspondence rate"));
}

void RateCurvePlot::setData(std::shared_ptr<const core::CorrespondenceEvaluation> evaluation, const QString& message) {
  m_evaluation = std::move(evaluation);
  m_message = message;
  update();
}

void RateCurvePlot::setMarkers(double first, double second) {
  m_firstMarker = first;
  m_secondMarker = second;
  update();
}

RateCurvePlot::Layout RateCurvePlot::layout(const QRectF& area) const {
  Layout l;
  l.tick = plotFont(*this, 0.9);
  l.title = plotFont(*this);
  if (m_evaluation == nullptr) return l;
  l.entries.push_back({kSeries, tr("ε ÷ bounding-box diagonal")});
  if (m_evaluation->hasArea) l.entries.push_back({kSqrtArea, tr("ε ÷ √area")});
  const double legendHeight = drawLegendRows(nullptr, l.tick, QPointF(area.left() + kPad, area.top() + kPad),
                                             area.width() - 2 * kPad, l.entries);
  l.legend = QRectF(area.left() + kPad, area.top() + kPad, area.width() - 2 * kPad, legendHeight);
  const QRectF rest = area.adjusted(0, kPad + legendHeight + 4, 0, 0);
  const double xMax = m_evaluation->thresholds.empty() ? 0.25 : m_evaluation->thresholds.back();
  l.axes = makeAxes(rest, l.tick, l.title, 0, xMax > 0 ? xMax : 0.25, 0, 1, false, false);
  return l;
}

void RateCurvePlot::paintPlot(QPainter& painter, const QRectF& area) const {
  const Layout l = layout(area);
  if (m_evaluation == nullptr) {
    drawCentredMessage(painter, area, l.title, m_message.isEmpty() ? tr("No evaluation yet.") : m_message);
    return;
  }
  drawLegendRows(&painter, l.tick, l.legend.topLeft(), l.legend.width(), l.entries);
  drawAxes(painter, l.axes, l.tick, l.title, tr("ε: error ÷ normalising length"), tr("correspondence rate"));
  const auto& e = *m_evaluation;
  const QFontMetricsF metrics(l.tick);
  painter.save();
  painter.setClipRect(l.axes.plot.adjusted(-1, -1, 1, 1));
  painter.setRenderHint(QPainter::Antialiasing, true);
  // The report thresholds: a dashed line each, the diagonal curve's rate written next to it.
  const std::array<std::pair<double, double>, 2> markers{
      {{m_firstMarker, e.diagonal.atReport}, {m_secondMarker, e.diagonal.atSecond}}};
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const auto [threshold, rate] = markers[i];
    if (threshold <= l.axes.x0 || threshold >= l.axes.x1) continue;
    const double x = l.axes.mapX(threshold);
    const QColor colour = i == 0 ? kAccent : kSecondary;
    painter.setPen(QPen(colour, 1.2, Qt::DashLine));
    painter.drawLine(QPointF(x, l.axes.plot.top()), QPointF(x, l.axes.plot.bottom()));
    painter.setPen(QPen(colour.darker(130), 1.2));
    painter.setBrush(colour);
    painter.drawEllipse(l.axes.map(threshold, rate), 3.5, 3.5);
    painter.setFont(l.tick);
    const QString label =
        tr("%1%: %2").arg(QLocale().toString(threshold * 100, 'f', 0), QLocale().toString(rate, 'f', 3));
    const double y = l.axes.plot.bottom() - 4 - metrics.descent() - static_cast<double>(i) * (metrics.height() + 1);
    painter.setPen(colour.darker(140));
    painter.drawText(QPointF(x + 4, y), label);
  }
  const auto curve = [&](const std::vector<double>& rate, const QColor& colour) {
    QPolygonF line;
    for (std::size_t i = 0; i < rate.size() && i < e.thresholds.size(); ++i)
      line << l.axes.map(e.thresholds[i], rate[i]);
    painter.setPen(QPen(colour, 2));
    painter.setBrush(Qt::NoBrush);
    painter.drawPolyline(line);
  };
  if (e.hasArea) curve(e.sqrtArea.rate, kSqrtArea);
  curve(e.diagonal.rate, kSeries);
  painter.restore();
}

void RateCurvePlot::mouseMoveEvent(QMouseEvent* event) {
  if (m_evaluation == nullptr || m_evaluation->thresholds.empty()) return;
  const Layout l = layout(QRectF(rect()));
  const QPointF pos = event->position();
  if (!l.axes.plot.contains(pos)) {
    QToolTip::hideText();
    return;
  }
  const auto& e = *m_evaluation;
  const double epsilon = l.axes.unmapX(pos.x());
  const auto nearest = static_cast<std::size_t>(std::distance(
      e.thresholds.begin(), std::min_element(e.thresholds.begin(), e.thresholds.end(), [&](double a, double b) {
        return std::abs(a - epsilon) < std::abs(b - epsilon);
      })));
  QString text =
      tr("ε = %1: %2 of the samples (diagonal)")
          .arg(QLocale().toString(e.thresholds[nearest], 'f', 4),
               QLocale().toString(nearest < e.diagonal.rate.size() ? e.diagonal.rate[nearest] : 0.0, 'f', 3));
  if (e.hasArea && nearest < e.sqrtArea.rate.size())
    text += QLatin1Char('\n') + tr("%1 (√area)").arg(QLocale().toString(e.sqrtArea.rate[nearest], 'f', 3));
  QToolTip::showText(event->globalPosition().toPoint(), text, this);
}

}  // namespace symskel::gui
