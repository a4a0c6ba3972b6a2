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

namespace symskel::gui::plot {

QFont plotFont(const QWidget& widget, double scale) {
  QFont font = widget.font();
  font.setPixelSize(std::max(8, static_cast<int>(std::lround(QFontInfo(widget.font()).pixelSize() * scale))));
  return font;
}

QString superscript(int value) {
  static const QString digits = QStringLiteral("⁰¹²³⁴⁵⁶⁷⁸⁹");
  QString out = value < 0 ? QStringLiteral("⁻") : QString();
  for (const QChar c : QString::number(std::abs(value))) out += digits[c.digitValue()];
  return out;
}

Ticks makeTicks(double lo, double hi, int target, bool integer) {
  Ticks ticks;
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return ticks;
  const double raw = span / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalised = raw / magnitude;
  double step = (normalised < 1.5 ? 1 : normalised < 3 ? 2 : normalised < 7 ? 5 : 10) * magnitude;
  if (integer) step = std::max(1.0, std::round(step));
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    ticks.values.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);

  const double largest = std::max(std::abs(lo), std::abs(hi));
  int exponent = 0;
  if (!integer && (largest >= 1e5 || step < 1e-3)) exponent = static_cast<int>(std::floor(std::log10(largest)));
  const double scale = std::pow(10.0, exponent);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step / scale) + 1e-9)));
  for (const double v : ticks.values) ticks.labels << QString::number(v / scale, 'f', integer ? 0 : decimals);
  if (exponent != 0) ticks.factor = QStringLiteral("×10") + superscript(exponent);
  return ticks;
}

Axes makeAxes(const QRectF& area, const QFont& tick, const QFont& title, double x0, double x1, double y0, double y1,
              bool xInteger, bool yInteger) {
  Axes axes;
  axes.x0 = x0, axes.x1 = x1, axes.y0 = y0, axes.y1 = y1;
  const QFontMetricsF tickMetrics(tick);
  const QFontMetricsF titleMetrics(title);
  axes.yTicks = makeTicks(y0, y1, std::max(2, static_cast<int>(area.height() / 45)), yInteger);
  double yLabelWidth = 0;
  for (const QString& label : axes.yTicks.labels)
    yLabelWidth = std::max(yLabelWidth, tickMetrics.horizontalAdvance(label));
  const double left = kPad + titleMetrics.height() + 4 + yLabelWidth + kTickLength + 2;
  const double bottom = kTickLength + 2 + tickMetrics.height() + 2 + titleMetrics.height() + kPad;
  const double top = tickMetrics.height() / 2 + 2;
  const double plotWidth = std::max(10.0, area.width() - left - kPad);
  axes.xTicks = makeTicks(x0, x1, std::max(2, static_cast<int>(plotWidth / 70)), xInteger);
  double lastHalf = 0;
  if (!axes.xTicks.labels.isEmpty()) lastHalf = tickMetrics.horizontalAdvance(axes.xTicks.labels.back()) / 2;
  const double right = std::max(kPad, lastHalf + 2);
  axes.plot = QRectF(area.left() + left, area.top() + top, std::max(10.0, area.width() - left - right),
                     std::max(10.0, area.height() - top - bottom));
  return axes;
}

void drawAxes(QPainter& painter, const Axes& axes, const QFont& tick, const QFont& title, const QString& xTitle,
              const QString& yTitle) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.fillRect(axes.plot, Qt::white);
  painter.setPen(QPen(kGrid, 1));
  for (const double v : axes.xTicks.values) {
    const double x = std::round(axes.mapX(v));
    painter.drawLine(QPointF(x, axes.plot.top()), QPointF(x, axes.plot.bottom()));
  }
  for (const double v : axes.yTicks.values) {
    const double y = std::round(axes.mapY(v));
    painter.drawLine(QPointF(axes.plot.left(), y), QPointF(axes.plot.right(), y));
  }
  painter.setPen(QPen(kFrame, 1));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(axes.plot);

  painter.setFont(tick);
  const QFontMetricsF tickMetrics(tick);
  for (std::size_t i = 0; i < axes.xTicks.values.size(); ++i) {
    const double x = std::round(axes.mapX(axes.xTicks.values[i]));
    painter.setPen(kFrame);
    painter.drawLine(QPointF(x, axes.plot.bottom()), QPointF(x, axes.plot.bottom() + kTickLength));
    painter.setPen(kText);
    const QString& label = axes.xTicks.labels[static_cast<qsizetype>(i)];
    const double w = tickMetrics.horizontalAdvance(label);
    painter.drawText(QPointF(x - w / 2, axes.plot.bottom() + kTickLength + 2 + tickMetrics.ascent()), label);
  }
  for (std::size_t i = 0; i < axes.yTicks.values.size(); ++i) {
    const double y = std::round(axes.mapY(axes.yTicks.values[i]));
    painter.setPen(kFrame);
    painter.drawLine(QPointF(axes.plot.left() - kTickLength, y), QPointF(axes.plot.left(), y));
    painter.setPen(kText);
    const QString& label = axes.yTicks.labels[static_cast<qsizetype>(i)];
    const double w = tickMetrics.horizontalAdvance(label);
    painter.drawText(QPointF(axes.plot.left() - kTickLength - 2 - w, y + tickMetrics.ascent() / 2 - 1), label);
  }

  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setFont(title);
  painter.setPen(kText);
  const QFontMetricsF titleMetrics(title);
  // Titles longer than their axis are elided rather than drawn over the neighbouring plot or legend.
  const QString xText = titleMetrics.elidedText(
      axes.xTicks.factor.isEmpty() ? xTitle : xTitle + QStringLiteral("  ") + axes.xTicks.factor, Qt::ElideRight,
      axes.plot.width() + 40);
  const double xTitleWidth = titleMetrics.horizontalAdvance(xText);
  painter.drawText(QPointF(axes.plot.center().x() - xTitleWidth / 2,
                           axes.plot.bottom() + kTickLength + 2 + tickMetrics.height() + 2 + titleMetrics.ascent()),
                   xText);
  const QString yText = titleMetrics.elidedText(
      axes.yTicks.factor.isEmpty() ? yTitle : yTitle + QStringLiteral("  ") + axes.yTicks.factor, Qt::ElideRight,
      axes.plot.height() + 10);
  const double yTitleWidth = titleMetrics.horizontalAdvance(yText);
  double yLabelWidth = 0;
  for (const QString& label : axes.yTicks.labels)
    yLabelWidth = std::max(yLabelWidth, tickMetrics.horizontalAdvance(label));
  painter.translate(axes.plot.left() - kTickLength - 2 - yLabelWidth - 4 - titleMetrics.descent(),
                    axes.plot.center().y() + yTitleWidth / 2);
  painter.rotate(-90);
  painter.drawText(QPointF(0, 0), yText);
  painter.restore();
}

double drawLegendRows(QPainter* painter, const QFont& font, const QPointF& origin, double width,
                      const std::vector<LegendEntry>& entries) {
  const QFontMetricsF metrics(font);
  const double swatch = std::round(metrics.height() * 0.6);
  const double rowHeight = metrics.height() + 2;
  double x = 0;
  double y = 0;
  if (painter != nullptr) painter->setFont(font);
  for (const LegendEntry& entry : entries) {
    const double w = swatch + 4 + metrics.horizontalAdvance(entry.text) + 12;
    if (x > 0 && x + w > width) x = 0, y += rowHeight;
    if (painter != nullptr) {
      const QRectF box(origin.x() + x, origin.y() + y + (rowHeight - swatch) / 2, swatch, swatch);
      painter->setPen(QPen(entry.colour.darker(140), 1));
      painter->setBrush(entry.colour);
      painter->drawRect(box);
      painter->setPen(kText);
      painter->drawText(
          QPointF(box.right() + 4, origin.y() + y + (rowHeight - metrics.height()) / 2 + metrics.ascent()), entry.text);
    }
    x += w;
  }
  return entries.empty() ? 0 : y + rowHeight;
}

std::pair<double, double> paddedRange(const std::vector<double>& values, double padBelow, double padAbove) {
  double lo = std::numeric_limits<double>::max();
  double hi = -lo;
  for (const double v : values) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi < lo) return {0.0, 1.0};
  const double span = hi - lo;
  if (span <= 1e-9 * std::max(1.0, std::abs(hi)))
    return {lo - 0.05 * std::max(1.0, std::abs(lo)), hi + 0.05 * std::max(1.0, std::abs(hi))};
  return {lo - padBelow * span, hi + padAbove * span};
}

void drawSeries(QPainter& painter, const QPolygonF& points, const QColor& colour, bool hollow, double radius) {
  painter.setPen(QPen(colour, 1.2));
  painter.setBrush(Qt::NoBrush);
  painter.drawPolyline(points);
  painter.setPen(QPen(hollow ? colour : colour.darker(130), 1.2));
  painter.setBrush(hollow ? QBrush(Qt::white) : QBrush(colour));
  for (const QPointF& p : points) painter.drawEllipse(p, radius, radius);
}

void drawCentredMessage(QPainter& painter, const QRectF& area, const QFont& font, const QString& text) {
  painter.save();
  painter.setFont(font);
  painter.setPen(kSecondary.darker(130));
  painter.drawText(area.adjusted(kPad, kPad, -kPad, -kPad), Qt::AlignCenter | Qt::TextWordWrap, text);
  painter.restore();
}

}  // namespace symskel::gui::plot
