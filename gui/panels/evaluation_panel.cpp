#include "panels/evaluation_panel.h"

#include "document.h"
#include "panels/plot_widgets.h"
#include "panels/scrolling_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include <algorithm>
#include <cstddef>

namespace symskel::gui {
namespace {

QString count(std::size_t value) { return QLocale().toString(static_cast<qulonglong>(value)); }

QLabel* valueLabel(const QString& objectName) {
  auto* label = new QLabel;
  label->setObjectName(objectName);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->setWordWrap(true);
  return label;
}

}  // namespace

QString EvaluationPanel::share(double value) {
  return QLocale().toString(100.0 * value, 'f', 1) + QStringLiteral(" %");
}

EvaluationPanel::EvaluationPanel(Document* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  QVBoxLayout* layout = scrollingContent(this);

  auto* buttons = new QHBoxLayout;
  auto* load = new QPushButton(tr("Load Ground Truth…"));
  load->setObjectName("evaluation.load");
  load->setToolTip(
      tr("A ground-truth symmetric map of the cloud: X.vts with X.sym.vts next to it (TOSCA/BCICP, "
         "1-based vertex pairs), or a list of each point's 0-based partner (-1 for none)"));
  m_clear = new QPushButton(tr("Clear"));
  m_clear->setObjectName("evaluation.clear");
  m_clear->setToolTip(tr("Forget the ground truth (undoable)"));
  buttons->addWidget(load);
  buttons->addWidget(m_clear);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  connect(load, &QPushButton::clicked, this, &EvaluationPanel::loadTruthRequested);
  connect(m_clear, &QPushButton::clicked, m_doc, &Document::clearTruth);

  m_truth = valueLabel("evaluation.truth");
  layout->addWidget(m_truth);

  auto* options = new QFormLayout;
  m_distance = new QComboBox;
  m_distance->setObjectName("evaluation.distance");
  m_distance->addItem(tr("Euclidean"));
  m_distance->addItem(tr("Mesh geodesic"));
  m_distance->setToolTip(
      tr("How the error between the detected and the true partner is measured: straight "
         "line, or shortest path along the mesh edges (meshes only; slower)"));
  connect(m_distance, &QComboBox::activated, this, [this](int index) {
    m_doc->setEvaluationDistance(index == 1 ? core::EvaluationDistance::MeshGeodesic
                                            : core::EvaluationDistance::Euclidean);
  });
  options->addRow(tr("Error distance"), m_distance);
  auto* colouring = new QHBoxLayout;
  m_limit = new QDoubleSpinBox;
  m_limit->setObjectName("evaluation.limit");
  m_limit->setRange(0.005, 0.25);
  m_limit->setSingleStep(0.01);
  m_limit->setDecimals(3);
  m_limit->setToolTip(tr("The error (÷ bounding-box diagonal) at which the 3D view's error colouring saturates"));
  connect(m_limit, &QDoubleSpinBox::valueChanged, this, [this](double value) { m_doc->setErrorColourLimit(value); });
  auto* colourButton = new QPushButton(tr("Colour by Error"));
  colourButton->setObjectName("evaluation.colour");
  colourButton->setToolTip(tr("Colour the cloud by each sample's error in the 3D view"));
  connect(colourButton, &QPushButton::clicked, this, &EvaluationPanel::colourByErrorRequested);
  colouring->addWidget(m_limit, 1);
  colouring->addWidget(colourButton);
  options->addRow(tr("Colour limit ε"), colouring);
  layout->addLayout(options);

  m_curve = new RateCurvePlot;
  m_curve->setObjectName("evaluation.curve");
  m_curve->setMinimumHeight(220);
  layout->addWidget(m_curve, 1);

  auto* figuresBox = new QGroupBox(tr("Figures"));
  auto* figures = new QFormLayout(figuresBox);
  const std::array<QString, 6> names{tr("Rate at 5%"),        tr("Rate at 10%"),        tr("Coverage"),
                                     tr("Orbit consistency"), tr("Region consistency"), tr("Evaluated")};
  const std::array<QString, 6> tips{
      tr("Share of the evaluated samples whose detected partner lies within 5% of the bounding-box diagonal "
         "(and of √area, for meshes) of the true one (Kim et al. 2010)"),
      tr("The same within 10%"),
      tr("Share of the evaluated samples with a detected partner"),
      tr("Share of the evaluated samples whose true partner lies in the sample's orbit (cluster)"),
      tr("Share whose true partner lies in the expected region: the same one for a self-symmetric region, the "
         "partner region for a pair"),
      tr("Samples with a true partner: the denominator of every share")};
  const std::array<const char*, 6> keys{"rate5", "rate10", "coverage", "orbit", "region", "evaluated"};
  for (std::size_t i = 0; i < m_figures.size(); ++i) {
    m_figures[i] = valueLabel(QStringLiteral("evaluation.") + QLatin1String(keys[i]));
    auto* name = new QLabel(names[i]);
    name->setToolTip(tips[i]);
    m_figures[i]->setToolTip(tips[i]);
    figures->addRow(name, m_figures[i]);
  }
  layout->addWidget(figuresBox);
  m_status = valueLabel("evaluation.status");
  m_status->setStyleSheet(QStringLiteral("color: palette(mid);"));
  layout->addWidget(m_status);
  layout->addStretch(0);

  connect(doc, &Document::truthChanged, this, &EvaluationPanel::refresh);
  connect(doc, &Document::inputsChanged, this, &EvaluationPanel::refresh);
  connect(doc, &Document::evaluationChanged, this, &EvaluationPanel::refresh);
  connect(doc, &Document::busyChanged, this, &EvaluationPanel::refresh);
  connect(doc, &Document::evaluationSettingsChanged, this, &EvaluationPanel::refreshSettings);
  refreshSettings();
  refresh();
}

QString EvaluationPanel::figureText(Figure figure) const { return m_figures[static_cast<std::size_t>(figure)]->text(); }

QString EvaluationPanel::statusText() const { return m_status->text(); }

void EvaluationPanel::refreshSettings() {
  const bool hasMesh = m_doc->inputs().truth && !m_doc->inputs().truth->triangles.empty();
  if (auto* model = qobject_cast<QStandardItemModel*>(m_distance->model())) model->item(1)->setEnabled(hasMesh);
  m_distance->setCurrentIndex(m_doc->evaluationDistance() == core::EvaluationDistance::MeshGeodesic ? 1 : 0);
  const QSignalBlocker block(m_limit);
  m_limit->setValue(m_doc->errorColourLimit());
}

void EvaluationPanel::refresh() {
  refreshSettings();
  const Inputs& in = m_doc->inputs();
  m_clear->setEnabled(in.truth != nullptr);
  if (in.truth) {
    QStringList files;
    for (const std::string& file : in.truth->map.files) files << QFileInfo(QString::fromStdString(file)).fileName();
    const auto withPartner = static_cast<std::size_t>(std::count_if(
        in.truth->map.partners.begin(), in.truth->map.partners.end(), [](const auto& p) { return !p.empty(); }));
    QString text = tr("%1: %2 pairs, %3 of %4 points with a true partner")
                       .arg(files.join(QStringLiteral(" + ")), count(in.truth->map.pairCount), count(withPartner),
                            count(in.truth->map.partners.size()));
    text += QLatin1Char('\n') + (in.truth->triangles.empty()
                                     ? tr("No mesh faces: no √area normalisation, Euclidean error only")
                                     : tr("Mesh: %1 triangles").arg(count(in.truth->triangles.size())));
    m_truth->setText(text);
  } else {
    m_truth->setText(tr("No ground truth loaded."));
  }

  const auto evaluation = m_doc->evaluation();
  QString status;
  if (!in.hasCloud()) {
    status = tr("Open a cloud, then its ground truth.");
  } else if (!in.truth) {
    status = tr("Load a ground truth (File ▸ Load Ground Truth…): X.vts with X.sym.vts, or a partner list.");
  } else if (m_doc->isEvaluating()) {
    status = tr("Scoring…");
  } else if (!m_doc->evaluationError().isEmpty()) {
    status = m_doc->evaluationError();
  } else if (!evaluation) {
    status = tr("Run the detection to score it against the truth.");
  } else if (evaluation->pointMap != m_doc->result().pointMap) {
    status = tr("Scores of the previous result; the detection is running.");
  } else {
    status = evaluation->distance == core::EvaluationDistance::MeshGeodesic ? tr("Error along the mesh edges.")
                                                                            : tr("Euclidean error.");
  }
  m_status->setText(status);

  if (!evaluation) {
    for (QLabel* label : m_figures) label->setText(QStringLiteral("—"));
    m_curve->setData(nullptr, status);
    return;
  }
  const core::CorrespondenceEvaluation& e = evaluation->figures;
  m_curve->setData(std::shared_ptr<const core::CorrespondenceEvaluation>(evaluation, &evaluation->figures));
  const auto rates = [&](double diagonal, double area) {
    return e.hasArea ? tr("%1 (diagonal) · %2 (√area)").arg(share(diagonal), share(area)) : share(diagonal);
  };
  m_figures[0]->setText(rates(e.diagonal.atReport, e.sqrtArea.atReport));
  m_figures[1]->setText(rates(e.diagonal.atSecond, e.sqrtArea.atSecond));
  m_figures[2]->setText(tr("%1 (%2 of %3)").arg(share(e.coverage), count(e.mappedCount), count(e.evaluatedCount)));
  m_figures[3]->setText(e.hasRegions ? share(e.orbitConsistency) : tr("— (no regions)"));
  m_figures[4]->setText(e.hasRegions ? share(e.regionConsistency) : tr("— (no regions)"));
  m_figures[5]->setText(e.hasRegions ? tr("%1 of %2 samples; %3 in no region")
                                           .arg(count(e.evaluatedCount), count(e.sampleCount), count(e.unassignedCount))
                                     : tr("%1 of %2 samples").arg(count(e.evaluatedCount), count(e.sampleCount)));
}

}  // namespace symskel::gui
