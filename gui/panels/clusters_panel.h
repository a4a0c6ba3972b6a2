// The Clusters panel (issue 3, panel 4): the symmetry regions (paper §3, Fig. 1(4)) listed with the colours
// the 3D view uses, the 2D scatter of the symmetry factored embedding (§3.6) linked both ways with the
// Document's selection, the spectrum behind the automatic cluster count, and the spectral parameters.
#pragma once

#include "document.h"

#include "symskel/core/regions.h"
#include "symskel/core/spectral.h"

#include <QPointF>
#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace symskel::gui {

class SfeScatter;
class SpectrumPlot;

class ClustersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ClustersPanel(Document* doc, QWidget* parent = nullptr);

  /// Writes the SFE scatter / the spectrum plot as SVG (path ends in .svg) or PNG; false on failure.
  bool exportScatter(const QString& path);
  bool exportEigenvalues(const QString& path);

  /// The scatter (for tests: click at samplePosition(s) to pick sample s).
  [[nodiscard]] QWidget* scatterWidget() const;
  /// Where sample `sample` is drawn in scatterWidget()'s coordinates; (-1, -1) if it is not plotted.
  [[nodiscard]] QPointF samplePosition(int sample) const;

 private:
  void onResultChanged();
  void refreshTable();
  void refreshComponents();
  void refreshStatus();
  void refreshCount();
  void refreshSelection();
  void onComponentChosen();
  void onTableSelection();
  void onSamplesPicked(const std::vector<int>& samples, bool extend);
  void onCountModeChosen(int index);
  void onManualCountChosen(int count);
  void exportWithDialog(bool scatter);

  Document* m_doc;
  QLabel* m_status = nullptr;
  QTableWidget* m_table = nullptr;
  QLabel* m_summary = nullptr;
  QComboBox* m_xComponent = nullptr;
  QComboBox* m_yComponent = nullptr;
  QComboBox* m_colouring = nullptr;
  QComboBox* m_projection = nullptr;
  SfeScatter* m_scatter = nullptr;
  QLabel* m_scatterNote = nullptr;
  SpectrumPlot* m_spectrum = nullptr;
  QComboBox* m_countMode = nullptr;
  QSpinBox* m_countBox = nullptr;
  /// The spectral and region stages shown: kept while a newer run is still computing them.
  std::shared_ptr<const core::SpectralResult> m_spectral;
  std::shared_ptr<const core::RegionResult> m_regions;
  std::shared_ptr<const core::MapConfidence> m_confidence;  ///< of the map behind m_regions
  core::ConfidenceOptions m_confidenceOptions;
  bool m_componentsChosen = false;  ///< the user picked the axes: keep them across results
};

}  // namespace symskel::gui
