#include "legend_widget.h"

#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace symskel::gui {
namespace {

constexpr int kNormalPadding = 10;
constexpr int kNormalSwatch = 12;
constexpr int kNormalBarWidth = 180;
constexpr int kBarHeight = 12;

}  // namespace

LegendWidget::LegendWidget(QWidget* parent) : QWidget(parent) {
  // Clicks and drags go to the 3D view underneath.
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
}

void LegendWidget::setContent(LegendContent content) {
  m_content = std::move(content);
  resize(sizeHint());
  update();
}

void LegendWidget::setCompact(bool compact) {
  if (compact == m_compact) return;
  m_compact = compact;
  resize(sizeHint());
  update();
}

QSize LegendWidget::sizeHint() const { return layout(nullptr); }

void LegendWidget::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  QPainterPath panel;
  panel.addRoundedRect(QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5), 6, 6);
  painter.fillPath(panel, QColor(16, 18, 24, 165));
  painter.setPen(QColor(255, 255, 255, 40));
  painter.drawPath(panel);
  layout(&painter);
}

QSize LegendWidget::layout(QPainter* painter) const {
  QFont body = font();
  if (m_compact) body.setPointSizeF(body.pointSizeF() * 0.85);
  const int padding = m_compact ? 6 : kNormalPadding;
  const int swatchSize = m_compact ? 9 : kNormalSwatch;
  const int swatchGap = m_compact ? 5 : 8;  // between a swatch and its text
  const int barWidth = m_compact ? 130 : kNormalBarWidth;
  QFont bold = body;
  bold.setBold(true);
  QFont small = body;
  small.setPointSizeF(std::max(6.0, body.pointSizeF() * 0.9));
  const QFontMetrics bodyMetrics(body);
  const QFontMetrics boldMetrics(bold);
  const QFontMetrics smallMetrics(small);
  const QColor text(235, 238, 242);
  const QColor dim(170, 176, 186);

  int y = padding;
  int width = 0;
  const int lineHeight = std::max(bodyMetrics.height(), swatchSize + (m_compact ? 2 : 4));

  auto drawText = [&](const QFont& font, const QFontMetrics& metrics, const QColor& colour, int x,
                      const QString& string) {
    width = std::max(width, x + metrics.horizontalAdvance(string));
    if (painter == nullptr) return;
    painter->setFont(font);
    painter->setPen(colour);
    painter->drawText(QPoint(x, y + metrics.ascent() + (lineHeight - metrics.height()) / 2), string);
  };
  auto drawEntry = [&](const LegendEntry& entry) {
    if (painter != nullptr) {
      const QRectF swatch(padding, y + (lineHeight - swatchSize) / 2.0, swatchSize, swatchSize);
      painter->setPen(QPen(QColor(0, 0, 0, 160), 1));
      painter->setBrush(entry.colour);
      switch (entry.shape) {
        case LegendEntry::Shape::Square:
          painter->drawRect(swatch);
          break;
        case LegendEntry::Shape::Disc:
          painter->drawEllipse(swatch);
          break;
        case LegendEntry::Shape::Line:
          painter->setPen(QPen(entry.colour, 2.5));
          painter->drawLine(swatch.left(), swatch.center().y(), swatch.right(), swatch.center().y());
          break;
      }
    }
    drawText(body, bodyMetrics, text, padding + swatchSize + swatchGap, entry.text);
    y += lineHeight;
  };

  if (!m_content.title.isEmpty()) {
    drawText(bold, boldMetrics, text, padding, m_content.title);
    y += lineHeight + 2;
    for (const auto& entry : m_content.entries) drawEntry(entry);
    if (m_content.moreEntries > 0) {
      drawText(small, smallMetrics, dim, padding + swatchSize + swatchGap,
               tr("… and %n more", "", m_content.moreEntries));
      y += lineHeight;
    }
    if (m_content.colourBar) {
      if (painter != nullptr) {
        const QRect bar(padding, y, barWidth, kBarHeight);
        painter->drawImage(bar, colourBar(barWidth, kBarHeight, m_content.barMap));
        painter->setPen(QColor(0, 0, 0, 160));
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(bar);
      }
      width = std::max(width, padding + barWidth);
      y += kBarHeight + 2;
      drawText(small, smallMetrics, text, padding, m_content.barMin);
      const int maxWidth = smallMetrics.horizontalAdvance(m_content.barMax);
      drawText(small, smallMetrics, text, padding + barWidth - maxWidth, m_content.barMax);
      y += lineHeight;
    }
  }
  if (!m_content.symbols.empty()) {
    if (!m_content.title.isEmpty()) y += 6;
    for (const auto& symbol : m_content.symbols) drawEntry(symbol);
  }
  if (!m_content.notes.isEmpty() || !m_content.warnings.isEmpty()) {
    y += 4;
    for (const auto& note : m_content.notes) {
      drawText(small, smallMetrics, dim, padding, note);
      y += smallMetrics.height() + 2;
    }
    for (const auto& warning : m_content.warnings) {
      drawText(body, bodyMetrics, QColor(255, 183, 77), padding, warning);
      y += bodyMetrics.height() + 2;
    }
  }
  return {width + padding, y + padding - 2};
}

}  // namespace symskel::gui
