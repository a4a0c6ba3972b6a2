// The Completion panel (paper §4.6, issue 6): the holes of the scan are painted on the cloud (the 3D view's Paint
// Hole mode: a brush or a rubber band) or given as spheres (scripted mode), Preview runs core::completeHoles on the
// Document's detection result off the GUI thread (progress, Cancel), the view shows the new points and the node
// pairs used, and Accept adds the points to the Document's cloud as one undoable step (Discard drops them).
// Each painted region is one hole: the points around a hole (its border) or on it; core::Hole::fromIndices makes
// the region the ball about them that contains them all.
#pragma once

#include "background.h"
#include "scene_view.h"

#include "symskel/core/completion.h"

#include <QFutureWatcher>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QToolButton;

namespace symskel::gui {

class Document;

class CompletionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CompletionPanel(Document* doc, QWidget* parent = nullptr);
  ~CompletionPanel() override;

  /// The 3D view's Paint Hole action, shown as the panel's Paint button.
  void setPaintAction(QAction* paint);

  // ---- holes ----------------------------------------------------------------------------------------------
  [[nodiscard]] const std::vector<core::Hole>& holes() const { return m_holes; }
  /// The hole a stroke paints into (-1: none yet; the first stroke starts one).
  [[nodiscard]] int currentHole() const { return m_current; }
  /// Adds the points to the current hole (a new one if there is none or it is a sphere), or erases them from it.
  /// What the view's brush and rubber band call (SceneView::holePainted).
  void paintPoints(const std::vector<int>& points, bool erase);
  /// Starts a new, empty hole: the next stroke paints into it.
  void newHole();
  /// Find Holes (beyond the paper, issue 24): adds a ball for each hole the current detection's symmetry reveals
  /// (core::findHoles: parts whose mirror image is missing), largest first; the user removes those not wanted.
  /// Returns how many were added (the status says why none).
  int findHoles();
  /// A hole given as a ball (centre and radius in the cloud's units), e.g. `--hole sphere:X,Y,Z,R`.
  void addSphereHole(const core::Vec3& centre, double radius);
  /// Empties the current hole's points.
  void clearCurrentHole();
  void removeHole(int hole);
  /// The holes of a session (indices into the loaded cloud): those out of range are dropped with a warning in
  /// the log. Replaces the current holes; what it restores counts as saved.
  void restoreHoles(std::vector<core::Hole> holes);
  /// True when the holes differ from the ones last saved or restored (markSaved), or a preview waits for Accept:
  /// work that closing the window would lose.
  [[nodiscard]] bool hasUnsavedWork() const;
  /// The holes as they are now were saved with the session.
  void markSaved();
  /// Brush radius as a fraction of the bounding-box diagonal (the spin box shows percent).
  [[nodiscard]] double brushRadius() const;
  void setBrushRadius(double fractionOfDiagonal);

  // ---- preview and accept ----------------------------------------------------------------------------------
  [[nodiscard]] QAction* previewAction() const { return m_previewAction; }
  [[nodiscard]] QAction* cancelAction() const { return m_cancelAction; }
  [[nodiscard]] QAction* acceptAction() const { return m_acceptAction; }
  [[nodiscard]] QAction* discardAction() const { return m_discardAction; }
  /// Runs completeHoles on the current result off the GUI thread; without a current complete result it starts
  /// the detection (if it is not running) and previews once it has finished.
  void preview();
  void cancel();
  /// Adds the preview's points to the Document (one undo step) and clears the holes; false (status says why)
  /// if there is no preview or the Document refused it.
  bool accept();
  void discard();
  [[nodiscard]] bool isRunning() const { return m_running; }
  /// True while a preview waits for the detection to finish.
  [[nodiscard]] bool isWaitingForDetection() const { return m_waitingForDetection; }
  [[nodiscard]] const std::optional<core::CompletionResult>& previewResult() const { return m_preview; }
  /// The line under the buttons: what is missing, the progress's stage, the outcome.
  [[nodiscard]] QString statusText() const;
  /// The per-hole figures as shown (pairs used, ICP residual, points added, notes).
  [[nodiscard]] QString figuresText() const;
  /// A note code in words (translated).
  [[nodiscard]] static QString noteText(core::CompletionNote note);

 signals:
  /// What the 3D view should draw over the cloud (painted points, preview, pairs).
  void overlayChanged(const CompletionOverlay& overlay);
  void brushRadiusChanged(double fractionOfDiagonal);
  /// A completion was accepted: the view may colour the synthesized points.
  void completionAccepted();

 private:
  struct Outcome {
    std::optional<core::CompletionResult> result;
    QString error;
  };
  void startPreview();
  void onFinished();
  void onInputsChanged();
  void onResultChanged();
  /// The preview, if any, no longer matches the holes.
  void dropPreview();
  void refresh();
  void emitOverlay();
  [[nodiscard]] QString describeHole(std::size_t hole) const;
  /// Why the current result cannot be completed ("" if it can).
  [[nodiscard]] QString resultProblem() const;

  Document* m_doc;
  std::vector<core::Hole> m_holes;
  std::vector<core::Hole> m_savedHoles;  ///< the holes as last saved or restored (non-empty ones)
  int m_current = -1;
  int m_cloudVersion = -1;  ///< the cloud the holes' indices and the preview refer to
  std::optional<core::CompletionResult> m_preview;
  int m_previewCloudVersion = -1;
  std::vector<core::Vec3> m_previewSources;  ///< refined node positions of the pairs used, per pair
  std::vector<core::Vec3> m_previewTargets;
  bool m_running = false;
  bool m_waitingForDetection = false;
  std::shared_ptr<std::atomic<bool>> m_cancelFlag;
  BackgroundJob<Outcome> m_job;               ///< the preview in flight (or finished, not yet taken)
  QFutureWatcher<void>* m_watcher = nullptr;  ///< watches m_job
  QString m_status;
  QString m_acceptedFigures;  ///< the figures of the completion accepted last, shown until the next change

  QToolButton* m_paint = nullptr;
  QDoubleSpinBox* m_brush = nullptr;
  QListWidget* m_list = nullptr;
  QPushButton* m_new = nullptr;
  QPushButton* m_find = nullptr;
  QPushButton* m_clear = nullptr;
  QPushButton* m_remove = nullptr;
  QAction* m_previewAction = nullptr;
  QAction* m_cancelAction = nullptr;
  QAction* m_acceptAction = nullptr;
  QAction* m_discardAction = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_statusLabel = nullptr;
  QLabel* m_figures = nullptr;
};

}  // namespace symskel::gui
