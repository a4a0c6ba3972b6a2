// A file name from the studio's dialogs and command line as the readers and writers take it.
#pragma once

#include <QString>

#include <filesystem>

namespace symskel::gui {

/// `path` (UTF-16, as Qt gives it) as a std::filesystem::path (UTF-8, as the file system takes it).
[[nodiscard]] inline std::filesystem::path toPath(const QString& path) {
  return std::filesystem::path(path.toStdString());
}

}  // namespace symskel::gui
