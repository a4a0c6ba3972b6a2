// Image and drawing exports written the way every SymSkel output is: to a temporary file renamed over the target
// only when complete (io::writeFileAtomically), so a failed export (full disk, no permission) leaves no partial
// file and the previous file intact. Both throw symskel::OutputError with the path and the reason.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>

#include <functional>

class QPainter;

namespace symskel::gui {

/// Writes `image` to `path` in the format its suffix names (PNG when it names none Qt knows).
void writeImageFile(const QString& path, const QImage& image);

/// Writes an SVG drawing of `size` that `paint` draws (QSvgGenerator).
void writeSvgFile(const QString& path, const QSize& size, const QString& title,
                  const std::function<void(QPainter&)>& paint);

}  // namespace symskel::gui
