// The Filters panel (issue 3, panel 2): one group per stage of the elector cascade (§3.3.1–3.3.4) and for
// voting (§3.4), each with its parameters, its enable switch (ablation) and the live count of the node pairs
// that survive it — the numbers behind the paper's Fig. 3 — plus "show these pairs" in the 3D view.
#pragma once

#include "document.h"

#include <QString>
#include <QWidget>

#include <vector>

class QComboBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QToolButton;

namespace symskel::gui {

class FiltersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit FiltersPanel(Document* doc, QWidget* parent = nullptr);

 private:
  /// A count label (objectName "count.<key>"; its "count" property holds the surviving number) and its
  /// "Show" button for `layer` (None: no button).
  struct Count {
    QLabel* caption = nullptr;
    QLabel* label = nullptr;
    QToolButton* show = nullptr;
    PairLayer layer = PairLayer::None;
  };

  QGroupBox* addGroup(const QString& title, const QString& enableParam);
  void addEditor(QFormLayout* form, const QString& label, const QString& paramName);
  void addCount(QFormLayout* form, const QString& key, PairLayer layer);
  void refreshCounts();
  void refreshEnables();
  void refreshPreset();
  void refreshShown();
  void setBusy(bool busy);

  Document* m_doc;
  QComboBox* m_preset = nullptr;
  QLabel* m_status = nullptr;
  QLabel* m_candidates = nullptr;
  QLabel* m_timing = nullptr;
  std::vector<std::pair<QGroupBox*, QString>> m_switches;  ///< checkable groups and their enable parameter
  std::vector<Count> m_counts;
};

}  // namespace symskel::gui
