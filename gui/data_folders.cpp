#include "data_folders.h"

#include <QCoreApplication>
#include <QDir>

namespace symskel::gui {

QString sharedDataFolder(const QString& name) {
  return QDir::cleanPath(QCoreApplication::applicationDirPath() + QStringLiteral("/../share/symskel/") + name);
}

}  // namespace symskel::gui
