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

class HeatmapWidget : public QWidget {
  Q_OBJECT

 public:
  explicit HeatmapWidget(QWidget* parent = nullptr);

  /// `image` is n × n in display order; `order` maps display index → node; `separators` are display indices
  /// where a new block (skeleton branch) starts; `marked` are display cells outlined (symmetric pairs) when
  /// zoomed in far enough for an outline not to hide the cell's colour.
  /// Keeps the zoom when n is unchanged, fits otherwise.
  void setMatrix(const QImage& image, std::vector<int> order, std::vector<int> separators, std::vector<QPoint> marked);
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

  QImage m_image;
  std::vector<int> m_order;
  std::vector<int> m_position;  ///< node → display index
  std::vector<int> m_separators;
  std::vector<QPoint> m_marked;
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
