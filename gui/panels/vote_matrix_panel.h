// The Vote-matrix panel (issue 3, panel 3): the N × N vote matrix of §3.4 (Fig. 4) as a heatmap with legend,
// zoom, pan and hover; the selection threshold drawn (cells at or below vote.threshold × max votes are dimmed,
// symmetric pairs outlined) and editable; clicking a cell selects the node pair and lists its electors.
// Rows and columns follow the skeleton's branches, with separators between branches and the branches' numbers and
// colours (as in the 3D view) in strips along both axes; a click on a branch label zooms to its cells.
#pragma once

#include "document.h"
#include "panels/heatmap_widget.h"

#include <QImage>
#include <QPoint>
#include <QString>
#include <QWidget>

#include <vector>

class QAction;
class QLabel;
class QTableWidget;

namespace symskel::gui {

class HeatmapWidget;
class VoteLegend;

class VoteMatrixPanel : public QWidget {
  Q_OBJECT

 public:
  explicit VoteMatrixPanel(Document* doc, QWidget* parent = nullptr);

  /// Writes the heatmap with its legend: PNG (or any raster suffix Qt writes) or SVG, chosen by `path`'s suffix.
  /// False if nothing is shown or the file cannot be written.
  bool exportImage(const QString& path);

  /// Cell under a heatmapWidget() position as (node i, node j), (-1, -1) outside.
  [[nodiscard]] QPoint cellAt(const QPoint& widgetPos) const;
  /// heatmapWidget() coordinates of the centre of cell (node i, node j).
  [[nodiscard]] QPoint cellCentre(int i, int j) const;
  [[nodiscard]] QWidget* heatmapWidget() const;

 private:
  void rebuild();       ///< on a new result: node order, separators, symmetric cells, image
  void rebuildImage();  ///< colours only (threshold or log scale changed)
  void refreshSelection();
  void refreshElectors();
  void showHover(int i, int j);
  [[nodiscard]] QString cellDescription(int i, int j, bool rich) const;
  [[nodiscard]] QImage colourImage(int cellPixels) const;  ///< display order, cellPixels × cellPixels per cell
  void paintExport(class QPainter& painter, const QSize& size, bool vectorCells) const;
  void exportWithDialog();

  Document* m_doc;
  HeatmapWidget* m_heatmap = nullptr;
  VoteLegend* m_legend = nullptr;
  QLabel* m_hoverLabel = nullptr;
  QLabel* m_electorsCaption = nullptr;
  QTableWidget* m_electors = nullptr;
  QAction* m_logScale = nullptr;
  QAction* m_export = nullptr;
  int m_builtSerial = -1;
  std::vector<int> m_order;            ///< display index → node
  std::vector<int> m_separators;       ///< display indices where a branch starts
  std::vector<HeatmapBlock> m_blocks;  ///< the branches along the axes (display indices)
  std::vector<char> m_symmetric;       ///< n × n, 1 for the symmetric pairs of the result
  int m_n = 0;
};

}  // namespace symskel::gui
