// A progress bar that repaints lazily. QProgressBar::setValue repaints synchronously, and in a window holding a
// QOpenGLWidget every repaint composes the whole window (40–80 ms on software OpenGL): a run's progress then
// took the GUI thread from the results it was waiting for. This one calls update(), so repaints coalesce into
// the next frame, and draws itself with the style's own progress bar.
#pragma once

#include <QString>
#include <QWidget>

namespace symskel::gui {

class ProgressIndicator : public QWidget {
  Q_OBJECT

 public:
  explicit ProgressIndicator(QWidget* parent = nullptr);

  /// The words for a stage code of the core's progress reports ("scm" → "Symmetry correspondence matrix (§3.5)");
  /// unknown codes come back as they are.
  [[nodiscard]] static QString stageTitle(const QString& code);

  /// minimum == maximum: busy without a fraction (drawn still, not animated).
  void setRange(int minimum, int maximum);
  void setValue(int value);
  /// As QProgressBar's: %p is the percentage, %v the value, %m the maximum.
  void setFormat(const QString& format);
  void setTextVisible(bool visible);
  [[nodiscard]] int value() const { return m_value; }
  [[nodiscard]] int minimum() const { return m_minimum; }
  [[nodiscard]] int maximum() const { return m_maximum; }
  [[nodiscard]] QString text() const;

  [[nodiscard]] QSize sizeHint() const override;
  [[nodiscard]] QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  int m_minimum = 0;
  int m_maximum = 100;
  int m_value = 0;
  QString m_format = QStringLiteral("%p%");
  bool m_textVisible = true;
};

}  // namespace symskel::gui
