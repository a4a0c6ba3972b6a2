#include "panels/heatmap_widget.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace symskel::gui {
namespace {

constexpr double kMargin = 6;          ///< pixels around the fitted matrix
constexpr double kMaximumScale = 64;   ///< widget pixels per cell at the deepest zoom
constexpr int kDragThreshold = 3;      ///< pixels a press may move and still be a click
constexpr double kOutlineScale = 5;    ///< pixels per cell from which symmetric pairs are outlined
const QColor kSelection(255, 140, 0);  ///< orange: contrasts with viridis everywhere

}  // namespace

HeatmapWidget::HeatmapWidget(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 160);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setCursor(Qt::CrossCursor);
}

void HeatmapWidget::setMatrix(const QImage& image, std::vector<int> order, std::vector<int> separators,
                              std::vector<QPoint> marked) {
  const bool sameSize = order.size() == m_order.size();
  m_image = image;
  m_order = std::move(order);
  m_separators = std::move(separators);
  m_marked = std::move(marked);
  m_position.assign(m_order.size(), -1);
  for (std::size_t k = 0; k < m_order.size(); ++k) {
    if (m_order[k] >= 0 && static_cast<std::size_t>(m_order[k]) < m_position.size()) m_position[m_order[k]] = int(k);
  }
  m_placeholder.clear();
  if (!sameSize || m_fitted) fitToView();
  update();
}

void HeatmapWidget::setImage(const QImage& image) {
  m_image = image;
  update();
}

void HeatmapWidget::clear(const QString& placeholder) {
  m_image = QImage();
  m_order.clear();
  m_position.clear();
  m_separators.clear();
  m_marked.clear();
  m_selectedColumn = m_selectedRow = m_selectedNode = -1;
  m_hover = {-1, -1};
  m_placeholder = placeholder;
  update();
}

void HeatmapWidget::setSelectedPair(int i, int j) {
  const int n = size();
  m_selectedColumn = (i >= 0 && i < n) ? m_position[i] : -1;
  m_selectedRow = (j >= 0 && j < n) ? m_position[j] : -1;
  update();
}

void HeatmapWidget::setSelectedNode(int node) {
  m_selectedNode = (node >= 0 && node < size()) ? m_position[node] : -1;
  update();
}

void HeatmapWidget::setBlocks(std::vector<HeatmapBlock> blocks) {
  const bool changed = blocks.size() != m_blocks.size();
  m_blocks = std::move(blocks);
  if (changed) m_zoomColumnBlock = m_zoomRowBlock = -1;
  if (m_fitted) fitToView();
  update();
}

QPointF HeatmapWidget::stripOrigin() const {
  // Against the matrix's top and left edges, kept inside the widget while the matrix is panned past them.
  return {std::clamp(m_offset.x() - kAxisStrip, 0.0, std::max(0.0, width() - 2.0 * kAxisStrip)),
          std::clamp(m_offset.y() - kAxisStrip, 0.0, std::max(0.0, height() - 2.0 * kAxisStrip))};
}

QRectF HeatmapWidget::plotArea() const {
  const double strip = m_blocks.empty() ? 0 : kAxisStrip;
  return QRectF(rect()).adjusted(strip, strip, 0, 0);
}

double HeatmapWidget::minimumScale() const {
  const int n = std::max(1, size());
  const QRectF area = plotArea();
  return std::max(1e-3, (std::min(area.width(), area.height()) - 2 * kMargin) / n) * 0.5;
}

void HeatmapWidget::fitToView() {
  const int n = std::max(1, size());
  const QRectF area = plotArea();
  const double side = std::max(1.0, std::min(area.width(), area.height()) - 2 * kMargin);
  m_scale = side / n;
  m_offset = QPointF(area.left() + (area.width() - side) / 2, area.top() + (area.height() - side) / 2);
  m_fitted = true;  // the branch picks stay: after Fit a label of the other axis pairs with them
  update();
}

void HeatmapWidget::zoomToBlocks(int column, int row) {
  const int count = static_cast<int>(m_blocks.size());
  if (column < 0 || row < 0 || column >= count || row >= count) return;
  m_zoomColumnBlock = column;
  m_zoomRowBlock = row;
  const HeatmapBlock& c = m_blocks[static_cast<std::size_t>(column)];
  const HeatmapBlock& r = m_blocks[static_cast<std::size_t>(row)];
  const QRectF area = plotArea().adjusted(kMargin, kMargin, -kMargin, -kMargin);
  const double scale = std::clamp(std::min(area.width() / std::max(1, c.length), area.height() / std::max(1, r.length)),
                                  minimumScale(), kMaximumScale);
  m_scale = scale;
  // The block's centre at the centre of the plot area.
  const QPointF centre(c.start + c.length / 2.0, r.start + r.length / 2.0);
  m_offset = area.center() - centre * m_scale;
  m_fitted = false;
  update();
}

std::pair<int, bool> HeatmapWidget::labelAt(const QPoint& widgetPos) const {
  if (m_blocks.empty() || m_image.isNull()) return {-1, false};
  const QPointF origin = stripOrigin();
  const bool top = widgetPos.y() >= origin.y() && widgetPos.y() < origin.y() + kAxisStrip &&
                   widgetPos.x() >= origin.x() + kAxisStrip;
  const bool left = widgetPos.x() >= origin.x() && widgetPos.x() < origin.x() + kAxisStrip &&
                    widgetPos.y() >= origin.y() + kAxisStrip;
  if (!top && !left) return {-1, false};
  const double at = top ? toMatrix(widgetPos).x() : toMatrix(widgetPos).y();
  for (std::size_t b = 0; b < m_blocks.size(); ++b)
    if (at >= m_blocks[b].start && at < m_blocks[b].start + m_blocks[b].length) return {static_cast<int>(b), top};
  return {-1, top};
}

QPoint HeatmapWidget::labelCentre(int block, bool top) const {
  if (block < 0 || block >= static_cast<int>(m_blocks.size())) return {-1, -1};
  const HeatmapBlock& b = m_blocks[static_cast<std::size_t>(block)];
  const double middle = b.start + b.length / 2.0;
  const QPointF origin = stripOrigin();
  if (top) return QPointF(m_offset.x() + middle * m_scale, origin.y() + kAxisStrip / 2.0).toPoint();
  return QPointF(origin.x() + kAxisStrip / 2.0, m_offset.y() + middle * m_scale).toPoint();
}

QPointF HeatmapWidget::toMatrix(const QPointF& widgetPos) const { return (widgetPos - m_offset) / m_scale; }

QRectF HeatmapWidget::cellRect(int column, int row) const {
  return {m_offset.x() + column * m_scale, m_offset.y() + row * m_scale, m_scale, m_scale};
}

QPoint HeatmapWidget::cellAt(const QPoint& widgetPos) const {
  if (!m_blocks.empty()) {  // the label strips are not cells
    const QPointF origin = stripOrigin();
    if ((widgetPos.x() >= origin.x() && widgetPos.x() < origin.x() + kAxisStrip) ||
        (widgetPos.y() >= origin.y() && widgetPos.y() < origin.y() + kAxisStrip))
      return {-1, -1};
  }
  const QPointF m = toMatrix(QPointF(widgetPos) + QPointF(0.5, 0.5));
  const int column = static_cast<int>(std::floor(m.x()));
  const int row = static_cast<int>(std::floor(m.y()));
  if (column < 0 || row < 0 || column >= size() || row >= size()) return {-1, -1};
  return {m_order[column], m_order[row]};
}

QPoint HeatmapWidget::cellCentre(int i, int j) const {
  if (i < 0 || j < 0 || i >= size() || j >= size()) return {-1, -1};
  const QPointF centre = cellRect(m_position[i], m_position[j]).center();
  return {static_cast<int>(std::floor(centre.x())), static_cast<int>(std::floor(centre.y()))};
}

void HeatmapWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().color(QPalette::Window).darker(108));
  if (m_image.isNull()) {
    painter.setPen(palette().color(QPalette::PlaceholderText));
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, m_placeholder);
    return;
  }
  const int n = size();
  const QRectF matrix(m_offset, QSizeF(n * m_scale, n * m_scale));
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.drawImage(matrix, m_image);

  // Only what is on screen: at deep zoom most cells are outside.
  const QRectF visible = matrix.intersected(QRectF(rect()));
  const int first = std::max(0, static_cast<int>(std::floor(toMatrix(visible.topLeft()).x())) - 1);
  const int firstRow = std::max(0, static_cast<int>(std::floor(toMatrix(visible.topLeft()).y())) - 1);
  const int last = std::min(n - 1, static_cast<int>(std::ceil(toMatrix(visible.bottomRight()).x())) + 1);
  const int lastRow = std::min(n - 1, static_cast<int>(std::ceil(toMatrix(visible.bottomRight()).y())) + 1);
  auto onScreen = [&](int column, int row) {
    return column >= first && column <= last && row >= firstRow && row <= lastRow;
  };

  // Branch boundaries.
  painter.setPen(QPen(QColor(255, 255, 255, 95), 0));
  for (int k : m_separators) {
    const double x = m_offset.x() + k * m_scale;
    const double y = m_offset.y() + k * m_scale;
    painter.drawLine(QPointF(x, matrix.top()), QPointF(x, matrix.bottom()));
    painter.drawLine(QPointF(matrix.left(), y), QPointF(matrix.right(), y));
  }

  // Symmetric pairs outlined, once cells are large enough for an outline not to hide their colour. Each outline
  // contrasts with its cell: white alone vanishes on the yellow of the most voted cells, where most pairs are.
  if (m_scale >= kOutlineScale) {
    painter.setBrush(Qt::NoBrush);
    const double width = m_scale >= 12 ? 1.5 : 1.0;
    const QPen light(Qt::white, width);
    const QPen dark(QColor(20, 20, 20), width);
    for (const QPoint& cell : m_marked) {
      if (!onScreen(cell.x(), cell.y())) continue;
      const bool bright = m_image.valid(cell) && qGray(m_image.pixel(cell)) > 140;
      painter.setPen(bright ? dark : light);
      painter.drawRect(cellRect(cell.x(), cell.y()).adjusted(0.5, 0.5, -0.5, -0.5));
    }
  }

  // The selected node's row and column.
  if (m_selectedNode >= 0) {
    const QColor band(255, 255, 255, 40);
    painter.fillRect(QRectF(matrix.left(), m_offset.y() + m_selectedNode * m_scale, matrix.width(), m_scale), band);
    painter.fillRect(QRectF(m_offset.x() + m_selectedNode * m_scale, matrix.top(), m_scale, matrix.height()), band);
    painter.setPen(QPen(kSelection, 0));
    painter.drawRect(QRectF(matrix.left(), m_offset.y() + m_selectedNode * m_scale, matrix.width(), m_scale));
    painter.drawRect(QRectF(m_offset.x() + m_selectedNode * m_scale, matrix.top(), m_scale, matrix.height()));
  }

  // The selected pair, in both triangles; never smaller than 7 px so it stays findable when zoomed out.
  if (m_selectedColumn >= 0 && m_selectedRow >= 0) {
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(QPen(kSelection, 2));
    for (const auto& [column, row] : {std::pair{m_selectedColumn, m_selectedRow}, {m_selectedRow, m_selectedColumn}}) {
      QRectF r = cellRect(column, row);
      const double grow = std::max(0.0, (7 - r.width()) / 2) + 1;
      painter.drawRect(r.adjusted(-grow, -grow, grow, grow));
    }
    painter.setRenderHint(QPainter::Antialiasing, false);
  }

  if (m_hover.x() >= 0 && m_scale >= 4) {
    painter.setPen(QPen(QColor(255, 255, 255, 180), 0));
    painter.drawRect(cellRect(m_hover.x(), m_hover.y()));
  }

  painter.setPen(QPen(palette().color(QPalette::Mid), 0));
  painter.drawRect(matrix);
  paintAxisStrips(painter);
}

void HeatmapWidget::paintAxisStrips(QPainter& painter) const {
  if (m_blocks.empty()) return;
  const QColor background = palette().color(QPalette::Window);
  const QPointF origin = stripOrigin();
  painter.fillRect(QRectF(0, origin.y(), width(), kAxisStrip), background);
  painter.fillRect(QRectF(origin.x(), 0, kAxisStrip, height()), background);
  QFont small = font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
  painter.setFont(small);
  const QFontMetricsF metrics(small);
  for (std::size_t b = 0; b < m_blocks.size(); ++b) {
    const HeatmapBlock& block = m_blocks[b];
    const double from = block.start * m_scale;
    const double to = (block.start + block.length) * m_scale;
    const bool picked = static_cast<int>(b) == m_zoomColumnBlock || static_cast<int>(b) == m_zoomRowBlock;
    for (const bool top : {true, false}) {
      QRectF band = top ? QRectF(m_offset.x() + from, origin.y() + 2, to - from, kAxisStrip - 4)
                        : QRectF(origin.x() + 2, m_offset.y() + from, kAxisStrip - 4, to - from);
      band = band.intersected(top ? QRectF(origin.x() + kAxisStrip, origin.y(), width(), kAxisStrip)
                                  : QRectF(origin.x(), origin.y() + kAxisStrip, kAxisStrip, height()));
      if (band.isEmpty()) continue;
      QColor fill = block.colour;
      fill.setAlpha(picked ? 255 : 190);
      painter.fillRect(band.adjusted(top ? 0.5 : 0, top ? 0 : 0.5, top ? -0.5 : 0, top ? 0 : -0.5), fill);
      const double extent = top ? band.width() : band.height();
      if (metrics.horizontalAdvance(block.label) + 4 > extent) continue;
      painter.setPen(qGray(fill.rgb()) > 150 ? QColor(20, 20, 20) : QColor(245, 245, 245));
      painter.save();
      if (top) {
        painter.drawText(band, Qt::AlignCenter, block.label);
      } else {
        painter.translate(band.center());
        painter.rotate(-90);
        painter.drawText(QRectF(-band.height() / 2, -band.width() / 2, band.height(), band.width()), Qt::AlignCenter,
                         block.label);
      }
      painter.restore();
    }
  }
}

void HeatmapWidget::resizeEvent(QResizeEvent*) {
  if (m_fitted) fitToView();
}

void HeatmapWidget::wheelEvent(QWheelEvent* event) {
  if (m_image.isNull()) return;
  const double steps = event->angleDelta().y() / 120.0;
  const double scale = std::clamp(m_scale * std::pow(1.2, steps), minimumScale(), kMaximumScale);
  // Keep the matrix point under the cursor fixed.
  const QPointF cursor = event->position();
  const QPointF anchor = toMatrix(cursor);
  m_scale = scale;
  m_offset = cursor - anchor * m_scale;
  m_fitted = false;
  update();
  event->accept();
}

void HeatmapWidget::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton && event->button() != Qt::MiddleButton) return;
  m_pressed = true;
  m_dragging = event->button() == Qt::MiddleButton;
  m_pressPos = event->position().toPoint();
  m_pressOffset = m_offset;
  if (m_dragging) setCursor(Qt::ClosedHandCursor);
}

void HeatmapWidget::mouseMoveEvent(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  if (m_pressed) {
    if (!m_dragging && (pos - m_pressPos).manhattanLength() > kDragThreshold) {
      m_dragging = true;
      setCursor(Qt::ClosedHandCursor);
    }
    if (m_dragging) {
      m_offset = m_pressOffset + QPointF(pos - m_pressPos);
      m_fitted = false;
      update();
      return;
    }
  }
  const QPoint cell = cellAt(pos);
  const QPoint display = cell.x() < 0 ? QPoint(-1, -1) : QPoint(m_position[cell.x()], m_position[cell.y()]);
  if (display != m_hover) {
    m_hover = display;
    update();
    emit cellHovered(cell.x(), cell.y());
  }
}

void HeatmapWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (!m_pressed) return;
  const bool click = !m_dragging && event->button() == Qt::LeftButton;
  m_pressed = false;
  m_dragging = false;
  setCursor(Qt::CrossCursor);
  if (click) {
    const QPoint pos = event->position().toPoint();
    if (const auto [block, top] = labelAt(pos); block >= 0) {
      // The other axis keeps its pick; at first it takes the same branch (its diagonal block).
      const int column = top ? block : (m_zoomColumnBlock >= 0 ? m_zoomColumnBlock : block);
      const int row = top ? (m_zoomRowBlock >= 0 ? m_zoomRowBlock : block) : block;
      zoomToBlocks(column, row);
      return;
    }
    const QPoint cell = cellAt(pos);
    if (cell.x() >= 0) emit cellClicked(cell.x(), cell.y());
  }
}

void HeatmapWidget::leaveEvent(QEvent*) {
  if (m_hover.x() >= 0) {
    m_hover = {-1, -1};
    update();
    emit cellHovered(-1, -1);
  }
}

bool HeatmapWidget::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    if (const auto [block, top] = labelAt(help->pos()); block >= 0) {
      QToolTip::showText(
          help->globalPos(),
          m_blocks[static_cast<std::size_t>(block)].toolTip +
              QStringLiteral("<br><i>%1</i>")
                  .arg(tr("Click: zoom to this branch; a label on the other axis then pairs it with that branch's %1 "
                          "(Fit first if it is out of view)")
                           .arg(top ? tr("rows") : tr("columns"))),
          this);
      return true;
    }
    const QPoint cell = cellAt(help->pos());
    if (cell.x() >= 0 && m_toolTip) {
      const QRectF r = cellRect(m_position[cell.x()], m_position[cell.y()]);
      QToolTip::showText(help->globalPos(), m_toolTip(cell.x(), cell.y()), this, r.toAlignedRect());
    } else {
      QToolTip::hideText();
      event->ignore();
    }
    return true;
  }
  return QWidget::event(event);
}

}  // namespace symskel::gui
