// One core parameter as an editor bound to the Document: slider + spin box for numbers, a check box for
// switches, a combo box for choices. Range, unit, paper value and description come from core::findParameter,
// so the studio never holds a second copy of the parameter table.
#pragma once

#include "symskel/core/params.h"

#include <QString>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSlider;
class QSpinBox;

namespace symskel::gui {

class Document;

class ParameterEditor : public QWidget {
  Q_OBJECT

 public:
  /// Throws symskel::ParameterError for an unknown `paramName`. The editor's objectName is `paramName`.
  ParameterEditor(Document* doc, const QString& paramName, QWidget* parent = nullptr);

  [[nodiscard]] const core::ParamInfo& info() const { return m_info; }
  /// The rich-text tooltip of `info`: name, section, description, unit, paper and default values, range.
  [[nodiscard]] static QString describe(const core::ParamInfo& info);
  /// A choice's name as shown (translated; the file and CLI name where no translation is loaded).
  [[nodiscard]] static QString choiceLabel(const QString& choice);
  /// The slider is shown by default for numbers, except for seeds (a slider over 10^9 identifiers means nothing).
  void setSliderVisible(bool visible);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void refresh();
  void commit(const core::ParamValue& value);
  [[nodiscard]] double sliderToValue(int position) const;
  [[nodiscard]] int valueToSlider(double value) const;

  Document* m_doc;
  core::ParamInfo m_info;
  bool m_logSlider = false;  ///< the slider is logarithmic over [m_sliderMin, m_sliderMax]
  double m_sliderMin = 0;
  double m_sliderMax = 1;
  QSlider* m_slider = nullptr;
  QDoubleSpinBox* m_doubleBox = nullptr;
  QSpinBox* m_intBox = nullptr;
  QCheckBox* m_check = nullptr;
  QComboBox* m_combo = nullptr;
};

}  // namespace symskel::gui
