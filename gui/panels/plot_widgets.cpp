#include "panels/plot_widgets.h"

#include "colour_maps.h"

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

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <tuple>

namespace symskel::gui {
namespace {

const QColor kText(0x22, 0x22, 0x22);
const QColor kFrame(0x70, 0x70, 0x70);
const QColor kGrid(0xe8, 0xe8, 0xe8);
const QColor kSeries(0x4c, 0x78, 0xa8);     // primary series (bars, stems)
const QColor kSecondary(0x9a, 0x9a, 0x9a);  // secondary series
const QColor kAccent(0xd6, 0x27, 0x28);     // the chosen count
const QColor kSqrtArea(0xdd, 0x84, 0x52);   // the curve normalised by √area (the diagonal's is kSeries)

constexpr double kPad = 8;
constexpr double kTickLength = 4;

/// Fonts in pixels, not points: an SVG generator (72 dpi) and the screen (96 dpi) then draw the same sizes.
QFont plotFont(const QWidget& widget, double scale = 1.0) {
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

/// Tick positions and labels of one axis; very small or large values share a "×10ⁿ" factor.
struct Ticks {
  std::vector<double> values;
  QStringList labels;
  QString factor;  ///< appended to the axis title, empty for none
};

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

/// A rectangular plot area and the linear map of a data range onto it (y grows upwards).
struct Axes {
  QRectF plot;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  Ticks xTicks, yTicks;
  [[nodiscard]] double mapX(double x) const { return plot.left() + (x - x0) / (x1 - x0) * plot.width(); }
  [[nodiscard]] double mapY(double y) const { return plot.bottom() - (y - y0) / (y1 - y0) * plot.height(); }
  [[nodiscard]] QPointF map(double x, double y) const { return {mapX(x), mapY(y)}; }
  [[nodiscard]] double unmapX(double px) const { return x0 + (px - plot.left()) / plot.width() * (x1 - x0); }
  [[nodiscard]] double unmapY(double py) const { return y0 + (plot.bottom() - py) / plot.height() * (y1 - y0); }
};

/// Fits the axes' plot area into `area`, leaving room for tick labels and titles (fonts: `tick`, `title`).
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

/// Grid, frame, ticks, tick labels and axis titles.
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

/// A legend entry: a swatch (filled square, or a marker drawn by the caller) and its text.
struct LegendEntry {
  QColor colour;
  QString text;
};

/// Lays `entries` out in rows across `width`; returns the height used. Draws when `painter` is not null.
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

/// [lo, hi] of `values` with a margin; a single value gets a span around it.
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

/// A series as a thin line through markers (filled, or hollow when `hollow`).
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

}  // namespace

// ---- PlotWidget ---------------------------------------------------------------------------------------------

bool PlotWidget::exportTo(const QString& path, QSize size) const {
  const QRectF area(QPointF(0, 0), QSizeF(size));
  if (path.endsWith(QStringLiteral(".svg"), Qt::CaseInsensitive)) {
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
    QSvgGenerator generator;
    generator.setOutputDevice(&file);
    generator.setSize(size);
    generator.setResolution(96);  // the default 72 dpi makes viewers show the drawing a third larger than `size`
    generator.setViewBox(area);
    generator.setTitle(windowTitle());
    QPainter painter;
    if (!painter.begin(&generator)) return false;
    painter.fillRect(area, Qt::white);
    paintPlot(painter, area);
    painter.end();
    file.close();
    return file.error() == QFileDevice::NoError;
  }
  QImage image(size * 2, QImage::Format_ARGB32_Premultiplied);
  image.setDevicePixelRatio(2);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    paintPlot(painter, area);
  }
  return image.save(path);
}

void PlotWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  painter.setRenderHint(QPainter::Antialiasing);
  paintPlot(painter, QRectF(rect()));
}

// ---- SfeScatter ---------------------------------------------------------------------------------------------

struct SfeScatter::Layout {
  Axes axes;
  QFont tick;
  QFont title;
  QRectF legend;  ///< where the legend rows go (above the plot)
};

SfeScatter::SfeScatter(QWidget* parent) : PlotWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);
  setWindowTitle(tr("Symmetry factored embedding"));
}

void SfeScatter::setData(std::shared_ptr<const core::SpectralResult> spectral,
                         std::shared_ptr<const core::RegionResult> regions) {
  m_spectral = std::move(spectral);
  m_regions = std::move(regions);
  // Sample indices refer to the new result: the caller sets the highlight again.
  m_highlighted.assign(m_spectral != nullptr ? m_spectral->labels.size() : 0, 0);
  m_anyHighlighted = false;
  rebuildCoordinates();
  fitView();
}

void SfeScatter::setProjection(Projection projection, bool unitRows) {
  m_projection = projection;
  m_unitRows = unitRows;
  rebuildCoordinates();
  fitView();
}

void SfeScatter::rebuildCoordinates() {
  m_coordinates.resize(0, 0);
  m_axisVariance.clear();
  if (m_spectral != nullptr) {
    const Eigen::MatrixXd& e = m_spectral->embedding;
    if (m_projection == Projection::Components || e.cols() == 0) {
      m_coordinates = e;
    } else {
      std::vector<Eigen::Index> rows;
      for (Eigen::Index i = 0; i < e.rows(); ++i)
        if (e.row(i).squaredNorm() > 0) rows.push_back(i);
      Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), e.cols());
      for (std::size_t r = 0; r < rows.size(); ++r) {
        x.row(static_cast<Eigen::Index>(r)) = e.row(rows[r]);
        if (m_unitRows) x.row(static_cast<Eigen::Index>(r)).normalize();
      }
      if (x.rows() > 0) x.rowwise() -= x.colwise().mean();
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(x.transpose() * x);
      // Ascending eigenvalues: reverse to put the axis of largest variance first.
      const Eigen::MatrixXd axes = solver.eigenvectors().rowwise().reverse();
      const Eigen::VectorXd variance = solver.eigenvalues().reverse().cwiseMax(0.0);
      const double total = variance.sum();
      for (Eigen::Index k = 0; k < variance.size(); ++k) m_axisVariance.push_back(total > 0 ? variance[k] / total : 0);
      const Eigen::MatrixXd projected = x * axes;
      m_coordinates = Eigen::MatrixXd::Zero(e.rows(), e.cols());
      for (std::size_t r = 0; r < rows.size(); ++r) {
        // A projected row may be exactly zero: nudge it so that the zero-row test still sees it as plotted.
        Eigen::RowVectorXd row = projected.row(static_cast<Eigen::Index>(r));
        if (row.squaredNorm() == 0) row[0] = std::numeric_limits<double>::min();
        m_coordinates.row(rows[r]) = row;
      }
    }
  }
  rebuildPoints();
}

QString SfeScatter::axisName(int k) const {
  return m_projection == Projection::Principal ? tr("PC%1").arg(k + 1) : QStringLiteral("ψ%1").arg(k + 1);
}

QString SfeScatter::axisTitle(int k) const {
  if (m_projection == Projection::Principal) {
    const double share = k < static_cast<int>(m_axisVariance.size()) ? m_axisVariance[static_cast<std::size_t>(k)] : 0;
    // Short, so that the vertical title fits the plot's height in a docked panel.
    return tr("PC%1 · %2 % of variance").arg(k + 1).arg(100 * share, 0, 'f', 0);
  }
  const auto& values = m_spectral->eigenvalues;
  const double lambda = k < static_cast<int>(values.size()) ? values[static_cast<std::size_t>(k)] : 0;
  return tr("SFE component ψ%1 (λ = %2)").arg(k + 1).arg(lambda, 0, 'f', 4);
}

void SfeScatter::setComponents(int x, int y) {
  m_xComponent = x;
  m_yComponent = y;
  rebuildPoints();
  fitView();
}

void SfeScatter::setColouring(Colouring colouring) {
  m_colouring = colouring;
  update();
}

void SfeScatter::setHighlighted(std::vector<int> samples) {
  const std::size_t m = m_spectral != nullptr ? m_spectral->labels.size() : 0;
  m_highlighted.assign(m, 0);
  m_anyHighlighted = false;
  for (const int s : samples) {
    if (s >= 0 && static_cast<std::size_t>(s) < m) m_highlighted[s] = 1, m_anyHighlighted = true;
  }
  update();
}

void SfeScatter::rebuildPoints() {
  m_plotted.clear();
  m_points.clear();
  m_unplotted = 0;
  if (m_spectral == nullptr) return;
  const Eigen::MatrixXd& e = m_coordinates;
  const bool valid = m_xComponent >= 0 && m_yComponent >= 0 && m_xComponent < e.cols() && m_yComponent < e.cols();
  for (Eigen::Index i = 0; i < e.rows(); ++i) {
    // Rows of samples without SCM entries are zero: they carry no SFE coordinates.
    if (!valid || e.row(i).squaredNorm() == 0) {
      ++m_unplotted;
      continue;
    }
    m_plotted.push_back(static_cast<int>(i));
    m_points.emplace_back(e(i, m_xComponent), e(i, m_yComponent));
  }
}

void SfeScatter::fitView() {
  if (m_points.empty()) {
    m_view = QRectF(-1, -1, 2, 2);
    update();
    return;
  }
  double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const QPointF& p : m_points) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  // A constant component (the trivial eigenvector) has zero extent: give it a span around its value.
  const auto widen = [](double& lo, double& hi) {
    const double span = hi - lo;
    const double scale = std::max(std::abs(lo), std::abs(hi));
    if (span <= 1e-12 * std::max(scale, 1e-300)) {
      const double half = scale > 0 ? scale * 0.5 : 1.0;
      lo -= half, hi += half;
    } else {
      lo -= 0.05 * span, hi += 0.05 * span;
    }
  };
  widen(x0, x1);
  widen(y0, y1);
  m_view = QRectF(x0, y0, x1 - x0, y1 - y0);
  update();
}

int SfeScatter::labelOf(int sample) const {
  if (m_colouring == Colouring::Region) {
    if (m_regions == nullptr || sample >= static_cast<int>(m_regions->regionOfSample.size())) return -1;
    return m_regions->regionOfSample[sample];
  }
  if (m_regions != nullptr && sample < static_cast<int>(m_regions->clusterOfSample.size()))
    return m_regions->clusterOfSample[sample];  // the orbits, as the 3D view's cluster colouring
  if (m_spectral == nullptr || sample >= static_cast<int>(m_spectral->labels.size())) return -1;
  return m_spectral->labels[sample];
}

QColor SfeScatter::colourOf(int label) const {
  if (m_colouring == Colouring::Region && m_regions != nullptr) return regionColour(m_regions->regions, label);
  return labelColour(label);
}

std::vector<int> SfeScatter::legendLabels() const {
  std::vector<int> labels;
  if (m_colouring == Colouring::Region) {
    if (m_regions != nullptr)
      for (const core::Region& region : m_regions->regions) labels.push_back(region.id);
  } else if (m_regions != nullptr) {
    for (int c = 0; c < m_regions->clusterCount; ++c) labels.push_back(c);
  } else if (m_spectral != nullptr) {
    for (int c = 0; c < m_spectral->clusterCount; ++c) labels.push_back(c);
  }
  return labels;
}

QString SfeScatter::legendName(int label) const {
  return m_colouring == Colouring::Region ? tr("Region %1").arg(label)
         : m_regions != nullptr           ? tr("Orbit %1").arg(label)
                                          : tr("Cluster %1").arg(label);
}

SfeScatter::Layout SfeScatter::layout(const QRectF& area) const {
  Layout l;
  l.tick = plotFont(*this, 0.9);
  l.title = plotFont(*this);
  std::vector<LegendEntry> entries;
  for (const int label : legendLabels()) entries.push_back({colourOf(label), legendName(label)});
  const double legendHeight =
      drawLegendRows(nullptr, l.tick, QPointF(area.left() + kPad, area.top() + kPad), area.width() - 2 * kPad, entries);
  l.legend = QRectF(area.left() + kPad, area.top() + kPad, area.width() - 2 * kPad, legendHeight);
  QRectF axesArea = area.adjusted(0, kPad + legendHeight + (legendHeight > 0 ? 4 : 0), 0, 0);
  // A square plot (the axes' labels aside): distances in SFE space read the same along both axes.
  const double labels = 3.2 * QFontMetricsF(l.tick).height();
  const double side = std::max(0.0, std::min(axesArea.width() - labels, axesArea.height() - labels));
  if (axesArea.width() - labels > side) {
    const double spare = axesArea.width() - labels - side;
    axesArea.adjust(spare / 2, 0, -spare / 2, 0);
  }
  l.axes =
      makeAxes(axesArea, l.tick, l.title, m_view.left(), m_view.right(), m_view.top(), m_view.bottom(), false, false);
  return l;
}

void SfeScatter::paintPlot(QPainter& painter, const QRectF& area) const {
  const Layout l = layout(area);
  if (m_spectral == nullptr || m_points.empty()) {
    drawCentredMessage(painter, area, l.title,
                       m_spectral == nullptr ? tr("No embedding yet: run the detection.")
                                             : tr("No sample has SFE coordinates (no symmetric pairs)."));
    return;
  }
  drawAxes(painter, l.axes, l.tick, l.title, axisTitle(m_xComponent), axisTitle(m_yComponent));

  std::vector<LegendEntry> entries;
  for (const int label : legendLabels()) entries.push_back({colourOf(label), legendName(label)});
  drawLegendRows(&painter, l.tick, l.legend.topLeft(), l.legend.width(), entries);

  painter.save();
  painter.setClipRect(l.axes.plot.adjusted(1, 1, -1, -1));
  painter.setRenderHint(QPainter::Antialiasing, true);
  const double radius = 2.6;
  // Samples on one spot (the SFE gives every sample of a tight orbit nearly the same coordinates) are drawn as one
  // disc whose area grows with their number, so that 2,000 samples on 8 spots do not read as 8 samples.
  const auto drawPoints = [&](bool highlightedPass) {
    struct Spot {
      QPointF at;
      QColor colour;
      int count = 0;
    };
    std::map<std::tuple<long, long, int>, Spot> spots;  // (pixel x, pixel y, label) → samples drawn there
    for (std::size_t k = 0; k < m_plotted.size(); ++k) {
      const int sample = m_plotted[k];
      const bool highlighted = m_anyHighlighted && m_highlighted[static_cast<std::size_t>(sample)] != 0;
      if (highlighted != highlightedPass) continue;
      const QPointF p = l.axes.map(m_points[k].x(), m_points[k].y());
      if (!l.axes.plot.adjusted(-6, -6, 6, 6).contains(p)) continue;
      const int label = labelOf(sample);
      Spot& spot = spots[{std::lround(p.x() / 2), std::lround(p.y() / 2), label}];
      if (spot.count++ == 0) {
        spot.at = p;
        spot.colour = colourOf(label);
      }
    }
    for (auto& [key, spot] : spots) {
      const double r = std::min(radius * std::sqrt(1.0 + 0.25 * (spot.count - 1)), 16.0);
      if (highlightedPass) {
        painter.setPen(QPen(QColor(0x10, 0x10, 0x10), 1.2));
        painter.setBrush(spot.colour);
        painter.drawEllipse(spot.at, r + 1.6, r + 1.6);
      } else {
        if (m_anyHighlighted) spot.colour.setAlphaF(0.25);
        painter.setPen(spot.count > 1 ? QPen(spot.colour.darker(140), 0.8) : QPen(Qt::NoPen));
        painter.setBrush(spot.colour);
        painter.drawEllipse(spot.at, r, r);
      }
    }
  };
  drawPoints(false);
  drawPoints(true);
  painter.restore();

  if (m_lasso.size() > 1 && painter.device() == this) {
    painter.save();
    painter.setPen(QPen(QColor(0x20, 0x20, 0x20), 1, Qt::DashLine));
    painter.setBrush(QColor(0x4c, 0x78, 0xa8, 40));
    painter.drawPolygon(m_lasso);
    painter.restore();
  }
}

QPointF SfeScatter::samplePosition(int sample) const {
  const auto it = std::lower_bound(m_plotted.begin(), m_plotted.end(), sample);
  if (it == m_plotted.end() || *it != sample) return {-1, -1};
  const Layout l = layout(QRectF(rect()));
  const QPointF& d = m_points[static_cast<std::size_t>(it - m_plotted.begin())];
  const QPointF p = l.axes.map(d.x(), d.y());
  return l.axes.plot.contains(p) ? p : QPointF(-1, -1);
}

int SfeScatter::sampleAt(QPointF pos, double radius) const {
  const Layout l = layout(QRectF(rect()));
  if (!l.axes.plot.adjusted(-radius, -radius, radius, radius).contains(pos)) return -1;
  int best = -1;
  double bestDistance = radius * radius;
  for (std::size_t k = 0; k < m_plotted.size(); ++k) {
    const QPointF d = l.axes.map(m_points[k].x(), m_points[k].y()) - pos;
    const double distance = QPointF::dotProduct(d, d);
    if (distance <= bestDistance) bestDistance = distance, best = m_plotted[k];
  }
  return best;
}

void SfeScatter::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    m_drag = Drag::Lasso;
    m_lasso.clear();
    m_lasso << event->position();
  } else if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
    m_drag = Drag::Pan;
    m_lastPan = event->position();
    setCursor(Qt::ClosedHandCursor);
  }
}

void SfeScatter::mouseMoveEvent(QMouseEvent* event) {
  if (m_drag == Drag::Lasso) {
    m_lasso << event->position();
    update();
  } else if (m_drag == Drag::Pan) {
    const Layout l = layout(QRectF(rect()));
    const QPointF delta = event->position() - m_lastPan;
    m_lastPan = event->position();
    m_view.translate(-delta.x() / l.axes.plot.width() * m_view.width(),
                     delta.y() / l.axes.plot.height() * m_view.height());
    update();
  } else {
    showToolTip(event->position(), event->globalPosition().toPoint());
  }
}

void SfeScatter::mouseReleaseEvent(QMouseEvent* event) {
  if (m_drag == Drag::Pan) {
    unsetCursor();
  } else if (m_drag == Drag::Lasso && event->button() == Qt::LeftButton) {
    const bool extend = (event->modifiers() & Qt::ShiftModifier) != 0;
    const QRectF bounds = m_lasso.boundingRect();
    std::vector<int> picked;
    if (bounds.width() < 4 && bounds.height() < 4) {
      const int sample = sampleAt(event->position(), 8);
      if (sample >= 0) picked.push_back(sample);
    } else {
      const Layout l = layout(QRectF(rect()));
      for (std::size_t k = 0; k < m_plotted.size(); ++k) {
        if (m_lasso.containsPoint(l.axes.map(m_points[k].x(), m_points[k].y()), Qt::OddEvenFill))
          picked.push_back(m_plotted[k]);
      }
    }
    m_lasso.clear();
    update();
    emit samplesPicked(picked, extend);
  }
  m_drag = Drag::None;
}

void SfeScatter::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) fitView();
}

void SfeScatter::wheelEvent(QWheelEvent* event) {
  const Layout l = layout(QRectF(rect()));
  const QPointF pos = event->position();
  const double factor = std::pow(1.2, -event->angleDelta().y() / 120.0);
  const double cx = l.axes.unmapX(pos.x());
  const double cy = l.axes.unmapY(pos.y());
  m_view = QRectF(cx - (cx - m_view.left()) * factor, cy - (cy - m_view.top()) * factor, m_view.width() * factor,
                  m_view.height() * factor);
  update();
  event->accept();
}

void SfeScatter::leaveEvent(QEvent*) { QToolTip::hideText(); }

void SfeScatter::showToolTip(QPointF pos, const QPoint& globalPos) {
  const int sample = sampleAt(pos, 6);
  if (sample < 0) {
    QToolTip::hideText();
    return;
  }
  const int cluster = m_spectral->labels[static_cast<std::size_t>(sample)];
  QString text = tr("Sample %1").arg(sample);
  // Samples drawn on the same spot (see paintPlot).
  const Layout l = layout(QRectF(rect()));
  const QPointF at = samplePosition(sample);
  int stacked = 0;
  for (const QPointF& d : m_points) {
    const QPointF p = l.axes.map(d.x(), d.y()) - at;
    if (std::abs(p.x()) <= 1 && std::abs(p.y()) <= 1) ++stacked;
  }
  if (stacked > 1) text += QLatin1Char(' ') + tr("(one of %1 samples on this spot)").arg(stacked);
  text += QLatin1Char('\n') + (cluster >= 0 ? tr("SFE cluster %1").arg(cluster) : tr("No cluster"));
  if (m_regions != nullptr && sample < static_cast<int>(m_regions->clusterOfSample.size()) &&
      m_regions->clusterOfSample[static_cast<std::size_t>(sample)] >= 0)
    text += QStringLiteral(" · ") + tr("orbit %1").arg(m_regions->clusterOfSample[static_cast<std::size_t>(sample)]);
  if (m_regions != nullptr && sample < static_cast<int>(m_regions->regionOfSample.size())) {
    const int region = m_regions->regionOfSample[static_cast<std::size_t>(sample)];
    if (region < 0) {
      text += QLatin1Char('\n') + tr("No region");
    } else {
      const auto it = std::find_if(m_regions->regions.begin(), m_regions->regions.end(),
                                   [region](const core::Region& r) { return r.id == region; });
      if (it != m_regions->regions.end() && it->kind == core::RegionKind::Pair)
        text += QLatin1Char('\n') + tr("Region %1 (pair with region %2)").arg(region).arg(it->partner);
      else
        text += QLatin1Char('\n') + tr("Region %1 (self-symmetric)").arg(region);
    }
  }
  QToolTip::showText(globalPos, text, this);
}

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
