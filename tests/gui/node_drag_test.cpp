// Moving a skeleton joint by dragging it in the 3D view (Skeleton ▸ Move Joints), driven by mouse and key events
// on the VTK widget as a user makes them, on the bundled sample under a real display.
#include "main_window.h"

#include "document.h"
#include "scene_view.h"
#include "studio_fixture.h"
#include "vtk_view.h"

#include "symskel/core/skeleton_graph.h"

#include <Eigen/Geometry>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMenuBar>
#include <QTest>
#include <QToolBar>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace symskel::gui {
namespace {

using testing::openSampleAndRun;
using testing::waitFor;

// Mouse offset of the drags, in widget pixels (right, down).
constexpr QPoint kDragOffset{70, -45};

class NodeDrag : public ::testing::Test {
 protected:
  void SetUp() override {
    window = std::make_unique<MainWindow>(&doc);
    window->setInteractive(false);
    window->resize(1500, 950);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    // Activation is best effort: GUI tests run in parallel on one X display, where another test's window may
    // hold the focus. The drags and key presses below go to the view directly and do not need it.
    window->activateWindow();
    (void)QTest::qWaitForWindowActive(window.get(), 2000);
    ASSERT_TRUE(openSampleAndRun(doc)) << doc.lastError().toStdString();
    settle();
  }
  void TearDown() override {
    doc.cancel();
    window.reset();
  }

  void settle() {
    for (int i = 0; i < 5; ++i) {
      QApplication::processEvents();
      QTest::qWait(20);
    }
  }

  SceneView* scene() const { return window->scene(); }
  VtkView* view() const { return scene()->vtkView(); }
  const core::Skeleton& inputSkeleton() const { return doc.inputs().data->skeleton; }

  // The terminal node of the input skeleton drawn farthest from every other node: a press there hits it alone.
  int loneTerminal() const {
    const core::Skeleton& skeleton = inputSkeleton();
    const core::SkeletonTopology topology = core::analyseTopology(skeleton);
    int best = -1;
    double bestGap = 0;
    for (const int node : topology.terminals) {
      const QPointF at = scene()->widgetPosition(skeleton.nodes[node]);
      if (!view()->rect().adjusted(100, 100, -100, -100).contains(at.toPoint())) continue;
      double gap = std::numeric_limits<double>::max();
      for (int other = 0; other < skeleton.nodeCount(); ++other)
        if (other != node) gap = std::min(gap, QLineF(at, scene()->widgetPosition(skeleton.nodes[other])).length());
      if (gap > bestGap) {
        bestGap = gap;
        best = node;
      }
    }
    return best;
  }

  // What a mouse offset means in the plane through `world` facing the camera (perspective projection), from the
  // camera alone: the visible height at the point's depth over the view's height.
  core::Vec3 planeDisplacement(const core::Vec3& world, QPoint offset) const {
    vtkCamera* camera = view()->renderer()->GetActiveCamera();
    core::Vec3 position;
    core::Vec3 direction;
    core::Vec3 up;
    camera->GetPosition(position.data());
    camera->GetDirectionOfProjection(direction.data());
    camera->GetViewUp(up.data());
    up = (up - up.dot(direction) * direction).normalized();
    const core::Vec3 right = direction.cross(up);
    const double depth = (world - position).dot(direction);
    const double perPixel = 2 * depth * std::tan(camera->GetViewAngle() * std::numbers::pi / 360) / view()->height();
    return perPixel * (offset.x() * right - offset.y() * up);
  }

  core::Vec3 viewDirection() const {
    core::Vec3 direction;
    view()->renderer()->GetActiveCamera()->GetDirectionOfProjection(direction.data());
    return direction;
  }

  Document doc;
  std::unique_ptr<MainWindow> window;
};

TEST_F(NodeDrag, TheModeIsACheckableActionInTheSkeletonMenuAndTheViewToolbar) {
  QAction* mode = scene()->moveJointsAction();
  ASSERT_NE(mode, nullptr);
  EXPECT_TRUE(mode->isCheckable());
  EXPECT_EQ(mode->shortcut(), QKeySequence(Qt::Key_G));
  bool inMenu = false;
  for (QAction* menu : window->menuBar()->actions())
    if (menu->menu() != nullptr && menu->menu()->actions().contains(mode)) inMenu = true;
  EXPECT_TRUE(inMenu);
  auto* tools = window->findChild<QToolBar*>("toolbar.view");
  ASSERT_NE(tools, nullptr);
  EXPECT_TRUE(tools->actions().contains(mode));

  // The action, not a key press: a shortcut reaches only the active window, and parallel GUI tests share one
  // X display, so which window is active is not up to this test.
  mode->trigger();
  EXPECT_TRUE(scene()->isMovingJoints());
  EXPECT_TRUE(mode->isChecked());
  mode->trigger();
  EXPECT_FALSE(scene()->isMovingJoints());
}

TEST_F(NodeDrag, DraggingAJointMovesItInTheViewPlaneAsOneUndoableEditThatReRunsTheDetection) {
  scene()->setMovingJoints(true);
  settle();
  const int node = loneTerminal();
  ASSERT_GE(node, 0);
  const core::Vec3 start = inputSkeleton().nodes[node];
  const QPoint press = scene()->widgetPosition(start).toPoint();
  const QPoint release = press + kDragOffset;
  const core::Vec3 expected = start + planeDisplacement(start, kDragOffset);
  const double tolerance = 0.01 * (expected - start).norm();
  const int undoCount = doc.undoStack()->count();
  const int resultSerial = doc.resultSerial();
  const QImage before = scene()->screenshot();

  QTest::mousePress(view(), Qt::LeftButton, {}, press);
  EXPECT_EQ(scene()->draggedNode(), node);
  EXPECT_EQ(doc.selectedNode(), node);
  // Live feedback through several moves, and nothing in the Document changes until the release.
  for (int step = 1; step <= 5; ++step) QTest::mouseMove(view(), press + kDragOffset * step / 5);
  settle();
  ASSERT_TRUE(scene()->draggedPosition().has_value());
  EXPECT_LT((*scene()->draggedPosition() - expected).norm(), tolerance);
  EXPECT_NE(scene()->screenshot(), before);
  EXPECT_EQ(inputSkeleton().nodes[node], start);
  EXPECT_EQ(doc.undoStack()->count(), undoCount);
  EXPECT_EQ(doc.resultSerial(), resultSerial);
  EXPECT_FALSE(doc.isBusy());

  QTest::mouseRelease(view(), Qt::LeftButton, {}, release);
  EXPECT_EQ(scene()->draggedNode(), -1);
  EXPECT_EQ(doc.undoStack()->count(), undoCount + 1);
  const core::Vec3 moved = inputSkeleton().nodes[node];
  EXPECT_LT((moved - expected).norm(), tolerance);
  // In the plane facing the camera, drawn under the mouse.
  EXPECT_LT(std::abs((moved - start).dot(viewDirection())), 1e-6 * (moved - start).norm());
  EXPECT_LT(QLineF(scene()->widgetPosition(moved), release).length(), 1.0);
  std::printf(
      "[ figures  ] a drag of (%d, %d) px moved node %d by %.4g (%.2f%% of the cloud's diagonal), %.2g off "
      "the expected position\n",
      kDragOffset.x(), kDragOffset.y(), node, (moved - start).norm(),
      100 * (moved - start).norm() / core::boundingBox(doc.inputs().data->cloud.points).diagonal(),
      (moved - expected).norm());

  // The detection re-ran on the moved skeleton (its refined skeleton starts with the input nodes).
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  ASSERT_TRUE(doc.hasResult() && doc.result().complete);
  EXPECT_GT(doc.resultSerial(), resultSerial);
  EXPECT_EQ(doc.result().skeleton->refined.skeleton.nodes[node], moved);

  doc.undoStack()->undo();
  EXPECT_EQ(inputSkeleton().nodes[node], start);
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  EXPECT_EQ(doc.result().skeleton->refined.skeleton.nodes[node], start);
}

TEST_F(NodeDrag, EscCancelsADragAndLeavesEverythingAsItWas) {
  scene()->setMovingJoints(true);
  settle();
  const int node = loneTerminal();
  ASSERT_GE(node, 0);
  const core::Vec3 start = inputSkeleton().nodes[node];
  const QPoint press = scene()->widgetPosition(start).toPoint();
  const int undoCount = doc.undoStack()->count();
  const int resultSerial = doc.resultSerial();
  doc.selectNode(node);  // as the press does: the cancelled drag leaves its node selected
  settle();
  const QImage before = scene()->screenshot();

  QTest::mousePress(view(), Qt::LeftButton, {}, press);
  QTest::mouseMove(view(), press + kDragOffset);
  ASSERT_TRUE(scene()->draggedPosition().has_value());
  ASSERT_GT((*scene()->draggedPosition() - start).norm(), 0);
  QTest::keyClick(view(), Qt::Key_Escape);
  EXPECT_EQ(scene()->draggedNode(), -1);
  QTest::mouseRelease(view(), Qt::LeftButton, {}, press + kDragOffset);
  settle();

  EXPECT_EQ(inputSkeleton().nodes[node], start);
  EXPECT_EQ(doc.undoStack()->count(), undoCount);
  EXPECT_EQ(doc.resultSerial(), resultSerial);
  EXPECT_EQ(scene()->screenshot(), before);
}

TEST_F(NodeDrag, OutsideTheModeAndOnEmptySpaceADragTurnsTheCamera) {
  const int node = loneTerminal();
  ASSERT_GE(node, 0);
  const core::Vec3 start = inputSkeleton().nodes[node];
  vtkCamera* camera = view()->renderer()->GetActiveCamera();
  const int undoCount = doc.undoStack()->count();
  auto drag = [&](QPoint from) {
    core::Vec3 before;
    camera->GetPosition(before.data());
    QTest::mousePress(view(), Qt::LeftButton, {}, from);
    for (int step = 1; step <= 5; ++step) QTest::mouseMove(view(), from + kDragOffset * step / 5);
    QTest::mouseRelease(view(), Qt::LeftButton, {}, from + kDragOffset);
    core::Vec3 after;
    camera->GetPosition(after.data());
    return (after - before).norm();
  };

  EXPECT_GT(drag(scene()->widgetPosition(start).toPoint()), 0);
  scene()->setMovingJoints(true);
  settle();
  EXPECT_GT(drag(QPoint(view()->width() - 40, view()->height() - 40)), 0);
  EXPECT_EQ(scene()->draggedNode(), -1);
  EXPECT_EQ(inputSkeleton().nodes[node], start);
  EXPECT_EQ(doc.undoStack()->count(), undoCount);
}

}  // namespace
}  // namespace symskel::gui
