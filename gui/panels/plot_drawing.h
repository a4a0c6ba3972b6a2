// Drawing shared by the studio's plots (plot_widgets.h: the SFE scatter, the spectrum, the rate curve): colours,
// fonts, axes with ticks, legends, series. Internal to gui/panels.
#pragma once

#include <QColor>
#include <QFont>
#include <QPainter>
#include <QPointF>
#include <QPolygonF>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <utility>
#include <vector>

namespace symskel::gui::plot {

inline const QColor kText(0x22, 0x22, 0x22);
inline const QColor kFrame(0x70, 0x70, 0x70);
inline const QColor kGrid(0xe8, 0xe8, 0xe8);
inline const QColor kSeries(0x4c, 0x78, 0xa8);     // primary series (bars, stems)
inline const QColor kSecondary(0x9a, 0x9a, 0x9a);  // secondary series
inline const QColor kAccent(0xd6, 0x27, 0x28);     // the chosen count
inline const QColor kSqrtArea(0xdd, 0x84, 0x52);   // the curve normalised by √area (the diagonal's is kSeries)

inline constexpr double kPad = 8;
inline constexpr double kTickLength = 4;

/// Fonts in pixels, not points: an SVG generator (72 dpi) and the screen (96 dpi) then draw the same sizes.
[[nodiscard]] QFont plotFont(const QWidget& widget, double scale = 1.0);

[[nodiscard]] QString superscript(int value);

/// Tick positions and labels of one axis; very small or large values share a "×10ⁿ" factor.
struct Ticks {
  std::vector<double> values;
  QStringList labels;
  QString factor;  ///< appended to the axis title, empty for none
};

[[nodiscard]] Ticks makeTicks(double lo, double hi, int target, bool integer);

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
[[nodiscard]] Axes makeAxes(const QRectF& area, const QFont& tick, const QFont& title, double x0, double x1, double y0,
                            double y1, bool xInteger, bool yInteger);

/// Grid, frame, ticks, tick labels and axis titles.
void drawAxes(QPainter& painter, const Axes& axes, const QFont& tick, const QFont& title, const QString& xTitle,
              const QString& yTitle);

/// A legend entry: a swatch (filled square, or a marker drawn by the caller) and its text.
struct LegendEntry {
  QColor colour;
  QString text;
};

/// Lays `entries` out in rows across `width`; returns the height used. Draws when `painter` is not null.
double drawLegendRows(QPainter* painter, const QFont& font, const QPointF& origin, double width,
                      const std::vector<LegendEntry>& entries);

/// [lo, hi] of `values` with a margin; a single value gets a span around it.
[[nodiscard]] std::pair<double, double> paddedRange(const std::vector<double>& values, double padBelow,
                                                    double padAbove);

/// A series as a thin line through markers (filled, or hollow when `hollow`).
void drawSeries(QPainter& painter, const QPolygonF& points, const QColor& colour, bool hollow, double radius);

void drawCentredMessage(QPainter& painter, const QRectF& area, const QFont& font, const QString& text);

}  // namespace symskel::gui::plot
