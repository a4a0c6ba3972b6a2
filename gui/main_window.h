// The studio's main window: the 3D view in the centre, the panels as docks, menus for files, export, undo,
// view and run, the status bar with progress, drag and drop, recent files, autosave and crash recovery.
#pragma once

#include "symskel/io/completed_cloud.h"

#include <QMainWindow>
#include <QStringList>

class QAction;
class QLabel;
class QMenu;
class QTimer;

namespace symskel::gui {

class ProgressIndicator;

class ClustersPanel;
class CompletionPanel;
class DataPanel;
class Document;
class EvaluationPanel;
class FiltersPanel;
class LogPanel;
class SceneView;
class VoteMatrixPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// `autosavePath`: where the crash-recovery session is kept (empty: no autosave, e.g. in tests).
  explicit MainWindow(Document* doc, QString autosavePath = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] Document* document() const { return m_doc; }
  [[nodiscard]] SceneView* scene() const { return m_scene; }
  [[nodiscard]] FiltersPanel* filtersPanel() const { return m_filters; }
  [[nodiscard]] VoteMatrixPanel* voteMatrixPanel() const { return m_votes; }
  [[nodiscard]] ClustersPanel* clustersPanel() const { return m_clusters; }
  [[nodiscard]] LogPanel* logPanel() const { return m_log; }
  [[nodiscard]] EvaluationPanel* evaluationPanel() const { return m_evaluation; }
  [[nodiscard]] CompletionPanel* completionPanel() const { return m_completion; }
  /// Brings the Completion panel to the front of its dock tabs.
  void showCompletionPanel();
  /// File ▸ Export ▸ Completed scan…: writes the cloud with its `synthesized` flags (PLY / XYZ / PCD by the
  /// extension), or only the synthesized points; false (and the user is told) on failure, nothing written.
  bool exportCompletedScan(const QString& path, bool onlyNew, io::XyzLayout xyz = io::XyzLayout::Plain);
  /// File ▸ Load Ground Truth… (asks for the file, then Document::openTruth).
  [[nodiscard]] QAction* loadTruthAction() const { return m_loadTruthAction; }
  /// Brings the Evaluation panel to the front of its dock tabs (scripted screenshots).
  void showEvaluationPanel();

  /// Opens a file by its kind (cloud, skeleton, surface map, ground truth `.vts`, session), as drag and drop and
  /// the command line do; a ground truth is read once a cloud opened with it is in.
  void openFiles(const QStringList& paths);
  /// Saves the session; returns false (and tells the user) on failure.
  bool saveSessionTo(const QString& path);
  bool openSessionFrom(const QString& path);
  /// Why the last openSessionFrom failed (the file and what was wrong).
  [[nodiscard]] QString lastSessionError() const { return m_lastSessionError; }
  /// The whole window as an image (scripted screenshots, the documentation's figures).
  [[nodiscard]] QImage grabWindow();
  /// Offers to recover an autosaved session left by a crash; returns true if one was restored.
  bool offerRecovery(bool ask = true);
  /// What Help ▸ About SymSkel Studio shows (rich text): the version, the git revision, the paper and the terms
  /// of the bundled samples (resources/samples/README.md).
  [[nodiscard]] static QString aboutText();
  /// Whether to ask before discarding unsaved changes on close (off in scripted mode).
  void setInteractive(bool interactive) { m_interactive = interactive; }

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createDocks();
  void createMenus();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void updateTitle();
  void autosave();
  void showError(const QString& title, const QString& message);
  /// A save dialog in the last export folder, suggesting CLOUD_what.suffix.
  QString chooseSaveFile(const QString& title, const QString& filters, const QString& suffix, const QString& what,
                         QString* selectedFilter = nullptr);
  /// The loaded cloud's folder (empty without one): where dialogs start before any folder is remembered.
  [[nodiscard]] QString inputFolder() const;

  void exportResultJson();
  void exportLabelledPly();
  void exportNodePairsCsv();
  void exportScreenshot();
  void loadTruth();
  void loadParameters();
  void saveParameters();
  void about();
  void createSkeletonMenu();
  /// The input skeleton node behind the selected (refined) node, or -1 with a message in the status bar.
  int selectedInputNode();

  Document* m_doc;
  SceneView* m_scene = nullptr;
  DataPanel* m_data = nullptr;
  FiltersPanel* m_filters = nullptr;
  VoteMatrixPanel* m_votes = nullptr;
  ClustersPanel* m_clusters = nullptr;
  LogPanel* m_log = nullptr;
  EvaluationPanel* m_evaluation = nullptr;
  CompletionPanel* m_completion = nullptr;
  QAction* m_loadTruthAction = nullptr;
  QMenu* m_recentMenu = nullptr;
  QMenu* m_viewMenu = nullptr;
  ProgressIndicator* m_progress = nullptr;
  QLabel* m_status = nullptr;
  QString m_lastSessionError;
  QTimer* m_autosaveTimer = nullptr;
  QString m_autosavePath;
  bool m_interactive = true;
  int m_markedNode = -1;  ///< input skeleton node marked as the first end of an edge or merge
};

}  // namespace symskel::gui
