#include "panels/filters_panel.h"

#include "parameter_editor.h"
#include "progress_indicator.h"

#include "symskel/core/error.h"

#include <QComboBox>
#include <QFontMetrics>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QStandardItemModel>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace symskel::gui {
namespace {

const char* const kPresets[] = {"default", "paper"};

}  // namespace

FiltersPanel::FiltersPanel(Document* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->setSpacing(0);

  // Header: preset and the worker's state, outside the scroll area so they stay visible.
  auto* header = new QWidget(this);
  auto* headerLayout = new QGridLayout(header);
  headerLayout->setContentsMargins(8, 6, 8, 6);
  headerLayout->setHorizontalSpacing(8);
  auto* presetLabel = new QLabel(tr("Preset:"), header);
  m_preset = new QComboBox(header);
  m_preset->setObjectName(QStringLiteral("preset"));
  m_preset->addItem(tr("SymSkel defaults"), QString::fromLatin1(kPresets[0]));
  m_preset->addItem(tr("Paper (as printed)"), QString::fromLatin1(kPresets[1]));
  m_preset->addItem(tr("Custom"));
  // "Custom" only reports that the parameters match no preset; it cannot be chosen.
  if (auto* model = qobject_cast<QStandardItemModel*>(m_preset->model())) model->item(2)->setEnabled(false);
  m_preset->setToolTip(
      tr("<b>default</b>: SymSkel's measured defaults.<br><b>paper</b>: the method exactly as "
         "printed (support over all pairs, signed Eq. 2, vote threshold 0.1, no axis nodes, …)."));
  presetLabel->setBuddy(m_preset);
  m_status = new QLabel(header);
  m_status->setObjectName(QStringLiteral("status"));
  m_status->setTextInteractionFlags(Qt::NoTextInteraction);
  m_candidates = new QLabel(header);
  m_candidates->setObjectName(QStringLiteral("count.candidates"));
  headerLayout->addWidget(presetLabel, 0, 0);
  headerLayout->addWidget(m_preset, 0, 1);
  headerLayout->addWidget(m_candidates, 1, 0, 1, 2);
  headerLayout->addWidget(m_status, 1, 2, Qt::AlignRight);
  headerLayout->setColumnStretch(1, 1);
  outer->addWidget(header);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* body = new QWidget(scroll);
  auto* column = new QVBoxLayout(body);
  column->setContentsMargins(8, 4, 8, 8);
  column->setSpacing(8);
  scroll->setWidget(body);
  outer->addWidget(scroll, 1);

  auto formOf = [](QGroupBox* group) { return static_cast<QFormLayout*>(group->layout()); };

  QGroupBox* similarity = addGroup(tr("Similarity  (§3.3.1)"), QStringLiteral("similarity.enabled"));
  addEditor(formOf(similarity), tr("SDF threshold"), QStringLiteral("similarity.threshold"));
  addCount(formOf(similarity), QStringLiteral("similarity"), PairLayer::Similarity);
  column->addWidget(similarity);

  QGroupBox* branch = addGroup(tr("Branch  (§3.3.2)"), QStringLiteral("branch.enabled"));
  addCount(formOf(branch), QStringLiteral("branch"), PairLayer::Branch);
  column->addWidget(branch);

  QGroupBox* profile = addGroup(tr("Distance profile  (§3.3.3)"), QStringLiteral("profile.enabled"));
  addEditor(formOf(profile), tr("Profile threshold"), QStringLiteral("profile.threshold"));
  addCount(formOf(profile), QStringLiteral("profile"), PairLayer::Profile);
  column->addWidget(profile);

  QGroupBox* support = addGroup(tr("Symmetry support  (§3.3.4)"), QStringLiteral("support.enabled"));
  addEditor(formOf(support), tr("Fraction p_d"), QStringLiteral("support.fraction"));
  addEditor(formOf(support), tr("Tolerance ε"), QStringLiteral("support.tolerance"));
  addEditor(formOf(support), tr("Counted among"), QStringLiteral("support.domain"));
  addEditor(formOf(support), tr("Deviation (Eq. 2)"), QStringLiteral("support.deviation"));
  addCount(formOf(support), QStringLiteral("support"), PairLayer::Electors);
  addCount(formOf(support), QStringLiteral("electorPairs"), PairLayer::ElectorPairs);
  column->addWidget(support);

  QGroupBox* voting = addGroup(tr("Voting  (§3.4)"), QString());
  addEditor(formOf(voting), tr("Vote threshold"), QStringLiteral("vote.threshold"));
  addEditor(formOf(voting), tr("Row ratio"), QStringLiteral("vote.row_ratio"));
  addEditor(formOf(voting), tr("Consistency share"), QStringLiteral("vote.consistency_share"));
  addEditor(formOf(voting), tr("Consistency ε"), QStringLiteral("vote.consistency_tolerance"));
  addEditor(formOf(voting), tr("Axis nodes"), QStringLiteral("vote.axis"));
  addEditor(formOf(voting), tr("Axis tolerance"), QStringLiteral("vote.axis_tolerance"));
  addEditor(formOf(voting), tr("Axis share"), QStringLiteral("vote.axis_share"));
  addCount(formOf(voting), QStringLiteral("symmetric"), PairLayer::Symmetric);
  addCount(formOf(voting), QStringLiteral("axis"), PairLayer::None);
  column->addWidget(voting);

  // One label column width for every group, so that all sliders start at the same x.
  std::vector<QLabel*> rowLabels;
  int labelWidth = 0;
  for (QGroupBox* group : {similarity, branch, profile, support, voting}) {
    QFormLayout* form = formOf(group);
    for (int row = 0; row < form->rowCount(); ++row) {
      if (QLayoutItem* item = form->itemAt(row, QFormLayout::LabelRole)) {
        if (auto* label = qobject_cast<QLabel*>(item->widget())) {
          rowLabels.push_back(label);
          labelWidth = std::max(labelWidth, label->sizeHint().width());
        }
      }
    }
  }
  for (QLabel* label : rowLabels) label->setMinimumWidth(labelWidth);
  int captionWidth = 0;
  for (const Count& count : m_counts) captionWidth = std::max(captionWidth, count.caption->sizeHint().width());
  for (const Count& count : m_counts) count.caption->setMinimumWidth(captionWidth);

  m_timing = new QLabel(body);
  m_timing->setObjectName(QStringLiteral("timing"));
  m_timing->setWordWrap(true);
  m_timing->setForegroundRole(QPalette::PlaceholderText);
  column->addWidget(m_timing);
  column->addStretch(1);

  connect(m_preset, &QComboBox::activated, this, [this](int index) {
    const QString name = m_preset->itemData(index).toString();
    if (name.isEmpty()) return;
    m_doc->setParams(core::presetParams(name.toStdString()), tr("Preset “%1”").arg(m_preset->itemText(index)));
  });
  connect(m_doc, &Document::paramsChanged, this, [this] {
    refreshEnables();
    refreshPreset();
  });
  connect(m_doc, &Document::resultChanged, this, &FiltersPanel::refreshCounts);
  connect(m_doc, &Document::inputsChanged, this, &FiltersPanel::refreshCounts);
  connect(m_doc, &Document::shownPairsChanged, this, &FiltersPanel::refreshShown);
  connect(m_doc, &Document::busyChanged, this, &FiltersPanel::setBusy);
  // The stage itself is in the Log panel and the status bar; the header has room for the percentage only.
  connect(m_doc, &Document::progress, this, [this](double fraction, const QString& stage) {
    if (!m_doc->isBusy()) return;
    m_status->setText(tr("Computing… %1 %").arg(static_cast<int>(100 * fraction)));
    m_status->setToolTip(ProgressIndicator::stageTitle(stage));
  });
  connect(m_doc, &Document::runFinished, this, [this](bool ok, const QString& message) {
    if (!ok) m_status->setText(message.section(QLatin1Char('\n'), 0, 0));
    m_status->setToolTip(message);
  });

  refreshEnables();
  refreshPreset();
  refreshCounts();
  refreshShown();
  setBusy(m_doc->isBusy());
}

QGroupBox* FiltersPanel::addGroup(const QString& title, const QString& enableParam) {
  auto* group = new QGroupBox(title, this);
  auto* form = new QFormLayout(group);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  form->setRowWrapPolicy(QFormLayout::DontWrapRows);
  form->setContentsMargins(8, 6, 8, 6);
  form->setVerticalSpacing(4);
  if (!enableParam.isEmpty()) {
    // The group's check box is the filter's enable switch (ablation, Fig. 3).
    const core::ParamInfo info = core::findParameter(enableParam.toStdString());
    group->setObjectName(enableParam);
    group->setCheckable(true);
    group->setToolTip(ParameterEditor::describe(info));
    m_switches.emplace_back(group, enableParam);
    connect(group, &QGroupBox::toggled, this, [this, enableParam](bool on) {
      try {
        m_doc->setParameter(enableParam, core::ParamValue{on});
      } catch (const Error& e) {
        m_doc->log(LogLevel::Warning, QString::fromStdString(e.what()));
      }
      refreshEnables();
    });
  }
  return group;
}

void FiltersPanel::addEditor(QFormLayout* form, const QString& label, const QString& paramName) {
  auto* editor = new ParameterEditor(m_doc, paramName, form->parentWidget());
  auto* text = new QLabel(label, form->parentWidget());
  text->setToolTip(editor->toolTip());
  text->setBuddy(editor);
  form->addRow(text, editor);
}

void FiltersPanel::addCount(QFormLayout* form, const QString& key, PairLayer layer) {
  QString caption;
  if (key == QLatin1String("support")) {
    caption = tr("Electors");
  } else if (key == QLatin1String("electorPairs")) {
    caption = tr("Elector pairs");
  } else if (key == QLatin1String("symmetric")) {
    caption = tr("Symmetric");
  } else if (key == QLatin1String("axis")) {
    caption = tr("Axis nodes");
  } else {
    caption = tr("Survivors");
  }
  // The row spans the form: counts are longer than the parameter fields and must not widen the label column.
  auto* row = new QWidget(form->parentWidget());
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 2, 0, 0);
  Count count;
  count.layer = layer;
  count.caption = new QLabel(caption, row);
  layout->addWidget(count.caption);
  count.label = new QLabel(row);
  count.label->setObjectName(QStringLiteral("count.") + key);
  QFont bold = count.label->font();
  bold.setBold(true);
  count.label->setFont(bold);
  // The numbers grow while a threshold is dragged: they must not widen the panel and move the slider away.
  // Room for five-digit counts, always the same (longer ones are cut; the tooltip has them whole).
  count.label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  count.label->setMinimumWidth(QFontMetrics(bold).horizontalAdvance(
      tr("%1 → %2 %3 (%4%)")
          .arg(QLocale().toString(88888), QLocale().toString(88888), tr("pairs"), QLocale().toString(88.8))));
  layout->addWidget(count.label, 1);
  if (layer != PairLayer::None) {
    count.show = new QToolButton(row);
    count.show->setObjectName(QStringLiteral("show.") + key);
    count.show->setText(tr("Show"));
    count.show->setCheckable(true);
    count.show->setToolTip(tr("Draw these node pairs in the 3D view"));
    layout->addWidget(count.show);
    connect(count.show, &QToolButton::clicked, this,
            [this, layer] { m_doc->showPairs(m_doc->shownPairs() == layer ? PairLayer::None : layer); });
  }
  m_counts.push_back(count);
  form->addRow(row);
}

void FiltersPanel::refreshCounts() {
  const bool have = m_doc->hasResult();
  const core::DetectionStats& s = m_doc->result().stats;
  const QLocale locale;
  auto number = [&](std::size_t n) { return locale.toString(static_cast<qulonglong>(n)); };
  auto share = [&](std::size_t part, std::size_t whole) {
    return whole == 0 ? QStringLiteral("—") : locale.toString(100.0 * double(part) / double(whole), 'f', 1);
  };

  if (have) {
    m_candidates->setText(tr("%1 nodes · %2 candidate pairs").arg(number(s.nodes), number(s.candidatePairs)));
    m_candidates->setToolTip(tr("C(N, 2) unordered pairs of the %1 refined skeleton nodes (%2 terminals, "
                                "%3 junctions, %4 branches)")
                                 .arg(number(s.nodes), number(s.terminals), number(s.junctions), number(s.branches)));
  } else {
    m_candidates->setText(m_doc->inputs().hasSkeleton() ? tr("Not run yet") : tr("No skeleton loaded"));
    m_candidates->setToolTip(QString());
  }

  for (Count& count : m_counts) {
    const QString key = count.label->objectName().mid(6);
    std::size_t in = 0;
    std::size_t out = 0;
    QString text;
    QString tip;
    if (key == QLatin1String("similarity")) {
      in = s.candidatePairs, out = s.afterSimilarity;
    } else if (key == QLatin1String("branch")) {
      in = s.afterSimilarity, out = s.afterBranch;
    } else if (key == QLatin1String("profile")) {
      in = s.afterBranch, out = s.afterProfile;
    } else if (key == QLatin1String("support")) {
      in = s.afterProfile, out = s.afterSupport;
    } else if (key == QLatin1String("electorPairs")) {
      in = s.afterSupport, out = s.electorPairs;
    } else if (key == QLatin1String("symmetric")) {
      in = s.electorPairs, out = s.symmetricPairs;
    } else {
      in = s.nodes, out = s.axisNodes;
    }
    if (!have) {
      text = QStringLiteral("—");
    } else if (key == QLatin1String("electorPairs")) {
      text = tr("%1 distinct pairs").arg(number(out));
      tip = tr("|Π_e|: distinct node pairs over the %1 electors (seed and supporting pairs)").arg(number(in));
    } else if (key == QLatin1String("axis")) {
      text = tr("%1 of %2 nodes").arg(number(out), number(in));
      tip = tr("Nodes equidistant from both nodes of the symmetric pairs (self-symmetric {n, n})");
    } else {
      const QString noun = key == QLatin1String("support") ? tr("electors") : tr("pairs");
      text = tr("%1 → %2 %3 (%4%)").arg(number(in), number(out), noun, share(out, in));
      tip = tr("%1% of all %2 candidate pairs").arg(share(out, s.candidatePairs), number(s.candidatePairs));
    }
    count.label->setText(text);
    count.label->setToolTip(QStringLiteral("<b>%1</b><br>%2").arg(text.toHtmlEscaped(), tip.toHtmlEscaped()));
    count.label->setProperty("count", have ? QVariant(static_cast<qulonglong>(out)) : QVariant());
    if (count.show != nullptr) count.show->setEnabled(have);
  }

  if (have) {
    const core::StageTimings& t = m_doc->result().timings;
    m_timing->setText(tr("Last run: filters and Eq. 2 %1 ms · voting %2 ms · %n stage(s) recomputed%3", nullptr,
                         m_doc->result().recomputedStages)
                          .arg(locale.toString(t.electors, 'f', 1), locale.toString(t.vote, 'f', 1))
                          .arg(m_doc->result().complete ? QString() : tr(" · later stages pending")));
  } else {
    m_timing->clear();
  }
  setBusy(m_doc->isBusy());
}

void FiltersPanel::refreshEnables() {
  for (const auto& [group, param] : m_switches) {
    const bool on = std::get<bool>(core::findParameter(param.toStdString()).get(m_doc->params()));
    {
      const QSignalBlocker block(group);
      group->setChecked(on);
    }
    // An unchecked group disables its children; its count still means something (the pairs pass through).
    for (const Count& count : m_counts) {
      QWidget* row = count.label->parentWidget();
      if (row->parentWidget() != group) continue;
      row->setEnabled(true);
      if (count.show != nullptr) count.show->setEnabled(m_doc->hasResult());
    }
  }
}

void FiltersPanel::refreshPreset() {
  const QSignalBlocker block(m_preset);
  int index = 2;
  for (int i = 0; i < 2; ++i) {
    if (core::presetParams(kPresets[i]) == m_doc->params()) index = i;
  }
  m_preset->setCurrentIndex(index);
}

void FiltersPanel::refreshShown() {
  for (const Count& count : m_counts) {
    if (count.show == nullptr) continue;
    const QSignalBlocker block(count.show);
    count.show->setChecked(m_doc->shownPairs() == count.layer);
  }
}

void FiltersPanel::setBusy(bool busy) {
  if (busy) {
    m_status->setText(tr("Computing…"));
  } else if (m_doc->hasResult()) {
    m_status->setText(m_doc->result().complete ? tr("Up to date") : tr("Partial result"));
  } else {
    m_status->clear();
  }
}

}  // namespace symskel::gui
