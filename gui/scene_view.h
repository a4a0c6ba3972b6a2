// The studio's central 3D view of the Document: the cloud (coloured by region, cluster, SDF, partner distance,
// error against a ground truth, input colour or plain), the refined skeleton (branches, junctions, terminals), the node
// pairs of the layer the Document chooses, the point-level symmetric map and the selection. Clicking a node or a point
// selects it in the Document; every change signal of the Document rebuilds only the parts it touches. In the "Move
// joints" mode the view shows the input skeleton and a left drag on one of its nodes moves it (one undoable Document
// edit). In the "Paint hole" mode (the Completion panel) a left drag paints the cloud's points under a brush, Shift
// erases, Ctrl drags a rubber band; the painted points, the completion's preview and its node pairs are overlays.
#pragma once

#include "document.h"
#include "legend_widget.h"
#include "point_inspection.h"

#include <vtkSmartPointer.h>

#include <QColor>
#include <QElapsedTimer>
#include <QImage>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <QWidget>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

class QAction;
class QActionGroup;
class QRubberBand;
class QTimer;
class vtkActor;
class vtkAxesActor;
class vtkCamera;
class vtkGlyph3DMapper;
class vtkOrientationMarkerWidget;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace symskel::core {
class PointIndex;
}

namespace symskel::gui {

class VtkView;

/// What the Completion panel shows over the cloud (all empty: nothing).
struct CompletionOverlay {
  std::vector<int> paintedPoints;   ///< cloud point indices of the painted holes (highlighted)
  std::vector<core::Vec3> preview;  ///< the new points of the preview (a distinct colour)
  std::vector<core::Vec3> sources;  ///< the node pairs used, source n_s ...
  std::vector<core::Vec3> targets;  ///< ... and target n_t (the same length)
};

/// What the cloud's colours show.
/// Error: each sample's normalised error against the ground truth (Document::evaluation).
/// Synthesized: the points added by completion (Inputs::synthesized) against the scanned ones.
enum class ColourMode { Plain, InputColour, Region, Cluster, Sdf, PartnerDistance, Error, Synthesized };

/// The toggleable layers of the view.
enum class SceneLayer { Cloud, Skeleton, NodePairs, PointMap, Legend, Axes };

/// Camera directions of the standard views (the camera looks along the named axis).
enum class StandardView { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ };

class SceneView : public QWidget {
  Q_OBJECT

 public:
  /// At most this many node-pair lines are drawn (evenly subsampled), and point-map lines.
  static constexpr std::size_t kMaxPairLines = 5000;
  static constexpr std::size_t kMaxMapLines = 300;
  /// Clouds larger than this are drawn from a random subset while the camera moves (and while a run is under way):
  /// at most this many points, fewer where the frames take longer than kInteractiveFrameMs (the point budget
  /// adapts to the machine: a software renderer draws about half of them, a GPU all), never fewer than
  /// kMinInteractionPoints. A frame is timed from the main renderer's start to the end of its drawing (the overlay
  /// and the buffer swap are not counted).
  static constexpr std::size_t kInteractionPoints = 200000;
  static constexpr std::size_t kMinInteractionPoints = 25000;
  static constexpr double kInteractiveFrameMs = 40;

  explicit SceneView(Document* doc, QWidget* parent = nullptr);
  ~SceneView() override;

  // ---- actions for the main window's View menu and toolbar ----------------------------------------------
  /// Reset and fit view, the six standard views, parallel projection, background colour, gradient, larger /
  /// smaller / automatic point size (separator actions between the groups; short icon texts for a toolbar).
  [[nodiscard]] QList<QAction*> viewActions() const { return m_viewActions; }
  /// One checkable action per SceneLayer, in the enum's order.
  [[nodiscard]] QList<QAction*> layerActions() const { return m_layerActions; }
  /// One checkable, exclusive action per ColourMode, in the enum's order (disabled while unavailable).
  [[nodiscard]] QList<QAction*> colourModeActions() const { return m_colourModeActions; }
  [[nodiscard]] QActionGroup* colourModeGroup() const { return m_colourModeGroup; }
  /// "Move joints" (checkable, G), for the Skeleton menu and the view's toolbar: see setMovingJoints.
  [[nodiscard]] QAction* moveJointsAction() const { return m_moveJointsAction; }
  /// "Paint Hole" (checkable, B), for the Completion panel and the view's toolbar: see setPaintingHoles.
  [[nodiscard]] QAction* paintHoleAction() const { return m_paintHoleAction; }

  // ---- painting holes (completion, §4.6) ---------------------------------------------------------------
  /// In this mode a left press or drag paints the cloud's points within the brush radius of the front-most point
  /// under the cursor (Shift: erases them), and a left drag with Ctrl selects the points inside the dragged
  /// rectangle (through the shape); each stroke emits holePainted. Other buttons still move the camera. Turns
  /// the joints mode off, and the other way round.
  [[nodiscard]] bool isPaintingHoles() const { return m_paintingHoles; }
  void setPaintingHoles(bool on);
  /// Brush radius as a fraction of the cloud's bounding-box diagonal (default 0.03).
  [[nodiscard]] double brushRadius() const { return m_brushRadius; }
  void setBrushRadius(double fractionOfDiagonal);
  /// The brush's stroke at a widget position (logical pixels): the points within the brush radius of the
  /// front-most cloud point under it, sorted; empty if no point is under it. What a press or drag paints.
  [[nodiscard]] std::vector<int> pointsUnderBrush(const QPointF& widgetPosition) const;
  /// Cloud points drawn inside a widget rectangle (logical pixels), sorted: what a rubber band selects.
  [[nodiscard]] std::vector<int> pointsInRectangle(const QRectF& widgetRectangle) const;
  /// Paints (or erases) as a brush stroke at the widget position would; false if no point was under it.
  bool paintAt(const QPointF& widgetPosition, bool erase = false);
  /// Selects as a rubber band over the rectangle would.
  void paintRectangle(const QRectF& widgetRectangle, bool erase = false);
  void setCompletionOverlay(CompletionOverlay overlay);
  [[nodiscard]] const CompletionOverlay& completionOverlay() const { return m_completion; }

  // ---- inspecting points and measuring --------------------------------------------------------------------
  /// A click on the cloud inspects the front-most point under the cursor: a card in the view's bottom-right corner
  /// gives its index, coordinates and region, its detected partner and the distance to it, and with a ground
  /// truth the true partner and the error (inspectPoint); the point (white), its partner (cyan) and true partner
  /// (green) are marked, with lines to them. Resting the mouse on a point shows the same as a tooltip.
  [[nodiscard]] int inspectedPoint() const { return m_inspected; }
  /// Inspects a cloud point (-1 or out of range: the card goes).
  void setInspectedPoint(int point);
  [[nodiscard]] PointInspection inspection() const;
  /// "Measure" (checkable, D): clicks on the cloud pick the two ends of a distance, shown as a yellow line and on
  /// the card in the cloud's units and in % of the bounding-box diagonal; a third click starts a new one, Esc
  /// clears it. Turns the joints and paint modes off, and the other way round.
  [[nodiscard]] QAction* measureAction() const { return m_measureAction; }
  [[nodiscard]] bool isMeasuring() const { return m_measuring; }
  void setMeasuring(bool on);
  /// The measured points (0, 1 or 2 cloud point indices).
  [[nodiscard]] const std::vector<int>& measuredPoints() const { return m_measured; }
  /// Adds an end of the distance (as a click in the measure mode does); a third point starts a new distance.
  void addMeasuredPoint(int point);
  /// What the card in the bottom-right corner shows (empty title: no card).
  [[nodiscard]] const LegendContent& inspectorCard() const { return m_inspector->content(); }
  /// The front-most cloud point drawn under a widget position (logical pixels), -1 for none.
  [[nodiscard]] int cloudPointAt(const QPointF& widgetPosition) const;
  /// The hover tooltip's text for a cloud point (the card's lines), empty for none.
  [[nodiscard]] QString pointTooltip(int point) const;

  // ---- moving joints -----------------------------------------------------------------------------------
  /// In this mode the view draws the input skeleton (the nodes an edit can move, not the refined ones) and a left
  /// press on one of its nodes drags it in the plane through the node facing the camera: the node and its bones
  /// follow the mouse, Esc cancels, the release moves it with one Document::moveSkeletonNode (undoable, re-runs
  /// the detection). A press elsewhere, and every other button, still moves the camera.
  [[nodiscard]] bool isMovingJoints() const { return m_movingJoints; }
  void setMovingJoints(bool on);
  /// The input skeleton node being dragged, or -1.
  [[nodiscard]] int draggedNode() const { return m_drag ? m_drag->node : -1; }
  /// Where the dragged node is drawn now (the start position until the mouse moved beyond VtkView::kClickSlop).
  [[nodiscard]] std::optional<core::Vec3> draggedPosition() const;

  // ---- view settings ------------------------------------------------------------------------------------
  [[nodiscard]] ColourMode colourMode() const { return m_colourMode; }
  void setColourMode(ColourMode mode);
  /// The mode's user-visible name (translated), e.g. "Region".
  [[nodiscard]] QString colourModeName() const;
  /// False while the result (or the cloud) lacks what the mode shows; the cloud is then drawn plain.
  [[nodiscard]] bool isColourModeAvailable(ColourMode mode) const;

  [[nodiscard]] bool isLayerVisible(SceneLayer layer) const;
  void setLayerVisible(SceneLayer layer, bool visible);

  /// The cloud's point size in pixels as drawn; setPointSize(0) chooses it from the point count and view size.
  [[nodiscard]] double pointSize() const;
  void setPointSize(double pixels);
  [[nodiscard]] QColor backgroundColour() const { return m_background; }
  void setBackgroundColour(const QColor& colour);
  [[nodiscard]] bool isGradientBackground() const { return m_gradient; }
  void setGradientBackground(bool on);
  [[nodiscard]] bool isParallelProjection() const;
  void setParallelProjection(bool on);

  /// Fits the camera to the scene, keeping its direction.
  void fitView();
  /// The default three-quarter view of the whole scene.
  void resetCamera();
  void setStandardView(StandardView view);

  // ---- output, sessions, tests ---------------------------------------------------------------------------
  /// The 3D view's pixels with the legend drawn over them.
  [[nodiscard]] QImage screenshot();
  bool saveScreenshot(const QString& pngPath);
  /// The 3D view rendered at `scale` (1 … 4) times its size, the legend and the point card drawn over it at the
  /// same scale; with `transparent` the background is left out (alpha 0; the picture is rendered on black and on
  /// white and each pixel's coverage read from the difference, so anti-aliased edges keep their partial alpha).
  /// The orientation axes are left out above scale 1 (VTK would tile them).
  [[nodiscard]] QImage renderImage(int scale, bool transparent);
  /// Camera (position, focal point, view up, parallel and its scale, view angle), colour mode, layers, point
  /// size, background. Applied to the camera after the next load when inputs are still loading.
  [[nodiscard]] QJsonObject viewState() const;
  void setViewState(const QJsonObject& state);

  /// Frame times of the view (the scripted mode's --frame-times): `frames` frames while the camera turns once
  /// around its view-up axis, drawn as during a mouse rotation (clouds above kInteractionPoints from the subset),
  /// then `frames` still frames. Each frame is rendered and read back (grabImage), so these are upper bounds.
  struct FrameTimes {
    int frames = 0;
    double rotatingMeanMs = 0, rotatingMaxMs = 0;
    double rotatingSettledMeanMs = 0;  ///< over the second half of the turning frames (the budget adapted)
    double stillMeanMs = 0, stillMaxMs = 0;
    std::size_t points = 0, pointsWhileRotating = 0;
  };
  [[nodiscard]] FrameTimes measureFrameTimes(int frames);

  /// Increases with every rebuild of the scene's content (tests wait for it; `rendered` follows).
  [[nodiscard]] int sceneSerial() const { return m_sceneSerial; }
  [[nodiscard]] const LegendContent& legend() const { return m_legend->content(); }
  /// Node-pair lines drawn and in the shown layer (the legend's "showing 5,000 of 12,345").
  [[nodiscard]] std::size_t pairLinesDrawn() const { return m_pairLinesDrawn; }
  [[nodiscard]] std::size_t pairLinesTotal() const { return m_pairLinesTotal; }
  /// Widget coordinates (logical pixels) where `world` is drawn, for tests that click on a node.
  [[nodiscard]] QPointF widgetPosition(const core::Vec3& world) const;
  /// The colour point `point` of the cloud is drawn in (invalid without a cloud or out of range), for tests.
  [[nodiscard]] QColor pointColour(std::size_t point) const;
  /// Selects what is under the widget position, as a click there would.
  void pickAt(const QPointF& widgetPosition);
  [[nodiscard]] VtkView* vtkView() const { return m_view; }
  /// False while a cloud of more than kInteractionPoints is drawn from its subset: during a mouse rotation, and from a
  /// parameter change until kFullDetailDelayMs after its run ends (a slider drag stays thinned and fast).
  [[nodiscard]] bool drawsFullDetail() const { return !m_thinned; }
  /// Draws the whole cloud now (screenshots, the end of a benchmark).
  void showFullDetail();
  static constexpr int kFullDetailDelayMs = 250;

 signals:
  /// A frame of the 3D view reached the screen.
  void rendered();
  void colourModeChanged(ColourMode mode);
  /// A line for the status bar (translated): what the joints mode expects, why a move did not apply.
  void statusMessage(const QString& message);
  /// A brush stroke or rubber band of the paint mode: these cloud points (sorted) are to be added to the hole
  /// being painted, or removed from it when `erase`.
  void holePainted(const std::vector<int>& points, bool erase);

 protected:
  void resizeEvent(QResizeEvent* event) override;
  /// The joints mode's mouse and Esc handling on the VTK widget, ahead of the camera interactor.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void createActions();
  void setUpScene();

  void onInputsChanged();
  /// Everything drawn from the result: the point → sample map, skeleton, bounds, colours, pairs, map, selection.
  void rebuildFromResult();
  void onResultChanged();
  void onSelectionChanged();
  void onShownPairsChanged();
  void onEvaluationChanged();

  /// True if the result's samples and surface map belong to the loaded cloud.
  [[nodiscard]] bool resultFitsCloud() const;
  /// True if the result's refined skeleton was refined from the loaded skeleton (its first nodes are the input's).
  [[nodiscard]] bool resultFitsSkeleton() const;
  void rebuildCloudGeometry();
  void updatePointToSample();
  void recolourCloud();
  void rebuildSkeleton();
  /// Polydata of the nodes and bones of m_skeleton (with m_topology).
  void drawSkeleton();
  void rebuildPairs();
  void rebuildPointMap();
  void rebuildSelection();
  void updateLegend();
  void updateActionStates();
  void sceneChanged();
  void applyPointSize();
  void applyBackground();

  void pick(const QPoint& displayPosition);
  /// The card of the inspected point or the measured distance, and their markers and lines.
  void updateInspector();
  /// The card's content for an inspection (title empty when there is nothing to show).
  [[nodiscard]] LegendContent inspectionContent(const PointInspection& inspection) const;
  void showHoverTooltip();
  /// The status line of a picked point in the Error colouring: its sample's detected and true partners and error.
  void describeError(std::size_t point);
  /// The drawn skeleton node under a display position, or -1.
  [[nodiscard]] int nodeAt(const QPointF& displayPosition) const;

  /// A node drag of the joints mode, from the press to the release or Esc.
  struct NodeDrag {
    int node = -1;            ///< input skeleton node
    core::Vec3 start;         ///< its position at the press
    core::Vec3 normal;        ///< of the drag plane: the camera's direction of projection at the press
    core::Vec3 grab;          ///< where the press's ray met the drag plane (the node follows it, no jump)
    QPointF pressPosition;    ///< widget coordinates
    bool moved = false;       ///< the mouse went beyond the click slop
    core::Skeleton skeleton;  ///< the input skeleton with the node where it is dragged: what is drawn
  };
  /// Starts a drag if a node is under the widget position; false (nothing changes) otherwise.
  bool beginNodeDrag(const QPointF& widgetPosition);
  void updateNodeDrag(const QPointF& widgetPosition);
  /// Ends the drag; `commit` moves the node in the Document if the mouse moved, otherwise the view is restored.
  void finishNodeDrag(bool commit);
  /// Where the ray under the widget position meets the drag plane (none if parallel to it).
  [[nodiscard]] std::optional<core::Vec3> dragPlanePoint(const QPointF& widgetPosition) const;
  /// Open hand over a node in the joints mode, the default cursor elsewhere.
  void updateHoverCursor(const QPointF& widgetPosition);
  /// The paint mode's mouse handling (eventFilter); true if the event was taken.
  bool handlePaintModeEvent(QEvent* event);
  void rebuildCompletionOverlay();
  /// True while the completion overlay shows painted points or a preview: the cloud is then drawn in greys.
  [[nodiscard]] bool completionBackdrop() const;
  void onStartInteraction();
  void onEndInteraction();
  /// Switches the cloud's actor between its subset (flat squares, slightly larger) and the whole cloud.
  void setThinned(bool thinned);
  void onEndRender();         ///< times a thinned frame and adapts m_interactionBudget
  void restartFrameTiming();  ///< a new run of frame times (interaction started, budget changed)
  void onStartRender();

  [[nodiscard]] double nodeRadius() const;
  /// Bounds of the cloud and the skeleton (xmin > xmax when empty), kept up to date by the rebuilds.
  void updateBounds();

  Document* m_doc;
  VtkView* m_view = nullptr;
  LegendWidget* m_legend = nullptr;

  QList<QAction*> m_viewActions;
  QList<QAction*> m_layerActions;
  QList<QAction*> m_colourModeActions;
  QActionGroup* m_colourModeGroup = nullptr;
  QAction* m_parallelAction = nullptr;
  QAction* m_gradientAction = nullptr;
  QAction* m_moveJointsAction = nullptr;
  QAction* m_paintHoleAction = nullptr;
  QAction* m_measureAction = nullptr;

  ColourMode m_colourMode = ColourMode::Region;
  std::array<bool, 6> m_layerVisible{true, true, true, false, true, true};
  double m_pointSize = 0;  ///< 0: automatic
  QColor m_background{40, 46, 58};
  bool m_gradient = true;
  std::optional<QJsonObject> m_pendingCamera;  ///< from setViewState while inputs were loading

  // The cloud as drawn: full geometry and the subset shown while the camera moves.
  std::shared_ptr<const core::PipelineInputs> m_inputs;
  std::vector<int> m_interactionSubset;  ///< a seeded random order: its first m_interactionBudget points are drawn
  std::size_t m_interactionBudget = kInteractionPoints;  ///< kept across clouds: it measures the machine
  double m_thinnedFrameMs = 0;                           ///< frames drawn thinned since the budget last changed
  int m_thinnedFrames = 0;
  bool m_skipNextFrameTime = true;
  vtkSmartPointer<vtkPolyData> m_cloudFull;
  vtkSmartPointer<vtkPolyData> m_cloudSubset;
  std::vector<int> m_pointToSample;  ///< #points nearest FPS sample, empty without a usable sampling
  std::shared_ptr<const core::SamplingStage> m_sampling;
  int m_colouredRegion = -1;

  // The skeleton drawn, and what it was built from (to rebuild only on change).
  std::shared_ptr<const void> m_skeletonSource;
  const core::Skeleton* m_skeleton = nullptr;  ///< what m_skeletonSource holds
  const core::SkeletonTopology* m_topology = nullptr;
  core::SkeletonTopology m_inputTopology;  ///< topology of the input skeleton, drawn before a result exists

  vtkSmartPointer<vtkRenderer> m_overlay;  ///< layer 1: skeleton, lines and selection, drawn over the cloud
  vtkSmartPointer<vtkActor> m_cloudActor;
  vtkSmartPointer<vtkPolyDataMapper> m_cloudMapper;
  vtkSmartPointer<vtkActor> m_bonesActor;
  std::array<vtkSmartPointer<vtkActor>, 3> m_nodeActors;  ///< ordinary, junction, terminal glyphs
  std::array<vtkSmartPointer<vtkGlyph3DMapper>, 3> m_nodeMappers;
  std::array<vtkSmartPointer<vtkPolyData>, 3> m_nodeData;
  std::array<std::vector<int>, 3> m_nodeIds;  ///< skeleton node of each glyph
  vtkSmartPointer<vtkActor> m_pairsActor;
  vtkSmartPointer<vtkActor> m_mapActor;
  vtkSmartPointer<vtkActor> m_selectedNodesActor;
  vtkSmartPointer<vtkGlyph3DMapper> m_selectedNodesMapper;
  vtkSmartPointer<vtkActor> m_selectedPairActor;
  vtkSmartPointer<vtkActor> m_regionPairsActor;  ///< a few point pairs of the selected region
  /// The last result colouring of this cloud and its legend, shown dimmed while the next result is computed.
  std::vector<std::array<std::uint8_t, 3>> m_staleColours;  ///< vtk_adapter.h's Rgb, per point
  ColourMode m_staleMode = ColourMode::Plain;
  LegendContent m_staleLegend;
  ColourMode m_staleLegendMode = ColourMode::Plain;  ///< the mode m_staleLegend describes
  bool m_showingStale = false;
  vtkSmartPointer<vtkActor> m_selectedSamplesActor;
  vtkSmartPointer<vtkAxesActor> m_axes;
  vtkSmartPointer<vtkOrientationMarkerWidget> m_axesWidget;
  std::array<unsigned long, 4> m_observers{};
  QElapsedTimer m_renderClock;  ///< started by onStartRender

  std::size_t m_pairLinesDrawn = 0;
  std::size_t m_pairLinesTotal = 0;
  std::size_t m_mapLinesDrawn = 0;
  std::size_t m_mapLinesTotal = 0;
  int m_sceneSerial = 0;
  std::array<double, 6> m_bounds{1, -1, 1, -1, 1, -1};
  double m_cloudDiagonal = 0;
  bool m_skeletonMismatch = false;
  QString m_refusal;  ///< the last refused input (Document::inputRefused), until the inputs change  ///< the skeleton's
                      ///< box is far off the cloud's or of another size
  bool m_cameraFitted = false;
  bool m_movingJoints = false;
  std::optional<NodeDrag> m_drag;

  bool m_paintingHoles = false;
  double m_brushRadius = 0.03;
  bool m_stroking = false;  ///< a brush stroke is under way (left button down)
  bool m_strokeErases = false;
  QPointF m_lastStroke;  ///< widget position of the stroke's last dab
  QRubberBand* m_rubberBand = nullptr;
  QPointF m_bandOrigin;
  mutable std::unique_ptr<core::PointIndex> m_pointIndex;  ///< over m_inputs->cloud, built at the first stroke
  CompletionOverlay m_completion;

  int m_inspected = -1;
  bool m_measuring = false;
  std::vector<int> m_measured;
  LegendWidget* m_inspector = nullptr;              ///< the card in the bottom-right corner
  vtkSmartPointer<vtkActor> m_inspectMarkersActor;  ///< overlay: the point, its partners, the measured ends
  vtkSmartPointer<vtkActor> m_inspectLinesActor;    ///< overlay: lines to the partners, the measured distance
  QTimer* m_hoverTimer = nullptr;
  bool m_thinned = false;      ///< the cloud is drawn from m_cloudSubset
  bool m_interacting = false;  ///< a mouse rotation is under way
  QTimer* m_fullDetailTimer = nullptr;
  QPointF m_hoverPosition;                           ///< widget position where the mouse rests
  vtkSmartPointer<vtkActor> m_paintedActor;          ///< base layer: depth-tested against the cloud
  vtkSmartPointer<vtkActor> m_previewActor;          ///< base layer
  vtkSmartPointer<vtkActor> m_completionPairsActor;  ///< overlay: source → target lines
  vtkSmartPointer<vtkActor> m_completionNodesActor;  ///< overlay: their end nodes
};

}  // namespace symskel::gui
