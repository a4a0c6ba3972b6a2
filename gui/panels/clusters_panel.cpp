#include "panels/clusters_panel.h"

#include "file_dialogs.h"

#include "colour_maps.h"
#include "panels/plot_widgets.h"
#include "panels/scrolling_panel.h"
#include "parameter_editor.h"

#include "symskel/core/error.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

namespace symskel::gui {
namespace {

enum Column {
  RegionColumn,
  KindColumn,
  PartnerColumn,
  ClusterColumn,
  SamplesColumn,
  ShareColumn,
  ConfidenceColumn,
  ColumnCount
};

QIcon swatch(const QColor& colour) {
  QPixmap pixmap(12, 12);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setPen(colour.darker(150));
  painter.setBrush(colour);
  painter.drawRect(0, 0, 11, 11);
  return QIcon(pixmap);
}

QTableWidgetItem* cell(const QString& text, Qt::Alignment alignment = Qt::AlignLeft | Qt::AlignVCenter) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(alignment);
  item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  return item;
}

}  // namespace

ClustersPanel::ClustersPanel(Document* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  QVBoxLayout* layout = scrollingContent(this);
  QWidget* content = layout->parentWidget();

  // Header: what is shown, and the exports. Status lines do not wrap: a word-wrapped label gives the scrolled
  // content a height-for-width that keeps it from shrinking with the dock.
  auto* header = new QHBoxLayout;
  m_status = new QLabel(content);
  m_status->setObjectName(QStringLiteral("clustersStatus"));
  m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  header->addWidget(m_status, 1);
  auto* exportButton = new QToolButton(content);
  exportButton->setText(tr("Export"));
  exportButton->setToolTip(tr("Export the SFE scatter or the spectrum plot as PNG or SVG"));
  exportButton->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
  exportButton->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  exportButton->setPopupMode(QToolButton::InstantPopup);
  auto* exportMenu = new QMenu(exportButton);
  exportMenu->addAction(tr("SFE scatter…"), this, [this] { exportWithDialog(true); });
  exportMenu->addAction(tr("Spectrum plot…"), this, [this] { exportWithDialog(false); });
  exportButton->setMenu(exportMenu);
  header->addWidget(exportButton);
  layout->addLayout(header);

  auto* splitter = new QSplitter(Qt::Vertical, content);
  splitter->setChildrenCollapsible(false);

  // Regions.
  auto* regionsBox = new QGroupBox(tr("Symmetry regions"), splitter);
  auto* regionsLayout = new QVBoxLayout(regionsBox);
  regionsLayout->setContentsMargins(6, 6, 6, 6);
  m_table = new QTableWidget(0, ColumnCount, regionsBox);
  m_table->setObjectName(QStringLiteral("regionsTable"));
  m_table->setHorizontalHeaderLabels(
      {tr("Region"), tr("Kind"), tr("Partner"), tr("Orbit"), tr("Samples"), tr("Share"), tr("Confidence")});
  m_table->horizontalHeaderItem(KindColumn)
      ->setToolTip(tr("Self-symmetric, or one of a pair of mutually "
                      "symmetric regions"));
  m_table->horizontalHeaderItem(ClusterColumn)
      ->setToolTip(tr("The orbit the region belongs to: the SFE clusters of one kind that touch, merged"));
  m_table->horizontalHeaderItem(ShareColumn)->setToolTip(tr("Share of all samples"));
  m_table->horizontalHeaderItem(ConfidenceColumn)
      ->setToolTip(tr("The estimated rate of the region's samples, from how well the map keeps their neighbour "
                      "distances (below the warning level in red)"));
  m_table->verticalHeader()->setVisible(false);
  m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setSectionResizeMode(ConfidenceColumn, QHeaderView::Stretch);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setAlternatingRowColors(true);
  // Six rows (a human's or a quadruped's regions) stay visible however the splitter is dragged; more scroll.
  m_table->setMinimumHeight(m_table->horizontalHeader()->sizeHint().height() +
                            6 * m_table->verticalHeader()->defaultSectionSize() + 2 * m_table->frameWidth() +
                            m_table->horizontalScrollBar()->sizeHint().height());
  regionsLayout->addWidget(m_table);
  m_summary = new QLabel(regionsBox);
  m_summary->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  m_summary->setForegroundRole(QPalette::PlaceholderText);
  regionsLayout->addWidget(m_summary);
  connect(m_table, &QTableWidget::itemSelectionChanged, this, &ClustersPanel::onTableSelection);

  // SFE scatter.
  // The scatter and the spectrum share a tab widget: each needs the height more than they need each other.
  auto* plots = new QTabWidget(splitter);
  plots->setObjectName(QStringLiteral("clusterPlots"));
  plots->setDocumentMode(true);
  auto* scatterBox = new QWidget(plots);
  auto* scatterLayout = new QVBoxLayout(scatterBox);
  scatterLayout->setContentsMargins(2, 6, 2, 2);
  auto* axesRow = new QHBoxLayout;
  m_xComponent = new QComboBox(scatterBox);
  m_yComponent = new QComboBox(scatterBox);
  m_xComponent->setObjectName(QStringLiteral("sfeX"));
  m_yComponent->setObjectName(QStringLiteral("sfeY"));
  m_xComponent->setToolTip(tr("SFE component on the horizontal axis: λᵢᵗ ψᵢ (paper §3.6)"));
  m_yComponent->setToolTip(tr("SFE component on the vertical axis: λᵢᵗ ψᵢ (paper §3.6)"));
  m_colouring = new QComboBox(scatterBox);
  m_colouring->addItem(tr("Cluster"));
  m_colouring->addItem(tr("Region"));
  m_colouring->setToolTip(tr("Colour the samples by their SFE cluster or by their symmetry region"));
  auto* fit = new QToolButton(scatterBox);
  fit->setText(tr("Fit"));
  fit->setToolTip(tr("Zoom to all samples (also: double click)"));
  m_projection = new QComboBox(scatterBox);
  m_projection->setObjectName(QStringLiteral("sfeProjection"));
  m_projection->addItem(tr("Principal axes"));
  m_projection->addItem(tr("SFE components"));
  m_projection->setItemData(0, tr("The principal axes of the SFE rows as k-means clusters them"), Qt::ToolTipRole);
  m_projection->setItemData(1, tr("The SFE coordinates λᵢᵗ ψᵢ themselves (paper §3.6)"), Qt::ToolTipRole);
  auto* viewRow = new QHBoxLayout;
  viewRow->addWidget(new QLabel(tr("Axes:"), scatterBox));
  viewRow->addWidget(m_projection, 1);
  viewRow->addWidget(new QLabel(tr("Colour:"), scatterBox));
  viewRow->addWidget(m_colouring, 1);
  viewRow->addWidget(fit);
  scatterLayout->addLayout(viewRow);
  axesRow->addWidget(new QLabel(tr("x:"), scatterBox));
  axesRow->addWidget(m_xComponent, 1);
  axesRow->addSpacing(8);
  axesRow->addWidget(new QLabel(tr("y:"), scatterBox));
  axesRow->addWidget(m_yComponent, 1);
  scatterLayout->addLayout(axesRow);
  connect(m_projection, &QComboBox::currentIndexChanged, this, [this] {
    m_componentsChosen = false;
    refreshComponents();
    refreshSelection();
  });
  m_scatter = new SfeScatter(scatterBox);
  m_scatter->setObjectName(QStringLiteral("sfeScatter"));
  scatterLayout->addWidget(m_scatter, 1);
  m_scatterNote = new QLabel(scatterBox);
  m_scatterNote->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  m_scatterNote->setForegroundRole(QPalette::PlaceholderText);
  m_scatterNote->setToolTip(
      tr("Drag: lasso selection · Click: pick a sample · Shift: add to the selection · "
         "Wheel: zoom · Right or middle drag: pan · Double click: fit"));
  scatterLayout->addWidget(m_scatterNote);
  connect(m_xComponent, &QComboBox::activated, this, &ClustersPanel::onComponentChosen);
  connect(m_yComponent, &QComboBox::activated, this, &ClustersPanel::onComponentChosen);
  connect(m_colouring, &QComboBox::currentIndexChanged, this, [this](int index) {
    m_scatter->setColouring(index == 1 ? SfeScatter::Colouring::Region : SfeScatter::Colouring::Cluster);
  });
  connect(fit, &QToolButton::clicked, m_scatter, &SfeScatter::fitView);
  connect(m_scatter, &SfeScatter::samplesPicked, this, &ClustersPanel::onSamplesPicked);

  // Spectrum.
  auto* spectrumBox = new QWidget(plots);
  auto* spectrumLayout = new QVBoxLayout(spectrumBox);
  spectrumLayout->setContentsMargins(2, 6, 2, 2);
  m_spectrum = new SpectrumPlot(spectrumBox);
  m_spectrum->setObjectName(QStringLiteral("spectrumPlot"));
  spectrumLayout->addWidget(m_spectrum);

  plots->addTab(scatterBox, tr("Embedding (SFE)"));
  plots->addTab(spectrumBox, tr("Spectrum"));
  plots->setTabToolTip(0, tr("The samples in two components of the symmetry factored embedding (§3.6)"));
  plots->setTabToolTip(1, tr("The eigenvalues and the criterion behind the automatic cluster count (§3.6)"));

  splitter->addWidget(regionsBox);
  splitter->addWidget(plots);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 5);
  layout->addWidget(splitter, 1);

  // Parameters of the SCM, the spectral stage and the regions: a tab of their own, so that the plots keep the
  // height.
  auto* paramsBox = new QWidget(plots);
  paramsBox->setObjectName(QStringLiteral("clusterParameters"));
  auto* form = new QFormLayout(paramsBox);
  form->setContentsMargins(6, 6, 6, 6);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->addRow(tr("Diffusion time t"), new ParameterEditor(doc, QStringLiteral("spectral.t"), paramsBox));
  form->addRow(tr("Kernel width σ"), new ParameterEditor(doc, QStringLiteral("scm.sigma"), paramsBox));
  form->addRow(tr("Neighbours k"), new ParameterEditor(doc, QStringLiteral("scm.k"), paramsBox));
  form->addRow(tr("SCM samples (0: all)"), new ParameterEditor(doc, QStringLiteral("scm.max_samples"), paramsBox));
  form->addRow(tr("Eigenpairs n"), new ParameterEditor(doc, QStringLiteral("spectral.eigenpairs"), paramsBox));
  // The count couples two parameters (method and manual count): switching to manual seeds the count with the
  // current K in the same undo step, so it has its own editor.
  auto* countRow = new QHBoxLayout;
  m_countMode = new QComboBox(paramsBox);
  m_countMode->setObjectName(QStringLiteral("spectral.count_method"));
  m_countMode->addItem(tr("Automatic (self-tuning)"));
  m_countMode->addItem(tr("Automatic (eigengap)"));
  m_countMode->addItem(tr("Manual"));
  m_countMode->setToolTip(ParameterEditor::describe(core::findParameter("spectral.count_method")));
  m_countBox = new QSpinBox(paramsBox);
  m_countBox->setObjectName(QStringLiteral("spectral.clusters"));
  const core::ParamInfo countInfo = core::findParameter("spectral.clusters");
  m_countBox->setRange(std::max(1, static_cast<int>(countInfo.min)), static_cast<int>(countInfo.max));
  m_countBox->setKeyboardTracking(false);
  m_countBox->setAlignment(Qt::AlignRight);
  m_countBox->setMinimumWidth(70);
  m_countBox->setToolTip(ParameterEditor::describe(countInfo));
  countRow->addWidget(m_countMode, 1);
  countRow->addWidget(m_countBox);
  form->addRow(tr("Cluster count"), countRow);
  form->addRow(tr("Merge touching clusters"), new ParameterEditor(doc, QStringLiteral("regions.merge"), paramsBox));
  form->addRow(tr("Touching share"), new ParameterEditor(doc, QStringLiteral("regions.touch_share"), paramsBox));
  form->addRow(tr("Smallest orbit"), new ParameterEditor(doc, QStringLiteral("regions.min_orbit_share"), paramsBox));
  plots->addTab(paramsBox, tr("Parameters"));
  plots->setTabToolTip(2, tr("The SCM's, the spectral analysis's and the regions' parameters (§3.5, §3.6)"));
  connect(m_countMode, &QComboBox::activated, this, &ClustersPanel::onCountModeChosen);
  connect(m_countBox, &QSpinBox::valueChanged, this, &ClustersPanel::onManualCountChosen);

  connect(m_doc, &Document::resultChanged, this, &ClustersPanel::onResultChanged);
  connect(m_doc, &Document::busyChanged, this, &ClustersPanel::refreshStatus);
  connect(m_doc, &Document::paramsChanged, this, &ClustersPanel::refreshCount);
  connect(m_doc, &Document::selectionChanged, this, &ClustersPanel::refreshSelection);
  onResultChanged();
}

QWidget* ClustersPanel::scatterWidget() const { return m_scatter; }

QPointF ClustersPanel::samplePosition(int sample) const { return m_scatter->samplePosition(sample); }

bool ClustersPanel::exportScatter(const QString& path) { return m_scatter->exportTo(path, QSize(800, 640)); }

bool ClustersPanel::exportEigenvalues(const QString& path) { return m_spectrum->exportTo(path, QSize(800, 560)); }

void ClustersPanel::onResultChanged() {
  const core::DetectionResult& result = m_doc->result();
  std::shared_ptr<const core::SpectralResult> spectral = m_spectral;
  std::shared_ptr<const core::RegionResult> regions = m_regions;
  std::shared_ptr<const core::MapConfidence> confidence = m_confidence;
  if (!m_doc->hasResult()) {
    // New inputs: the previous embedding belongs to another cloud.
    spectral.reset();
    regions.reset();
    confidence.reset();
  } else if (result.spectral != nullptr) {
    spectral = result.spectral;
    regions = result.regions;
    confidence = result.confidence;
    m_confidenceOptions = result.params.confidence;
  }
  // A partial result (stopped after voting) keeps the previous plots until the new spectral stage arrives.
  if (spectral != m_spectral || regions != m_regions || confidence != m_confidence) {
    m_spectral = std::move(spectral);
    m_regions = std::move(regions);
    m_confidence = std::move(confidence);
    m_scatter->setData(m_spectral, m_regions);
    m_spectrum->setData(m_spectral, result.params.spectral.countMethod);
    refreshComponents();
    refreshTable();
  }
  refreshStatus();
  refreshCount();
  refreshSelection();
}

void ClustersPanel::refreshComponents() {
  const QSignalBlocker blockX(m_xComponent);
  const QSignalBlocker blockY(m_yComponent);
  const int previousX = m_xComponent->currentIndex();
  const int previousY = m_yComponent->currentIndex();
  m_xComponent->clear();
  m_yComponent->clear();
  if (m_spectral == nullptr) return;
  const bool principal = m_projection->currentIndex() == 0;
  m_scatter->setProjection(principal ? SfeScatter::Projection::Principal : SfeScatter::Projection::Components,
                           m_doc->result().params.spectral.rowNormalise);
  // The leading eigenvalue-1 columns are constant on each connected part of the SCM, whichever basis of that
  // eigenspace the solver gave (read off the eigenvalues, not the columns' values).
  const auto constant =
      static_cast<int>(core::componentColumns(m_spectral->eigenvalues, m_doc->result().params.spectral.normalise));
  const int columns = m_scatter->axisCount();
  for (int k = 0; k < columns; ++k) {
    QString tip = m_scatter->axisTitle(k);
    if (!principal && k < constant)
      tip += QLatin1Char('\n') + tr("Constant on each connected part of the SCM (eigenvalue 1)");
    for (QComboBox* box : {m_xComponent, m_yComponent}) {
      box->addItem(m_scatter->axisName(k));
      box->setItemData(k, tip, Qt::ToolTipRole);
    }
  }
  if (columns == 0) return;
  int x = 0;
  int y = std::min(1, columns - 1);
  if (m_componentsChosen && previousX >= 0 && previousY >= 0 && previousX < columns && previousY < columns) {
    x = previousX, y = previousY;
  } else if (!principal) {
    // Skip the leading eigenvalue-1 columns: they put each component's samples on one point.
    int first = 0;
    while (first < columns - 2 && first < constant) ++first;
    x = first, y = std::min(first + 1, columns - 1);
  }
  m_xComponent->setCurrentIndex(x);
  m_yComponent->setCurrentIndex(y);
  m_scatter->setComponents(x, y);
}

void ClustersPanel::onComponentChosen() {
  m_componentsChosen = true;
  m_scatter->setComponents(m_xComponent->currentIndex(), m_yComponent->currentIndex());
  refreshSelection();
}

void ClustersPanel::refreshTable() {
  const QSignalBlocker block(m_table);
  m_table->setRowCount(0);
  if (m_regions == nullptr) {
    m_summary->setText(QString());
    return;
  }
  const auto& regions = m_regions->regions;
  const double total = std::max<double>(1.0, static_cast<double>(m_regions->regionOfSample.size()));
  m_table->setRowCount(static_cast<int>(regions.size()));
  int pairs = 0;
  int selfSymmetric = 0;
  std::size_t covered = 0;
  for (std::size_t row = 0; row < regions.size(); ++row) {
    const core::Region& region = regions[row];
    const bool pair = region.kind == core::RegionKind::Pair;
    pair ? ++pairs : ++selfSymmetric;
    covered += region.samples.size();
    const auto r = static_cast<int>(row);
    auto* id = cell(QString::number(region.id));
    id->setIcon(swatch(regionColour(m_regions->regions, region.id)));
    id->setData(Qt::UserRole, region.id);
    m_table->setItem(r, RegionColumn, id);
    m_table->setItem(r, KindColumn, cell(pair ? tr("pair") : tr("self")));
    m_table->setItem(r, PartnerColumn, cell(pair ? QString::number(region.partner) : QStringLiteral("—")));
    if (pair) m_table->item(r, PartnerColumn)->setIcon(swatch(regionColour(m_regions->regions, region.partner)));
    m_table->setItem(r, ClusterColumn, cell(QString::number(region.cluster), Qt::AlignRight | Qt::AlignVCenter));
    m_table->setItem(r, SamplesColumn, cell(QString::number(region.samples.size()), Qt::AlignRight | Qt::AlignVCenter));
    m_table->setItem(
        r, ShareColumn,
        cell(QStringLiteral("%1 %").arg(100.0 * static_cast<double>(region.samples.size()) / total, 0, 'f', 1),
             Qt::AlignRight | Qt::AlignVCenter));
    if (m_confidence != nullptr) {
      const double score = core::groupScore(*m_confidence, region.samples, m_confidenceOptions);
      auto* item = cell(QString::number(score, 'f', 2), Qt::AlignRight | Qt::AlignVCenter);
      if (score < m_confidenceOptions.warnBelow) item->setForeground(QColor(200, 40, 40));
      m_table->setItem(r, ConfidenceColumn, item);
    }
  }
  const auto unassigned = m_regions->regionOfSample.size() - std::min(covered, m_regions->regionOfSample.size());
  QString summary = tr("%1 pairs, %2 self-symmetric").arg(pairs / 2).arg(selfSymmetric);
  if (unassigned > 0) summary += QStringLiteral(" · ") + tr("%1 samples in no region").arg(unassigned);
  m_summary->setText(summary);
  m_summary->setToolTip(summary);
}

void ClustersPanel::refreshStatus() {
  const core::DetectionResult& result = m_doc->result();
  const bool computing = m_doc->isBusy() || (m_doc->hasResult() && result.spectral == nullptr);
  QString text;
  if (!m_doc->hasResult() && !m_doc->isBusy()) {
    text = tr("No result: load a cloud and its skeleton, then run.");
  } else if (computing && m_spectral != nullptr && m_spectral != result.spectral) {
    text = tr("Computing… (showing the previous clusters)");
  } else if (computing && m_spectral == nullptr) {
    text = tr("Computing…");
  } else if (m_spectral != nullptr) {
    const int regions = m_regions != nullptr ? static_cast<int>(m_regions->regions.size()) : 0;
    if (m_regions != nullptr && m_regions->clusterCount != m_spectral->clusterCount) {
      text = tr("<b>%1</b> orbits (from %2 spectral clusters), <b>%3</b> regions")
                 .arg(m_regions->clusterCount)
                 .arg(m_spectral->clusterCount)
                 .arg(regions);
    } else {
      text = tr("<b>%1</b> clusters, <b>%2</b> regions").arg(m_spectral->clusterCount).arg(regions);
    }
    if (computing) text += QStringLiteral(" · ") + tr("computing…");
  }
  m_status->setText(text);

  if (m_spectral == nullptr) {
    m_scatterNote->setText(QString());
  } else if (m_scatter->unplottedCount() > 0) {
    m_scatterNote->setText(tr("%1 of %2 samples have no SFE coordinates (not plotted)")
                               .arg(m_scatter->unplottedCount())
                               .arg(m_spectral->labels.size()));
  } else {
    m_scatterNote->setText(tr("All %1 samples plotted.").arg(m_spectral->labels.size()));
  }
}

void ClustersPanel::refreshCount() {
  const core::SpectralOptions& options = m_doc->params().spectral;
  const QSignalBlocker blockMode(m_countMode);
  const QSignalBlocker blockBox(m_countBox);
  m_countMode->setCurrentIndex(static_cast<int>(options.countMethod));
  const bool manual = options.countMethod == core::ClusterCount::Manual;
  m_countBox->setEnabled(manual);
  // In the automatic modes the box shows the count that was chosen.
  if (manual)
    m_countBox->setValue(options.clusterCount);
  else if (m_spectral != nullptr)
    m_countBox->setValue(m_spectral->clusterCount);
}

void ClustersPanel::onCountModeChosen(int index) {
  const auto method = static_cast<core::ClusterCount>(index);
  core::Params params = m_doc->params();
  if (params.spectral.countMethod == method) return;
  params.spectral.countMethod = method;
  if (method == core::ClusterCount::Manual && params.spectral.clusterCount < 1)
    params.spectral.clusterCount = std::max(1, m_spectral != nullptr ? m_spectral->clusterCount : 2);
  m_doc->setParams(params, tr("Cluster count: %1").arg(m_countMode->itemText(index)));
}

void ClustersPanel::onManualCountChosen(int count) {
  if (m_doc->params().spectral.countMethod != core::ClusterCount::Manual) return;
  try {
    m_doc->setParameter(QStringLiteral("spectral.clusters"), core::ParamValue{static_cast<long long>(count)});
  } catch (const Error& e) {
    m_doc->log(LogLevel::Warning, QString::fromStdString(e.what()));
    refreshCount();
  }
}

void ClustersPanel::refreshSelection() {
  {
    const QSignalBlocker block(m_table);
    m_table->clearSelection();
    const int region = m_doc->selectedRegion();
    for (int row = 0; row < m_table->rowCount(); ++row) {
      if (m_table->item(row, RegionColumn)->data(Qt::UserRole).toInt() == region) {
        m_table->selectRow(row);
        m_table->scrollToItem(m_table->item(row, RegionColumn));
        break;
      }
    }
  }
  // Picked samples take precedence; otherwise the selected region's samples are emphasised.
  std::vector<int> highlighted = m_doc->selectedSamples();
  if (highlighted.empty() && m_regions != nullptr && m_doc->selectedRegion() >= 0) {
    for (const core::Region& region : m_regions->regions)
      if (region.id == m_doc->selectedRegion()) highlighted = region.samples;
  }
  m_scatter->setHighlighted(std::move(highlighted));
}

void ClustersPanel::onTableSelection() {
  const QList<QTableWidgetItem*> items = m_table->selectedItems();
  const int region =
      items.isEmpty() ? -1 : m_table->item(items.front()->row(), RegionColumn)->data(Qt::UserRole).toInt();
  m_doc->selectSamples({});
  m_doc->selectRegion(region);
}

void ClustersPanel::onSamplesPicked(const std::vector<int>& samples, bool extend) {
  std::vector<int> selection = samples;
  if (extend) {
    const std::vector<int>& current = m_doc->selectedSamples();
    selection.insert(selection.end(), current.begin(), current.end());
  }
  m_doc->selectRegion(-1);
  m_doc->selectSamples(std::move(selection));
}

void ClustersPanel::exportWithDialog(bool scatter) {
  const QString title = scatter ? tr("Export SFE scatter") : tr("Export spectrum plot");
  const QString cloud = m_doc->inputs().cloudPath;
  const QString suggested =
      suggestedFileName(cloud, scatter ? QStringLiteral("sfe") : QStringLiteral("spectrum"), "png");
  QString filter;
  QString path = chooseSaveFile(this, title, tr("PNG image (*.png);;SVG drawing (*.svg)"), "png", suggested,
                                cloud.isEmpty() ? QString() : QFileInfo(cloud).absolutePath(), &filter);
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += filter.contains(QStringLiteral("svg")) ? ".svg" : ".png";
  const bool ok = scatter ? exportScatter(path) : exportEigenvalues(path);
  if (ok) {
    m_doc->log(LogLevel::Info, tr("Exported %1").arg(QDir::toNativeSeparators(path)));
  } else {
    const QString message = tr("Could not write %1").arg(QDir::toNativeSeparators(path));
    m_doc->log(LogLevel::Error, message);
    QMessageBox::warning(this, title, message);
  }
}

}  // namespace symskel::gui
