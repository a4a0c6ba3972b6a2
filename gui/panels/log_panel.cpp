#include "panels/log_panel.h"

#include <QApplication>
#include <QClipboard>
#include <QDateTime>
#include <QFontDatabase>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QResizeEvent>
#include <QSplitter>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QTextCursor>
#include <QTextDocumentFragment>
#include <QToolTip>
#include <QVBoxLayout>
#include "panels/scrolling_panel.h"
#include "progress_indicator.h"

#include <algorithm>

namespace symskel::gui {
namespace {

constexpr int kProgressSteps = 1000;
constexpr int kShareRole = Qt::UserRole + 1;  ///< a stage's share of the total time, in [0, 1]

enum Column { StageColumn, TimeColumn, ShareColumn, ColumnCount };

/// Paints a stage's share of the run as a horizontal bar behind its percentage.
class ShareDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  void paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const override {
    QStyledItemDelegate::paint(painter, option, QModelIndex());
    const QVariant share = index.data(kShareRole);
    if (share.isValid()) {
      const QRectF bar = QRectF(option.rect).adjusted(3, 4, -3, -4);
      painter->save();
      painter->setRenderHint(QPainter::Antialiasing, false);
      painter->fillRect(
          QRectF(bar.topLeft(), QSizeF(bar.width() * std::clamp(share.toDouble(), 0.0, 1.0), bar.height())),
          QColor(0x4c, 0x78, 0xa8, 110));
      painter->restore();
    }
    painter->save();
    painter->setPen(option.palette.color(QPalette::Text));
    painter->drawText(option.rect.adjusted(6, 0, -6, 0), Qt::AlignRight | Qt::AlignVCenter,
                      index.data(Qt::DisplayRole).toString());
    painter->restore();
  }
};

/// A one-line label that elides its plain text instead of clipping it, and shows the whole text as its tooltip.
/// Word wrap would give the scrolled panel a height-for-width that keeps it from shrinking with the dock.
class ElidedLabel : public QLabel {
 public:
  using QLabel::QLabel;
  [[nodiscard]] QSize minimumSizeHint() const override { return {0, QLabel::minimumSizeHint().height()}; }

 protected:
  bool event(QEvent* event) override {
    if (event->type() == QEvent::ToolTip && toolTip().isEmpty()) {
      QToolTip::showText(static_cast<QHelpEvent*>(event)->globalPos(), text(), this);
      return true;
    }
    return QLabel::event(event);
  }
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    painter.setPen(palette().color(foregroundRole()));
    const QRect area = contentsRect();
    painter.drawText(area, Qt::AlignLeft | Qt::AlignVCenter,
                     fontMetrics().elidedText(text(), Qt::ElideRight, area.width()));
  }
};

QTableWidgetItem* cell(const QString& text, Qt::Alignment alignment) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(alignment);
  item->setFlags(Qt::ItemIsEnabled);
  return item;
}

}  // namespace

LogPanel::LogPanel(Document* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  QVBoxLayout* layout = scrollingContent(this);
  QWidget* content = layout->parentWidget();

  // Progress, timings and log are three panes: side by side when the dock is wide and short (its default place
  // under the 3D view), stacked when it is tall.
  m_splitter = new QSplitter(Qt::Vertical, content);
  m_splitter->setChildrenCollapsible(false);

  // Progress, and what the last run cost.
  auto* progressBox = new QGroupBox(tr("Progress"), m_splitter);
  auto* progressLayout = new QVBoxLayout(progressBox);
  progressLayout->setContentsMargins(6, 6, 6, 6);
  progressLayout->setSpacing(4);
  auto* barRow = new QHBoxLayout;
  m_progress = new ProgressIndicator(progressBox);
  m_progress->setObjectName(QStringLiteral("runProgress"));
  m_progress->setRange(0, kProgressSteps);
  m_progress->setValue(0);
  m_progress->setTextVisible(true);
  m_progress->setFormat(QStringLiteral("%p %"));
  m_cancel = new QPushButton(tr("Cancel"), progressBox);
  m_cancel->setObjectName(QStringLiteral("cancelRun"));
  m_cancel->setIcon(style()->standardIcon(QStyle::SP_DialogCancelButton));
  m_cancel->setToolTip(tr("Stop the detection in flight; the previous result stays"));
  barRow->addWidget(m_progress, 1);
  barRow->addWidget(m_cancel);
  progressLayout->addLayout(barRow);
  m_stage = new ElidedLabel(tr("Idle"), progressBox);
  m_stage->setObjectName(QStringLiteral("runStage"));
  progressLayout->addWidget(m_stage);
  m_cache = new ElidedLabel(progressBox);
  m_cache->setObjectName(QStringLiteral("recomputedStages"));
  m_cache->setForegroundRole(QPalette::PlaceholderText);
  progressLayout->addWidget(m_cache);
  progressLayout->addStretch(1);
  connect(m_cancel, &QPushButton::clicked, m_doc, &Document::cancel);

  // Timings per stage.
  auto* timingsBox = new QGroupBox(tr("Stage timings"), m_splitter);
  auto* timingsLayout = new QVBoxLayout(timingsBox);
  timingsLayout->setContentsMargins(6, 6, 6, 6);
  m_timings = new QTableWidget(0, ColumnCount, timingsBox);
  m_timings->setObjectName(QStringLiteral("stageTimings"));
  m_timings->setHorizontalHeaderLabels({tr("Stage"), tr("Time (ms)"), tr("Share")});
  m_timings->horizontalHeaderItem(TimeColumn)
      ->setToolTip(tr("Wall-clock time of the stage's last computation; a cached stage keeps the time it took then"));
  m_timings->verticalHeader()->setVisible(false);
  m_timings->verticalHeader()->setDefaultSectionSize(m_timings->fontMetrics().height() + 4);
  m_timings->horizontalHeader()->setSectionResizeMode(StageColumn, QHeaderView::Stretch);
  m_timings->horizontalHeader()->setSectionResizeMode(TimeColumn, QHeaderView::ResizeToContents);
  m_timings->horizontalHeader()->setSectionResizeMode(ShareColumn, QHeaderView::Fixed);
  m_timings->horizontalHeader()->resizeSection(ShareColumn, 110);
  m_timings->setItemDelegateForColumn(ShareColumn, new ShareDelegate(m_timings));
  m_timings->setSelectionMode(QAbstractItemView::NoSelection);
  m_timings->setFocusPolicy(Qt::NoFocus);
  m_timings->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_timings->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  m_timings->setRowCount(7);
  // All stages fit without scrolling when there is room; three rows at least, so that the panel fits the
  // default dock height under the 3D view without a scroll bar of its own.
  const int header = m_timings->horizontalHeader()->sizeHint().height() + 2 * m_timings->frameWidth();
  const int row = m_timings->verticalHeader()->defaultSectionSize();
  m_timings->setMinimumHeight(header + 3 * row);
  m_timings->setMaximumHeight(header + 7 * row + 2);
  m_timings->setMinimumWidth(280);
  timingsLayout->addWidget(m_timings);
  timingsLayout->addStretch(1);

  // Log.
  auto* logBox = new QGroupBox(tr("Log"), m_splitter);
  auto* logLayout = new QVBoxLayout(logBox);
  logLayout->setContentsMargins(6, 6, 6, 6);
  m_log = new QPlainTextEdit(logBox);
  m_log->setObjectName(QStringLiteral("logView"));
  m_log->setReadOnly(true);
  m_log->setMaximumBlockCount(10000);
  m_log->setLineWrapMode(QPlainTextEdit::WidgetWidth);
  m_log->setMinimumHeight(3 * m_log->fontMetrics().height());
  m_log->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  logLayout->addWidget(m_log, 1);
  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  auto* copy = new QPushButton(tr("Copy"), logBox);
  copy->setToolTip(tr("Copy the selected lines, or the whole log, to the clipboard"));
  auto* clear = new QPushButton(tr("Clear"), logBox);
  buttons->addWidget(copy);
  buttons->addWidget(clear);
  logLayout->addLayout(buttons);
  connect(clear, &QPushButton::clicked, m_log, &QPlainTextEdit::clear);
  connect(copy, &QPushButton::clicked, this, [this] {
    const QString selected = m_log->textCursor().selection().toPlainText();
    QApplication::clipboard()->setText(selected.isEmpty() ? logText() : selected);
  });

  m_splitter->addWidget(progressBox);
  m_splitter->addWidget(timingsBox);
  m_splitter->addWidget(logBox);
  m_splitter->setStretchFactor(0, 2);
  m_splitter->setStretchFactor(1, 2);
  m_splitter->setStretchFactor(2, 4);
  layout->addWidget(m_splitter, 1);

  connect(m_doc, &Document::logMessage, this, &LogPanel::append);
  connect(m_doc, &Document::progress, this, &LogPanel::onProgress);
  connect(m_doc, &Document::runStarted, this, [this] {
    m_progress->setRange(0, kProgressSteps);
    m_progress->setValue(0);
    m_stage->setText(tr("Starting…"));
  });
  connect(m_doc, &Document::runFinished, this, &LogPanel::onRunFinished);
  connect(m_doc, &Document::busyChanged, this, &LogPanel::refreshBusy);
  connect(m_doc, &Document::loadingChanged, this, &LogPanel::refreshBusy);
  connect(m_doc, &Document::resultChanged, this, &LogPanel::refreshTimings);
  refreshBusy();
  refreshTimings();
}

void LogPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  const Qt::Orientation orientation = width() > 1.4 * height() ? Qt::Horizontal : Qt::Vertical;
  if (m_splitter->orientation() == orientation && m_splitterArranged) return;
  m_splitter->setOrientation(orientation);
  m_splitterArranged = true;
  // A new arrangement starts from shares that suit it; later drags of the handles are kept.
  const int length = orientation == Qt::Horizontal ? width() : height();
  if (orientation == Qt::Horizontal) {
    int names = 0;
    for (int r = 0; r < m_timings->rowCount(); ++r)
      if (const QTableWidgetItem* item = m_timings->item(r, StageColumn))
        names = std::max(names, m_timings->fontMetrics().horizontalAdvance(item->text()));
    const int timings = names + m_timings->horizontalHeader()->sectionSize(TimeColumn) +
                        m_timings->horizontalHeader()->sectionSize(ShareColumn) + 60;
    const int progress = std::max(200, length / 5);  // the log itself gets what is left, the most
    m_splitter->setSizes({progress, timings, std::max(1, length - progress - timings)});
  } else {
    m_splitter->setSizes({length / 5, 2 * length / 5, 2 * length / 5});
  }
}

QString LogPanel::logText() const { return m_log->toPlainText(); }

void LogPanel::append(LogLevel level, const QString& message) {
  const QString time = QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss.zzz"));
  QString colour;
  QString prefix;
  if (level == LogLevel::Warning) {
    colour = QStringLiteral("#a85d00");
    prefix = tr("Warning: ");
  } else if (level == LogLevel::Error) {
    colour = QStringLiteral("#c62828");
    prefix = tr("Error: ");
  }
  const QString body = (prefix + message).toHtmlEscaped();
  const QString styled =
      colour.isEmpty() ? body : QStringLiteral("<span style=\"color:%1\">%2</span>").arg(colour, body);
  m_log->appendHtml(QStringLiteral("<span style=\"color:#808080\">%1</span>&nbsp;&nbsp;%2").arg(time, styled));
}

void LogPanel::onProgress(double fraction, const QString& stage) {
  m_progress->setRange(0, kProgressSteps);
  m_progress->setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * kProgressSteps));
  m_stage->setText(ProgressIndicator::stageTitle(stage));
}

void LogPanel::onRunFinished(bool ok, const QString& message) {
  m_progress->setRange(0, kProgressSteps);
  if (ok) m_progress->setValue(kProgressSteps);
  m_stage->setText(message);
}

void LogPanel::refreshBusy() {
  m_cancel->setEnabled(m_doc->isBusy());
  // A load has no fraction: the bar runs as a busy indicator.
  if (m_doc->isLoading() && !m_doc->isBusy()) {
    m_progress->setRange(0, 0);
    m_stage->setText(tr("Loading…"));
  } else if (m_progress->maximum() == 0) {
    m_progress->setRange(0, kProgressSteps);
    m_progress->setValue(0);
    if (!m_doc->isBusy()) m_stage->setText(tr("Idle"));
  }
}

void LogPanel::refreshTimings() {
  const core::DetectionResult& result = m_doc->result();
  const core::StageTimings& t = result.timings;
  struct Row {
    QString name;
    bool available;
    double ms;
  };
  const std::vector<Row> rows{
      {tr("Preprocessing (§3.1)"), result.skeleton != nullptr && result.sampling != nullptr, t.preprocess},
      {tr("Electors (§3.3)"), result.electors != nullptr, t.electors},
      {tr("Voting (§3.4)"), result.votes != nullptr, t.vote},
      {tr("SCM (§3.5)"), result.scm != nullptr, t.scm},
      {tr("Point map"), result.pointMap != nullptr, t.pointMap},
      {tr("Spectral (§3.6)"), result.spectral != nullptr, t.spectral},
      {tr("Regions"), result.regions != nullptr, t.regions},
  };
  const bool any = m_doc->hasResult();
  m_timings->setRowCount(static_cast<int>(rows.size()));
  const double total = std::max(t.total, 1e-9);
  const auto right = Qt::AlignRight | Qt::AlignVCenter;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto r = static_cast<int>(i);
    const bool shown = any && rows[i].available;
    m_timings->setItem(r, StageColumn, cell(rows[i].name, Qt::AlignLeft | Qt::AlignVCenter));
    m_timings->setItem(r, TimeColumn, cell(shown ? QString::number(rows[i].ms, 'f', 1) : QStringLiteral("—"), right));
    auto* share = cell(shown ? QStringLiteral("%1 %").arg(100.0 * rows[i].ms / total, 0, 'f', 0) : QString(), right);
    if (shown) share->setData(kShareRole, rows[i].ms / total);
    m_timings->setItem(r, ShareColumn, share);
  }
  if (!any) {
    m_cache->setText(tr("No run yet."));
    return;
  }
  // A partial run (stopped after voting) covers the entries up to and including Vote.
  const int entries = core::cacheEntriesUpTo(result.complete ? core::Stage::Regions : core::Stage::Vote);
  const int stages = std::max(entries, result.recomputedStages);
  m_cache->setText(tr("Total %1 ms · recomputed %2 of %3 stages (%4 from the stage cache)")
                       .arg(QLocale().toString(t.total, 'f', 1))
                       .arg(result.recomputedStages)
                       .arg(stages)
                       .arg(std::max(0, stages - result.recomputedStages)));
}

}  // namespace symskel::gui
