// The Data panel: what is loaded (files, counts, bounding box), the refined skeleton's structure, and the
// parameters of the preprocessing (§3.1: sample count, node spacing). Opening files is the main window's job
// (menus, drag and drop, recent files); the panel's buttons trigger the same actions.
#pragma once

#include <QWidget>

class QLabel;
class QPushButton;
class QComboBox;

namespace symskel::gui {

class ProgressIndicator;

class Document;

class DataPanel : public QWidget {
  Q_OBJECT

 public:
  explicit DataPanel(Document* doc, QWidget* parent = nullptr);

 signals:
  void openCloudRequested();
  void openSkeletonRequested();
  void openSurfaceMapRequested();
  void saveSkeletonRequested();

 private:
  void refresh();

  Document* m_doc;
  QLabel* m_cloud = nullptr;
  QLabel* m_skeleton = nullptr;
  QLabel* m_refined = nullptr;
  ProgressIndicator* m_loading = nullptr;
  QComboBox* m_samples = nullptr;
  QPushButton* m_extract = nullptr;
  QPushButton* m_saveSkeleton = nullptr;
};

}  // namespace symskel::gui
