// SpectrumPlot (plot_widgets.h): the eigenvalues and the self-tuning scores behind the cluster count.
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

// ---- SpectrumPlot -------------------------------------------------------------------------------------------

struct SpectrumPlot::Layout {
  QFont tick;
  QFont title;
  QRectF legend;
  Axes top;     ///< eigenvalues against their index
  Axes bottom;  ///< count score against the candidate count
  bool hasScores = false;
  QRectF bottomArea;
};

SpectrumPlot::SpectrumPlot(QWidget* parent) : PlotWidget(parent) {
  setMouseTracking(true);
  setWindowTitle(tr("Spectrum and cluster count"));
}

void SpectrumPlot::setData(std::shared_ptr<const core::SpectralResult> spectral, core::ClusterCount method) {
  m_spectral = std::move(spectral);
  m_method = method;
  update();
}

SpectrumPlot::Layout SpectrumPlot::layout(const QRectF& area) const {
  Layout l;
  l.tick = plotFont(*this, 0.9);
  l.title = plotFont(*this);
  if (m_spectral == nullptr) return l;
  const std::vector<LegendEntry> entries{{kSeries, tr("Affinity eigenvalues")},
                                         {kSecondary, tr("SCM eigenvalues (SFE)")},
                                         {kAccent, tr("Chosen count K")}};
  const double legendHeight =
      drawLegendRows(nullptr, l.tick, QPointF(area.left() + kPad, area.top() + kPad), area.width() - 2 * kPad, entries);
  l.legend = QRectF(area.left() + kPad, area.top() + kPad, area.width() - 2 * kPad, legendHeight);
  const QRectF rest = area.adjusted(0, kPad + legendHeight + 4, 0, 0);

  const auto& affinity = m_spectral->affinityEigenvalues;
  const auto& scm = m_spectral->eigenvalues;
  const std::size_t count = std::max(affinity.size(), scm.size());
  // Autoscaled: the leading eigenvalues of a normalised matrix all lie close to 1, and the gaps between them
  // are what matters.
  std::vector<double> all = affinity;
  all.insert(all.end(), scm.begin(), scm.end());
  const auto [lo, hi] = paddedRange(all, 0.08, 0.12);
  l.hasScores = !m_spectral->countScores.empty();
  const double split = l.hasScores ? 0.55 : 1.0;
  const QRectF topArea(rest.left(), rest.top(), rest.width(), rest.height() * split);
  l.top = makeAxes(topArea, l.tick, l.title, 0.5, static_cast<double>(std::max<std::size_t>(count, 1)) + 0.5, lo, hi,
                   true, false);
  l.bottomArea = QRectF(rest.left(), topArea.bottom() + 6, rest.width(), rest.height() - topArea.height() - 6);
  if (l.hasScores) {
    const auto& scores = m_spectral->countScores;
    const auto [sLo, sHi] = paddedRange(scores, 0.08, 0.25);
    l.bottom =
        makeAxes(l.bottomArea, l.tick, l.title, 0.5, static_cast<double>(scores.size()) + 0.5, sLo, sHi, true, false);
    // Both plots share the index axis visually: align their left edges.
    const double left = std::max(l.top.plot.left(), l.bottom.plot.left());
    const double right = std::min(l.top.plot.right(), l.bottom.plot.right());
    l.top.plot.setLeft(left), l.top.plot.setRight(right);
    l.bottom.plot.setLeft(left), l.bottom.plot.setRight(right);
  }
  return l;
}

void SpectrumPlot::paintPlot(QPainter& painter, const QRectF& area) const {
  const Layout l = layout(area);
  if (m_spectral == nullptr) {
    drawCentredMessage(painter, area, l.title, tr("No spectrum yet: run the detection."));
    return;
  }
  const auto& affinity = m_spectral->affinityEigenvalues;
  const auto& scm = m_spectral->eigenvalues;
  const int k = m_spectral->clusterCount;

  std::vector<LegendEntry> entries{{kSeries, tr("Affinity eigenvalues")},
                                   {kSecondary, tr("SCM eigenvalues (SFE)")},
                                   {kAccent, tr("Chosen count K")}};
  drawLegendRows(&painter, l.tick, l.legend.topLeft(), l.legend.width(), entries);

  // Top: eigenvalues; the SCM's (which weight the SFE, λᵢᵗ) grey and hollow, the affinity's blue.
  drawAxes(painter, l.top, l.tick, l.title, tr("index i"), tr("eigenvalue λᵢ"));
  const QFontMetricsF metrics(l.tick);
  painter.save();
  painter.setClipRect(l.top.plot);
  painter.setRenderHint(QPainter::Antialiasing, true);
  QPolygonF scmLine;
  for (std::size_t i = 0; i < scm.size(); ++i) scmLine << l.top.map(static_cast<double>(i + 1), scm[i]);
  drawSeries(painter, scmLine, kSecondary, true, 2.8);
  QPolygonF affinityLine;
  for (std::size_t i = 0; i < affinity.size(); ++i) affinityLine << l.top.map(static_cast<double>(i + 1), affinity[i]);
  drawSeries(painter, affinityLine, kSeries, false, 3.2);
  // The affinity's gap between λ_K and λ_{K+1}: where the chosen count splits the spectrum.
  if (k >= 1 && static_cast<std::size_t>(k) < affinity.size()) {
    const double xGap = l.top.mapX(k + 0.5);
    painter.setPen(QPen(kAccent, 1.2, Qt::DashLine));
    painter.drawLine(QPointF(xGap, l.top.plot.top()), QPointF(xGap, l.top.plot.bottom()));
    const double yA = l.top.mapY(affinity[static_cast<std::size_t>(k - 1)]);
    const double yB = l.top.mapY(affinity[static_cast<std::size_t>(k)]);
    painter.setPen(QPen(kAccent, 2));
    painter.drawLine(QPointF(xGap, yA), QPointF(xGap, yB));
    painter.drawLine(QPointF(xGap - 4, yA), QPointF(xGap + 4, yA));
    painter.drawLine(QPointF(xGap - 4, yB), QPointF(xGap + 4, yB));
    painter.setFont(l.tick);
    // Gaps below rounding (exactly separate blocks of the affinity) read as 0, not as 2e-16.
    double gap = affinity[static_cast<std::size_t>(k - 1)] - affinity[static_cast<std::size_t>(k)];
    if (std::abs(gap) < 1e-12) gap = 0;
    const QString label = tr("gap λ%1 − λ%2 = %3").arg(k).arg(k + 1).arg(gap, 0, 'g', 3);
    const double w = metrics.horizontalAdvance(label);
    double x = xGap + 5;
    if (x + w > l.top.plot.right() - 4) x = xGap - 5 - w;
    painter.setPen(kAccent.darker(120));
    painter.drawText(QPointF(x, l.top.plot.bottom() - 4 - metrics.descent()), label);
  }
  painter.restore();

  // Bottom: the criterion per candidate count.
  if (!l.hasScores) {
    drawCentredMessage(painter, l.bottomArea, l.title,
                       tr("Manual cluster count K = %1: no automatic criterion.").arg(k));
    return;
  }
  const auto& scores = m_spectral->countScores;
  const QString criterion =
      m_method == core::ClusterCount::Eigengap ? tr("eigengap λc − λc+1") : tr("alignment quality");
  drawAxes(painter, l.bottom, l.tick, l.title, tr("cluster count c"), criterion);
  painter.save();
  painter.setClipRect(l.bottom.plot);
  painter.setRenderHint(QPainter::Antialiasing, true);
  QPolygonF scoreLine;
  for (std::size_t c = 1; c <= scores.size(); ++c) scoreLine << l.bottom.map(static_cast<double>(c), scores[c - 1]);
  drawSeries(painter, scoreLine, kSeries, false, 3.2);
  if (k >= 1 && static_cast<std::size_t>(k) <= scores.size()) {
    const QPointF chosen = scoreLine[k - 1];
    painter.setPen(QPen(kAccent, 1.2, Qt::DashLine));
    painter.drawLine(QPointF(chosen.x(), l.bottom.plot.top()), QPointF(chosen.x(), l.bottom.plot.bottom()));
    painter.setPen(QPen(kAccent.darker(130), 1.2));
    painter.setBrush(kAccent);
    painter.drawEllipse(chosen, 5, 5);
    painter.setFont(l.tick);
    const QString label = QStringLiteral("K = %1").arg(k);
    const double w = metrics.horizontalAdvance(label);
    double x = chosen.x() + 6;
    if (x + w > l.bottom.plot.right() - 4) x = chosen.x() - 6 - w;
    painter.setPen(kAccent.darker(120));
    painter.drawText(QPointF(x, l.bottom.plot.top() + 3 + metrics.ascent()), label);
  }
  painter.restore();
}

void SpectrumPlot::mouseMoveEvent(QMouseEvent* event) {
  if (m_spectral == nullptr) return;
  const Layout l = layout(QRectF(rect()));
  const QPointF pos = event->position();
  QString text;
  if (l.top.plot.contains(pos)) {
    const auto i = static_cast<std::size_t>(std::lround(l.top.unmapX(pos.x())));
    if (i >= 1) {
      if (i <= m_spectral->affinityEigenvalues.size())
        text += tr("Affinity λ%1 = %2").arg(i).arg(m_spectral->affinityEigenvalues[i - 1], 0, 'g', 5);
      if (i <= m_spectral->eigenvalues.size()) {
        if (!text.isEmpty()) text += QLatin1Char('\n');
        text += tr("SCM λ%1 = %2").arg(i).arg(m_spectral->eigenvalues[i - 1], 0, 'g', 5);
      }
    }
  } else if (l.hasScores && l.bottom.plot.contains(pos)) {
    const auto c = static_cast<std::size_t>(std::lround(l.bottom.unmapX(pos.x())));
    if (c >= 1 && c <= m_spectral->countScores.size())
      text = tr("c = %1: score %2").arg(c).arg(m_spectral->countScores[c - 1], 0, 'g', 5);
  }
  if (text.isEmpty())
    QToolTip::hideText();
  else
    QToolTip::showText(event->globalPosition().toPoint(), text, this);
}

}  // namespace symskel::gui
