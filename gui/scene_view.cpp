#include "scene_view.h"

#include "colour_maps.h"
#include "vtk_adapter.h"
#include "vtk_view.h"

#include "symskel/core/point_index.h"
#include "symskel/core/skeleton_graph.h"

#include <Eigen/Geometry>

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageData.h>
#include <vtkInteractorObserver.h>
#include <vtkMatrix4x4.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPointData.h>
#include <vtkPointPicker.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QColorDialog>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QKeyEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QRubberBand>
#include <QTimer>
#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <random>

namespace symskel::gui {
namespace {

/// The colourings that come from a detection result (and are missing while a new one is computed).
bool isResultColouring(ColourMode mode) {
  return mode == ColourMode::Region || mode == ColourMode::Cluster || mode == ColourMode::Sdf ||
         mode == ColourMode::PartnerDistance || mode == ColourMode::Error;
}

/// Each sample's orbit: the regions' merged clusters where the result has regions, else the spectral labels (empty
/// without either).
const std::vector<int>& clusterLabels(const core::DetectionResult& result) {
  static const std::vector<int> kNone;
  if (result.regions) return result.regions->clusterOfSample;
  return result.spectral ? result.spectral->labels : kNone;
}

constexpr Rgb kPlainColour{214, 212, 204};
constexpr Rgb kPairColour{245, 245, 245};
constexpr Rgb kMapColour{110, 220, 255};
constexpr Rgb kHighlightColour{255, 40, 150};
constexpr Rgb kDimTarget{64, 70, 82};
constexpr Rgb kUnmappedColour{40, 190, 255};     ///< Error colouring: an evaluated sample without a detected partner
constexpr Rgb kSynthesizedColour{255, 150, 30};  ///< points added by completion (Synthesized colouring)
// Completion draws over a grey cloud (recolourCloud): no colour of the region palette can be taken for a hole.
constexpr Rgb kPaintedColour{200, 70, 255};         ///< the painted hole regions (violet)
constexpr Rgb kPreviewColour = kSynthesizedColour;  ///< the preview: what Accept adds, in its colour
constexpr Rgb kSourceColour{255, 90, 255};          ///< n_s of the completion's node pairs (and the lines)
constexpr Rgb kTargetColour{255, 220, 60};          ///< n_t

constexpr std::array<ColourMode, 8> kColourModes{
    ColourMode::Plain, ColourMode::InputColour,     ColourMode::Region, ColourMode::Cluster,
    ColourMode::Sdf,   ColourMode::PartnerDistance, ColourMode::Error,  ColourMode::Synthesized};
constexpr std::array<const char*, 8> kColourModeKeys{
    "plain", "input", "region", "cluster", "sdf", "partner-distance", "error", "synthesized"};
constexpr std::array<SceneLayer, 6> kLayers{SceneLayer::Cloud,    SceneLayer::Skeleton, SceneLayer::NodePairs,
                                            SceneLayer::PointMap, SceneLayer::Legend,   SceneLayer::Axes};
constexpr std::array<const char*, 6> kLayerKeys{"cloud", "skeleton", "nodePairs", "pointMap", "legend", "axes"};

Rgb rgbOf(const QColor& colour) {
  return {static_cast<std::uint8_t>(colour.red()), static_cast<std::uint8_t>(colour.green()),
          static_cast<std::uint8_t>(colour.blue())};
}

QColor qColour(Rgb rgb) { return {rgb[0], rgb[1], rgb[2]}; }

/// Mappers colour by the polydata's own RGB array (point or cell data).
void colourByArray(vtkMapper* mapper, bool cellData) {
  mapper->ScalarVisibilityOn();
  mapper->SetColorModeToDirectScalars();
  if (cellData)
    mapper->SetScalarModeToUseCellData();
  else
    mapper->SetScalarModeToUsePointData();
}

/// Points drawn as shaded spheres of `size` pixels, coloured by their own array (markerPolyData).
vtkSmartPointer<vtkActor> markerActor(vtkRenderer* renderer, double size) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  colourByArray(mapper, false);
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->SetPointSize(static_cast<float>(size));
  actor->PickableOff();
  renderer->AddActor(actor);
  return actor;
}

vtkSmartPointer<vtkActor> lineActor(vtkRenderer* renderer, double width) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  colourByArray(mapper, true);
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->SetLighting(false);
  actor->PickableOff();
  renderer->AddActor(actor);
  return actor;
}

std::size_t stableHash(const std::vector<core::Vec3>& points) {
  std::size_t hash = points.size();
  const std::size_t stride = std::max<std::size_t>(1, points.size() / 997);
  for (std::size_t i = 0; i < points.size(); i += stride)
    for (int c = 0; c < 3; ++c) hash = hash * 1000003U ^ std::hash<double>{}(points[i][c]);
  return hash;
}

bool sameCloud(const std::shared_ptr<const core::PipelineInputs>& a,
               const std::shared_ptr<const core::PipelineInputs>& b) {
  const bool aHas = a != nullptr && !a->cloud.empty();
  const bool bHas = b != nullptr && !b->cloud.empty();
  if (!aHas || !bHas) return aHas == bHas;
  if (&a->cloud == &b->cloud) return true;
  return a->cloud.size() == b->cloud.size() && a->cloud.hasColors() == b->cloud.hasColors() &&
         stableHash(a->cloud.points) == stableHash(b->cloud.points);
}

/// True if one cloud's points are the first points of the other: a completion accepted (or undone) on the same
/// scan, which keeps the camera where the user put it.
bool sameScan(const std::shared_ptr<const core::PipelineInputs>& a,
              const std::shared_ptr<const core::PipelineInputs>& b) {
  if (a == nullptr || b == nullptr || a->cloud.empty() || b->cloud.empty()) return false;
  const auto& shorter = a->cloud.size() <= b->cloud.size() ? a->cloud.points : b->cloud.points;
  const auto& longer = a->cloud.size() <= b->cloud.size() ? b->cloud.points : a->cloud.points;
  return std::equal(shorter.begin(), shorter.end(), longer.begin());
}

double autoPointSize(std::size_t count, QSize view) {
  if (count == 0) return 3;
  // Points that just close the surface of a shape filling half the view: 6.5 px for 6K points in a 1200 × 850
  // view, 1.5 px for 1M; proportional to the view's linear size.
  const double viewScale = std::sqrt(std::max(1, view.width() * view.height()) / (1200.0 * 850.0));
  const double size = 6.5 * viewScale * std::pow(6000.0 / static_cast<double>(count), 0.3);
  return std::clamp(std::round(size * 2) / 2, 1.5, 6.0);
}

QJsonArray toJson(const double* v) { return QJsonArray{v[0], v[1], v[2]}; }

bool fromJson(const QJsonValue& value, double* out) {
  const QJsonArray array = value.toArray();
  if (array.size() != 3) return false;
  for (int i = 0; i < 3; ++i) out[i] = array[i].toDouble();
  return std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]);
}

}  // namespace

SceneView::SceneView(Document* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  m_view = new VtkView(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_view);
  m_legend = new LegendWidget(this);
  m_legend->move(10, 10);
  m_legend->raise();
  m_inspector = new LegendWidget(this);
  m_inspector->hide();
  m_hoverTimer = new QTimer(this);
  m_hoverTimer->setSingleShot(true);
  m_hoverTimer->setInterval(350);
  connect(m_hoverTimer, &QTimer::timeout, this, &SceneView::showHoverTooltip);

  setUpScene();
  createActions();

  connect(m_doc, &Document::inputsChanged, this, &SceneView::onInputsChanged);
  connect(m_doc, &Document::resultChanged, this, &SceneView::onResultChanged);
  // Level of detail while tuning: from a change until a pause after its run, a large cloud is drawn thinned, so
  // that its frames do not take the cores the run needs (on software OpenGL a frame of 1M points takes longer
  // than most runs).
  m_fullDetailTimer = new QTimer(this);
  m_fullDetailTimer->setSingleShot(true);
  m_fullDetailTimer->setInterval(kFullDetailDelayMs);
  connect(m_fullDetailTimer, &QTimer::timeout, this, [this] {
    if (m_doc->isBusy() || m_interacting || !m_thinned) return;
    setThinned(false);
    m_view->scheduleRender();
  });
  connect(m_doc, &Document::busyChanged, this, [this](bool busy) {
    if (busy && m_cloudSubset) {
      m_fullDetailTimer->stop();
      setThinned(true);
    } else if (!busy && m_thinned) {
      m_fullDetailTimer->start();
    }
  });
  connect(m_doc, &Document::busyChanged, this, [this](bool busy) {
    if (busy || !m_showingStale) return;
    recolourCloud();  // the run ended without the colouring: the dimmed previous one goes
    updateLegend();
    sceneChanged();
  });
  connect(m_doc, &Document::selectionChanged, this, &SceneView::onSelectionChanged);
  connect(m_doc, &Document::shownPairsChanged, this, &SceneView::onShownPairsChanged);
  connect(m_doc, &Document::evaluationChanged, this, &SceneView::onEvaluationChanged);
  connect(m_doc, &Document::evaluationSettingsChanged, this, [this] {
    if (m_colourMode == ColourMode::Error) onEvaluationChanged();
  });
  connect(m_view, &VtkView::clicked, this, &SceneView::pick);
  connect(m_doc, &Document::inputRefused, this, [this](const QString& message) {
    m_refusal = message;  // shown in the legend until the inputs change
    updateLegend();
    sceneChanged();
  });
  connect(m_view, &QOpenGLWidget::frameSwapped, this, &SceneView::rendered);
  m_view->installEventFilter(this);
  m_view->setMouseTracking(true);  // the hover tooltip and the joints mode's cursor
  onInputsChanged();
}

SceneView::~SceneView() {
  m_view->interactor()->GetInteractorStyle()->RemoveObserver(m_observers[0]);
  m_view->interactor()->GetInteractorStyle()->RemoveObserver(m_observers[1]);
  m_view->renderer()->RemoveObserver(m_observers[2]);
  m_view->renderer()->RemoveObserver(m_observers[3]);
  m_axesWidget->SetEnabled(0);
}

// ---- set-up ---------------------------------------------------------------------------------------------

void SceneView::setUpScene() {
  vtkRenderer* base = m_view->renderer();
  vtkGenericOpenGLRenderWindow* window = m_view->renderWindow();
  // The skeleton, the pairs and the selection are drawn over the cloud (a second layer sharing the camera):
  // the skeleton lies inside the surface the points sample, and would otherwise be hidden.
  m_overlay = vtkSmartPointer<vtkRenderer>::New();
  m_overlay->SetLayer(1);
  m_overlay->InteractiveOff();
  m_overlay->SetActiveCamera(base->GetActiveCamera());
  window->SetNumberOfLayers(2);
  window->AddRenderer(m_overlay);

  m_cloudMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  colourByArray(m_cloudMapper, false);
  m_cloudMapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  m_cloudActor = vtkSmartPointer<vtkActor>::New();
  m_cloudActor->SetMapper(m_cloudMapper);
  base->AddActor(m_cloudActor);

  m_bonesActor = lineActor(m_overlay, 3.0);
  m_bonesActor->GetProperty()->SetRenderLinesAsTubes(true);
  m_bonesActor->GetProperty()->SetLighting(true);

  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetThetaResolution(18);
  sphere->SetPhiResolution(12);
  sphere->SetRadius(1.0);
  auto cube = vtkSmartPointer<vtkCubeSource>::New();
  cube->SetXLength(1.6);
  cube->SetYLength(1.6);
  cube->SetZLength(1.6);
  for (std::size_t i = 0; i < m_nodeActors.size(); ++i) {
    m_nodeData[i] = vtkSmartPointer<vtkPolyData>::New();
    m_nodeMappers[i] = vtkSmartPointer<vtkGlyph3DMapper>::New();
    m_nodeMappers[i]->SetInputData(m_nodeData[i]);
    m_nodeMappers[i]->SetSourceConnection(i == 2 ? cube->GetOutputPort() : sphere->GetOutputPort());
    m_nodeMappers[i]->SetScaleArray(kScaleArray);
    m_nodeMappers[i]->SetScaleModeToScaleByMagnitude();
    m_nodeMappers[i]->OrientOff();
    colourByArray(m_nodeMappers[i], false);
    m_nodeActors[i] = vtkSmartPointer<vtkActor>::New();
    m_nodeActors[i]->SetMapper(m_nodeMappers[i]);
    m_nodeActors[i]->GetProperty()->SetSpecular(0.3);
    m_nodeActors[i]->GetProperty()->SetSpecularPower(30);
    m_overlay->AddActor(m_nodeActors[i]);
  }

  m_pairsActor = lineActor(m_overlay, 1.5);
  m_mapActor = lineActor(m_overlay, 1.0);

  m_selectedPairActor = lineActor(m_overlay, 9.0);
  m_selectedPairActor->GetProperty()->SetRenderLinesAsTubes(true);
  m_selectedPairActor->GetProperty()->SetLighting(true);
  m_regionPairsActor = lineActor(m_overlay, 2.5);
  m_selectedNodesMapper = vtkSmartPointer<vtkGlyph3DMapper>::New();
  m_selectedNodesMapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  m_selectedNodesMapper->SetSourceConnection(sphere->GetOutputPort());
  m_selectedNodesMapper->SetScaleModeToNoDataScaling();
  colourByArray(m_selectedNodesMapper, false);
  m_selectedNodesActor = vtkSmartPointer<vtkActor>::New();
  m_selectedNodesActor->SetMapper(m_selectedNodesMapper);
  m_selectedNodesActor->PickableOff();
  m_overlay->AddActor(m_selectedNodesActor);

  auto samplesMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  colourByArray(samplesMapper, false);
  samplesMapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  m_selectedSamplesActor = vtkSmartPointer<vtkActor>::New();
  m_selectedSamplesActor->SetMapper(samplesMapper);
  m_selectedSamplesActor->GetProperty()->SetRenderPointsAsSpheres(true);
  m_selectedSamplesActor->GetProperty()->SetPointSize(11);
  m_selectedSamplesActor->PickableOff();
  m_overlay->AddActor(m_selectedSamplesActor);

  // Completion: painted points and the preview are depth-tested against the cloud (base layer), drawn a little
  // larger than its points so that they cover them; the node pairs used go over everything, like the others.
  m_paintedActor = markerActor(base, 5);
  m_previewActor = markerActor(base, 5);
  m_completionPairsActor = lineActor(m_overlay, 2.5);
  m_completionNodesActor = markerActor(m_overlay, 9);
  m_inspectLinesActor = lineActor(m_overlay, 3.0);
  m_inspectLinesActor->GetProperty()->SetRenderLinesAsTubes(true);
  m_inspectMarkersActor = markerActor(m_overlay, 13);

  m_axes = vtkSmartPointer<vtkAxesActor>::New();
  for (vtkCaptionActor2D* caption :
       {m_axes->GetXAxisCaptionActor2D(), m_axes->GetYAxisCaptionActor2D(), m_axes->GetZAxisCaptionActor2D()}) {
    caption->GetCaptionTextProperty()->SetBold(false);
    caption->GetCaptionTextProperty()->SetItalic(false);
    caption->GetCaptionTextProperty()->SetShadow(false);
  }
  m_axesWidget = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
  m_axesWidget->SetOrientationMarker(m_axes);
  m_axesWidget->SetInteractor(m_view->interactor());
  m_axesWidget->SetCurrentRenderer(base);
  m_axesWidget->SetViewport(0.0, 0.0, 0.14, 0.2);
  applyBackground();  // after the axes: it colours their letters

  m_cloudActor->SetVisibility(m_layerVisible[0]);
  m_bonesActor->SetVisibility(m_layerVisible[1]);
  for (auto& actor : m_nodeActors) actor->SetVisibility(m_layerVisible[1]);
  m_pairsActor->SetVisibility(m_layerVisible[2]);
  m_mapActor->SetVisibility(m_layerVisible[3]);
  m_axesWidget->SetEnabled(m_layerVisible[5] ? 1 : 0);
  m_axesWidget->InteractiveOff();

  vtkInteractorObserver* style = m_view->interactor()->GetInteractorStyle();
  m_observers[0] = style->AddObserver(vtkCommand::StartInteractionEvent, this, &SceneView::onStartInteraction);
  m_observers[1] = style->AddObserver(vtkCommand::EndInteractionEvent, this, &SceneView::onEndInteraction);
  m_observers[2] = base->AddObserver(vtkCommand::StartEvent, this, &SceneView::onStartRender);
  m_observers[3] = base->AddObserver(vtkCommand::EndEvent, this, &SceneView::onEndRender);
}

void SceneView::createActions() {
  auto addAction = [this](QList<QAction*>& list, const QString& text, const QString& tip, auto slot) {
    auto* action = new QAction(text, this);
    action->setToolTip(tip);
    action->setStatusTip(tip);
    connect(action, &QAction::triggered, this, slot);
    list.append(action);
    return action;
  };
  auto separator = [this](QList<QAction*>& list) {
    auto* action = new QAction(this);
    action->setSeparator(true);
    list.append(action);
  };

  QAction* reset = addAction(m_viewActions, tr("&Reset View"), tr("Show the whole scene from the default direction"),
                             [this] { resetCamera(); });
  reset->setShortcut(Qt::Key_Home);
  reset->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  addAction(m_viewActions, tr("&Fit View"), tr("Fit the whole scene into the view, keeping the direction"),
            [this] { fitView(); });
  separator(m_viewActions);
  const std::array<std::pair<StandardView, QString>, 6> views{{{StandardView::PlusX, tr("View Along +&X")},
                                                               {StandardView::MinusX, tr("View Along −X")},
                                                               {StandardView::PlusY, tr("View Along +&Y")},
                                                               {StandardView::MinusY, tr("View Along −Y")},
                                                               {StandardView::PlusZ, tr("View Along +&Z")},
                                                               {StandardView::MinusZ, tr("View Along −Z")}}};
  for (const auto& [view, text] : views)
    addAction(m_viewActions, text, tr("Look along this axis"), [this, view = view] { setStandardView(view); });
  separator(m_viewActions);
  m_parallelAction =
      addAction(m_viewActions, tr("&Parallel Projection"), tr("Orthographic instead of perspective projection"),
                [this](bool on) { setParallelProjection(on); });
  m_parallelAction->setCheckable(true);
  addAction(m_viewActions, tr("&Background Colour…"), tr("Choose the 3D view's background colour"), [this] {
    const QColor colour = QColorDialog::getColor(m_background, this, tr("Background Colour"));
    if (colour.isValid()) setBackgroundColour(colour);
  });
  m_gradientAction = addAction(m_viewActions, tr("&Gradient Background"), tr("Shade the background top to bottom"),
                               [this](bool on) { setGradientBackground(on); });
  m_gradientAction->setCheckable(true);
  m_gradientAction->setChecked(m_gradient);
  separator(m_viewActions);
  addAction(m_viewActions, tr("&Larger Points"), tr("Draw the cloud's points larger"),
            [this] { setPointSize(std::min(pointSize() + 0.5, 20.0)); });
  addAction(m_viewActions, tr("&Smaller Points"), tr("Draw the cloud's points smaller"),
            [this] { setPointSize(std::max(pointSize() - 0.5, 1.0)); });
  addAction(m_viewActions, tr("Automatic Point Size"), tr("Choose the point size from the number of points"),
            [this] { setPointSize(0); });
  // Short labels for a toolbar without icons (menus show the full text).
  const QStringList iconTexts{tr("Reset"),    tr("Fit"),      tr("+X"),       tr("−X"),       tr("+Y"),
                              tr("−Y"),       tr("+Z"),       tr("−Z"),       tr("Parallel"), tr("Background"),
                              tr("Gradient"), tr("Points +"), tr("Points −"), tr("Auto Size")};
  qsizetype next = 0;
  for (QAction* action : m_viewActions)
    if (!action->isSeparator()) action->setIconText(iconTexts[next++]);

  const std::array<QString, 6> layerNames{tr("&Cloud"),           tr("&Skeleton"), tr("Node &Pairs"),
                                          tr("Point &Map Lines"), tr("&Legend"),   tr("Orientation &Axes")};
  const std::array<QString, 6> layerTips{tr("Show the point cloud"),
                                         tr("Show the refined skeleton with its junctions and terminals"),
                                         tr("Show the node pairs of the chosen filter stage as lines"),
                                         tr("Show the point-level symmetric map as lines (subsampled)"),
                                         tr("Show the colour legend"),
                                         tr("Show the orientation axes")};
  for (std::size_t i = 0; i < kLayers.size(); ++i) {
    const SceneLayer layer = kLayers[i];
    QAction* action =
        addAction(m_layerActions, layerNames[i], layerTips[i], [this, layer](bool on) { setLayerVisible(layer, on); });
    action->setCheckable(true);
    action->setChecked(m_layerVisible[i]);
  }

  m_colourModeGroup = new QActionGroup(this);
  m_colourModeGroup->setExclusive(true);
  const std::array<QString, 8> modeNames{tr("Plain"), tr("Input Colour"),        tr("Region"), tr("Cluster"),
                                         tr("SDF"),   tr("Distance to Partner"), tr("Error"),  tr("Synthesized")};
  const std::array<QString, 8> modeTips{
      tr("One colour for every point"),
      tr("The colours stored in the cloud file"),
      tr("The symmetry region of each point's nearest sample"),
      tr("The spectral cluster (orbit) of each point's nearest sample"),
      tr("The approximate shape diameter (SDF) of each point's skeleton node"),
      tr("Distance between the nearest sample and its symmetric partner, relative to the bounding-box diagonal"),
      tr("Error of the nearest sample's detected partner against the ground truth (File ▸ Load Ground Truth…), "
         "relative to the bounding-box diagonal"),
      tr("The points added by completion (Completion panel) in orange, the scanned ones plain")};
  for (std::size_t i = 0; i < kColourModes.size(); ++i) {
    const ColourMode mode = kColourModes[i];
    QAction* action = addAction(m_colourModeActions, modeNames[i], modeTips[i], [this, mode] { setColourMode(mode); });
    action->setCheckable(true);
    action->setChecked(mode == m_colourMode);
    action->setData(QString::fromLatin1(kColourModeKeys[i]));
    m_colourModeGroup->addAction(action);
  }
  addActions(m_viewActions);

  m_moveJointsAction = new QAction(tr("Move &Joints"), this);
  m_moveJointsAction->setIconText(tr("Move Joints"));
  m_moveJointsAction->setShortcut(QKeySequence(tr("G")));
  m_moveJointsAction->setCheckable(true);
  const QString moveTip = tr("Drag the input skeleton's nodes in the 3D view (Esc cancels a drag)");
  m_moveJointsAction->setToolTip(moveTip);
  m_moveJointsAction->setStatusTip(moveTip);
  connect(m_moveJointsAction, &QAction::toggled, this, &SceneView::setMovingJoints);

  m_paintHoleAction = new QAction(tr("Paint &Hole"), this);
  m_paintHoleAction->setIconText(tr("Paint Hole"));
  m_paintHoleAction->setShortcut(QKeySequence(tr("B")));
  m_paintHoleAction->setCheckable(true);
  const QString paintTip =
      tr("Paint the region of a hole on the cloud: drag with the brush, Shift+drag erases, Ctrl+drag selects a "
         "rectangle");
  m_paintHoleAction->setToolTip(paintTip);
  m_paintHoleAction->setStatusTip(paintTip);
  connect(m_paintHoleAction, &QAction::toggled, this, &SceneView::setPaintingHoles);

  m_measureAction = new QAction(tr("&Measure"), this);
  m_measureAction->setIconText(tr("Measure"));
  m_measureAction->setShortcut(QKeySequence(tr("D")));
  m_measureAction->setCheckable(true);
  const QString measureTip =
      tr("Measure the distance between two points of the cloud: click one, then the other (Esc clears)");
  m_measureAction->setToolTip(measureTip);
  m_measureAction->setStatusTip(measureTip);
  connect(m_measureAction, &QAction::toggled, this, &SceneView::setMeasuring);
}

// ---- document signals -------------------------------------------------------------------------------------

void SceneView::onInputsChanged() {
  m_refusal.clear();
  if (m_drag) finishNodeDrag(false);  // the dragged node belongs to the skeleton that was replaced
  const auto data = m_doc->inputs().data;
  const bool cloudChanged = !sameCloud(m_inputs, data);
  const bool completedOnly = cloudChanged && sameScan(m_inputs, data);
  m_inputs = data;
  if (cloudChanged) {
    m_staleColours.clear();  // colours of another cloud
    m_pointIndex.reset();
    rebuildCloudGeometry();
    m_sampling.reset();
    m_pointToSample.clear();
    // Indices into another cloud go; on the same scan completed (or the completion undone) those that remain.
    const auto size = static_cast<int>(m_inputs != nullptr ? m_inputs->cloud.size() : 0);
    if (!completedOnly || m_inspected >= size) m_inspected = -1;
    if (!completedOnly || std::any_of(m_measured.begin(), m_measured.end(), [&](int p) { return p >= size; }))
      m_measured.clear();
  }
  rebuildFromResult();
  rebuildCompletionOverlay();
  applyPointSize();
  if ((cloudChanged && !completedOnly) || !m_cameraFitted) {
    if (m_pendingCamera && m_inputs != nullptr) {
      setViewState(QJsonObject{{"camera", *m_pendingCamera}});
      m_pendingCamera.reset();
      m_cameraFitted = true;
    } else {
      resetCamera();
    }
  }
  sceneChanged();
}

void SceneView::rebuildFromResult() {
  updatePointToSample();
  rebuildSkeleton();
  updateBounds();
  recolourCloud();
  rebuildPairs();
  rebuildPointMap();
  rebuildSelection();
  updateActionStates();
  updateLegend();
  updateInspector();
}

void SceneView::onResultChanged() {
  rebuildFromResult();
  if (!m_cameraFitted) resetCamera();
  sceneChanged();
}

void SceneView::onSelectionChanged() {
  const bool nothingSelected = m_doc->selectedNode() < 0 && !m_doc->hasSelectedPair() && m_doc->selectedRegion() < 0 &&
                               m_doc->selectedSamples().empty();
  if (nothingSelected && (m_inspected >= 0 || !m_measured.empty())) {
    // Edit ▸ Clear Selection (Esc) and a click on nothing also clear the inspected point and the distance.
    const bool measured = !m_measured.empty();
    m_inspected = -1;
    m_measured.clear();
    updateInspector();
    if (measured) emit statusMessage(QString());  // the distance's status line goes with it
  }
  if (m_doc->selectedRegion() != m_colouredRegion) recolourCloud();
  rebuildSelection();
  updateLegend();
  sceneChanged();
}

void SceneView::onShownPairsChanged() {
  rebuildPairs();
  updateLegend();
  sceneChanged();
}

void SceneView::onEvaluationChanged() {
  updateActionStates();
  updateInspector();
  if (m_colourMode != ColourMode::Error) return;
  recolourCloud();
  updateLegend();
  sceneChanged();
}

void SceneView::sceneChanged() {
  ++m_sceneSerial;
  m_view->scheduleRender();
}

// ---- consistency of the result with the inputs -------------------------------------------------------------

bool SceneView::resultFitsCloud() const {
  const core::DetectionResult& result = m_doc->result();
  if (m_inputs == nullptr || m_inputs->cloud.empty() || !result.surface || !result.sampling) return false;
  const std::size_t count = m_inputs->cloud.size();
  if (result.surface->pointToNode.size() != count) return false;
  return std::all_of(result.sampling->samples.begin(), result.sampling->samples.end(),
                     [count](int s) { return s >= 0 && static_cast<std::size_t>(s) < count; }) &&
         result.sampling->positions.size() == result.sampling->samples.size();
}

bool SceneView::resultFitsSkeleton() const {
  const core::DetectionResult& result = m_doc->result();
  if (!result.skeleton) return false;
  if (m_inputs == nullptr || m_inputs->skeleton.nodeCount() == 0) return true;
  // The refined skeleton starts with the input nodes the refinement kept (all of them unless it decimated).
  const core::RefinedSkeleton& refined = result.skeleton->refined;
  const auto& input = m_inputs->skeleton.nodes;
  if (refined.nodeOfInput.size() != input.size()) return false;
  for (std::size_t r = 0; r < refined.inputNode.size() && refined.inputNode[r] >= 0; ++r) {
    if (static_cast<std::size_t>(refined.inputNode[r]) >= input.size() ||
        refined.skeleton.nodes[r] != input[refined.inputNode[r]]) {
      return false;
    }
  }
  return true;
}

// ---- the cloud ------------------------------------------------------------------------------------------------

void SceneView::rebuildCloudGeometry() {
  m_interactionSubset.clear();
  m_cloudSubset = nullptr;
  m_thinned = false;  // the mapper takes the new whole cloud below
  if (m_inputs == nullptr || m_inputs->cloud.empty()) {
    m_cloudFull = vtkSmartPointer<vtkPolyData>::New();
    m_cloudMapper->SetInputData(m_cloudFull);
    return;
  }
  const auto& points = m_inputs->cloud.points;
  m_cloudFull = cloudPolyData(points);
  if (points.size() > kInteractionPoints) {
    // A fixed random subset (seeded: the same points every time) keeps rotation fluid on big clouds.
    std::vector<int> all(points.size());
    std::iota(all.begin(), all.end(), 0);
    std::mt19937 random(1);
    for (std::size_t i = 0; i < kInteractionPoints; ++i) {
      std::uniform_int_distribution<std::size_t> pickOne(i, all.size() - 1);
      std::swap(all[i], all[pickOne(random)]);
    }
    // Kept in the random order: any first part of it is itself a random subset (the point budget).
    m_interactionSubset.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(kInteractionPoints));
    m_cloudSubset = cloudPolyData(points, &m_interactionSubset);
    drawFirstPoints(m_cloudSubset, m_interactionBudget);
  }
  m_cloudMapper->SetInputData(m_cloudFull);
}

void SceneView::updatePointToSample() {
  const core::DetectionResult& result = m_doc->result();
  if (!resultFitsCloud()) {
    m_pointToSample.clear();
    m_sampling.reset();
    return;
  }
  if (result.sampling == m_sampling && m_pointToSample.size() == m_inputs->cloud.size()) return;
  m_sampling = result.sampling;
  // Each point takes its nearest FPS sample's labels (as the labelled PLY: core::nearestSites).
  m_pointToSample = core::nearestSites(m_inputs->cloud.points, m_sampling->positions);
}

bool SceneView::isColourModeAvailable(ColourMode mode) const {
  const core::DetectionResult& result = m_doc->result();
  const bool fits = !m_pointToSample.empty();
  switch (mode) {
    case ColourMode::Plain:
      return true;
    case ColourMode::InputColour:
      return m_inputs != nullptr && m_inputs->cloud.hasColors();
    case ColourMode::Region:
      return fits && result.regions && result.regions->regionOfSample.size() == m_sampling->samples.size();
    case ColourMode::Cluster:
      return fits && clusterLabels(result).size() == m_sampling->samples.size();
    case ColourMode::Sdf:
      return fits && result.skeleton &&
             result.surface->features.sdf.size() == result.skeleton->refined.skeleton.nodes.size();
    case ColourMode::PartnerDistance:
      return fits && result.pointMap && result.pointMap->partnerPoint.size() == m_sampling->samples.size();
    case ColourMode::Synthesized: {
      const Inputs& in = m_doc->inputs();
      return m_inputs != nullptr && in.data == m_inputs && in.synthesized.size() == m_inputs->cloud.size() &&
             in.synthesizedCount() > 0;
    }
    case ColourMode::Error: {
      // The scoring of these very samples: a partial result of a new run keeps the previous scoring meanwhile.
      const auto evaluation = m_doc->evaluation();
      return fits && evaluation && evaluation->sampling == m_sampling &&
             evaluation->figures.sampleError.size() == m_sampling->samples.size();
    }
  }
  return false;
}

void SceneView::recolourCloud() {
  m_colouredRegion = m_doc->selectedRegion();
  if (m_inputs == nullptr || m_inputs->cloud.empty()) return;
  const core::DetectionResult& result = m_doc->result();
  const auto& cloud = m_inputs->cloud;
  const std::size_t count = cloud.size();
  std::vector<Rgb> colours(count, kPlainColour);
  const bool available = isColourModeAvailable(m_colourMode);
  const bool resultColouring = isResultColouring(m_colourMode);
  // While a new result of the same cloud is computed, its colouring is not there yet: the previous one stays,
  // dimmed (the legend says "updating"), instead of a plain grey frame on every step of a slider drag.
  m_showingStale = !available && resultColouring && m_doc->isBusy() && m_staleMode == m_colourMode &&
                   m_staleLegendMode == m_colourMode && m_staleColours.size() == count;
  if (m_showingStale) {
    for (std::size_t i = 0; i < count; ++i)
      for (int c = 0; c < 3; ++c)
        colours[i][c] = static_cast<std::uint8_t>((m_staleColours[i][c] * 4 + kDimTarget[c]) / 5);
    setCloudColours(m_cloudFull, colours);
    if (m_cloudSubset) setCloudColours(m_cloudSubset, colours, &m_interactionSubset);
    return;
  }
  const ColourMode mode = available ? m_colourMode : ColourMode::Plain;

  // Per-sample colours, spread to the points through their nearest sample.
  std::vector<Rgb> sampleColours;
  switch (mode) {
    case ColourMode::Plain:
      break;
    case ColourMode::InputColour:
      std::copy(cloud.colors.begin(), cloud.colors.end(), colours.begin());
      break;
    case ColourMode::Synthesized: {
      const auto& synthesized = m_doc->inputs().synthesized;
      for (std::size_t i = 0; i < count; ++i)
        if (synthesized[i] != 0) colours[i] = kSynthesizedColour;
      break;
    }
    case ColourMode::Region:
      for (const int region : result.regions->regionOfSample)
        sampleColours.push_back(rgbOf(regionColour(result.regions->regions, region)));
      break;
    case ColourMode::Cluster:
      for (const int label : clusterLabels(result)) sampleColours.push_back(rgbOf(labelColour(label)));
      break;
    case ColourMode::Sdf: {
      const auto& sdf = result.surface->features.sdf;
      const auto [low, high] = std::minmax_element(sdf.begin(), sdf.end());
      const double range = *high - *low;
      std::vector<Rgb> nodeColours;
      for (const double value : sdf)
        nodeColours.push_back(rgbOf(sequentialColour(range > 0 ? (value - *low) / range : 0.5)));
      const auto& pointToNode = result.surface->pointToNode;
      for (std::size_t i = 0; i < count; ++i) {
        const int node = pointToNode[i];
        if (node >= 0 && static_cast<std::size_t>(node) < nodeColours.size())
          colours[i] = nodeColours[static_cast<std::size_t>(node)];
      }
      break;
    }
    case ColourMode::PartnerDistance: {
      const auto& partner = result.pointMap->partnerPoint;
      const double diagonal = std::max(m_cloudDiagonal, 1e-12);
      std::vector<double> distance(partner.size(), -1);
      double maxDistance = 0;
      for (std::size_t s = 0; s < partner.size(); ++s) {
        if (partner[s] < 0 || static_cast<std::size_t>(partner[s]) >= count) continue;
        distance[s] = (m_sampling->positions[s] - cloud.points[static_cast<std::size_t>(partner[s])]).norm() / diagonal;
        maxDistance = std::max(maxDistance, distance[s]);
      }
      for (const double d : distance)
        sampleColours.push_back(
            d < 0 ? rgbOf(labelColour(-1))
                  : rgbOf(sequentialColour(maxDistance > 0 ? d / maxDistance : 0.0, SequentialMap::Inferno)));
      break;
    }
    case ColourMode::Error: {
      const auto evaluation = m_doc->evaluation();
      const double limit = m_doc->errorColourLimit();
      const auto& error = evaluation->figures.sampleError;
      for (std::size_t s = 0; s < error.size(); ++s) {
        if (error[s] < 0) {
          sampleColours.push_back(rgbOf(labelColour(-1)));  // no true partner: not evaluated
        } else if (evaluation->detectedPartner[s] < 0) {
          sampleColours.push_back(kUnmappedColour);
        } else {  // +inf (no geodesic path within reach) saturates like any error beyond the limit
          sampleColours.push_back(rgbOf(sequentialColour(std::min(error[s] / limit, 1.0), SequentialMap::Inferno)));
        }
      }
      break;
    }
  }
  if (!sampleColours.empty())
    for (std::size_t i = 0; i < count; ++i) colours[i] = sampleColours[static_cast<std::size_t>(m_pointToSample[i])];
  if (available && resultColouring) {
    m_staleColours = colours;
    m_staleMode = mode;
  } else if (!available) {
    m_staleColours.clear();
  }

  // A selected region stands out with its mirror partner: every other point fades towards the background.
  if (m_colouredRegion >= 0 && result.regions && !m_pointToSample.empty() &&
      static_cast<std::size_t>(m_colouredRegion) < result.regions->regions.size() &&
      result.regions->regionOfSample.size() == m_sampling->samples.size()) {
    const auto& regionOfSample = result.regions->regionOfSample;
    const auto& regions = result.regions->regions;
    const int partner = static_cast<std::size_t>(m_colouredRegion) < regions.size()
                            ? regions[static_cast<std::size_t>(m_colouredRegion)].partner
                            : -1;
    for (std::size_t i = 0; i < count; ++i) {
      const int region = regionOfSample[static_cast<std::size_t>(m_pointToSample[i])];
      if (region == m_colouredRegion || (partner >= 0 && region == partner)) continue;
      for (int c = 0; c < 3; ++c)
        colours[i][c] = static_cast<std::uint8_t>((colours[i][c] * 3 + kDimTarget[c] * 7) / 10);
    }
  }
  if (completionBackdrop()) {
    // Painting a hole or previewing its fill: the cloud in greys (its shading kept), so that the hole and the new
    // points are the only colours.
    for (auto& colour : colours) {
      const int grey = (colour[0] * 30 + colour[1] * 59 + colour[2] * 11) / 100;
      const auto toned = static_cast<std::uint8_t>(70 + grey * 110 / 255);
      colour = {toned, toned, toned};
    }
  }
  setCloudColours(m_cloudFull, colours);
  if (m_cloudSubset) setCloudColours(m_cloudSubset, colours, &m_interactionSubset);
}

bool SceneView::completionBackdrop() const {
  return !m_completion.paintedPoints.empty() || !m_completion.preview.empty();
}

// ---- skeleton, pairs, map, selection ----------------------------------------------------------------------

void SceneView::rebuildSkeleton() {
  if (m_drag) {
    drawSkeleton();  // the dragged draft stays until the release, whatever result arrives meanwhile
    return;
  }
  const core::DetectionResult& result = m_doc->result();
  std::shared_ptr<const void> source;
  // The joints mode draws the input skeleton: most refined nodes are inserted ones, which no edit can move.
  if (!m_movingJoints && resultFitsSkeleton()) {
    source = result.skeleton;
  } else if (m_inputs != nullptr && m_inputs->skeleton.nodeCount() > 0) {
    source = m_inputs;
  }
  if (source == m_skeletonSource) return;
  m_skeletonSource = source;
  m_skeleton = nullptr;
  m_topology = nullptr;
  if (source == result.skeleton && source != nullptr) {
    m_skeleton = &result.skeleton->refined.skeleton;
    m_topology = &result.skeleton->topology;
  } else if (source != nullptr) {
    const core::Skeleton& input = m_inputs->skeleton;
    const bool edgesValid = std::all_of(input.edges.begin(), input.edges.end(), [&](const auto& edge) {
      return edge.first >= 0 && edge.second >= 0 && edge.first < input.nodeCount() && edge.second < input.nodeCount();
    });
    m_inputTopology = edgesValid ? core::analyseTopology(input) : core::SkeletonTopology{};
    m_skeleton = &input;
    m_topology = &m_inputTopology;
  }
  drawSkeleton();
}

void SceneView::drawSkeleton() {
  std::array<vtkSmartPointer<vtkPolyData>, 3> nodes;
  vtkSmartPointer<vtkPolyData> bones;
  if (m_skeleton != nullptr) {
    SkeletonPolyData data = skeletonPolyData(*m_skeleton, *m_topology);
    bones = data.bones;
    nodes = {data.nodes, data.junctions, data.terminals};
    m_nodeIds = {{{}, m_topology->junctions, m_topology->terminals}};
    for (int node = 0; node < m_skeleton->nodeCount(); ++node) {
      const auto n = static_cast<std::size_t>(node);
      const int degree = n < m_topology->degree.size() ? m_topology->degree[n] : 0;
      if (degree != 1 && degree < 3) m_nodeIds[0].push_back(node);
    }
  } else {
    bones = vtkSmartPointer<vtkPolyData>::New();
    for (auto& polyData : nodes) polyData = vtkSmartPointer<vtkPolyData>::New();
    m_nodeIds = {};
  }
  vtkMapper::SafeDownCast(m_bonesActor->GetMapper())->SetInputDataObject(bones);
  const double radius = nodeRadius();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    m_nodeData[i] = nodes[i];
    m_nodeMappers[i]->SetInputData(nodes[i]);
    m_nodeMappers[i]->SetScaleFactor(radius);
  }
  m_selectedNodesMapper->SetScaleFactor(radius * 3.4);  // the selected pair: boldly, not to be missed
}

double SceneView::nodeRadius() const {
  const core::DetectionResult& result = m_doc->result();
  if (m_skeleton == nullptr) return 1;
  // Joints are grab targets, the ordinary ones too; sized by the loaded skeleton, steady during a drag.
  if (m_movingJoints && m_inputs != nullptr) return 0.01 * core::boundingBox(m_inputs->skeleton.nodes).diagonal();
  const double diagonal = core::boundingBox(m_skeleton->nodes).diagonal();
  if (result.skeleton && m_skeletonSource == result.skeleton && result.skeleton->refined.spacing > 0)
    return std::clamp(0.5 * result.skeleton->refined.spacing, 0.005 * diagonal, 0.01 * diagonal);
  return 0.007 * diagonal;
}

void SceneView::rebuildPairs() {
  std::vector<core::NodePair> pairs;
  if (m_skeleton != nullptr && m_skeletonSource == m_doc->result().skeleton)
    pairs = pairsOfLayer(m_doc->result(), m_doc->shownPairs());
  m_pairLinesTotal = pairs.size();
  m_pairLinesDrawn = 0;
  auto lines = m_skeleton != nullptr ? nodePairLines(*m_skeleton, pairs, kMaxPairLines, kPairColour, &m_pairLinesDrawn)
                                     : vtkSmartPointer<vtkPolyData>::New();
  vtkMapper::SafeDownCast(m_pairsActor->GetMapper())->SetInputDataObject(lines);
}

void SceneView::rebuildPointMap() {
  const core::DetectionResult& result = m_doc->result();
  m_mapLinesDrawn = 0;
  m_mapLinesTotal = 0;
  vtkSmartPointer<vtkPolyData> lines;
  if (resultFitsCloud() && result.pointMap) {
    lines = pointMapLines(m_inputs->cloud.points, result.sampling->samples, result.pointMap->partnerPoint, kMaxMapLines,
                          kMapColour, &m_mapLinesTotal, &m_mapLinesDrawn);
  } else {
    lines = vtkSmartPointer<vtkPolyData>::New();
  }
  vtkMapper::SafeDownCast(m_mapActor->GetMapper())->SetInputDataObject(lines);
}

void SceneView::rebuildSelection() {
  std::vector<core::Vec3> nodes;
  std::vector<core::NodePair> pair;
  if (m_skeleton != nullptr) {
    auto valid = [&](int node) { return node >= 0 && node < m_skeleton->nodeCount(); };
    if (valid(m_doc->selectedNode()))
      nodes.push_back(m_skeleton->nodes[static_cast<std::size_t>(m_doc->selectedNode())]);
    const core::NodePair selected = m_doc->selectedPair();
    if (m_doc->hasSelectedPair() && valid(selected.a) && valid(selected.b)) {
      nodes.push_back(m_skeleton->nodes[static_cast<std::size_t>(selected.a)]);
      nodes.push_back(m_skeleton->nodes[static_cast<std::size_t>(selected.b)]);
      pair.push_back(selected);
    }
  }
  m_selectedNodesMapper->SetInputData(markerPolyData(nodes, kHighlightColour));
  vtkMapper::SafeDownCast(m_selectedPairActor->GetMapper())
      ->SetInputDataObject(m_skeleton != nullptr ? nodePairLines(*m_skeleton, pair, 1, kHighlightColour)
                                                 : vtkSmartPointer<vtkPolyData>::New());

  std::vector<core::Vec3> samples;
  if (resultFitsCloud()) {
    const auto& positions = m_doc->result().sampling->positions;
    for (const int s : m_doc->selectedSamples())
      if (s >= 0 && static_cast<std::size_t>(s) < positions.size())
        samples.push_back(positions[static_cast<std::size_t>(s)]);
  }
  vtkMapper::SafeDownCast(m_selectedSamplesActor->GetMapper())
      ->SetInputDataObject(markerPolyData(samples, kHighlightColour));

  // A selected region: a few of its samples joined to their counterparts (in the partner region for a pair).
  std::vector<int> regionSamples;
  std::vector<int> regionPartners;
  const core::DetectionResult& result = m_doc->result();
  const int region = m_doc->selectedRegion();
  if (resultFitsCloud() && result.regions && result.pointMap && region >= 0 &&
      static_cast<std::size_t>(region) < result.regions->regions.size()) {
    for (const int s : result.regions->regions[static_cast<std::size_t>(region)].samples) {
      if (static_cast<std::size_t>(s) >= result.pointMap->partnerPoint.size()) continue;
      regionSamples.push_back(result.sampling->samples[static_cast<std::size_t>(s)]);
      regionPartners.push_back(result.pointMap->partnerPoint[static_cast<std::size_t>(s)]);
    }
  }
  if (!regionSamples.empty()) {
    constexpr std::size_t kRegionPairLines = 24;
    vtkMapper::SafeDownCast(m_regionPairsActor->GetMapper())
        ->SetInputDataObject(
            pointMapLines(m_inputs->cloud.points, regionSamples, regionPartners, kRegionPairLines, kHighlightColour));
  } else {
    vtkMapper::SafeDownCast(m_regionPairsActor->GetMapper())->SetInputDataObject(vtkSmartPointer<vtkPolyData>::New());
  }
}

// ---- legend and actions ------------------------------------------------------------------------------------

void SceneView::updateLegend() {
  const core::DetectionResult& result = m_doc->result();
  const QLocale locale;
  LegendContent content;
  const bool hasCloud = m_inputs != nullptr && !m_inputs->cloud.empty();
  const bool available = isColourModeAvailable(m_colourMode);
  // The categorical list takes at most about half the view's height.
  const int kMaxEntries = std::clamp((height() * 2 / 5 - 120) / (m_legend->isCompact() ? 14 : 18), 3, 12);

  if (hasCloud && m_layerVisible[0]) {
    content.title = colourModeName();
    if (!available && m_showingStale) {
      // The previous result's colours stay (dimmed) while the new one is computed, with their legend.
      content = m_staleLegend;  // only the colour section was saved
      content.notes << tr("updating… (showing the previous result, dimmed)");
    } else if (!available) {
      if (m_colourMode == ColourMode::InputColour) {
        content.notes << tr("The cloud has no colours: plain");
      } else if (m_colourMode == ColourMode::Synthesized) {
        content.notes << tr("No point was synthesized (Completion panel): plain");
      } else {
        content.notes << tr("%1 not computed yet: plain").arg(colourModeName());
      }
    } else if (m_colourMode == ColourMode::Region) {
      const auto& regions = result.regions->regions;
      content.title = tr("Symmetry regions (%n), samples", "", static_cast<int>(regions.size()));
      for (const auto& region : regions) {
        if (static_cast<int>(content.entries.size()) == kMaxEntries) break;
        // "0 ↔ 1": region 0 mirrors region 1; "2 self": a self-symmetric region.
        const QString name = region.kind == core::RegionKind::Self ? tr("%1 self").arg(region.id)
                                                                   : tr("%1 ↔ %2").arg(region.id).arg(region.partner);
        content.entries.push_back({regionColour(regions, region.id),
                                   tr("%1 · %2").arg(name, locale.toString(static_cast<int>(region.samples.size()))),
                                   LegendEntry::Shape::Square});
      }
      content.moreEntries = std::max(0, static_cast<int>(regions.size()) - kMaxEntries);
      if (std::count(result.regions->regionOfSample.begin(), result.regions->regionOfSample.end(), -1) > 0)
        content.entries.push_back({labelColour(-1), tr("in no region")});
    } else if (m_colourMode == ColourMode::Cluster) {
      const auto& labels = clusterLabels(result);
      std::map<int, int> sizes;
      for (const int label : labels) ++sizes[label];
      content.title = result.regions && result.spectral && result.regions->clusterCount != result.spectral->clusterCount
                          ? tr("Orbits (%1, from %2 spectral clusters), samples")
                                .arg(result.regions->clusterCount)
                                .arg(result.spectral->clusterCount)
                          : tr("Clusters (K = %1), samples").arg(result.spectral->clusterCount);
      for (const auto& [label, size] : sizes) {
        if (static_cast<int>(content.entries.size()) == kMaxEntries) break;
        content.entries.push_back({labelColour(label), label < 0
                                                           ? tr("none · %1").arg(locale.toString(size))
                                                           : tr("%1 · %2").arg(label).arg(locale.toString(size))});
      }
      content.moreEntries = std::max(0, static_cast<int>(sizes.size()) - kMaxEntries);
    } else if (m_colourMode == ColourMode::Sdf) {
      const auto& sdf = result.surface->features.sdf;
      const auto [low, high] = std::minmax_element(sdf.begin(), sdf.end());
      content.title = tr("SDF of the skeleton node");
      content.colourBar = true;
      content.barMin = locale.toString(*low, 'g', 3);
      content.barMax = locale.toString(*high, 'g', 3);
    } else if (m_colourMode == ColourMode::PartnerDistance) {
      const auto& partner = result.pointMap->partnerPoint;
      const double diagonal = std::max(m_cloudDiagonal, 1e-12);
      double maxDistance = 0;
      for (std::size_t s = 0; s < partner.size(); ++s)
        if (partner[s] >= 0)
          maxDistance = std::max(
              maxDistance,
              (m_sampling->positions[s] - m_inputs->cloud.points[static_cast<std::size_t>(partner[s])]).norm() /
                  diagonal);
      content.title = tr("Distance to the partner (÷ diagonal)");
      content.colourBar = true;
      content.barMap = SequentialMap::Inferno;
      content.barMin = locale.toString(0.0, 'f', 2);
      content.barMax = locale.toString(maxDistance, 'f', 3);
      content.entries.push_back({labelColour(-1), tr("no partner")});
    } else if (m_colourMode == ColourMode::Error) {
      const auto evaluation = m_doc->evaluation();
      const core::CorrespondenceEvaluation& e = evaluation->figures;
      content.title = evaluation->distance == core::EvaluationDistance::MeshGeodesic
                          ? tr("Error along the mesh ÷ diagonal")
                          : tr("Error ÷ diagonal");
      content.colourBar = true;
      content.barMap = SequentialMap::Inferno;
      content.barMin = locale.toString(0.0, 'f', 2);
      content.barMax = tr("≥ %1").arg(locale.toString(m_doc->errorColourLimit(), 'f', 3));
      const std::size_t unmapped = e.evaluatedCount - e.mappedCount;
      content.entries.push_back(
          {qColour(kUnmappedColour),
           tr("no detected partner · %1").arg(locale.toString(static_cast<qulonglong>(unmapped)))});
      content.entries.push_back(
          {labelColour(-1), tr("not evaluated (no true partner) · %1")
                                .arg(locale.toString(static_cast<qulonglong>(e.sampleCount - e.evaluatedCount)))});
      content.notes << tr("rate at 5%: %1 of %2 samples")
                           .arg(locale.toString(100.0 * e.diagonal.atReport, 'f', 1) + QStringLiteral(" %"),
                                locale.toString(static_cast<qulonglong>(e.evaluatedCount)));
    } else if (m_colourMode == ColourMode::Synthesized) {
      const std::size_t added = m_doc->inputs().synthesizedCount();
      content.title = tr("Synthesized points");
      content.entries.push_back({qColour(kSynthesizedColour),
                                 tr("made by completion · %1").arg(locale.toString(static_cast<qulonglong>(added)))});
      content.entries.push_back(
          {qColour(kPlainColour),
           tr("scanned · %1").arg(locale.toString(static_cast<qulonglong>(m_inputs->cloud.size() - added)))});
    } else if (m_colourMode == ColourMode::Plain) {
      content.title.clear();
    }
    if (available && isResultColouring(m_colourMode)) {  // the colour section so far, for the dimmed view
      m_staleLegendMode = m_colourMode;
      m_staleLegend = content;
    }
  }

  if (m_skeleton != nullptr && m_layerVisible[1]) {
    content.symbols.push_back({qColour(kJunctionColour),
                               tr("junction (%n)", "", static_cast<int>(m_topology->junctions.size())),
                               LegendEntry::Shape::Disc});
    content.symbols.push_back({qColour(kTerminalColour),
                               tr("terminal (%n)", "", static_cast<int>(m_topology->terminals.size())),
                               LegendEntry::Shape::Square});
    content.symbols.push_back({labelColour(0),
                               tr("skeleton: %n branches", "", static_cast<int>(m_topology->branches.size())),
                               LegendEntry::Shape::Line});
  }
  if (m_layerVisible[2] && m_doc->shownPairs() != PairLayer::None && m_skeletonSource == result.skeleton &&
      result.skeleton) {
    const std::array<QString, 7> layerNames{tr("none"),          tr("after Similarity"), tr("after Branch"),
                                            tr("after Profile"), tr("electors"),         tr("electors' pairs"),
                                            tr("symmetric")};
    const QString name = layerNames[static_cast<std::size_t>(m_doc->shownPairs())];
    const QString count = m_pairLinesDrawn < m_pairLinesTotal
                              ? tr("showing %1 of %2")
                                    .arg(locale.toString(static_cast<qulonglong>(m_pairLinesDrawn)),
                                         locale.toString(static_cast<qulonglong>(m_pairLinesTotal)))
                              : locale.toString(static_cast<qulonglong>(m_pairLinesTotal));
    content.symbols.push_back(
        {qColour(kPairColour), tr("node pairs, %1: %2").arg(name, count), LegendEntry::Shape::Line});
  }
  if (m_layerVisible[3] && m_mapLinesTotal > 0) {
    content.symbols.push_back({qColour(kMapColour),
                               tr("point map: %1 of %2 samples")
                                   .arg(locale.toString(static_cast<qulonglong>(m_mapLinesDrawn)),
                                        locale.toString(static_cast<qulonglong>(m_mapLinesTotal))),
                               LegendEntry::Shape::Line});
  }
  if (completionBackdrop() && !content.title.isEmpty()) {
    // The colour section describes a colouring that is not on show: the cloud is grey under the completion.
    content.title = tr("Completion: the cloud in grey");
    content.entries.clear();
    content.moreEntries = 0;
    content.colourBar = false;
  }
  if (!m_completion.paintedPoints.empty())
    content.symbols.push_back({qColour(kPaintedColour),
                               tr("painted hole region: %1 points")
                                   .arg(locale.toString(static_cast<qulonglong>(m_completion.paintedPoints.size()))),
                               LegendEntry::Shape::Disc});
  if (!m_completion.preview.empty())
    content.symbols.push_back({qColour(kPreviewColour),
                               tr("completion preview: %1 new points")
                                   .arg(locale.toString(static_cast<qulonglong>(m_completion.preview.size()))),
                               LegendEntry::Shape::Disc});
  if (!m_completion.sources.empty())
    content.symbols.push_back(
        {qColour(kSourceColour),
         tr("completion: %n node pair(s) used, source → target", "", static_cast<int>(m_completion.sources.size())),
         LegendEntry::Shape::Line});
  if (result.confidence && resultFitsCloud()) {
    const core::MapConfidence& confidence = *result.confidence;
    content.notes << tr("map confidence: estimated rate %1 (neighbour distortion %2)")
                         .arg(locale.toString(confidence.score, 'f', 2),
                              locale.toString(confidence.distortion, 'f', 2));
    if (confidence.poor) {
      content.warnings << tr("Unreliable map: estimated rate %1 < %2.")
                              .arg(locale.toString(confidence.score, 'f', 2),
                                   locale.toString(result.params.confidence.warnBelow, 'f', 2))
                       << (m_doc->inputs().skeletonPath.isEmpty() ? tr("Open a skeleton file instead;")
                                                                  : tr("Check the skeleton against the cloud;"))
                       << tr("the Clusters panel lists each region's confidence.");
    }
  }
  if (m_paintingHoles) content.notes << tr("paint: drag · Shift erases · Ctrl selects a rectangle");
  if (hasCloud && !m_doc->inputs().hasSkeleton())
    content.warnings << tr("No skeleton: ▶ Detect (F5) extracts one,")
                     << tr("or open the cloud's skeleton (File ▸ Open skeleton…).");
  if (m_skeletonMismatch)
    content.warnings << tr("The skeleton does not fit the cloud (position or scale):")
                     << tr("is it this cloud's skeleton, in the same units?");
  if (!m_refusal.isEmpty())
    content.warnings << tr("Not loaded: the skeleton opened does not fit the cloud")
                     << tr("(position or size: another shape, or other units?).");
  if (m_drag) {
    content.notes << tr("moving node %1 (Esc cancels)").arg(m_drag->node);
  } else if (m_movingJoints) {
    content.notes << tr("drag a node to move it");
  }
  if (m_doc->selectedNode() >= 0) content.notes << tr("selected node %1").arg(m_doc->selectedNode());
  if (m_doc->hasSelectedPair())
    content.notes << tr("selected pair %1 – %2").arg(m_doc->selectedPair().a).arg(m_doc->selectedPair().b);
  if (m_doc->selectedRegion() >= 0) content.notes << tr("selected region %1").arg(m_doc->selectedRegion());
  if (!m_doc->selectedSamples().empty())
    content.notes << tr("%n selected samples", "", static_cast<int>(m_doc->selectedSamples().size()));
  if (hasCloud) content.notes << tr("%1 points").arg(locale.toString(static_cast<qulonglong>(m_inputs->cloud.size())));

  m_legend->setContent(std::move(content));
  m_legend->setVisible(m_layerVisible[4] && (m_inputs != nullptr));
}

void SceneView::updateActionStates() {
  for (std::size_t i = 0; i < kColourModes.size(); ++i)
    m_colourModeActions[static_cast<qsizetype>(i)]->setEnabled(isColourModeAvailable(kColourModes[i]));
}

// ---- view settings -------------------------------------------------------------------------------------------

void SceneView::setColourMode(ColourMode mode) {
  const auto index =
      static_cast<qsizetype>(std::find(kColourModes.begin(), kColourModes.end(), mode) - kColourModes.begin());
  m_colourModeActions[index]->setChecked(true);
  if (mode == m_colourMode) return;
  m_colourMode = mode;
  recolourCloud();
  updateLegend();
  sceneChanged();
  emit colourModeChanged(mode);
}

QString SceneView::colourModeName() const {
  const auto index =
      static_cast<qsizetype>(std::find(kColourModes.begin(), kColourModes.end(), m_colourMode) - kColourModes.begin());
  return m_colourModeActions[index]->text();
}

bool SceneView::isLayerVisible(SceneLayer layer) const { return m_layerVisible[static_cast<std::size_t>(layer)]; }

void SceneView::setLayerVisible(SceneLayer layer, bool visible) {
  const auto index = static_cast<std::size_t>(layer);
  m_layerActions[static_cast<qsizetype>(index)]->setChecked(visible);
  m_layerVisible[index] = visible;
  switch (layer) {
    case SceneLayer::Cloud:
      m_cloudActor->SetVisibility(visible);
      break;
    case SceneLayer::Skeleton:
      m_bonesActor->SetVisibility(visible);
      for (auto& actor : m_nodeActors) actor->SetVisibility(visible);
      break;
    case SceneLayer::NodePairs:
      m_pairsActor->SetVisibility(visible);
      break;
    case SceneLayer::PointMap:
      m_mapActor->SetVisibility(visible);
      break;
    case SceneLayer::Legend:
      break;
    case SceneLayer::Axes:
      m_axesWidget->SetEnabled(visible ? 1 : 0);
      m_axesWidget->InteractiveOff();
      break;
  }
  updateLegend();
  sceneChanged();
}

double SceneView::pointSize() const {
  return m_pointSize > 0 ? m_pointSize : autoPointSize(m_inputs != nullptr ? m_inputs->cloud.size() : 0, size());
}

void SceneView::setPointSize(double pixels) {
  m_pointSize = std::max(0.0, pixels);
  applyPointSize();
  sceneChanged();
}

void SceneView::applyPointSize() {
  // Shaded spheres only where they show: below 3 px they look like squares and cost a third more per frame.
  const double size = pointSize();
  m_cloudActor->GetProperty()->SetPointSize(static_cast<float>(m_thinned ? size * 1.6 : size));
  m_cloudActor->GetProperty()->SetRenderPointsAsSpheres(!m_thinned && size >= 3);
  m_paintedActor->GetProperty()->SetPointSize(static_cast<float>(size + 2));
  m_previewActor->GetProperty()->SetPointSize(static_cast<float>(size + 1.5));
}

void SceneView::setBackgroundColour(const QColor& colour) {
  m_background = colour;
  applyBackground();
  sceneChanged();
}

void SceneView::setGradientBackground(bool on) {
  m_gradient = on;
  m_gradientAction->setChecked(on);
  applyBackground();
  sceneChanged();
}

void SceneView::applyBackground() {
  vtkRenderer* base = m_view->renderer();
  const QColor bottom = m_background;
  const QColor top = m_background.darker(200);
  base->SetBackground(bottom.redF(), bottom.greenF(), bottom.blueF());
  base->SetBackground2(top.redF(), top.greenF(), top.blueF());
  base->SetGradientBackground(m_gradient);
  // The axis letters stay readable on a light background (the default one is dark).
  const double ink = m_background.lightnessF() > 0.6 ? 0.1 : 0.95;
  for (vtkCaptionActor2D* caption :
       {m_axes->GetXAxisCaptionActor2D(), m_axes->GetYAxisCaptionActor2D(), m_axes->GetZAxisCaptionActor2D()}) {
    caption->GetCaptionTextProperty()->SetColor(ink, ink, ink);
  }
}

bool SceneView::isParallelProjection() const {
  return m_view->renderer()->GetActiveCamera()->GetParallelProjection() != 0;
}

void SceneView::setParallelProjection(bool on) {
  m_parallelAction->setChecked(on);
  m_view->renderer()->GetActiveCamera()->SetParallelProjection(on);
  sceneChanged();
}

void SceneView::updateBounds() {
  core::BoundingBox box;
  bool any = false;
  auto include = [&](const std::vector<core::Vec3>& points) {
    if (points.empty()) return;
    const core::BoundingBox b = core::boundingBox(points);
    box = any ? core::BoundingBox{box.min.cwiseMin(b.min), box.max.cwiseMax(b.max)} : b;
    any = true;
  };
  if (m_inputs != nullptr) include(m_inputs->cloud.points);
  m_cloudDiagonal = any ? box.diagonal() : 0;
  // A skeleton of another shape, or in other units: the detection still runs, so the view says why its result
  // means nothing.
  m_skeletonMismatch =
      m_inputs != nullptr && m_skeleton != nullptr && !core::skeletonFitsCloud(*m_skeleton, m_inputs->cloud.points);
  if (m_skeleton != nullptr) include(m_skeleton->nodes);
  m_bounds = any ? std::array<double, 6>{box.min.x(), box.max.x(), box.min.y(), box.max.y(), box.min.z(), box.max.z()}
                 : std::array<double, 6>{1, -1, 1, -1, 1, -1};
}

void SceneView::fitView() {
  if (m_bounds[0] > m_bounds[1]) return;
  // Fits the bounding box's corners as the camera sees them, in width and height: fitting the box's sphere
  // (vtkRenderer::ResetCamera) leaves a compact shape small, and any fixed zoom after it cuts off an elongated
  // one seen from the side.
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  camera->OrthogonalizeViewUp();
  Eigen::Vector3d direction;
  Eigen::Vector3d up;
  camera->GetDirectionOfProjection(direction.data());
  camera->GetViewUp(up.data());
  const Eigen::Vector3d right = direction.cross(up).normalized();
  const Eigen::Vector3d centre((m_bounds[0] + m_bounds[1]) / 2, (m_bounds[2] + m_bounds[3]) / 2,
                               (m_bounds[4] + m_bounds[5]) / 2);
  const double aspect = m_view->height() > 0 ? double(m_view->width()) / m_view->height() : 1.0;
  const double tanHalfAngle = std::tan(camera->GetViewAngle() * std::numbers::pi / 360);
  constexpr double kMargin = 1.08;
  double halfHeight = 1e-9;  // of the view at the focal point, parallel projection
  double distance = 1e-9;    // from the focal point, perspective
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p(m_bounds[corner & 1], m_bounds[2 + ((corner >> 1) & 1)], m_bounds[4 + ((corner >> 2) & 1)]);
    const Eigen::Vector3d v = p - centre;
    const double extent = kMargin * std::max(std::abs(v.dot(up)), std::abs(v.dot(right)) / aspect);
    halfHeight = std::max(halfHeight, extent);
    distance = std::max(distance, extent / tanHalfAngle - v.dot(direction));
  }
  camera->SetFocalPoint(centre.data());
  const Eigen::Vector3d position = centre - distance * direction;
  camera->SetPosition(position.data());
  camera->SetParallelScale(halfHeight);
  std::array<double, 6> bounds = m_bounds;
  m_view->renderer()->ResetCameraClippingRange(bounds.data());
  sceneChanged();
}

void SceneView::resetCamera() {
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  // Three-quarter view, y up (the convention of the bundled samples and most mesh formats).
  camera->SetPosition(0.55, 0.4, 1.0);
  camera->SetViewUp(0, 1, 0);
  m_cameraFitted = m_bounds[0] <= m_bounds[1];
  fitView();
}

void SceneView::setStandardView(StandardView view) {
  // Direction, then view up: y stays up where it can, as in the default view.
  static constexpr std::array<std::array<double, 6>, 6> kViews{{
      {1, 0, 0, 0, 1, 0},
      {-1, 0, 0, 0, 1, 0},
      {0, 1, 0, 0, 0, -1},
      {0, -1, 0, 0, 0, 1},
      {0, 0, 1, 0, 1, 0},
      {0, 0, -1, 0, 1, 0},
  }};
  const auto& v = kViews[static_cast<std::size_t>(view)];
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(-v[0], -v[1], -v[2]);
  camera->SetViewUp(v[3], v[4], v[5]);
  fitView();
}

// ---- output and state -----------------------------------------------------------------------------------------

QImage SceneView::screenshot() {
  if (m_thinned && !m_interacting) showFullDetail();  // an exported picture shows the whole cloud
  m_view->scheduleRender();
  return grab().toImage();
}

bool SceneView::saveScreenshot(const QString& pngPath) { return screenshot().save(pngPath, "PNG"); }

QImage SceneView::renderImage(int scale, bool transparent) {
  if (m_thinned && !m_interacting) showFullDetail();  // an exported picture shows the whole cloud
  scale = std::clamp(scale, 1, 4);
  vtkRenderer* base = m_view->renderer();
  const bool axes = m_axesWidget->GetEnabled() != 0;
  if (scale > 1 && axes) m_axesWidget->SetEnabled(0);
  // Points and lines are sized in pixels: scaled with the picture, so that it looks as on screen.
  std::vector<std::pair<vtkProperty*, std::array<float, 2>>> sizes;
  for (vtkActor* actor :
       {m_cloudActor.GetPointer(), m_bonesActor.GetPointer(), m_pairsActor.GetPointer(), m_mapActor.GetPointer(),
        m_selectedPairActor.GetPointer(), m_regionPairsActor.GetPointer(), m_selectedSamplesActor.GetPointer(),
        m_paintedActor.GetPointer(), m_previewActor.GetPointer(), m_completionPairsActor.GetPointer(),
        m_completionNodesActor.GetPointer(), m_inspectLinesActor.GetPointer(), m_inspectMarkersActor.GetPointer()}) {
    vtkProperty* property = actor->GetProperty();
    sizes.push_back({property, {property->GetPointSize(), property->GetLineWidth()}});
    property->SetPointSize(property->GetPointSize() * static_cast<float>(scale));
    property->SetLineWidth(property->GetLineWidth() * static_cast<float>(scale));
  }
  auto capture = [&]() {
    auto filter = vtkSmartPointer<vtkWindowToImageFilter>::New();
    filter->SetInput(m_view->renderWindow());
    filter->SetScale(scale, scale);
    filter->SetInputBufferTypeToRGB();
    filter->ReadFrontBufferOff();
    filter->ShouldRerenderOn();
    filter->Update();
    vtkImageData* data = filter->GetOutput();
    int dims[3] = {0, 0, 0};
    data->GetDimensions(dims);
    QImage image(dims[0], dims[1], QImage::Format_RGB888);
    const auto* pixels = static_cast<const unsigned char*>(data->GetScalarPointer());
    for (int y = 0; y < dims[1]; ++y)  // VTK's rows run bottom to top
      std::memcpy(image.scanLine(dims[1] - 1 - y), pixels + static_cast<std::size_t>(y) * dims[0] * 3,
                  static_cast<std::size_t>(dims[0]) * 3);
    return image.convertToFormat(QImage::Format_ARGB32);
  };
  QImage image;
  if (transparent) {
    const bool gradient = base->GetGradientBackground();
    double background[3];
    base->GetBackground(background);
    base->GradientBackgroundOff();
    base->SetBackground(0, 0, 0);
    const QImage onBlack = capture();
    base->SetBackground(1, 1, 1);
    const QImage onWhite = capture();
    base->SetBackground(background);
    base->SetGradientBackground(gradient);
    image = QImage(onBlack.size(), QImage::Format_ARGB32);
    for (int y = 0; y < image.height(); ++y) {
      const auto* black = reinterpret_cast<const QRgb*>(onBlack.constScanLine(y));
      const auto* white = reinterpret_cast<const QRgb*>(onWhite.constScanLine(y));
      auto* out = reinterpret_cast<QRgb*>(image.scanLine(y));
      for (int x = 0; x < image.width(); ++x) {
        // On black c·a, on white c·a + (1 − a): the difference is 1 − a.
        const int difference = (qRed(white[x]) - qRed(black[x]) + qGreen(white[x]) - qGreen(black[x]) +
                                qBlue(white[x]) - qBlue(black[x])) /
                               3;
        const int alpha = std::clamp(255 - difference, 0, 255);
        auto unmix = [&](int c) { return alpha == 0 ? 0 : std::clamp(c * 255 / alpha, 0, 255); };
        out[x] = qRgba(unmix(qRed(black[x])), unmix(qGreen(black[x])), unmix(qBlue(black[x])), alpha);
      }
    }
  } else {
    image = capture();
  }
  for (const auto& [property, size] : sizes) {
    property->SetPointSize(size[0]);
    property->SetLineWidth(size[1]);
  }
  if (scale > 1 && axes) m_axesWidget->SetEnabled(1);
  m_view->scheduleRender();
  // The overlays Qt draws: the legend and the point card, at the same scale.
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.scale(scale * m_view->devicePixelRatioF(), scale * m_view->devicePixelRatioF());
  for (QWidget* overlay : {static_cast<QWidget*>(m_legend), static_cast<QWidget*>(m_inspector)})
    if (overlay->isVisible()) overlay->render(&painter, overlay->pos(), QRegion(), QWidget::DrawChildren);
  return image;
}

QJsonObject SceneView::viewState() const {
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  const QJsonObject cameraJson{
      {"position", toJson(camera->GetPosition())},   {"focalPoint", toJson(camera->GetFocalPoint())},
      {"viewUp", toJson(camera->GetViewUp())},       {"parallel", camera->GetParallelProjection() != 0},
      {"parallelScale", camera->GetParallelScale()}, {"viewAngle", camera->GetViewAngle()}};
  QJsonObject layers;
  for (std::size_t i = 0; i < kLayers.size(); ++i) layers[QString::fromLatin1(kLayerKeys[i])] = m_layerVisible[i];
  const auto mode = static_cast<std::size_t>(std::find(kColourModes.begin(), kColourModes.end(), m_colourMode) -
                                             kColourModes.begin());
  return {{"camera", m_pendingCamera ? *m_pendingCamera : cameraJson},
          {"colourMode", QString::fromLatin1(kColourModeKeys[mode])},
          {"layers", layers},
          {"pointSize", m_pointSize},
          {"background", m_background.name()},
          {"gradient", m_gradient}};
}

void SceneView::setViewState(const QJsonObject& state) {
  if (state.contains("colourMode")) {
    const QString key = state["colourMode"].toString();
    for (std::size_t i = 0; i < kColourModes.size(); ++i)
      if (key == QLatin1String(kColourModeKeys[i])) setColourMode(kColourModes[i]);
  }
  const QJsonObject layers = state["layers"].toObject();
  for (std::size_t i = 0; i < kLayers.size(); ++i) {
    const QString key = QString::fromLatin1(kLayerKeys[i]);
    if (layers.contains(key)) setLayerVisible(kLayers[i], layers[key].toBool());
  }
  if (state.contains("pointSize")) setPointSize(state["pointSize"].toDouble());
  if (state.contains("background")) {
    const QColor colour(state["background"].toString());
    if (colour.isValid()) setBackgroundColour(colour);
  }
  if (state.contains("gradient")) setGradientBackground(state["gradient"].toBool());
  if (state.contains("camera")) {
    const QJsonObject cameraJson = state["camera"].toObject();
    if (m_doc->isLoading() || m_inputs == nullptr) {
      // The inputs arrive after the session's view: the camera waits for them (a load resets the camera).
      m_pendingCamera = cameraJson;
    } else {
      double position[3];
      double focal[3];
      double up[3];
      if (fromJson(cameraJson["position"], position) && fromJson(cameraJson["focalPoint"], focal) &&
          fromJson(cameraJson["viewUp"], up)) {
        vtkCamera* camera = m_view->renderer()->GetActiveCamera();
        camera->SetPosition(position);
        camera->SetFocalPoint(focal);
        camera->SetViewUp(up);
        camera->SetParallelProjection(cameraJson["parallel"].toBool());
        m_parallelAction->setChecked(cameraJson["parallel"].toBool());
        if (cameraJson["parallelScale"].toDouble() > 0)
          camera->SetParallelScale(cameraJson["parallelScale"].toDouble());
        if (cameraJson["viewAngle"].toDouble() > 0) camera->SetViewAngle(cameraJson["viewAngle"].toDouble());
        camera->OrthogonalizeViewUp();
      }
    }
  }
  sceneChanged();
}

QPointF SceneView::widgetPosition(const core::Vec3& world) const {
  vtkRenderer* renderer = m_view->renderer();
  renderer->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
  renderer->WorldToDisplay();
  const double* display = renderer->GetDisplayPoint();
  const double ratio = m_view->devicePixelRatioF();
  return {display[0] / ratio, m_view->height() - 1 - display[1] / ratio};
}

void SceneView::pickAt(const QPointF& widgetPosition) { pick(m_view->toDisplay(widgetPosition).toPoint()); }

void SceneView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // Below about 720 × 520 the full-size legend would hide a good part of the shape.
  m_legend->setCompact(width() < 720 || height() < 520);
  m_legend->move(m_legend->isCompact() ? 6 : 10, m_legend->isCompact() ? 6 : 10);
  if (m_pointSize <= 0) applyPointSize();
  updateLegend();
  updateInspector();
}

// ---- picking and level of detail --------------------------------------------------------------------------------

int SceneView::nodeAt(const QPointF& displayPosition) const {
  if (m_skeleton == nullptr || !m_layerVisible[1]) return -1;
  auto picker = vtkSmartPointer<vtkPointPicker>::New();
  picker->SetTolerance(0.008);
  picker->PickFromListOn();
  for (const auto& actor : m_nodeActors) picker->AddPickList(actor);
  if (picker->Pick(displayPosition.x(), displayPosition.y(), 0, m_overlay) == 0 || picker->GetPointId() < 0) return -1;
  const auto id = static_cast<std::size_t>(picker->GetPointId());
  for (std::size_t i = 0; i < m_nodeActors.size(); ++i)
    if (picker->GetActor() == m_nodeActors[i] && id < m_nodeIds[i].size()) return m_nodeIds[i][id];
  return -1;
}

void SceneView::pick(const QPoint& displayPosition) {
  const QPointF widget = m_view->fromDisplay(QPointF(displayPosition));
  if (m_measuring) {
    if (const int point = cloudPointAt(widget); point >= 0) addMeasuredPoint(point);
    return;
  }
  if (const int node = nodeAt(displayPosition); node >= 0) {
    m_doc->selectNode(node);
    setInspectedPoint(-1);
    return;
  }
  const int point = cloudPointAt(widget);
  if (point < 0) {
    m_doc->clearSelection();
    setInspectedPoint(-1);
    return;
  }
  const auto p = static_cast<std::size_t>(point);
  const core::DetectionResult& result = m_doc->result();
  if (m_colourMode == ColourMode::Error && isColourModeAvailable(ColourMode::Error)) describeError(p);
  if (p < m_pointToSample.size() && result.regions &&
      result.regions->regionOfSample.size() == m_sampling->samples.size()) {
    m_doc->selectRegion(result.regions->regionOfSample[static_cast<std::size_t>(m_pointToSample[p])]);
  } else if (resultFitsCloud() && m_skeletonSource == result.skeleton) {
    m_doc->selectNode(result.surface->pointToNode[p]);
  } else {
    m_doc->clearSelection();
  }
  setInspectedPoint(point);
}

int SceneView::cloudPointAt(const QPointF& widgetPosition) const {
  if (m_inputs == nullptr || m_inputs->cloud.empty() || !m_layerVisible[0]) return -1;
  const QPointF display = m_view->toDisplay(widgetPosition);
  // The cell picker returns the front-most vertex within the tolerance (a point picker takes the one nearest
  // the ray, which may lie on the far side of the shape).
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.004);
  picker->PickFromListOn();
  picker->AddPickList(m_cloudActor);
  if (picker->Pick(display.x(), display.y(), 0, m_view->renderer()) == 0 || picker->GetPointId() < 0) return -1;
  const auto id = static_cast<std::size_t>(picker->GetPointId());
  // While the camera moves or a run is under way (setThinned) the mapper draws the subset: its ids are subset
  // positions.
  if (m_cloudMapper->GetInput() == m_cloudSubset.GetPointer() && !m_interactionSubset.empty())
    return id < m_interactionSubset.size() ? m_interactionSubset[id] : -1;
  return id < m_inputs->cloud.size() ? static_cast<int>(id) : -1;
}

QColor SceneView::pointColour(std::size_t point) const {
  if (!m_cloudFull) return {};
  auto* array = vtkUnsignedCharArray::SafeDownCast(m_cloudFull->GetPointData()->GetArray(kColourArray));
  if (array == nullptr || point >= static_cast<std::size_t>(array->GetNumberOfTuples())) return {};
  const std::uint8_t* rgb = array->GetPointer(static_cast<vtkIdType>(3 * point));
  return {rgb[0], rgb[1], rgb[2]};
}

void SceneView::describeError(std::size_t point) {
  if (point >= m_pointToSample.size()) return;
  const auto evaluation = m_doc->evaluation();
  const auto s = static_cast<std::size_t>(m_pointToSample[point]);
  const int samplePoint = m_sampling->samples[s];
  const QLocale locale;
  QStringList truePartners;
  const auto& partners = evaluation->truth->map.partners;
  if (samplePoint >= 0 && static_cast<std::size_t>(samplePoint) < partners.size())
    for (const int partner : partners[static_cast<std::size_t>(samplePoint)]) truePartners << QString::number(partner);
  const int detected = evaluation->detectedPartner[s];
  const double error = evaluation->figures.sampleError[s];
  QString message;
  if (error < 0) {
    message = tr("Sample %1 (point %2): no true partner, not evaluated").arg(s).arg(samplePoint);
  } else if (detected < 0) {
    message = tr("Sample %1 (point %2): no detected partner; true partner %3")
                  .arg(s)
                  .arg(samplePoint)
                  .arg(truePartners.join(QStringLiteral(", ")));
  } else {
    message = tr("Sample %1 (point %2): detected partner %3, true partner %4, error %5 of the diagonal")
                  .arg(s)
                  .arg(samplePoint)
                  .arg(detected)
                  .arg(truePartners.join(QStringLiteral(", ")),
                       std::isfinite(error) ? locale.toString(error, 'f', 4) : QStringLiteral("∞"));
  }
  emit statusMessage(message);
}

void SceneView::onStartInteraction() {
  m_interacting = true;
  setThinned(true);
  restartFrameTiming();
}

void SceneView::restartFrameTiming() {
  m_thinnedFrameMs = 0;
  m_thinnedFrames = 0;
  m_skipNextFrameTime = true;  // the first frame uploads the subset's buffers anew
}

void SceneView::setThinned(bool thinned) {
  if (!m_cloudSubset) thinned = false;
  if (thinned == m_thinned) return;
  m_thinned = thinned;
  if (thinned) {
    // On llvmpipe, 1M points: 230–330 ms per still frame, 60 ms with the 200K subset as flat squares, slightly
    // larger so that the thinned cloud still looks closed.
    m_cloudMapper->SetInputData(m_cloudSubset);
  } else {
    m_cloudMapper->SetInputData(m_cloudFull);
  }
  applyPointSize();
}

void SceneView::showFullDetail() {
  m_fullDetailTimer->stop();
  if (!m_thinned) return;
  setThinned(false);
  m_view->scheduleRender();
}

SceneView::FrameTimes SceneView::measureFrameTimes(int frames) {
  FrameTimes out;
  out.frames = std::max(frames, 1);
  out.points = m_inputs != nullptr ? m_inputs->cloud.size() : 0;

  const auto frame = [this] {
    QElapsedTimer timer;
    timer.start();
    (void)m_view->grabImage();
    return static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  };
  vtkCamera* camera = m_view->renderer()->GetActiveCamera();
  onStartInteraction();
  for (int i = 0; i < out.frames; ++i) {
    camera->Azimuth(360.0 / out.frames);
    const double ms = frame();
    out.rotatingMeanMs += ms / out.frames;
    out.rotatingMaxMs = std::max(out.rotatingMaxMs, ms);
    if (i >= out.frames / 2) out.rotatingSettledMeanMs += ms / (out.frames - out.frames / 2);
  }
  out.pointsWhileRotating = m_cloudSubset ? std::min(m_interactionBudget, m_interactionSubset.size()) : out.points;
  onEndInteraction();
  for (int i = 0; i < out.frames; ++i) {
    const double ms = frame();
    out.stillMeanMs += ms / out.frames;
    out.stillMaxMs = std::max(out.stillMaxMs, ms);
  }
  return out;
}

void SceneView::onEndInteraction() {
  m_interacting = false;
  if (!m_thinned) return;
  if (m_doc->isBusy()) return;  // a run is under way: the full cloud comes after it (m_fullDetailTimer)
  setThinned(false);
  m_view->scheduleRender();
}

void SceneView::onEndRender() {
  if (!m_thinned || !m_interacting || !m_renderClock.isValid()) return;
  // The drawing itself: a renderer (llvmpipe, or a GPU) may still be working on the frame's commands.
  m_view->renderWindow()->WaitForCompletion();
  if (m_skipNextFrameTime) {
    m_skipNextFrameTime = false;
    return;
  }
  m_thinnedFrameMs += static_cast<double>(m_renderClock.nsecsElapsed()) * 1e-6;
  constexpr int kFramesPerDecision = 4;
  if (++m_thinnedFrames < kFramesPerDecision) return;
  const double mean = m_thinnedFrameMs / m_thinnedFrames;
  m_thinnedFrameMs = 0;
  m_thinnedFrames = 0;
  // Fewer points when the frames are slow, more (up to the subset) when they are well within the target: scaled by
  // target / mean (the frames' fixed cost makes that a cautious step), at most halved or doubled at a time.
  std::size_t budget = m_interactionBudget;
  if (mean > kInteractiveFrameMs || mean < 0.7 * kInteractiveFrameMs) {
    const double factor = std::clamp(0.9 * kInteractiveFrameMs / std::max(mean, 1e-3), 0.5, 2.0);
    budget = static_cast<std::size_t>(static_cast<double>(budget) * factor);
  }
  budget = std::clamp(budget, kMinInteractionPoints, kInteractionPoints);
  if (budget == m_interactionBudget) return;
  m_interactionBudget = budget;
  if (m_cloudSubset) drawFirstPoints(m_cloudSubset, m_interactionBudget);
  restartFrameTiming();
}

void SceneView::onStartRender() {
  m_renderClock.start();
  // One clipping range for both layers, from everything in the scene (the overlay shares the camera).
  std::array<double, 6> bounds = m_bounds;
  if (bounds[0] <= bounds[1]) m_view->renderer()->ResetCameraClippingRange(bounds.data());
}

// ---- moving joints ------------------------------------------------------------------------------------------

void SceneView::setMovingJoints(bool on) {
  if (on == m_movingJoints) return;
  if (on) {
    setPaintingHoles(false);
    setMeasuring(false);
  }
  m_movingJoints = on;
  m_moveJointsAction->setChecked(on);
  if (m_drag) finishNodeDrag(false);
  m_view->unsetCursor();
  if (on && !m_layerVisible[1]) setLayerVisible(SceneLayer::Skeleton, true);
  m_skeletonSource = nullptr;  // redrawn: the input skeleton with larger joints, or the refined one again
  rebuildFromResult();
  sceneChanged();
  emit statusMessage(on ? tr("Move joints: drag a node of the skeleton; the camera still turns elsewhere") : QString());
}

std::optional<core::Vec3> SceneView::draggedPosition() const {
  if (!m_drag) return std::nullopt;
  return m_drag->skeleton.nodes[static_cast<std::size_t>(m_drag->node)];
}

bool SceneView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == m_view) {
    // The hover tooltip: shown where the mouse rests on the cloud, gone as soon as it moves or leaves.
    if (event->type() == QEvent::MouseMove) {
      auto* mouse = static_cast<QMouseEvent*>(event);
      QToolTip::hideText();
      if (mouse->buttons() == Qt::NoButton) {
        m_hoverPosition = mouse->position();
        m_hoverTimer->start();
      } else {
        m_hoverTimer->stop();
      }
    } else if (event->type() == QEvent::Leave || event->type() == QEvent::MouseButtonPress ||
               event->type() == QEvent::Wheel) {
      m_hoverTimer->stop();
    }
  }
  if (watched == m_view && m_paintingHoles) return handlePaintModeEvent(event);
  if (watched != m_view || !m_movingJoints) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (m_drag) return true;  // other buttons during a drag: no camera motion under the moving node
      return mouse->button() == Qt::LeftButton && beginNodeDrag(mouse->position());
    }
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (m_drag) {
        updateNodeDrag(mouse->position());
        return true;
      }
      if (mouse->buttons() == Qt::NoButton) updateHoverCursor(mouse->position());
      return false;
    }
    case QEvent::MouseButtonRelease:
      if (!m_drag) return false;
      if (static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton) finishNodeDrag(true);
      return true;
    case QEvent::MouseButtonDblClick:
    case QEvent::Wheel:
      return m_drag.has_value();
    case QEvent::ShortcutOverride:
      // Esc is also Edit ▸ Clear selection: during a drag it goes to the view, which cancels the drag.
      if (m_drag && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        event->accept();
        return true;
      }
      return false;
    case QEvent::KeyPress:
      if (m_drag && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        finishNodeDrag(false);
        emit statusMessage(tr("Move cancelled"));
        return true;
      }
      return false;
    default:
      return false;
  }
}

std::optional<core::Vec3> SceneView::dragPlanePoint(const QPointF& widgetPosition) const {
  vtkRenderer* renderer = m_view->renderer();
  const QPointF display = m_view->toDisplay(widgetPosition);
  auto toWorld = [&](double depth) {
    renderer->SetDisplayPoint(display.x(), display.y(), depth);
    renderer->DisplayToWorld();
    const double* world = renderer->GetWorldPoint();
    return core::Vec3(world[0] / world[3], world[1] / world[3], world[2] / world[3]);
  };
  // The ray from the near to the far clipping plane under the mouse (perspective or parallel alike).
  const core::Vec3 nearPoint = toWorld(0.0);
  const core::Vec3 ray = toWorld(1.0) - nearPoint;
  const double along = ray.dot(m_drag->normal);
  if (std::abs(along) < 1e-12 * ray.norm()) return std::nullopt;
  return nearPoint + ((m_drag->start - nearPoint).dot(m_drag->normal) / along) * ray;
}

bool SceneView::beginNodeDrag(const QPointF& widgetPosition) {
  // In the joints mode the drawn skeleton is the input one, so a drawn node is an input node.
  if (m_inputs == nullptr || m_skeleton != &m_inputs->skeleton) return false;
  const int node = nodeAt(m_view->toDisplay(widgetPosition));
  if (node < 0) return false;
  NodeDrag drag;
  drag.node = node;
  drag.start = m_skeleton->nodes[static_cast<std::size_t>(node)];
  m_view->renderer()->GetActiveCamera()->GetDirectionOfProjection(drag.normal.data());
  drag.pressPosition = widgetPosition;
  drag.skeleton = *m_skeleton;
  m_drag = std::move(drag);
  const std::optional<core::Vec3> grab = dragPlanePoint(widgetPosition);
  if (!grab) {
    m_drag.reset();
    return false;
  }
  m_drag->grab = *grab;
  m_skeleton = &m_drag->skeleton;
  m_view->setFocus(Qt::MouseFocusReason);  // for Esc
  m_view->setCursor(Qt::ClosedHandCursor);
  onStartInteraction();
  m_doc->selectNode(node);  // redraws the selection marker, on the draft from now on
  updateLegend();
  sceneChanged();
  return true;
}

void SceneView::updateNodeDrag(const QPointF& widgetPosition) {
  if (!m_drag->moved && (widgetPosition - m_drag->pressPosition).manhattanLength() < VtkView::kClickSlop) return;
  const std::optional<core::Vec3> hit = dragPlanePoint(widgetPosition);
  if (!hit) return;
  m_drag->moved = true;
  const core::Vec3 position = m_drag->start + (*hit - m_drag->grab);
  m_drag->skeleton.nodes[static_cast<std::size_t>(m_drag->node)] = position;
  // The clipping range follows the bounds: a node dragged out of the cloud's box must not vanish.
  for (int axis = 0; axis < 3; ++axis) {
    m_bounds[2 * axis] = std::min(m_bounds[2 * axis], position[axis]);
    m_bounds[2 * axis + 1] = std::max(m_bounds[2 * axis + 1], position[axis]);
  }
  drawSkeleton();
  rebuildSelection();
  sceneChanged();
}

void SceneView::finishNodeDrag(bool commit) {
  const NodeDrag drag = std::move(*m_drag);
  m_drag.reset();
  // The next rebuild draws the skeleton as it now is (m_skeleton pointed into the draft).
  m_skeleton = nullptr;
  m_skeletonSource = nullptr;
  m_view->setCursor(Qt::OpenHandCursor);
  onEndInteraction();
  if (commit && drag.moved) {
    try {
      // The Document's inputsChanged rebuilds the view.
      m_doc->moveSkeletonNode(drag.node, drag.skeleton.nodes[static_cast<std::size_t>(drag.node)]);
      return;
    } catch (const std::exception& error) {
      emit statusMessage(QString::fromStdString(error.what()));
    }
  }
  rebuildFromResult();
  sceneChanged();
}

void SceneView::updateHoverCursor(const QPointF& widgetPosition) {
  if (nodeAt(m_view->toDisplay(widgetPosition)) >= 0) {
    m_view->setCursor(Qt::OpenHandCursor);
  } else {
    m_view->unsetCursor();
  }
}

}  // namespace symskel::gui

// ---- painting holes -----------------------------------------------------------------------------------------

namespace symskel::gui {

void SceneView::setPaintingHoles(bool on) {
  if (on == m_paintingHoles) return;
  if (on) {
    setMovingJoints(false);
    setMeasuring(false);
  }
  m_paintingHoles = on;
  m_paintHoleAction->setChecked(on);
  m_stroking = false;
  if (m_rubberBand != nullptr) m_rubberBand->hide();
  if (on) {
    m_view->setCursor(Qt::CrossCursor);
  } else {
    m_view->unsetCursor();
  }
  updateLegend();
  sceneChanged();
  emit statusMessage(on ? tr("Paint hole: drag over the points around the hole (Shift erases, Ctrl+drag selects a "
                             "rectangle); the camera still turns with the other buttons")
                        : QString());
}

void SceneView::setBrushRadius(double fractionOfDiagonal) {
  m_brushRadius = std::clamp(fractionOfDiagonal, 0.001, 0.5);
}

std::vector<int> SceneView::pointsUnderBrush(const QPointF& widgetPosition) const {
  // The front-most point under the cursor (as a click picks; a cloud point even while the subset is drawn), then
  // every point within the radius of it: a ball on the surface, not a cylinder through the shape.
  const int picked = cloudPointAt(widgetPosition);
  if (picked < 0) return {};
  const auto centre = static_cast<std::size_t>(picked);
  const auto& points = m_inputs->cloud.points;
  if (!m_pointIndex) m_pointIndex = std::make_unique<core::PointIndex>(points);
  std::vector<int> inside = m_pointIndex->withinRadius(points[centre], m_brushRadius * m_cloudDiagonal);
  std::sort(inside.begin(), inside.end());
  return inside;
}

std::vector<int> SceneView::pointsInRectangle(const QRectF& widgetRectangle) const {
  if (m_inputs == nullptr || m_inputs->cloud.empty()) return {};
  vtkRenderer* renderer = m_view->renderer();
  const QRectF rectangle = widgetRectangle.normalized();
  std::vector<int> inside;
  const auto& points = m_inputs->cloud.points;
  // One composite matrix instead of WorldToDisplay per point (clouds of a million points).
  vtkMatrix4x4* matrix =
      renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
  const double ratio = m_view->devicePixelRatioF();
  const int* size = renderer->GetSize();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const core::Vec3& p = points[i];
    double view[4];
    for (int r = 0; r < 4; ++r)
      view[r] = matrix->GetElement(r, 0) * p.x() + matrix->GetElement(r, 1) * p.y() + matrix->GetElement(r, 2) * p.z() +
                matrix->GetElement(r, 3);
    if (view[3] <= 0) continue;
    const double x = (view[0] / view[3] + 1) / 2 * size[0] / ratio;
    const double y = m_view->height() - 1 - (view[1] / view[3] + 1) / 2 * size[1] / ratio;
    if (rectangle.contains(x, y)) inside.push_back(static_cast<int>(i));
  }
  return inside;
}

bool SceneView::paintAt(const QPointF& widgetPosition, bool erase) {
  std::vector<int> points = pointsUnderBrush(widgetPosition);
  if (points.empty()) return false;
  emit holePainted(points, erase);
  return true;
}

void SceneView::paintRectangle(const QRectF& widgetRectangle, bool erase) {
  std::vector<int> points = pointsInRectangle(widgetRectangle);
  if (!points.empty()) emit holePainted(points, erase);
}

bool SceneView::handlePaintModeEvent(QEvent* event) {
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton)
        return m_stroking || (m_rubberBand != nullptr && m_rubberBand->isVisible());
      m_strokeErases = (mouse->modifiers() & Qt::ShiftModifier) != 0;
      if ((mouse->modifiers() & Qt::ControlModifier) != 0) {
        if (m_rubberBand == nullptr) m_rubberBand = new QRubberBand(QRubberBand::Rectangle, m_view);
        m_bandOrigin = mouse->position();
        m_rubberBand->setGeometry(QRect(m_bandOrigin.toPoint(), QSize()));
        m_rubberBand->show();
        return true;
      }
      m_stroking = true;
      m_lastStroke = mouse->position();
      paintAt(mouse->position(), m_strokeErases);
      return true;
    }
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (m_rubberBand != nullptr && m_rubberBand->isVisible()) {
        m_rubberBand->setGeometry(QRectF(m_bandOrigin, mouse->position()).normalized().toRect());
        return true;
      }
      if (!m_stroking) return false;
      // A dab every few pixels: each one picks and searches the cloud.
      if ((mouse->position() - m_lastStroke).manhattanLength() >= 3) {
        m_lastStroke = mouse->position();
        paintAt(mouse->position(), m_strokeErases);
      }
      return true;
    }
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) return false;
      if (m_rubberBand != nullptr && m_rubberBand->isVisible()) {
        m_rubberBand->hide();
        paintRectangle(QRectF(m_bandOrigin, mouse->position()), m_strokeErases);
        return true;
      }
      const bool was = m_stroking;
      m_stroking = false;
      return was;
    }
    case QEvent::MouseButtonDblClick:
      return static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton;
    default:
      return false;
  }
}

void SceneView::setCompletionOverlay(CompletionOverlay overlay) {
  const bool backdrop = completionBackdrop();
  m_completion = std::move(overlay);
  if (completionBackdrop() != backdrop) recolourCloud();
  rebuildCompletionOverlay();
  updateLegend();
  sceneChanged();
}

void SceneView::rebuildCompletionOverlay() {
  std::vector<core::Vec3> painted;
  if (m_inputs != nullptr) {
    const auto& points = m_inputs->cloud.points;
    for (const int i : m_completion.paintedPoints)
      if (i >= 0 && static_cast<std::size_t>(i) < points.size()) painted.push_back(points[static_cast<std::size_t>(i)]);
  }
  vtkMapper::SafeDownCast(m_paintedActor->GetMapper())->SetInputDataObject(markerPolyData(painted, kPaintedColour));
  vtkMapper::SafeDownCast(m_previewActor->GetMapper())
      ->SetInputDataObject(markerPolyData(m_completion.preview, kPreviewColour));
  // The pairs as a little skeleton of their own: node 2k is the source, 2k + 1 the target of pair k.
  core::Skeleton ends;
  std::vector<core::NodePair> pairs;
  const std::size_t n = std::min(m_completion.sources.size(), m_completion.targets.size());
  for (std::size_t k = 0; k < n; ++k) {
    ends.nodes.push_back(m_completion.sources[k]);
    ends.nodes.push_back(m_completion.targets[k]);
    pairs.push_back({static_cast<int>(2 * k), static_cast<int>(2 * k + 1)});
  }
  vtkMapper::SafeDownCast(m_completionPairsActor->GetMapper())
      ->SetInputDataObject(nodePairLines(ends, pairs, pairs.size(), kSourceColour));
  auto nodes = markerPolyData(ends.nodes, kSourceColour);
  auto* colours = vtkUnsignedCharArray::SafeDownCast(nodes->GetPointData()->GetScalars());
  for (std::size_t k = 0; k < n; ++k)
    std::memcpy(colours->GetPointer(static_cast<vtkIdType>(3 * (2 * k + 1))), kTargetColour.data(), 3);
  vtkMapper::SafeDownCast(m_completionNodesActor->GetMapper())->SetInputDataObject(nodes);
}

}  // namespace symskel::gui

// ---- inspecting points and measuring ----------------------------------------------------------------------------

namespace symskel::gui {
namespace {

constexpr Rgb kInspectedColour{250, 250, 250};
constexpr Rgb kPartnerColour{110, 220, 255};
constexpr Rgb kTruePartnerColour{90, 230, 120};
constexpr Rgb kMeasureColour{255, 214, 0};

}  // namespace

PointInspection SceneView::inspection() const {
  if (m_inputs == nullptr || m_inspected < 0) return {};
  const core::DetectionResult& result = m_doc->result();
  // The nearest-sample map is the result's only while the result belongs to this cloud.
  static const std::vector<int> kNone;
  const bool fits = resultFitsCloud() && m_sampling == result.sampling;
  const auto evaluation = m_doc->evaluation();
  return gui::inspectPoint(m_inspected, m_inputs->cloud, fits ? m_pointToSample : kNone, result, evaluation.get());
}

void SceneView::setInspectedPoint(int point) {
  if (m_inputs == nullptr || point < 0 || static_cast<std::size_t>(point) >= m_inputs->cloud.size()) point = -1;
  if (point == m_inspected) return;
  m_inspected = point;
  updateInspector();
  sceneChanged();
}

void SceneView::setMeasuring(bool on) {
  if (on == m_measuring) return;
  if (on) {
    setMovingJoints(false);
    setPaintingHoles(false);
  }
  m_measuring = on;
  m_measureAction->setChecked(on);
  if (on) {
    m_view->setCursor(Qt::CrossCursor);
  } else {
    m_view->unsetCursor();
    m_measured.clear();
  }
  updateInspector();
  sceneChanged();
  emit statusMessage(on ? tr("Measure: click two points of the cloud; the camera still turns with a drag") : QString());
}

void SceneView::addMeasuredPoint(int point) {
  if (m_inputs == nullptr || point < 0 || static_cast<std::size_t>(point) >= m_inputs->cloud.size()) return;
  if (m_measured.size() == 2) m_measured.clear();
  m_measured.push_back(point);
  updateInspector();
  sceneChanged();
  if (m_measured.size() == 2) {
    const auto& points = m_inputs->cloud.points;
    const double distance =
        (points[static_cast<std::size_t>(m_measured[1])] - points[static_cast<std::size_t>(m_measured[0])]).norm();
    const QLocale locale;
    emit statusMessage(tr("Distance between points %1 and %2: %3 (%4% of the diagonal)")
                           .arg(locale.toString(m_measured[0]), locale.toString(m_measured[1]),
                                locale.toString(distance, 'g', 5),
                                locale.toString(m_cloudDiagonal > 0 ? 100 * distance / m_cloudDiagonal : 0, 'f', 2)));
  }
}

LegendContent SceneView::inspectionContent(const PointInspection& inspection) const {
  LegendContent content;
  if (inspection.point < 0) return content;
  const QLocale locale;
  const double diagonal = m_cloudDiagonal;
  auto percent = [&](double distance) {
    return locale.toString(diagonal > 0 ? 100 * distance / diagonal : 0.0, 'f', 2);
  };
  auto coordinates = [&](const core::Vec3& v) {
    return tr("(%1, %2, %3)")
        .arg(locale.toString(v.x(), 'g', 5), locale.toString(v.y(), 'g', 5), locale.toString(v.z(), 'g', 5));
  };
  content.title = tr("Point %1").arg(locale.toString(inspection.point));
  content.entries.push_back({qColour(kInspectedColour), coordinates(inspection.position), LegendEntry::Shape::Disc});
  const core::DetectionResult& result = m_doc->result();
  if (inspection.region >= 0 && result.regions) {
    const QString kind =
        inspection.regionPartner >= 0
            ? tr("region %1, the mirror of region %2").arg(inspection.region).arg(inspection.regionPartner)
            : tr("region %1, self-symmetric").arg(inspection.region);
    content.entries.push_back(
        {regionColour(result.regions->regions, inspection.region), kind, LegendEntry::Shape::Square});
  } else if (inspection.sample >= 0 && result.regions) {
    content.notes << tr("in no region (its sample is unassigned)");
  }
  if (inspection.sample < 0) {
    content.notes << tr("no detection of this cloud yet: no partner");
    return content;
  }
  if (inspection.partnerPoint >= 0) {
    content.entries.push_back(
        {qColour(kPartnerColour),
         tr("partner point %1 · %2 (%3% of the diagonal)")
             .arg(locale.toString(inspection.partnerPoint), locale.toString(inspection.partnerDistance, 'g', 4),
                  percent(inspection.partnerDistance)),
         LegendEntry::Shape::Disc});
  } else {
    content.notes << tr("no detected partner");
  }
  if (!inspection.truePartners.empty()) {
    QStringList partners;
    for (const int partner : inspection.truePartners) partners << locale.toString(partner);
    const QString error = inspection.error < 0 ? tr("not evaluated")
                          : std::isfinite(inspection.error)
                              ? tr("error %1% of the diagonal").arg(locale.toString(100 * inspection.error, 'f', 2))
                              : tr("no detected partner within reach");
    content.entries.push_back({qColour(kTruePartnerColour),
                               tr("true partner %1 · %2").arg(partners.join(QStringLiteral(", ")), error),
                               LegendEntry::Shape::Disc});
  } else if (m_doc->hasTruth()) {
    content.notes << tr("no true partner in the ground truth");
  }
  if (inspection.samplePoint != inspection.point)
    content.notes << tr("the map is defined on samples: through sample %1 (point %2)")
                         .arg(locale.toString(inspection.sample), locale.toString(inspection.samplePoint));
  else
    content.notes << tr("sample %1").arg(locale.toString(inspection.sample));
  return content;
}

void SceneView::updateInspector() {
  std::vector<core::Vec3> markers;
  std::vector<Rgb> markerColours;
  std::vector<core::Vec3> ends;
  std::vector<Rgb> lineColours;
  LegendContent content;
  if (m_inputs != nullptr) {
    const auto& points = m_inputs->cloud.points;
    auto at = [&](int point) { return points[static_cast<std::size_t>(point)]; };
    if (!m_measured.empty()) {
      content.title = tr("Distance");
      const QLocale locale;
      for (std::size_t i = 0; i < m_measured.size(); ++i) {
        markers.push_back(at(m_measured[i]));
        markerColours.push_back(kMeasureColour);
        const core::Vec3 v = at(m_measured[i]);
        content.entries.push_back(
            {qColour(kMeasureColour),
             tr("%1: point %2 (%3, %4, %5)")
                 .arg(i == 0 ? QStringLiteral("A") : QStringLiteral("B"), locale.toString(m_measured[i]),
                      locale.toString(v.x(), 'g', 5), locale.toString(v.y(), 'g', 5), locale.toString(v.z(), 'g', 5)),
             LegendEntry::Shape::Disc});
      }
      if (m_measured.size() == 2) {
        ends = {at(m_measured[0]), at(m_measured[1])};
        lineColours = {kMeasureColour};
        const double distance = (ends[1] - ends[0]).norm();
        content.entries.push_back(
            {qColour(kMeasureColour),
             tr("A–B %1 (%2% of the diagonal)")
                 .arg(locale.toString(distance, 'g', 5),
                      locale.toString(m_cloudDiagonal > 0 ? 100 * distance / m_cloudDiagonal : 0.0, 'f', 2)),
             LegendEntry::Shape::Line});
      } else {
        content.notes << tr("click the second point");
      }
    } else if (m_inspected >= 0) {
      const PointInspection inspection = this->inspection();
      content = inspectionContent(inspection);
      markers.push_back(inspection.position);
      markerColours.push_back(kInspectedColour);
      const core::Vec3 from = inspection.samplePoint >= 0 ? at(inspection.samplePoint) : inspection.position;
      if (inspection.partnerPoint >= 0) {
        markers.push_back(at(inspection.partnerPoint));
        markerColours.push_back(kPartnerColour);
        ends.insert(ends.end(), {from, at(inspection.partnerPoint)});
        lineColours.push_back(kPartnerColour);
      }
      for (const int partner : inspection.truePartners) {
        if (partner < 0 || static_cast<std::size_t>(partner) >= points.size()) continue;
        markers.push_back(at(partner));
        markerColours.push_back(kTruePartnerColour);
        ends.insert(ends.end(), {from, at(partner)});
        lineColours.push_back(kTruePartnerColour);
      }
    }
  }
  vtkMapper::SafeDownCast(m_inspectMarkersActor->GetMapper())
      ->SetInputDataObject(colouredMarkers(markers, markerColours));
  vtkMapper::SafeDownCast(m_inspectLinesActor->GetMapper())->SetInputDataObject(colouredSegments(ends, lineColours));
  m_inspector->setContent(content);
  m_inspector->setCompact(m_legend->isCompact());
  m_inspector->setVisible(!content.title.isEmpty());
  // The bottom-right corner: the legend has the top-left one, the axes the bottom-left.
  const int margin = m_legend->isCompact() ? 6 : 10;
  m_inspector->move(std::max(0, width() - m_inspector->width() - margin),
                    std::max(0, height() - m_inspector->height() - margin));
  m_inspector->raise();
}

QString SceneView::pointTooltip(int point) const {
  if (m_inputs == nullptr || point < 0 || static_cast<std::size_t>(point) >= m_inputs->cloud.size()) return {};
  const core::DetectionResult& result = m_doc->result();
  static const std::vector<int> kNone;
  const bool fits = resultFitsCloud() && m_sampling == result.sampling;
  const auto evaluation = m_doc->evaluation();
  const LegendContent content = inspectionContent(
      gui::inspectPoint(point, m_inputs->cloud, fits ? m_pointToSample : kNone, result, evaluation.get()));
  QStringList lines{QStringLiteral("<b>%1</b>").arg(content.title.toHtmlEscaped())};
  for (const auto& entry : content.entries)
    lines << QStringLiteral("<span style='color:%1'>●</span> %2").arg(entry.colour.name(), entry.text.toHtmlEscaped());
  for (const auto& note : content.notes) lines << QStringLiteral("<i>%1</i>").arg(note.toHtmlEscaped());
  return lines.join(QStringLiteral("<br>"));
}

void SceneView::showHoverTooltip() {
  if (!m_view->underMouse() || m_paintingHoles || m_movingJoints || QApplication::mouseButtons() != Qt::NoButton)
    return;
  const QString text = pointTooltip(cloudPointAt(m_hoverPosition));
  if (text.isEmpty()) {
    QToolTip::hideText();
    return;
  }
  QToolTip::showText(m_view->mapToGlobal(m_hoverPosition.toPoint()), text, m_view);
}

}  // namespace symskel::gui
