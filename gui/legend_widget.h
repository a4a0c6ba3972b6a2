// The 3D view's legend: a translucent panel over the view's corner with the colour map in use (categories with
// their ids, or a colour bar with min/max), the skeleton's glyphs and notes such as "showing 5,000 of 12,345".
#pragma once

#include "colour_maps.h"

#include <QColor>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

namespace symskel::gui {

struct LegendEntry {
  enum class Shape { Square, Disc, Line };
  QColor colour;
  QString text;
  Shape shape = Shape::Square;
};

struct LegendContent {
  QString title;                     ///< the colour map's name (empty: no colour section)
  std::vector<LegendEntry> entries;  ///< categorical colours
  int moreEntries = 0;               ///< categories left out of the list
  bool colourBar = false;            ///< a continuous map from barMin to barMax instead of entries
  SequentialMap barMap = SequentialMap::Viridis;
  QString barMin;
  QString barMax;
  std::vector<LegendEntry> symbols;  ///< the other layers' glyphs (skeleton, pairs, map lines)
  QStringList notes;                 ///< small grey lines at the bottom
  QStringList warnings;              ///< amber lines under the notes (inputs that do not fit together)
};

class LegendWidget : public QWidget {
  Q_OBJECT

 public:
  explicit LegendWidget(QWidget* parent = nullptr);

  void setContent(LegendContent content);
  [[nodiscard]] const LegendContent& content() const { return m_content; }
  /// Smaller type and padding, for a small 3D view that the legend would otherwise cover.
  void setCompact(bool compact);
  [[nodiscard]] bool isCompact() const { return m_compact; }
  [[nodiscard]] QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  /// Lays out (and, with a painter, draws) the content; returns the size it needs.
  QSize layout(QPainter* painter) const;

  LegendContent m_content;
  bool m_compact = false;
};

}  // namespace symskel::gui
