// SfeScatter (plot_widgets.h): the spectral embedding of the samples (§3.6) as a square scatter.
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

}  // namespace symskel::gui
