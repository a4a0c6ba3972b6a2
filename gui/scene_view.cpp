// SceneView: the 3D view's construction, its scene and actions, and what follows the document (inputs, result,
// selection): the skeleton, node pairs, point map and selection drawn. The other parts: scene_*.cpp.
#include "scene_view.h"

#include "scene_view_support.h"

#include "colour_maps.h"
#include "vtk_adapter.h"
#include "vtk_view.h"

#include "symskel/core/point_index.h"
#include "symskel/core/skeleton_graph.h"

#include <Eigen/Geometry>

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCaptionActor2D.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkGlyph3DMapper.h>
#include <vtkInteractorObserver.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>

#include <QAction>
#include <QActionGroup>
#include <QColorDialog>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <memory>

namespace symskel::gui {

using namespace scene_support;  // NOLINT(google-build-using-namespace): this view's own helpers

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

}  // namespace symskel::gui
