// The Log panel (issue 3, panel 5): progress of the detection stage by stage with Cancel, the Document's
// log with time stamps, and the time each pipeline stage took together with how many stages the last run
// recomputed (the rest came from the stage cache, docs/design.md §4).
#pragma once

#include "document.h"

#include <QWidget>

class QLabel;
class QPlainTextEdit;
class QPushButton;
class QSplitter;
class QTableWidget;

namespace symskel::gui {

class ProgressIndicator;

class LogPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LogPanel(Document* doc, QWidget* parent = nullptr);

  /// The log as plain text, one time-stamped line per message.
  [[nodiscard]] QString logText() const;

 protected:
  /// Docked under the 3D view the panel is wide and short: timings and log then sit side by side.
  void resizeEvent(QResizeEvent* event) override;

 private:
  void append(LogLevel level, const QString& message);
  void onProgress(double fraction, const QString& stage);
  void onRunFinished(bool ok, const QString& message);
  void refreshBusy();
  void refreshTimings();

  Document* m_doc;
  ProgressIndicator* m_progress = nullptr;
  QLabel* m_stage = nullptr;
  QPushButton* m_cancel = nullptr;
  QPlainTextEdit* m_log = nullptr;
  QSplitter* m_splitter = nullptr;
  QTableWidget* m_timings = nullptr;
  QLabel* m_cache = nullptr;
  bool m_splitterArranged = false;  ///< the splitter's shares were set for its orientation
};

}  // namespace symskel::gui
