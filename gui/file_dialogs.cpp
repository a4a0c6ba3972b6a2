#include "file_dialogs.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>

namespace symskel::gui {
namespace {

QString startFolder(const char* key, const QString& fallback) {
  const QString remembered = QSettings().value(QLatin1String(key)).toString();
  if (!remembered.isEmpty() && QFileInfo(remembered).isDir()) return remembered;
  if (!fallback.isEmpty() && QFileInfo(fallback).isDir()) return fallback;
  return QDir::homePath();
}

void remember(const char* key, const QString& file) {
  QSettings().setValue(QLatin1String(key), QFileInfo(file).absolutePath());
}

}  // namespace

QString chooseOpenFile(QWidget* parent, const QString& title, const QString& filters, const QString& fallbackFolder) {
  const QString path =
      QFileDialog::getOpenFileName(parent, title, startFolder("folders/open", fallbackFolder), filters);
  if (!path.isEmpty()) remember("folders/open", path);
  return path;
}

QString chooseSaveFile(QWidget* parent, const QString& title, const QString& filters, const QString& suffix,
                       const QString& suggestedName, const QString& fallbackFolder, QString* selectedFilter) {
  QFileDialog dialog(parent, title, startFolder("folders/export", fallbackFolder), filters);
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setDefaultSuffix(suffix);
  if (!suggestedName.isEmpty()) dialog.selectFile(suggestedName);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  const QString path = dialog.selectedFiles().front();
  remember("folders/export", path);
  if (selectedFilter != nullptr) *selectedFilter = dialog.selectedNameFilter();
  return path;
}

QString suggestedFileName(const QString& cloudPath, const QString& what, const QString& suffix) {
  const QString base = QFileInfo(cloudPath).completeBaseName();
  return (base.isEmpty() ? what : base + QLatin1Char('_') + what) + QLatin1Char('.') + suffix;
}

}  // namespace symskel::gui
