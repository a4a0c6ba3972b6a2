#include "panels/vote_matrix_panel.h"

#include "colour_maps.h"
#include "file_dialogs.h"
#include "panels/heatmap_widget.h"
#include "parameter_editor.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QImageWriter>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPainter>
#include <QSplitter>
#include <QSvgGenerator>
#include <QTableWidget>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace symskel::gui {
namespace {

const QColor kZeroCell(38, 40, 46);  ///< cells without votes: neutral, darker than viridis' darkest
constexpr double kDimming = 0.5;     ///< how far cells at or below the threshold blend towards kZeroCell
constexpr int kMaxElectorRows = 5000;
constexpr int kVectorCellLimit = 400;  ///< larger matrices go into an SVG as an embedded image
constexpr int kExportStrip = 22;       ///< the exported figure's branch-label strips, pixels

/// Position of `votes` on the colour bar.
double barPosition(double votes, double maxVotes, bool logScale) {
  if (maxVotes <= 0) return 0;
  return logScale ? std::log1p(votes) / std::log1p(maxVotes) : votes / maxVotes;
}

QColor blend(const QColor& a, const QColor& b, double t) {
  return QColor::fromRgbF(float(a.redF() + t * (b.redF() - a.redF())),
                          float(a.greenF() + t * (b.greenF() - a.greenF())),
                          float(a.blueF() + t * (b.blueF() - a.blueF())));
}

QColor cellColour(double votes, double maxVotes, double limit, bool logScale) {
  if (votes <= 0) return kZeroCell;
  const QColor c = sequentialColour(barPosition(votes, maxVotes, logScale));
  return votes > limit ? c : blend(c, kZeroCell, kDimming);
}

/// The legend: colour bar (dimmed left of the threshold, as the cells are), 0 and max labels, threshold mark.
void paintLegend(QPainter& painter, const QRectF& area, double maxVotes, double threshold, bool logScale,
                 const QColor& text) {
  const QFontMetricsF metrics(painter.font());
  const double labelHeight = metrics.height();
  const QString maxText = QObject::tr("%1 votes").arg(QLocale().toString(maxVotes, 'g', 6));
  const QRectF bar(area.left() + 4, area.top() + labelHeight + 4, area.width() - 8,
                   std::max(8.0, area.height() - 2 * labelHeight - 10));
  painter.drawImage(bar, colourBar(std::max(2, int(bar.width())), std::max(2, int(bar.height()))));
  const double limit = threshold * maxVotes;
  const double tx = bar.left() + bar.width() * std::clamp(barPosition(limit, maxVotes, logScale), 0.0, 1.0);
  QColor shade = kZeroCell;
  shade.setAlphaF(float(kDimming));
  painter.fillRect(QRectF(bar.left(), bar.top(), tx - bar.left(), bar.height()), shade);
  painter.setPen(QPen(text, 0));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(bar);

  painter.setPen(QPen(QColor(255, 140, 0), 2));
  painter.drawLine(QPointF(tx, bar.top() - 3), QPointF(tx, bar.bottom() + 3));
  painter.setPen(text);
  const QString thresholdText = QObject::tr("threshold %1 × max = %2 votes")
                                    .arg(QLocale().toString(threshold, 'g', 3), QLocale().toString(limit, 'g', 4));
  const double w = metrics.horizontalAdvance(thresholdText);
  const double x = std::clamp(tx - w / 2, area.left(), area.right() - w);
  painter.drawText(QRectF(x, area.top(), w + 1, labelHeight), Qt::AlignLeft | Qt::AlignVCenter, thresholdText);
  const QRectF below(bar.left(), bar.bottom() + 3, bar.width(), labelHeight);
  painter.drawText(below, Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("0"));
  painter.drawText(below, Qt::AlignRight | Qt::AlignVCenter, maxText);
  if (logScale) painter.drawText(below, Qt::AlignHCenter | Qt::AlignVCenter, QObject::tr("log scale"));
}

/// The key to the cell markers, on one line: outlined cell = symmetric pair, orange frame = selected pair, orange band
/// = the selected node's row and column, thin lines = branch boundaries. Returns the height used.
double paintMarkerKey(QPainter& painter, const QRectF& area, const QColor& text) {
  const QFontMetricsF metrics(painter.font());
  const double h = metrics.height();
  const double box = std::min(10.0, h - 3);
  double x = area.left() + 4;
  const double y = area.top() + (h - box) / 2;
  auto label = [&](const QString& string) {
    painter.setPen(text);
    const double w = metrics.horizontalAdvance(string);
    painter.drawText(QRectF(x, area.top(), w + 1, h), Qt::AlignLeft | Qt::AlignVCenter, string);
    x += w + 12;
  };
  painter.setBrush(sequentialColour(0.9));
  painter.setPen(QPen(QColor(20, 20, 20), 1.2));
  painter.drawRect(QRectF(x, y, box, box));
  x += box + 4;
  label(QObject::tr("symmetric pair"));
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(QColor(255, 140, 0), 2));
  painter.drawRect(QRectF(x, y, box, box));
  x += box + 4;
  label(QObject::tr("selected pair"));
  painter.fillRect(QRectF(x, y + box / 2 - 2, box * 1.6, 4), QColor(255, 140, 0, 160));
  x += box * 1.6 + 4;
  label(QObject::tr("selected node"));
  painter.setPen(QPen(text, 0, Qt::SolidLine));
  painter.drawLine(QPointF(x + box / 2, area.top() + 1), QPointF(x + box / 2, area.top() + h - 1));
  x += box + 4;
  label(QObject::tr("branch"));
  return h;
}

/// Branch labels in strips of `strip` pixels above and left of `matrix` (n display indices), for the export.
void paintBlockStrips(QPainter& painter, const QRectF& matrix, int n, const std::vector<HeatmapBlock>& blocks,
                      double strip) {
  const double cell = matrix.width() / std::max(1, n);
  const QFontMetricsF metrics(painter.font());
  for (const HeatmapBlock& block : blocks) {
    const double from = block.start * cell;
    const double extent = block.length * cell;
    const QRectF top(matrix.left() + from, matrix.top() - strip, extent, strip - 2);
    const QRectF left(matrix.left() - strip, matrix.top() + from, strip - 2, extent);
    for (const bool horizontal : {true, false}) {
      const QRectF& band = horizontal ? top : left;
      painter.fillRect(band.adjusted(0.5, 0.5, -0.5, -0.5), block.colour);
      if (metrics.horizontalAdvance(block.label) + 4 > extent) continue;
      painter.setPen(qGray(block.colour.rgb()) > 150 ? QColor(20, 20, 20) : QColor(245, 245, 245));
      painter.save();
      if (horizontal) {
        painter.drawText(band, Qt::AlignCenter, block.label);
      } else {
        painter.translate(band.center());
        painter.rotate(-90);
        painter.drawText(QRectF(-band.height() / 2, -band.width() / 2, band.height(), band.width()), Qt::AlignCenter,
                         block.label);
      }
      painter.restore();
    }
  }
}

/// A table cell showing formatted text that sorts by its number (DisplayRole doubles print as 0.13441, 0.143101).
class NumericItem : public QTableWidgetItem {
 public:
  NumericItem(const QString& text, double value) : QTableWidgetItem(text), m_value(value) {}
  bool operator<(const QTableWidgetItem& other) const override {
    const auto* numeric = dynamic_cast<const NumericItem*>(&other);
    return numeric != nullptr ? m_value < numeric->m_value : QTableWidgetItem::operator<(other);
  }

 private:
  double m_value;
};

}  // namespace

/// The panel's legend under the heatmap.
class VoteLegend : public QWidget {
 public:
  explicit VoteLegend(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(4 * fontMetrics().height() + 12);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  }
  void setState(double maxVotes, double threshold, bool logScale) {
    m_max = maxVotes, m_threshold = threshold, m_log = logScale;
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    if (m_max <= 0) return;
    QPainter painter(this);
    const QColor text = palette().color(QPalette::WindowText);
    const double keyHeight = fontMetrics().height() + 2;
    paintLegend(painter, QRectF(rect()).adjusted(4, 0, -4, -keyHeight), m_max, m_threshold, m_log, text);
    paintMarkerKey(painter, QRectF(4, height() - keyHeight, width() - 8, keyHeight), text);
  }

 private:
  double m_max = 0;
  double m_threshold = 0;
  bool m_log = false;
};

VoteMatrixPanel::VoteMatrixPanel(Document* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);

  auto* toolbar = new QToolBar(this);
  toolbar->setIconSize(QSize(16, 16));
  toolbar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  QAction* fit = toolbar->addAction(tr("Fit"));
  fit->setObjectName(QStringLiteral("fit"));
  fit->setToolTip(tr("Show the whole matrix (wheel: zoom around the cursor, drag: pan)"));
  m_logScale = toolbar->addAction(tr("Log"));
  m_logScale->setObjectName(QStringLiteral("logScale"));
  m_logScale->setCheckable(true);
  m_logScale->setToolTip(tr("Logarithmic colour scale: log(1 + votes)"));
  toolbar->addSeparator();
  auto* thresholdLabel = new QLabel(tr("Threshold "), toolbar);
  toolbar->addWidget(thresholdLabel);
  auto* threshold = new ParameterEditor(doc, QStringLiteral("vote.threshold"), toolbar);
  threshold->setMinimumWidth(170);
  thresholdLabel->setToolTip(threshold->toolTip());
  toolbar->addWidget(threshold);
  toolbar->addSeparator();
  m_export = toolbar->addAction(tr("Export…"));
  m_export->setObjectName(QStringLiteral("export"));
  m_export->setToolTip(tr("Save the heatmap with its legend as PNG or SVG"));
  layout->addWidget(toolbar);

  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->setChildrenCollapsible(false);
  auto* top = new QWidget(splitter);
  auto* topLayout = new QVBoxLayout(top);
  topLayout->setContentsMargins(4, 4, 4, 2);
  topLayout->setSpacing(2);
  m_heatmap = new HeatmapWidget(top);
  m_heatmap->setObjectName(QStringLiteral("heatmap"));
  m_heatmap->setToolTipProvider([this](int i, int j) { return cellDescription(i, j, true); });
  topLayout->addWidget(m_heatmap, 1);
  m_legend = new VoteLegend(top);
  topLayout->addWidget(m_legend);
  m_hoverLabel = new QLabel(top);
  m_hoverLabel->setObjectName(QStringLiteral("hover"));
  m_hoverLabel->setMinimumWidth(50);
  m_hoverLabel->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  topLayout->addWidget(m_hoverLabel);
  showHover(-1, -1);

  auto* bottom = new QWidget(splitter);
  auto* bottomLayout = new QVBoxLayout(bottom);
  bottomLayout->setContentsMargins(4, 2, 4, 4);
  bottomLayout->setSpacing(2);
  m_electorsCaption = new QLabel(bottom);
  m_electorsCaption->setObjectName(QStringLiteral("electorsCaption"));
  m_electorsCaption->setWordWrap(true);
  bottomLayout->addWidget(m_electorsCaption);
  m_electors = new QTableWidget(0, 4, bottom);
  m_electors->setObjectName(QStringLiteral("electors"));
  m_electors->setHorizontalHeaderLabels({tr("Elector seed"), tr("Deviation D_E"), tr("Pairs |E|"), tr("Vote")});
  m_electors->horizontalHeaderItem(1)->setToolTip(tr("Intrinsic deviation of the elector (Eq. 2)"));
  m_electors->horizontalHeaderItem(2)->setToolTip(tr("The seed and its supporting pairs Σ"));
  m_electors->horizontalHeaderItem(3)->setToolTip(
      tr("Each elector casts one vote (weight 1) for every pair it contains (§3.4)"));
  m_electors->verticalHeader()->setVisible(false);
  m_electors->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
  m_electors->horizontalHeader()->setStretchLastSection(true);
  m_electors->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  m_electors->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_electors->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_electors->setAlternatingRowColors(true);
  m_electors->setToolTip(tr("Double-click an elector to select its seed pair"));
  bottomLayout->addWidget(m_electors, 1);
  splitter->addWidget(top);
  splitter->addWidget(bottom);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  layout->addWidget(splitter, 1);

  connect(fit, &QAction::triggered, m_heatmap, &HeatmapWidget::fitToView);
  connect(m_logScale, &QAction::toggled, this, &VoteMatrixPanel::rebuildImage);
  connect(m_export, &QAction::triggered, this, &VoteMatrixPanel::exportWithDialog);
  connect(m_heatmap, &HeatmapWidget::cellClicked, this,
          [this](int i, int j) { m_doc->selectPair(core::makePair(i, j)); });
  connect(m_heatmap, &HeatmapWidget::cellHovered, this, &VoteMatrixPanel::showHover);
  connect(m_electors, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    const QVariant seed = m_electors->item(row, 0)->data(Qt::UserRole);
    if (seed.isValid()) {
      const QPoint p = seed.toPoint();
      m_doc->selectPair(core::makePair(p.x(), p.y()));
    }
  });
  connect(m_doc, &Document::resultChanged, this, &VoteMatrixPanel::rebuild);
  connect(m_doc, &Document::inputsChanged, this, &VoteMatrixPanel::rebuild);
  connect(m_doc, &Document::paramsChanged, this, &VoteMatrixPanel::rebuildImage);
  connect(m_doc, &Document::selectionChanged, this, &VoteMatrixPanel::refreshSelection);

  rebuild();
}

QWidget* VoteMatrixPanel::heatmapWidget() const { return m_heatmap; }
QPoint VoteMatrixPanel::cellAt(const QPoint& widgetPos) const { return m_heatmap->cellAt(widgetPos); }
QPoint VoteMatrixPanel::cellCentre(int i, int j) const { return m_heatmap->cellCentre(i, j); }

void VoteMatrixPanel::rebuild() {
  const core::DetectionResult& result = m_doc->result();
  if (!result.votes || result.votes->votes.rows() == 0) {
    m_builtSerial = -1;
    m_n = 0;
    m_order.clear();
    m_separators.clear();
    m_blocks.clear();
    m_heatmap->setBlocks({});
    m_symmetric.clear();
    const Inputs& inputs = m_doc->inputs();
    m_heatmap->clear(inputs.hasSkeleton() && inputs.hasCloud() ? tr("Run the detection to see the vote matrix.")
                     : inputs.hasCloud()
                         ? tr("Open the cloud's skeleton (File ▸ Open skeleton…) to see the vote matrix.")
                         : tr("Load a cloud and its skeleton, then run the detection to see the vote matrix."));
    m_legend->setState(0, 0, false);
    m_export->setEnabled(false);
    refreshElectors();
    return;
  }
  if (m_builtSerial == m_doc->resultSerial()) return;
  m_builtSerial = m_doc->resultSerial();
  m_n = static_cast<int>(result.votes->votes.rows());

  // Display order: branch after branch, each node where it first appears, so that a limb is one block.
  m_order.clear();
  m_separators.clear();
  std::vector<char> seen(static_cast<std::size_t>(m_n), 0);
  auto append = [&](int node) {
    if (node >= 0 && node < m_n && !seen[node]) {
      seen[node] = 1;
      m_order.push_back(node);
    }
  };
  m_blocks.clear();
  if (result.skeleton) {
    const auto& branches = result.skeleton->topology.branches;
    for (std::size_t b = 0; b < branches.size(); ++b) {
      const std::size_t start = m_order.size();
      for (int node : branches[b]) append(node);
      if (start > 0 && m_order.size() > start) m_separators.push_back(static_cast<int>(start));
      if (m_order.size() == start) continue;
      // The branch's colour and number as in the 3D view's skeleton.
      m_blocks.push_back(
          {static_cast<int>(start), static_cast<int>(m_order.size() - start), tr("B%1").arg(b),
           labelColour(static_cast<int>(b)),
           tr("<b>Branch %1</b>: %n node(s), from node %2 to node %3", "", static_cast<int>(branches[b].size()))
               .arg(b)
               .arg(branches[b].front())
               .arg(branches[b].back())});
    }
  }
  const std::size_t rest = m_order.size();
  for (int node = 0; node < m_n; ++node) append(node);
  if (rest > 0 && m_order.size() > rest) m_separators.push_back(static_cast<int>(rest));
  if (m_order.size() > rest)
    m_blocks.push_back({static_cast<int>(rest), static_cast<int>(m_order.size() - rest), tr("–"), labelColour(-1),
                        tr("Nodes on no branch")});
  std::vector<int> position(static_cast<std::size_t>(m_n));
  for (int k = 0; k < m_n; ++k) position[m_order[k]] = k;

  m_symmetric.assign(static_cast<std::size_t>(m_n) * m_n, 0);
  std::vector<QPoint> marked;
  for (const core::VotedPair& voted : result.votes->symmetricPairs) {
    const auto [a, b] = voted.pair;
    m_symmetric[std::size_t(a) * m_n + b] = m_symmetric[std::size_t(b) * m_n + a] = 1;
    marked.emplace_back(position[a], position[b]);
    marked.emplace_back(position[b], position[a]);
  }
  m_heatmap->setMatrix(colourImage(1), m_order, m_separators, std::move(marked));
  m_heatmap->setBlocks(m_blocks);
  m_legend->setState(result.votes->maxVotes, m_doc->params().vote.threshold, m_logScale->isChecked());
  m_export->setEnabled(true);
  refreshSelection();
  refreshElectors();
}

void VoteMatrixPanel::rebuildImage() {
  if (m_n == 0 || !m_doc->result().votes) return;
  m_heatmap->setImage(colourImage(1));
  m_legend->setState(m_doc->result().votes->maxVotes, m_doc->params().vote.threshold, m_logScale->isChecked());
}

QImage VoteMatrixPanel::colourImage(int cellPixels) const {
  const core::VoteResult& votes = *m_doc->result().votes;
  // The current threshold, not the result's: the overlay follows the slider before the worker answers.
  const double limit = m_doc->params().vote.threshold * votes.maxVotes;
  const bool logScale = m_logScale->isChecked();
  QImage image(m_n * cellPixels, m_n * cellPixels, QImage::Format_RGB32);
  for (int row = 0; row < m_n; ++row) {
    for (int column = 0; column < m_n; ++column) {
      const QRgb rgb = cellColour(votes.votes(m_order[row], m_order[column]), votes.maxVotes, limit, logScale).rgb();
      for (int dy = 0; dy < cellPixels; ++dy) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(row * cellPixels + dy));
        std::fill(line + column * cellPixels, line + (column + 1) * cellPixels, rgb);
      }
    }
  }
  return image;
}

void VoteMatrixPanel::refreshSelection() {
  const core::NodePair pair = m_doc->selectedPair();
  m_heatmap->setSelectedPair(pair.a, pair.b);
  m_heatmap->setSelectedNode(m_doc->selectedNode());
  refreshElectors();
}

void VoteMatrixPanel::refreshElectors() {
  m_electors->setSortingEnabled(false);
  m_electors->setRowCount(0);
  const core::DetectionResult& result = m_doc->result();
  const core::NodePair pair = m_doc->selectedPair();
  if (!m_doc->hasSelectedPair() || !result.electors || m_n == 0 || pair.b >= m_n) {
    m_electorsCaption->setText(tr("Click a cell to list the electors that voted for its node pair."));
    return;
  }
  std::vector<const core::Elector*> voters;
  for (const core::Elector& elector : result.electors->electors) {
    if (std::find(elector.pairs.begin(), elector.pairs.end(), pair) != elector.pairs.end()) voters.push_back(&elector);
  }
  std::sort(voters.begin(), voters.end(),
            [](const core::Elector* x, const core::Elector* y) { return x->deviation < y->deviation; });
  QString caption =
      tr("Pair {%1, %2}: %n elector(s) voted for it (one vote each, §3.4)", nullptr, static_cast<int>(voters.size()))
          .arg(pair.a)
          .arg(pair.b);
  if (m_symmetric[std::size_t(pair.a) * m_n + pair.b]) caption += tr(" — symmetric pair");
  if (static_cast<int>(voters.size()) > kMaxElectorRows) {
    caption += tr("; the %1 with the smallest deviation are listed").arg(kMaxElectorRows);
    voters.resize(kMaxElectorRows);
  }
  m_electorsCaption->setText(caption);
  m_electors->setRowCount(static_cast<int>(voters.size()));
  for (int row = 0; row < static_cast<int>(voters.size()); ++row) {
    const core::Elector& e = *voters[row];
    auto* seed = new QTableWidgetItem(QStringLiteral("{%1, %2}").arg(e.seed.a).arg(e.seed.b));
    seed->setData(Qt::UserRole, QPoint(e.seed.a, e.seed.b));
    QTableWidgetItem* deviation = new NumericItem(QLocale().toString(e.deviation, 'f', 4), e.deviation);
    auto* size = new QTableWidgetItem;
    size->setData(Qt::DisplayRole, static_cast<int>(e.pairs.size()));
    auto* role = new QTableWidgetItem(e.seed == pair ? tr("1 (seed)") : tr("1 (support)"));
    for (QTableWidgetItem* item : {deviation, size}) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_electors->setItem(row, 0, seed);
    m_electors->setItem(row, 1, deviation);
    m_electors->setItem(row, 2, size);
    m_electors->setItem(row, 3, role);
  }
  m_electors->resizeColumnsToContents();
  m_electors->setSortingEnabled(true);
}

QString VoteMatrixPanel::cellDescription(int i, int j, bool rich) const {
  if (m_n == 0 || i < 0 || j < 0 || !m_doc->result().votes) return {};
  const core::VoteResult& votes = *m_doc->result().votes;
  const double v = votes.votes(i, j);
  const QLocale locale;
  const double share = votes.maxVotes > 0 ? v / votes.maxVotes : 0;
  QString state;
  if (m_symmetric[std::size_t(i) * m_n + j]) {
    state = tr("symmetric pair");
  } else if (v > m_doc->params().vote.threshold * votes.maxVotes) {
    state = tr("above the threshold, removed by the row-ratio or consistency test");
  } else {
    state = tr("below the threshold");
  }
  if (rich) {
    return tr("<b>Nodes %1 × %2</b><br>%3 votes (%4 × max)<br>%5")
        .arg(i)
        .arg(j)
        .arg(locale.toString(v, 'g', 6), locale.toString(share, 'f', 3), state);
  }
  return tr("Nodes %1 × %2: %3 votes (%4 × max) — %5")
      .arg(i)
      .arg(j)
      .arg(locale.toString(v, 'g', 6), locale.toString(share, 'f', 3), state);
}

void VoteMatrixPanel::showHover(int i, int j) {
  const QString text = cellDescription(i, j, false);
  m_hoverLabel->setText(text.isEmpty() ? tr("Hover a cell for its votes; click it to select the node pair.") : text);
  m_hoverLabel->setToolTip(text);
}

void VoteMatrixPanel::paintExport(QPainter& painter, const QSize& size, bool vectorCells) const {
  const core::VoteResult& votes = *m_doc->result().votes;
  const double margin = 16;
  const QFontMetricsF metrics(painter.font());
  const double titleHeight = 2 * metrics.height() + 8;
  const double legendHeight = 3 * metrics.height() + 12;
  const double strip = kExportStrip;
  const double side = size.width() - 2 * margin - strip;
  const double cell = side / m_n;
  const QRectF matrix(margin + strip, margin + titleHeight + strip, side, side);

  painter.fillRect(QRectF(QPointF(0, 0), QSizeF(size)), Qt::white);
  painter.setPen(Qt::black);
  painter.drawText(QRectF(margin, margin, size.width() - 2 * margin, titleHeight), Qt::AlignLeft | Qt::AlignVCenter,
                   tr("Vote matrix (§3.4): %1 nodes, %2 symmetric pairs\nRows and columns: skeleton nodes, branch "
                      "after branch (B0, B1, … as in the 3D view)")
                       .arg(m_n)
                       .arg(static_cast<qulonglong>(votes.symmetricPairs.size())));
  paintBlockStrips(painter, matrix, m_n, m_blocks, strip);
  const double limit = m_doc->params().vote.threshold * votes.maxVotes;
  if (vectorCells) {
    painter.fillRect(matrix, kZeroCell);
    for (int row = 0; row < m_n; ++row) {
      for (int column = 0; column < m_n; ++column) {
        const double v = votes.votes(m_order[row], m_order[column]);
        if (v <= 0) continue;
        painter.fillRect(QRectF(matrix.left() + column * cell, matrix.top() + row * cell, cell, cell),
                         cellColour(v, votes.maxVotes, limit, m_logScale->isChecked()));
      }
    }
  } else {
    painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
    painter.drawImage(matrix, colourImage(1));
  }
  painter.setPen(QPen(QColor(255, 255, 255, 95), 0));
  for (int k : m_separators) {
    painter.drawLine(QPointF(matrix.left() + k * cell, matrix.top()),
                     QPointF(matrix.left() + k * cell, matrix.bottom()));
    painter.drawLine(QPointF(matrix.left(), matrix.top() + k * cell), QPointF(matrix.right(), matrix.top() + k * cell));
  }
  std::vector<int> position(static_cast<std::size_t>(m_n));
  for (int k = 0; k < m_n; ++k) position[m_order[k]] = k;
  // Outlines that contrast with their cell (white alone vanishes on the most voted, yellow cells).
  const QPen light(Qt::white, std::max(0.5, cell / 8));
  const QPen dark(QColor(20, 20, 20), std::max(0.5, cell / 8));
  painter.setBrush(Qt::NoBrush);
  for (const core::VotedPair& voted : votes.symmetricPairs) {
    for (const auto& [a, b] : {std::pair{voted.pair.a, voted.pair.b}, {voted.pair.b, voted.pair.a}}) {
      const QColor colour = cellColour(votes.votes(a, b), votes.maxVotes, limit, m_logScale->isChecked());
      painter.setPen(qGray(colour.rgb()) > 140 ? dark : light);
      painter.drawRect(QRectF(matrix.left() + position[a] * cell, matrix.top() + position[b] * cell, cell, cell));
    }
  }
  painter.setPen(QPen(Qt::gray, 0));
  painter.drawRect(matrix);
  paintLegend(painter, QRectF(matrix.left(), matrix.bottom() + 6, side, legendHeight), votes.maxVotes,
              m_doc->params().vote.threshold, m_logScale->isChecked(), Qt::black);
  paintMarkerKey(painter, QRectF(matrix.left(), matrix.bottom() + 6 + legendHeight, side, metrics.height() + 2),
                 Qt::black);
}

bool VoteMatrixPanel::exportImage(const QString& path) {
  if (m_n == 0 || !m_doc->result().votes) return false;
  // At least ~900 px across, whole pixels per cell so that no cell is resampled.
  const int cellPixels = std::max(1, static_cast<int>(std::ceil(900.0 / m_n)));
  QFont font;
  font.setPointSize(10);
  const QFontMetrics metrics(font);
  const int side = m_n * cellPixels + 32 + kExportStrip;
  // Title (two lines), the top strip, the matrix, the colour bar and the marker key.
  const QSize size(side, (2 * metrics.height() + 8) + kExportStrip + (side - 32 - kExportStrip) + 6 +
                             (3 * metrics.height() + 12) + metrics.height() + 2 + 16 + 16);

  if (QFileInfo(path).suffix().compare(QLatin1String("svg"), Qt::CaseInsensitive) == 0) {
    QSvgGenerator svg;
    svg.setFileName(path);
    svg.setSize(size);
    svg.setResolution(96);  // the default 72 dpi makes viewers show the drawing a third larger than `size`
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(tr("SymSkel vote matrix"));
    QPainter painter;
    if (!painter.begin(&svg)) return false;
    painter.setFont(font);
    paintExport(painter, size, m_n <= kVectorCellLimit);
    return painter.end();
  }
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  {
    QPainter painter(&image);
    painter.setFont(font);
    paintExport(painter, size, false);
  }
  return image.save(path);
}

void VoteMatrixPanel::exportWithDialog() {
  QString filter;
  const QString cloud = m_doc->inputs().cloudPath;
  QString path = chooseSaveFile(this, tr("Export vote matrix"), tr("PNG image (*.png);;SVG drawing (*.svg)"), "png",
                                suggestedFileName(cloud, QStringLiteral("votes"), "png"),
                                cloud.isEmpty() ? QString() : QFileInfo(cloud).absolutePath(), &filter);
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += filter.contains(QLatin1String("svg")) ? ".svg" : ".png";
  if (exportImage(path)) {
    m_doc->log(LogLevel::Info, tr("Vote matrix exported to %1").arg(path));
  } else {
    QMessageBox::warning(this, tr("Export vote matrix"), tr("Could not write %1.").arg(path));
  }
}

}  // namespace symskel::gui
