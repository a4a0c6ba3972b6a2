// A zoomable, pannable view of a square matrix image (one pixel per cell) for the vote-matrix panel. Rows and
// columns are displayed in `order` (display index → node id); every public coordinate is a node id.
#pragma once

#include <QImage>
#include <QPoint>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <functional>
#include <vector>

namespace symskel::gui {

/// A run of consecutive display indices (a skeleton branch) with its label on both axes.
struct HeatmapBlock {
  int start = 0;    ///< first display index
  int length = 0;   ///< display indices in the block
  QString label;    ///< short, e.g. "B3"
  QColor colour;    ///< the branch's colour in the 3D view
  QString toolTip;  ///< e.g. "branch 3: 14 nodes, 5 … 17"
};

class HeatmapWidget : public QWidget {
  Q_OBJECT

 public:
  /// Width of the label strips along the top and the left of the matrix, in pixels.
  static constexpr int kAxisStrip = 18;

  explicit HeatmapWidget(QWidget* parent = nullptr);

  /// `image` is n × n in display order; `order` maps display index → node; `separators` are display indices
  /// where a new block (skeleton branch) starts; `marked` are display cells outlined (symmetric pairs) when
  /// zoomed in far enough for an outline not to hide the cell's colour.
  /// Keeps the zoom when n is unchanged, fits otherwise.
  void setMatrix(const QImage& image, std::vector<int> order, std::vector<int> separators, std::vector<QPoint> marked);
  /// The branch blocks labelled along both axes (display indices). A click on a label of the top strip picks the
  /// columns, on the left strip the rows, of the block the view zooms to (the other axis keeps its pick, or takes
  /// the same branch at first): B3 on top, then (after Fit, if it is out of view) B5 on the left shows the cells of
  /// branch 3 × branch 5. The picks stay until the blocks change.
  void setBlocks(std::vector<HeatmapBlock> blocks);
  [[nodiscard]] const std::vector<HeatmapBlock>& blocks() const { return m_blocks; }
  /// Zooms to the cells of column block `column` × row block `row` (indices into blocks()).
  void zoomToBlocks(int column, int row);
  /// The block whose label is under a widget position and whether it is on the top strip, or -1.
  [[nodiscard]] std::pair<int, bool> labelAt(const QPoint& widgetPos) const;
  /// Widget position of the centre of block `block`'s label on the top (or left) strip.
  [[nodiscard]] QPoint labelCentre(int block, bool top) const;
  /// Replaces only the colours (same size and order), e.g. when the threshold overlay changes.
  void setImage(const QImage& image);
  void clear(const QString& placeholder);
  [[nodiscard]] int size() const { return static_cast<int>(m_order.size()); }

  void setSelectedPair(int i, int j);  ///< nodes; -1 for none
  void setSelectedNode(int node);      ///< highlights its row and column; -1 for none

  /// The cell under `widgetPos` as (column node, row node), or (-1, -1) outside the matrix.
  [[nodiscard]] QPoint cellAt(const QPoint& widgetPos) const;
  /// Widget coordinates of the centre of the cell in column node i, row node j.
  [[nodiscard]] QPoint cellCentre(int i, int j) const;

  void fitToView();
  /// Text of the hover tooltip of the cell in column node i, row node j.
  void setToolTipProvider(std::function<QString(int i, int j)> provider) { m_toolTip = std::move(provider); }

 signals:
  void cellClicked(int i, int j);
  /// (-1, -1) when the cursor leaves the matrix.
  void cellHovered(int i, int j);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;
  bool event(QEvent* event) override;

 private:
  [[nodiscard]] QPointF toMatrix(const QPointF& widgetPos) const;  ///< display-cell coordinates (fractional)
  [[nodiscard]] QRectF cellRect(int column, int row) const;        ///< display indices → widget rect
  [[nodiscard]] double minimumScale() const;
  /// The area the matrix is fitted into: the widget less the label strips.
  [[nodiscard]] QRectF plotArea() const;
  /// Top-left corner of the label strips: just above and left of the matrix.
  [[nodiscard]] QPointF stripOrigin() const;
  void paintAxisStrips(class QPainter& painter) const;

  QImage m_image;
  std::vector<int> m_order;
  std::vector<int> m_position;  ///< node → display index
  std::vector<int> m_separators;
  std::vector<QPoint> m_marked;
  std::vector<HeatmapBlock> m_blocks;
  int m_zoomColumnBlock = -1;  ///< the blocks picked by label clicks
  int m_zoomRowBlock = -1;
  QString m_placeholder;
  std::function<QString(int, int)> m_toolTip;
  double m_scale = 1;  ///< widget pixels per cell
  QPointF m_offset;    ///< widget position of the matrix's top-left corner
  bool m_fitted = true;
  int m_selectedColumn = -1;  ///< display indices
  int m_selectedRow = -1;
  int m_selectedNode = -1;  ///< display index
  QPoint m_hover{-1, -1};   ///< display indices
  QPoint m_pressPos;
  QPointF m_pressOffset;
  bool m_pressed = false;
  bool m_dragging = false;
};

}  // namespace symskel::gui
