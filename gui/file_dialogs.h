// The studio's file dialogs: each starts in the folder last used for its purpose (opening inputs, or saving
// exports), remembered across runs, else in the loaded cloud's folder; a save dialog suggests a name made of the
// cloud's name and what is saved ("cat0_votes.png").
#pragma once

#include <QString>

class QWidget;

namespace symskel::gui {

/// A file to open (empty if cancelled). `fallbackFolder`: where to start when no folder is remembered yet.
[[nodiscard]] QString chooseOpenFile(QWidget* parent, const QString& title, const QString& filters,
                                     const QString& fallbackFolder);
/// A file to save (empty if cancelled), `suffix` appended when the name has none; `selectedFilter` (may be null)
/// receives the filter chosen.
[[nodiscard]] QString chooseSaveFile(QWidget* parent, const QString& title, const QString& filters,
                                     const QString& suffix, const QString& suggestedName, const QString& fallbackFolder,
                                     QString* selectedFilter = nullptr);
/// "NAME_what.suffix" for the cloud file `cloudPath` ("what.suffix" without a cloud).
[[nodiscard]] QString suggestedFileName(const QString& cloudPath, const QString& what, const QString& suffix);

}  // namespace symskel::gui
