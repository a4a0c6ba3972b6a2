#include "panels/data_panel.h"

#include "panels/scrolling_panel.h"

#include "document.h"
#include "parameter_editor.h"

#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>
#include "progress_indicator.h"

namespace symskel::gui {
namespace {

QString number(double value, int decimals = 3) { return QLocale().toString(value, 'g', decimals + 2); }
QString count(std::size_t value) { return QLocale().toString(static_cast<qulonglong>(value)); }

QLabel* infoLabel(const QString& objectName) {
  auto* label = new QLabel;
  label->setObjectName(objectName);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->setWordWrap(true);
  label->setTextFormat(Qt::RichText);
  return label;
}

}  // namespace

DataPanel::DataPanel(Document* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  // Scrolling, as the other panels: its dock then does not hold the Log under it to a minimum height.
  QVBoxLayout* layout = scrollingContent(this);

  auto* buttons = new QHBoxLayout;
  auto* openCloud = new QPushButton(tr("Cloud…"));
  openCloud->setToolTip(tr("Open a point cloud or mesh (PLY, XYZ, PTS, TXT, CSV, PCD, OFF, OBJ, STL)"));
  auto* openSkeleton = new QPushButton(tr("Skeleton…"));
  openSkeleton->setToolTip(
      tr("Open a curve skeleton (CG, OBJ polylines, PLY edges, CGAL polylines, SWC, TGF, "
         ".skeleton)"));
  auto* openMap = new QPushButton(tr("Surface map…"));
  openMap->setToolTip(tr("Open a point → skeleton node map (one node index per point)"));
  buttons->addWidget(openCloud);
  buttons->addWidget(openSkeleton);
  buttons->addWidget(openMap);
  layout->addLayout(buttons);
  connect(openCloud, &QPushButton::clicked, this, &DataPanel::openCloudRequested);
  connect(openSkeleton, &QPushButton::clicked, this, &DataPanel::openSkeletonRequested);
  connect(openMap, &QPushButton::clicked, this, &DataPanel::openSurfaceMapRequested);

  m_samples = new QComboBox;
  m_samples->setObjectName("data.samples");
  m_samples->addItem(tr("Bundled samples…"));
  for (const Document::Sample& sample : Document::bundledSamples()) m_samples->addItem(sample.name);
  connect(m_samples, &QComboBox::activated, this, [this](int index) {
    const auto samples = Document::bundledSamples();
    if (index >= 1 && index <= static_cast<int>(samples.size())) {
      m_doc->openPair(samples[index - 1].cloudPath, samples[index - 1].skeletonPath);
    }
    m_samples->setCurrentIndex(0);
  });
  layout->addWidget(m_samples);

  m_loading = new ProgressIndicator;
  m_loading->setRange(0, 0);  // a reader has no fraction to report: busy indicator
  m_loading->setFormat(tr("Loading…"));
  m_loading->setTextVisible(true);
  m_loading->setVisible(false);
  layout->addWidget(m_loading);

  auto* cloudBox = new QGroupBox(tr("Point cloud"));
  (new QVBoxLayout(cloudBox))->addWidget(m_cloud = infoLabel("data.cloud"));
  layout->addWidget(cloudBox);
  auto* skeletonBox = new QGroupBox(tr("Skeleton"));
  (new QVBoxLayout(skeletonBox))->addWidget(m_skeleton = infoLabel("data.skeleton"));
  layout->addWidget(skeletonBox);

  auto* extraction = new QGroupBox(tr("Skeleton extraction (Cao et al. 2010)"));
  auto* extractionLayout = new QVBoxLayout(extraction);
  auto* extractionForm = new QFormLayout;
  extractionForm->addRow(tr("Neighbours k"), new ParameterEditor(doc, "skeleton.neighbours"));
  extractionForm->addRow(tr("Ball radius"), new ParameterEditor(doc, "skeleton.sample_radius"));
  extractionForm->addRow(tr("Twig reach"), new ParameterEditor(doc, "skeleton.twig_reach"));
  extractionForm->addRow(tr("Prune shorter than"), new ParameterEditor(doc, "skeleton.prune_length"));
  extractionLayout->addLayout(extractionForm);
  auto* extractionButtons = new QHBoxLayout;
  m_extract = new QPushButton(tr("Extract skeleton"));
  m_extract->setObjectName("data.extract");
  m_extract->setToolTip(
      tr("Extract a curve skeleton and its point → node map from the cloud (Laplacian-based "
         "contraction); it replaces the current skeleton (undoable)"));
  m_saveSkeleton = new QPushButton(tr("Save skeleton…"));
  m_saveSkeleton->setObjectName("data.saveSkeleton");
  m_saveSkeleton->setToolTip(tr("Write the skeleton as .cg or .ply, and its point → node map next to it"));
  extractionButtons->addWidget(m_extract);
  extractionButtons->addWidget(m_saveSkeleton);
  extractionLayout->addLayout(extractionButtons);
  layout->addWidget(extraction);
  connect(m_extract, &QPushButton::clicked, doc, &Document::extractSkeleton);
  connect(m_saveSkeleton, &QPushButton::clicked, this, &DataPanel::saveSkeletonRequested);
  connect(doc, &Document::busyChanged, this, &DataPanel::refresh);

  auto* preprocess = new QGroupBox(tr("Preprocessing (§3.1)"));
  auto* form = new QFormLayout(preprocess);
  form->addRow(tr("Samples"), new ParameterEditor(doc, "sampling.count"));
  form->addRow(tr("Node spacing"), new ParameterEditor(doc, "refine.spacing"));
  form->addRow(m_refined = infoLabel("data.refined"));
  layout->addWidget(preprocess);
  layout->addStretch(1);

  connect(doc, &Document::inputsChanged, this, &DataPanel::refresh);
  connect(doc, &Document::resultChanged, this, &DataPanel::refresh);
  connect(doc, &Document::loadingChanged, m_loading, &QWidget::setVisible);
  refresh();
}

void DataPanel::refresh() {
  const Inputs& in = m_doc->inputs();
  m_extract->setEnabled(in.hasCloud() && !m_doc->isBusy());
  m_saveSkeleton->setEnabled(in.hasSkeleton());
  if (in.hasCloud()) {
    const core::PointCloud& cloud = in.data->cloud;
    const core::BoundingBox box = core::boundingBox(cloud.points);
    QStringList extras;
    if (cloud.hasNormals()) extras << tr("normals");
    if (cloud.hasColors()) extras << tr("colours");
    if (in.meshSampled) extras << tr("sampled from a mesh");
    m_cloud->setText(tr("<b>%1</b><br>%2 points%3<br>box %4 × %5 × %6, diagonal %7")
                         .arg(QFileInfo(in.cloudPath).fileName().toHtmlEscaped(), count(cloud.size()),
                              extras.isEmpty() ? QString() : QStringLiteral(" (") + extras.join(", ") + ")",
                              number(box.max.x() - box.min.x()), number(box.max.y() - box.min.y()),
                              number(box.max.z() - box.min.z()), number(box.diagonal())));
    m_cloud->setToolTip(in.cloudPath);
  } else {
    m_cloud->setText(tr("<i>No cloud: open one, drop a file here, or pick a bundled sample.</i>"));
  }
  if (in.hasSkeleton()) {
    const core::Skeleton& skeleton = in.data->skeleton;
    const QString name = in.skeletonPath.isEmpty() ? tr("extracted from the cloud (not saved)")
                                                   : QFileInfo(in.skeletonPath).fileName().toHtmlEscaped();
    QString text = tr("<b>%1</b><br>%2 nodes, %3 edges").arg(name).arg(skeleton.nodeCount()).arg(skeleton.edges.size());
    if (!in.mapPath.isEmpty()) {
      text += tr("<br>surface map: %1").arg(QFileInfo(in.mapPath).fileName().toHtmlEscaped());
    } else if (!in.data->surfaceMap.empty()) {
      text += tr("<br>surface map: the extraction's");
    } else {
      text += tr("<br>surface map: nearest node");
    }
    m_skeleton->setText(text);
    m_skeleton->setToolTip(in.skeletonPath);
  } else {
    m_skeleton->setText(tr("<i>No skeleton.</i>"));
  }
  const core::DetectionResult& r = m_doc->result();
  if (r.skeleton) {
    m_refined->setText(tr("Refined: %1 nodes, h = %2<br>%3 terminals, %4 junctions, %5 branches")
                           .arg(r.stats.nodes)
                           .arg(number(r.skeleton->refined.spacing))
                           .arg(r.stats.terminals)
                           .arg(r.stats.junctions)
                           .arg(r.stats.branches));
    if (r.skeleton->refined.droppedNodes > 0) {
      m_refined->setText(
          m_refined->text() +
          tr("<br>%1 input nodes closer than h dropped (over-dense skeleton)").arg(r.skeleton->refined.droppedNodes));
    }
  } else {
    m_refined->setText(QString());
  }
}

}  // namespace symskel::gui
