#include "progress_indicator.h"

#include <QFontMetrics>
#include <QPainter>
#include <QStyle>
#include <QStyleOptionProgressBar>

#include <algorithm>

namespace symskel::gui {

QString ProgressIndicator::stageTitle(const QString& code) {
  if (code == QLatin1String("sampling")) return tr("Farthest point sampling (§3.1)");
  if (code == QLatin1String("electors")) return tr("Electors: filters and intrinsic deviation (§3.3)");
  if (code == QLatin1String("scm")) return tr("Symmetry correspondence matrix (§3.5)");
  if (code == QLatin1String("point map")) return tr("Point-level symmetric map");
  if (code == QLatin1String("spectral")) return tr("Spectral analysis and clustering (§3.6)");
  if (code == QLatin1String("done")) return tr("Finishing");
  if (code == QLatin1String("contraction")) return tr("Skeleton extraction: contraction (Cao et al. 2010)");
  if (code == QLatin1String("thinning")) return tr("Skeleton extraction: thinning (Cao et al. 2010)");
  if (code == QLatin1String("skeleton choice")) return tr("Skeleton extraction: detecting with each candidate");
  return code;
}

ProgressIndicator::ProgressIndicator(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ProgressIndicator::setRange(int minimum, int maximum) {
  if (minimum == m_minimum && maximum == m_maximum) return;
  m_minimum = minimum;
  m_maximum = std::max(minimum, maximum);
  m_value = std::clamp(m_value, m_minimum, m_maximum);
  update();
}

void ProgressIndicator::setValue(int value) {
  value = std::clamp(value, m_minimum, m_maximum);
  if (value == m_value) return;
  m_value = value;
  update();
}

void ProgressIndicator::setFormat(const QString& format) {
  if (format == m_format) return;
  m_format = format;
  update();
}

void ProgressIndicator::setTextVisible(bool visible) {
  m_textVisible = visible;
  update();
}

QString ProgressIndicator::text() const {
  if (m_maximum == m_minimum) return {};
  const int percent = static_cast<int>(100.0 * (m_value - m_minimum) / (m_maximum - m_minimum));
  QString result = m_format;
  result.replace(QLatin1String("%p"), QString::number(percent));
  result.replace(QLatin1String("%v"), QString::number(m_value));
  result.replace(QLatin1String("%m"), QString::number(m_maximum));
  return result;
}

QSize ProgressIndicator::sizeHint() const {
  const QFontMetrics metrics = fontMetrics();
  QStyleOptionProgressBar option;
  option.initFrom(this);
  const QSize content(metrics.horizontalAdvance(QLatin1Char('0')) * 12, metrics.height() + 4);
  return style()->sizeFromContents(QStyle::CT_ProgressBar, &option, content, this);
}

QSize ProgressIndicator::minimumSizeHint() const { return {sizeHint().height(), sizeHint().height()}; }

void ProgressIndicator::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  QStyleOptionProgressBar option;
  option.initFrom(this);
  option.minimum = m_minimum;
  option.maximum = m_maximum == m_minimum ? m_minimum + 1 : m_maximum;
  // Busy: a full bar, still; an animation would repaint the whole window many times a second.
  option.progress = m_maximum == m_minimum ? option.maximum : m_value;
  option.text = text();
  option.textVisible = m_textVisible && !option.text.isEmpty();
  option.textAlignment = Qt::AlignCenter;
  option.state |= QStyle::State_Horizontal;
  style()->drawControl(QStyle::CE_ProgressBar, &option, &painter, this);
}

}  // namespace symskel::gui
