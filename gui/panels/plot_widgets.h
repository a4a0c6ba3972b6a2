// The studio's plots, painted with QPainter (no chart library): the Clusters panel's 2D scatter of the symmetry
// factored embedding (SFE, paper §3.6) and the spectrum behind the automatic cluster count, and the Evaluation
// panel's correspondence-rate curve. Each paints into any QPainter, so that the figure on screen and the
// exported PNG/SVG are the same drawing.
#pragma once

#include "symskel/core/evaluation.h"
#include "symskel/core/regions.h"
#include "symskel/core/spectral.h"

#include <QPointF>
#include <QPolygonF>
#include <QRectF>
#include <QWidget>

#include <memory>
#include <vector>

namespace symskel::gui {

/// A widget whose whole content is one plot that can also be written to a file.
class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  using QWidget::QWidget;

  /// Paints the plot over `area` of `painter` (the screen, an image or an SVG generator).
  virtual void paintPlot(QPainter& painter, const QRectF& area) const = 0;

  /// Writes the plot at `size` (logical pixels) as SVG if `path` ends in .svg, as PNG (2× resolution)
  /// otherwise; false if the file could not be written.
  bool exportTo(const QString& path, QSize size) const;

 protected:
  void paintEvent(QPaintEvent* event) override;
};

/// The SFE scatter: one point per sample with SFE entries, two chosen components, coloured by cluster or
/// region. Left drag draws a lasso, a click picks the nearest sample (Shift adds to the selection), the wheel
/// zooms about the cursor, right or middle drag pans, a double click fits.
class SfeScatter : public PlotWidget {
  Q_OBJECT

 public:
  enum class Colouring { Cluster, Region };
  /// Components: the SFE coordinates λᵢᵗ ψᵢ themselves. Principal: the principal axes of the SFE rows as
  /// k-means sees them (scaled to unit length when `spectral.row_normalise` is on); the raw coordinates are
  /// heavy-tailed (a few low-degree samples far out), the principal axes spread the clusters apart.
  enum class Projection { Components, Principal };

  explicit SfeScatter(QWidget* parent = nullptr);

  /// A null `spectral` clears the plot. `regions` may be null (then colouring by region shows grey).
  void setData(std::shared_ptr<const core::SpectralResult> spectral, std::shared_ptr<const core::RegionResult> regions);
  [[nodiscard]] bool hasData() const { return m_spectral != nullptr; }
  /// `unitRows`: project the rows scaled to unit length (Principal only).
  void setProjection(Projection projection, bool unitRows);
  /// Columns of the projection shown on the x and y axes (0-based); the view is fitted.
  void setComponents(int x, int y);
  /// Number of axes of the projection, and the name of axis `k` (for the axis title and the choosers).
  [[nodiscard]] int axisCount() const { return static_cast<int>(m_coordinates.cols()); }
  [[nodiscard]] QString axisName(int k) const;
  [[nodiscard]] QString axisTitle(int k) const;
  void setColouring(Colouring colouring);
  /// Samples drawn emphasised (the others fade); empty for none.
  void setHighlighted(std::vector<int> samples);
  /// Zooms to the extent of the plotted samples.
  void fitView();

  /// Where `sample` is drawn, in this widget's coordinates; (-1, -1) if it is not plotted or out of view.
  [[nodiscard]] QPointF samplePosition(int sample) const;
  /// The plotted sample nearest to `pos` within `radius` pixels, -1 for none.
  [[nodiscard]] int sampleAt(QPointF pos, double radius) const;
  /// Samples without SFE entries (no off-diagonal SCM entry): they sit at the origin and are not plotted.
  [[nodiscard]] int unplottedCount() const { return m_unplotted; }

  void paintPlot(QPainter& painter, const QRectF& area) const override;
  [[nodiscard]] QSize sizeHint() const override { return {400, 320}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {220, 180}; }

 signals:
  /// The user picked these samples (sorted); `extend` asks to add them to the current selection.
  void samplesPicked(const std::vector<int>& samples, bool extend);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  struct Layout;
  [[nodiscard]] Layout layout(const QRectF& area) const;
  [[nodiscard]] int labelOf(int sample) const;
  [[nodiscard]] QColor colourOf(int label) const;  ///< a label's colour as the 3D view gives it
  [[nodiscard]] std::vector<int> legendLabels() const;
  [[nodiscard]] QString legendName(int label) const;
  void rebuildCoordinates();
  void rebuildPoints();
  void showToolTip(QPointF pos, const QPoint& globalPos);

  std::shared_ptr<const core::SpectralResult> m_spectral;
  std::shared_ptr<const core::RegionResult> m_regions;
  int m_xComponent = 0;
  int m_yComponent = 1;
  Colouring m_colouring = Colouring::Cluster;
  Projection m_projection = Projection::Components;
  bool m_unitRows = false;
  Eigen::MatrixXd m_coordinates;       ///< #M by axes: the projected embedding (zero rows: not plotted)
  std::vector<double> m_axisVariance;  ///< Principal: share of the variance along each axis
  std::vector<int> m_plotted;          ///< sample indices with SFE entries
  std::vector<QPointF> m_points;       ///< their (x, y) in data coordinates
  std::vector<char> m_highlighted;     ///< per sample
  bool m_anyHighlighted = false;
  int m_unplotted = 0;
  QRectF m_view;  ///< visible data range: left = x min, top = y min, width and height > 0

  enum class Drag { None, Lasso, Pan };
  Drag m_drag = Drag::None;
  QPolygonF m_lasso;  ///< widget coordinates
  QPointF m_lastPan;
};

/// The spectrum behind the cluster count: on top, the leading eigenvalues of the self-tuning affinity (the
/// eigengap at the chosen count K marked) with the SCM eigenvalues that weight the SFE; below, the automatic
/// method's score per candidate count (alignment quality or eigengap), K highlighted.
class SpectrumPlot : public PlotWidget {
  Q_OBJECT

 public:
  explicit SpectrumPlot(QWidget* parent = nullptr);

  /// A null `spectral` clears the plot; `method` names the criterion of `spectral->countScores`.
  void setData(std::shared_ptr<const core::SpectralResult> spectral, core::ClusterCount method);
  [[nodiscard]] bool hasData() const { return m_spectral != nullptr; }

  void paintPlot(QPainter& painter, const QRectF& area) const override;
  [[nodiscard]] QSize sizeHint() const override { return {400, 300}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {220, 200}; }

 protected:
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  struct Layout;
  [[nodiscard]] Layout layout(const QRectF& area) const;

  std::shared_ptr<const core::SpectralResult> m_spectral;
  core::ClusterCount m_method = core::ClusterCount::SelfTuning;
};

/// The correspondence-rate curve of a scoring against a ground truth (Kim et al. 2010 / SHREC): the share of
/// evaluated samples whose error is within ε, for ε relative to the bounding-box diagonal and, for meshes, to
/// √area; the rates at the report thresholds (5%, 10%) marked. Hovering reads the curve off at the cursor.
class RateCurvePlot : public PlotWidget {
  Q_OBJECT

 public:
  explicit RateCurvePlot(QWidget* parent = nullptr);

  /// A null `evaluation` clears the plot; `message` is then drawn in its place (e.g. what is missing).
  void setData(std::shared_ptr<const core::CorrespondenceEvaluation> evaluation, const QString& message = {});
  [[nodiscard]] const std::shared_ptr<const core::CorrespondenceEvaluation>& data() const { return m_evaluation; }
  /// The report thresholds marked on the curve (default 0.05 and 0.10, as core::EvaluationOptions).
  void setMarkers(double first, double second);

  void paintPlot(QPainter& painter, const QRectF& area) const override;
  [[nodiscard]] QSize sizeHint() const override { return {400, 280}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {220, 180}; }

 protected:
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  struct Layout;
  [[nodiscard]] Layout layout(const QRectF& area) const;

  std::shared_ptr<const core::CorrespondenceEvaluation> m_evaluation;
  QString m_message;
  double m_firstMarker = 0.05;
  double m_secondMarker = 0.10;
};

}  // namespace symskel::gui
