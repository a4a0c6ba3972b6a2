// PlotWidget (plot_widgets.h): painting and PNG/SVG export shared by the plots; each plot has a file of its own
// (sfe_scatter.cpp, spectrum_plot.cpp, rate_curve_plot.cpp), their drawing helpers are in plot_drawing.h.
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

#include "panels/plot_drawing.h"

namespace symskel::gui {

using namespace plot;  // NOLINT(google-build-using-namespace)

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

}  // namespace symskel::gui
