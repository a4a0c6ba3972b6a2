#include "image_files.h"

#include "symskel/core/error.h"
#include "symskel/io/output.h"

#include <QBuffer>
#include <QFileInfo>
#include <QImageWriter>
#include <QPainter>
#include <QSvgGenerator>

#include <ostream>

namespace symskel::gui {
namespace {

void writeBytes(const QString& path, const QByteArray& bytes) {
  io::writeFileAtomically(std::filesystem::path(path.toStdString()),
                          [&](std::ostream& out) { out.write(bytes.constData(), bytes.size()); });
}

}  // namespace

void writeImageFile(const QString& path, const QImage& image) {
  QByteArray format = QFileInfo(path).suffix().toLower().toLatin1();
  if (!QImageWriter::supportedImageFormats().contains(format)) format = "png";
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (image.isNull() || !image.save(&buffer, format.constData())) {
    throw OutputError(path.toStdString() + ": cannot encode the image as " + format.toStdString());
  }
  writeBytes(path, bytes);
}

void writeSvgFile(const QString& path, const QSize& size, const QString& title,
                  const std::function<void(QPainter&)>& paint) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(size);
  svg.setViewBox(QRect(QPoint(0, 0), size));
  svg.setTitle(title);
  svg.setDescription(QStringLiteral("SymSkel Studio"));
  {
    QPainter painter(&svg);
    paint(painter);
  }
  writeBytes(path, bytes);
}

}  // namespace symskel::gui
