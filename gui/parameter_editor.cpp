#include "parameter_editor.h"

#include "document.h"

#include "symskel/core/error.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QKeySequence>
#include <QPainter>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSlider>

#include <algorithm>
#include <cmath>
#include <map>

namespace symskel::gui {
namespace {

constexpr int kSliderSteps = 1000;

double numberOf(const core::ParamValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return *d;
  if (const auto* i = std::get_if<long long>(&value)) return static_cast<double>(*i);
  if (const auto* b = std::get_if<bool>(&value)) return *b ? 1.0 : 0.0;
  return 0.0;
}

QString formatNumber(double v) { return QString::number(v, 'g', 6); }

/// Shows 0.0001 rather than 0.00010000: trailing zeros beyond two decimals are dropped.
class CompactDoubleSpinBox : public QDoubleSpinBox {
 public:
  using QDoubleSpinBox::QDoubleSpinBox;

 protected:
  QString textFromValue(double value) const override {
    QString text = locale().toString(value, 'f', decimals());
    text.remove(locale().groupSeparator());
    const int point = text.indexOf(locale().decimalPoint());
    if (point < 0) return text;
    int end = text.size();
    while (end > point + 3 && text[end - 1] == QLatin1Char('0')) --end;
    return text.left(end);
  }
};

/// A slider with marks under its groove: the paper's value (amber) and SymSkel's default (white), where they
/// differ from the track's ends and from each other.
class MarkedSlider : public QSlider {
 public:
  using QSlider::QSlider;
  struct Mark {
    int position = 0;
    QColor colour;
  };
  void setMarks(std::vector<Mark> marks) {
    m_marks = std::move(marks);
    update();
  }
  [[nodiscard]] const std::vector<Mark>& marks() const { return m_marks; }

 protected:
  void paintEvent(QPaintEvent* event) override {
    QSlider::paintEvent(event);
    if (m_marks.empty()) return;
    QStyleOptionSlider option;
    initStyleOption(&option);
    const QRect groove = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
    const QRect handle = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
    const int span = groove.width() - handle.width();
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    for (const Mark& mark : m_marks) {
      const int x = groove.left() + handle.width() / 2 +
                    QStyle::sliderPositionFromValue(minimum(), maximum(), mark.position, span, option.upsideDown);
      const double y = height() - 1.0;
      QPolygonF triangle;
      triangle << QPointF(x, y - 5) << QPointF(x - 3.5, y) << QPointF(x + 3.5, y);
      painter.setPen(QPen(QColor(0, 0, 0, 140), 0.8));
      painter.setBrush(mark.colour);
      painter.drawPolygon(triangle);
    }
  }

 private:
  std::vector<Mark> m_marks;
};

}  // namespace

QString ParameterEditor::describe(const core::ParamInfo& info) {
  const core::ParamValue defaultValue = info.get(core::Params{});
  QString text = QStringLiteral("<b>%1</b> <i>(%2)</i><br>%3")
                     .arg(QString::fromStdString(info.name), QString::fromStdString(info.section).toHtmlEscaped(),
                          QString::fromStdString(info.description).toHtmlEscaped());
  if (!info.unit.empty()) {
    text += QStringLiteral("<br>") + tr("Unit: %1").arg(QString::fromStdString(info.unit).toHtmlEscaped());
  }
  text += QStringLiteral("<br>") + tr("Paper: %1 · SymSkel default: %2")
                                       .arg(QString::fromStdString(info.paperValue).toHtmlEscaped(),
                                            QString::fromStdString(core::formatParameterValue(defaultValue)));
  if (info.type == core::ParamType::Int || info.type == core::ParamType::Double) {
    text += QStringLiteral("<br>") + tr("Range: [%1, %2]").arg(formatNumber(info.min), formatNumber(info.max));
    text += QStringLiteral("<br>") + tr("On the slider: <span style='color:#ffb74d'>▲</span> the paper's value, ▲ "
                                        "SymSkel's default");
  } else if (info.type == core::ParamType::Choice) {
    QStringList choices;
    for (const auto& c : info.choices) choices << QString::fromStdString(c);
    text += QStringLiteral("<br>") + tr("Choices: %1").arg(choices.join(QStringLiteral(", ")).toHtmlEscaped());
  }
  return text;
}

ParameterEditor::ParameterEditor(Document* doc, const QString& paramName, QWidget* parent)
    : QWidget(parent), m_doc(doc), m_info(core::findParameter(paramName.toStdString())) {
  setObjectName(paramName);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(6);

  const double defaultNumber = numberOf(m_info.get(core::Params{}));
  if (m_info.type == core::ParamType::Double || m_info.type == core::ParamType::Int) {
    // A linear slider over [0, 10] is useless for a default of 0.05: where the range spans more than ~20× the
    // default, the slider is logarithmic from a hundredth of the default (the spin box still reaches the bounds).
    m_sliderMin = m_info.min;
    m_sliderMax = m_info.max;
    if (defaultNumber > 0 && (m_info.max - m_info.min) > 20 * defaultNumber) {
      m_logSlider = true;
      m_sliderMin = m_info.min > 0 ? m_info.min : defaultNumber / 100;
    }
    auto* slider = new MarkedSlider(Qt::Horizontal, this);
    slider->setObjectName(paramName + QStringLiteral(".slider"));
    m_slider = slider;
    m_slider->setRange(0, kSliderSteps);
    m_slider->setMinimumWidth(80);
    // The paper's value and the default marked on the track (the tooltip names them).
    std::vector<MarkedSlider::Mark> marks;
    const double paperNumber = numberOf(m_info.get(core::paperParams()));
    const int defaultPosition = valueToSlider(defaultNumber);
    const int paperPosition = valueToSlider(paperNumber);
    if (paperNumber >= m_sliderMin && paperNumber <= m_sliderMax && paperPosition != defaultPosition)
      marks.push_back({paperPosition, QColor(255, 183, 77)});
    marks.push_back({defaultPosition, QColor(235, 238, 242)});
    slider->setMarks(std::move(marks));
    layout->addWidget(m_slider, 1);
    if (m_info.type == core::ParamType::Double) {
      m_doubleBox = new CompactDoubleSpinBox(this);
      m_doubleBox->setRange(m_info.min, m_info.max);
      // Enough decimals to show a hundredth of the default (or of the slider's step on a linear range).
      const double finest = m_logSlider ? m_sliderMin : std::max((m_info.max - m_info.min) / kSliderSteps, 1e-9);
      int decimals = static_cast<int>(std::ceil(-std::log10(finest))) + 1;
      if (defaultNumber > 0) decimals = std::max(decimals, static_cast<int>(std::ceil(-std::log10(defaultNumber))) + 2);
      m_doubleBox->setDecimals(std::clamp(decimals, 2, 8));
      m_doubleBox->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
      m_doubleBox->setKeyboardTracking(false);
      m_doubleBox->setFixedWidth(std::max(86, m_doubleBox->sizeHint().width()));  // steady while values change
      m_doubleBox->setAlignment(Qt::AlignRight);
      layout->addWidget(m_doubleBox);
      connect(m_doubleBox, &QDoubleSpinBox::valueChanged, this, [this](double v) { commit(core::ParamValue{v}); });
    } else {
      m_intBox = new QSpinBox(this);
      m_intBox->setRange(static_cast<int>(m_info.min), static_cast<int>(std::min(m_info.max, 2147483647.0)));
      m_intBox->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
      m_intBox->setKeyboardTracking(false);
      m_intBox->setFixedWidth(std::max(86, m_intBox->sizeHint().width()));
      m_intBox->setAlignment(Qt::AlignRight);
      layout->addWidget(m_intBox);
      connect(m_intBox, &QSpinBox::valueChanged, this,
              [this](int v) { commit(core::ParamValue{static_cast<long long>(v)}); });
      if (defaultNumber == 0 && m_info.max - m_info.min > 1e6) m_slider->setVisible(false);
    }
    connect(m_slider, &QSlider::valueChanged, this, [this](int position) {
      const double v = sliderToValue(position);
      if (m_info.type == core::ParamType::Int) {
        commit(core::ParamValue{static_cast<long long>(std::llround(v))});
      } else {
        const double scale = std::pow(10.0, m_doubleBox->decimals());
        commit(core::ParamValue{std::clamp(std::round(v * scale) / scale, m_info.min, m_info.max)});
      }
    });
  } else if (m_info.type == core::ParamType::Bool) {
    m_check = new QCheckBox(this);
    layout->addWidget(m_check);
    layout->addStretch(1);
    connect(m_check, &QCheckBox::toggled, this, [this](bool on) { commit(core::ParamValue{on}); });
  } else {
    m_combo = new QComboBox(this);
    for (const auto& choice : m_info.choices) m_combo->addItem(choiceLabel(QString::fromStdString(choice)));
    layout->addWidget(m_combo, 1);
    connect(m_combo, &QComboBox::currentIndexChanged, this, [this](int index) {
      if (index >= 0) commit(core::ParamValue{m_info.choices[static_cast<std::size_t>(index)]});
    });
  }

  const QString tip = describe(m_info);
  setToolTip(tip);
  for (QWidget* child : findChildren<QWidget*>()) {
    child->setToolTip(tip);
    // Scrolling a panel must not change the parameters the wheel passes over: only a focused editor takes it.
    child->setFocusPolicy(Qt::StrongFocus);
    child->installEventFilter(this);
  }

  connect(m_doc, &Document::paramsChanged, this, &ParameterEditor::refresh);
  refresh();
}

QString ParameterEditor::choiceLabel(const QString& choice) {
  // The names are those of the parameter files and `symskel detect --set`; a translation shows them beside its
  // own words ("幸存节点对 (survivors)").
  static const std::map<QString, const char*> kLabels{{"confidence", QT_TR_NOOP("confidence")},
                                                      {"agreement", QT_TR_NOOP("agreement")},
                                                      {"survivors", QT_TR_NOOP("survivors")},
                                                      {"all", QT_TR_NOOP("all")},
                                                      {"absolute", QT_TR_NOOP("absolute")},
                                                      {"signed", QT_TR_NOOP("signed")},
                                                      {"mapped", QT_TR_NOOP("mapped")},
                                                      {"knn", QT_TR_NOOP("knn")},
                                                      {"symmetric", QT_TR_NOOP("symmetric")},
                                                      {"electors", QT_TR_NOOP("electors")},
                                                      {"normalised", QT_TR_NOOP("normalised")},
                                                      {"paper", QT_TR_NOOP("paper")},
                                                      {"reflective", QT_TR_NOOP("reflective")},
                                                      {"scm", QT_TR_NOOP("scm")},
                                                      {"self-tuning", QT_TR_NOOP("self-tuning")},
                                                      {"eigengap", QT_TR_NOOP("eigengap")},
                                                      {"manual", QT_TR_NOOP("manual")}};
  const auto it = kLabels.find(choice);
  return it == kLabels.end() ? choice : tr(it->second);
}

bool ParameterEditor::eventFilter(QObject* watched, QEvent* event) {
  // Ctrl+Z / Ctrl+Shift+Z undo the Document's edits everywhere: a spin box must not take them for its text.
  if (event->type() == QEvent::ShortcutOverride) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo) ||
        (key->key() == Qt::Key_Z && key->modifiers() == (Qt::ControlModifier | Qt::ShiftModifier))) {
      event->ignore();
      return true;
    }
  }
  if (event->type() == QEvent::Wheel) {
    if (auto* widget = qobject_cast<QWidget*>(watched); widget != nullptr && !widget->hasFocus()) {
      event->ignore();  // handled here but not accepted: QApplication passes it on to the scroll area
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

void ParameterEditor::setSliderVisible(bool visible) {
  if (m_slider != nullptr) m_slider->setVisible(visible);
}

double ParameterEditor::sliderToValue(int position) const {
  const double t = static_cast<double>(position) / kSliderSteps;
  if (m_logSlider) return m_sliderMin * std::pow(m_sliderMax / m_sliderMin, t);
  return m_sliderMin + t * (m_sliderMax - m_sliderMin);
}

int ParameterEditor::valueToSlider(double value) const {
  double t = 0;
  if (m_logSlider) {
    t = value <= m_sliderMin ? 0.0 : std::log(value / m_sliderMin) / std::log(m_sliderMax / m_sliderMin);
  } else if (m_sliderMax > m_sliderMin) {
    t = (value - m_sliderMin) / (m_sliderMax - m_sliderMin);
  }
  return static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * kSliderSteps));
}

void ParameterEditor::commit(const core::ParamValue& value) {
  if (m_info.get(m_doc->params()) == value) return;
  try {
    m_doc->setParameter(QString::fromStdString(m_info.name), value);
  } catch (const Error& e) {
    m_doc->log(LogLevel::Warning, QString::fromStdString(e.what()));
    refresh();
  }
}

void ParameterEditor::refresh() {
  const core::ParamValue value = m_info.get(m_doc->params());
  if (m_slider != nullptr) {
    const double v = numberOf(value);
    // While dragging, the slider's own position produced `v`: moving it to the rounded position would jitter.
    if (std::abs(sliderToValue(m_slider->value()) - v) > 1e-9 * std::max(1.0, std::abs(v)) &&
        valueToSlider(v) != m_slider->value()) {
      const QSignalBlocker block(m_slider);
      m_slider->setValue(valueToSlider(v));
    }
    if (m_doubleBox != nullptr) {
      const QSignalBlocker block(m_doubleBox);
      m_doubleBox->setValue(v);
    }
    if (m_intBox != nullptr) {
      const QSignalBlocker block(m_intBox);
      m_intBox->setValue(static_cast<int>(v));
    }
  }
  if (m_check != nullptr) {
    const QSignalBlocker block(m_check);
    m_check->setChecked(std::get<bool>(value));
  }
  if (m_combo != nullptr) {
    const QSignalBlocker block(m_combo);
    const auto it = std::find(m_info.choices.begin(), m_info.choices.end(), std::get<std::string>(value));
    if (it != m_info.choices.end()) m_combo->setCurrentIndex(static_cast<int>(it - m_info.choices.begin()));
  }
}

}  // namespace symskel::gui
