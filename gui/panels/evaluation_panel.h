// The Evaluation panel: the detection scored against a ground-truth symmetric map (issue 5; the paper leaves
// quantitative evaluation to future work, §4.5), as `symskel eval` scores it: the correspondence-rate curve, the
// rates at 5% and 10%, coverage and orbit / region consistency, with the error distance and the 3D view's error
// colouring limit. Loading the truth is the main window's job (File ▸ Load Ground Truth…); the button asks for it.
#pragma once

#include <QWidget>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace symskel::gui {

class Document;
class RateCurvePlot;

class EvaluationPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EvaluationPanel(Document* doc, QWidget* parent = nullptr);

  /// The figures shown, in the order of the panel (tests read them).
  enum class Figure { RateAtReport, RateAtSecond, Coverage, OrbitConsistency, RegionConsistency, Evaluated };
  [[nodiscard]] QString figureText(Figure figure) const;
  /// The line under the figures: what is missing, "Scoring…", or why the scoring failed.
  [[nodiscard]] QString statusText() const;
  [[nodiscard]] RateCurvePlot* curve() const { return m_curve; }

  /// A share as the panel writes it: "87.3 %".
  [[nodiscard]] static QString share(double value);

 signals:
  void loadTruthRequested();
  /// "Colour by error": the 3D view should switch to its Error colouring.
  void colourByErrorRequested();

 private:
  void refresh();
  void refreshSettings();

  Document* m_doc;
  QLabel* m_truth = nullptr;
  QPushButton* m_clear = nullptr;
  QComboBox* m_distance = nullptr;
  QDoubleSpinBox* m_limit = nullptr;
  RateCurvePlot* m_curve = nullptr;
  std::array<QLabel*, 6> m_figures{};
  QLabel* m_status = nullptr;
};

}  // namespace symskel::gui
