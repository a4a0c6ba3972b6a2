// The studio's completion of a scan (§4.6, issue 6) on the bundled elephant with a ball of points cut out of its
// right shin: holes painted with the 3D view's brush and rubber band (the code path of the mouse), the preview
// computed off the GUI thread and cancelled, Accept as one undoable step that keeps every scanned point, the
// export of the completed scan round-tripping through the io readers, and the scripted mode's --hole/--complete.
#include "panels/completion_panel.h"

#include "document.h"
#include "main_window.h"
#include "scene_view.h"
#include "studio_fixture.h"
#include "vtk_view.h"

#include "symskel/core/point_index.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/completed_cloud.h"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonObject>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>

namespace symskel::gui {
namespace {

using testing::sampleCloud;
using testing::sampleSkeleton;
using testing::waitFor;

// The ball cut out of the elephant's right shin (node 17 of elephant.tgf is at (13.9, 10.5, -0.4)): 152 of the
// 6,034 vertices, the whole segment of the leg.
const core::Vec3 kCentre(13.9, 14.0, -0.4);
constexpr double kRadius = 11.0;

struct CutElephant {
  core::PointCloud full;
  core::PointCloud holed;
  std::vector<core::Vec3> removed;
  QString path;  ///< the holed cloud as a PLY
};

CutElephant cutElephant(const QTemporaryDir& dir) {
  CutElephant cut;
  cut.full = io::readPointCloud(sampleCloud().toStdString());
  for (const core::Vec3& p : cut.full.points) {
    if ((p - kCentre).norm() <= kRadius) {
      cut.removed.push_back(p);
    } else {
      cut.holed.points.push_back(p);
    }
  }
  cut.path = dir.filePath("elephant_cut.ply");
  io::writeFlaggedCloud(cut.path.toStdString(), cut.holed, std::vector<std::uint8_t>(cut.holed.size(), 0));
  return cut;
}

class CompletionPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir.isValid());
    cut = cutElephant(dir);
    window = std::make_unique<MainWindow>(&doc);
    window->setInteractive(false);
    window->resize(1500, 950);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    doc.openPair(cut.path, sampleSkeleton());
    ASSERT_TRUE(doc.waitUntilIdle(120'000) && doc.hasResult() && doc.result().complete)
        << doc.lastError().toStdString();
    ASSERT_EQ(doc.inputs().data->cloud.size(), cut.holed.size());
    // Looking along −x: the right leg (x > 0) is in front of the left one.
    window->scene()->setStandardView(StandardView::MinusX);
    settle();
  }
  void TearDown() override {
    panel()->cancel();
    doc.cancel();
    window.reset();
  }

  void settle() {
    for (int i = 0; i < 5; ++i) {
      QApplication::processEvents();
      QTest::qWait(20);
    }
  }

  CompletionPanel* panel() const { return window->completionPanel(); }
  SceneView* scene() const { return window->scene(); }

  /// A brush stroke along the front half of the hole's rim (the points within 3 of the cut, on the camera's
  /// side): dabs at the screen positions of a dozen of them, as a drag over them paints.
  std::vector<int> paintRim() {
    const auto& points = doc.inputs().data->cloud.points;
    std::vector<int> rim;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = (points[i] - kCentre).norm();
      if (d <= kRadius + 3 && points[i].x() > kCentre.x() + 2) rim.push_back(static_cast<int>(i));
    }
    EXPECT_GE(rim.size(), 12U);
    std::vector<int> touched;
    const std::size_t step = std::max<std::size_t>(1, rim.size() / 12);
    for (std::size_t k = 0; k < rim.size(); k += step) {
      const QPointF at = scene()->widgetPosition(points[static_cast<std::size_t>(rim[k])]);
      const std::vector<int> under = scene()->pointsUnderBrush(at);
      if (scene()->paintAt(at)) touched.insert(touched.end(), under.begin(), under.end());
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    return touched;
  }

  bool waitForPreview() {
    return waitFor([&] { return !panel()->isRunning() && !panel()->isWaitingForDetection(); });
  }

  QTemporaryDir dir;
  CutElephant cut;
  Document doc;
  std::unique_ptr<MainWindow> window;
};

TEST_F(CompletionPanelTest, PaintPreviewAcceptUndoRedoAndExport) {
  // Paint mode, from the panel's Paint button (the view's action).
  scene()->paintHoleAction()->trigger();
  ASSERT_TRUE(scene()->isPaintingHoles());
  panel()->setBrushRadius(0.03);
  EXPECT_DOUBLE_EQ(scene()->brushRadius(), 0.03);

  const std::vector<int> painted = paintRim();
  ASSERT_EQ(panel()->holes().size(), 1U);
  const core::Hole& hole = panel()->holes()[0];
  EXPECT_EQ(hole.kind, core::Hole::Kind::Indices);
  EXPECT_EQ(hole.indices, painted);  // exactly what the brush had under it
  ASSERT_GT(hole.indices.size(), 20U);
  const auto& points = doc.inputs().data->cloud.points;
  const double diagonal = core::boundingBox(cut.full.points).diagonal();
  for (const int i : hole.indices)  // a brush's reach from the rim, no point across the shape
    EXPECT_LT((points[static_cast<std::size_t>(i)] - kCentre).norm(), kRadius + 3 + 2 * 0.03 * diagonal);
  EXPECT_EQ(scene()->completionOverlay().paintedPoints, hole.indices);  // highlighted

  // Shift erases: the same dab takes its points out again; painting it again puts them back.
  const QPointF first = scene()->widgetPosition(points[static_cast<std::size_t>(hole.indices.front())]);
  const std::vector<int> under = scene()->pointsUnderBrush(first);
  ASSERT_FALSE(under.empty());
  const std::vector<int> before = panel()->holes()[0].indices;
  std::vector<int> erased;
  std::set_difference(before.begin(), before.end(), under.begin(), under.end(), std::back_inserter(erased));
  ASSERT_LT(erased.size(), before.size());
  scene()->paintAt(first, true);
  EXPECT_EQ(panel()->holes()[0].indices, erased);
  std::vector<int> repainted;
  std::set_union(erased.begin(), erased.end(), under.begin(), under.end(), std::back_inserter(repainted));
  scene()->paintAt(first);
  EXPECT_EQ(panel()->holes()[0].indices, repainted);

  // A rubber band starts a second hole; it is listed with its count and removed again.
  panel()->newHole();
  const QPointF at = scene()->widgetPosition(kCentre);
  const QRectF band(at - QPointF(15, 15), at + QPointF(15, 15));
  const std::vector<int> inBand = scene()->pointsInRectangle(band);
  ASSERT_FALSE(inBand.empty());
  scene()->paintRectangle(band);
  ASSERT_EQ(panel()->holes().size(), 2U);
  EXPECT_EQ(panel()->holes()[1].indices, inBand);
  panel()->removeHole(1);
  ASSERT_EQ(panel()->holes().size(), 1U);

  // Preview, off the GUI thread.
  panel()->previewAction()->trigger();
  EXPECT_TRUE(panel()->isRunning());
  ASSERT_TRUE(waitForPreview());
  ASSERT_TRUE(panel()->previewResult().has_value()) << panel()->statusText().toStdString();
  const core::CompletionResult result = *panel()->previewResult();
  ASSERT_EQ(result.holes.size(), 1U);
  const std::size_t added = result.points.size();
  ASSERT_GT(added, 40U) << panel()->figuresText().toStdString();
  EXPECT_EQ(result.holes[0].pointsAdded, added);
  EXPECT_FALSE(result.holes[0].pairs.empty());
  EXPECT_EQ(scene()->completionOverlay().preview, result.points);
  EXPECT_EQ(scene()->completionOverlay().sources.size(), result.holes[0].pairs.size());
  EXPECT_TRUE(panel()->figuresText().contains(QString::number(added)));
  EXPECT_TRUE(panel()->acceptAction()->isEnabled());
  // The new points fill the cut: near the removed vertices, none far off the true surface (the issue's bounds:
  // mean ≤ 1% of the diagonal, worst ≤ 3%).
  const core::PointIndex removed(cut.removed);
  const core::PointIndex truth(cut.full.points);
  double sum = 0;
  double worst = 0;
  for (const core::Vec3& p : result.points) {
    sum += (cut.removed[static_cast<std::size_t>(removed.nearest(p))] - p).norm();
    worst = std::max(worst, (cut.full.points[static_cast<std::size_t>(truth.nearest(p))] - p).norm());
  }
  std::printf("elephant shin: %zu new points for %zu removed, mean %.2f%%, worst %.2f%% of the diagonal\n", added,
              cut.removed.size(), 100 * sum / added / diagonal, 100 * worst / diagonal);
  EXPECT_LE(sum / static_cast<double>(added), 0.01 * diagonal);
  EXPECT_LE(worst, 0.03 * diagonal);

  // Accept: one undo step; the scanned points first, unchanged, then the new ones, flagged.
  const core::PointCloud original = doc.inputs().data->cloud;
  const int undoSteps = doc.undoStack()->count();
  panel()->acceptAction()->trigger();
  ASSERT_EQ(doc.undoStack()->count(), undoSteps + 1);
  const core::PointCloud& completed = doc.inputs().data->cloud;
  ASSERT_EQ(completed.size(), original.size() + added);
  EXPECT_TRUE(std::equal(original.points.begin(), original.points.end(), completed.points.begin()));
  EXPECT_TRUE(std::equal(result.points.begin(), result.points.end(), completed.points.begin() + original.size()));
  std::vector<std::uint8_t> flags(original.size(), 0);
  flags.resize(completed.size(), 1);
  EXPECT_EQ(doc.inputs().synthesized, flags);
  EXPECT_TRUE(panel()->holes().empty());
  EXPECT_TRUE(scene()->completionOverlay().preview.empty());
  EXPECT_EQ(scene()->colourMode(), ColourMode::Synthesized);
  settle();
  EXPECT_EQ(scene()->pointColour(original.size()), QColor(255, 150, 30));
  EXPECT_NE(scene()->pointColour(0), QColor(255, 150, 30));
  ASSERT_TRUE(doc.waitUntilIdle(120'000));  // the detection re-runs on the completed cloud
  EXPECT_TRUE(doc.result().complete);
  EXPECT_EQ(doc.result().surface->pointToNode.size(), completed.size());

  // Undo restores the cloud exactly; redo puts the same points back.
  doc.undoStack()->undo();
  EXPECT_EQ(doc.inputs().data->cloud.points, original.points);
  EXPECT_TRUE(doc.inputs().synthesized.empty());
  doc.undoStack()->redo();
  ASSERT_EQ(doc.inputs().data->cloud.size(), original.size() + added);
  EXPECT_TRUE(std::equal(result.points.begin(), result.points.end(),
                         doc.inputs().data->cloud.points.begin() + original.size()));
  EXPECT_EQ(doc.inputs().synthesized, flags);
  ASSERT_TRUE(doc.waitUntilIdle(120'000));

  // Export: PLY, XYZ and PCD with the flag; the points read back as written (single precision in PLY).
  for (const char* name : {"completed.ply", "completed.xyz", "completed.pcd"}) {
    const QString path = dir.filePath(QString::fromLatin1(name));
    ASSERT_TRUE(window->exportCompletedScan(path, false, io::XyzLayout::Flagged)) << name;
    const core::PointCloud back = io::readPointCloud(path.toStdString());
    ASSERT_EQ(back.size(), completed.size()) << name;
    for (std::size_t i = 0; i < back.size(); i += 97)
      EXPECT_LT((back.points[i] - completed.points[i]).norm(), 1e-5 * diagonal) << name << " point " << i;
    EXPECT_EQ(io::readSynthesizedFlags(path.toStdString()), flags) << name;
  }
  // XYZ is plain by default: x y z on every line, no header, no flag column (what other tools read).
  const QString plain = dir.filePath("plain.xyz");
  ASSERT_TRUE(window->exportCompletedScan(plain, false));
  QFile plainFile(plain);
  ASSERT_TRUE(plainFile.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = plainFile.readAll().split('\n');
  ASSERT_GE(lines.size(), static_cast<qsizetype>(completed.size()));
  EXPECT_EQ(lines.front().split(' ').size(), completed.hasNormals() ? 6 : 3) << lines.front().toStdString();
  bool isNumber = false;
  lines.front().split(' ').front().toDouble(&isNumber);
  EXPECT_TRUE(isNumber) << "a header line: " << lines.front().toStdString();
  EXPECT_EQ(io::readPointCloud(plain.toStdString()).size(), completed.size());
  EXPECT_TRUE(io::readSynthesizedFlags(plain.toStdString()).empty());
  // Only the new points.
  const QString onlyNew = dir.filePath("new_points.ply");
  ASSERT_TRUE(window->exportCompletedScan(onlyNew, true));
  const core::PointCloud newBack = io::readPointCloud(onlyNew.toStdString());
  ASSERT_EQ(newBack.size(), added);
  EXPECT_LT((newBack.points.back() - result.points.back()).norm(), 1e-5 * diagonal);
  EXPECT_EQ(io::readSynthesizedFlags(onlyNew.toStdString()), std::vector<std::uint8_t>(added, 1));
  // Reopened, the completed scan keeps its flags.
  doc.openCloud(dir.filePath("completed.ply"));
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  EXPECT_EQ(doc.inputs().synthesized, flags);
  doc.undoStack()->undo();
  ASSERT_TRUE(doc.waitUntilIdle(120'000));

  // Never over the input, never a partial file: both are refused with the file named, nothing written.
  const QByteArray input = [&] {
    QFile file(cut.path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly));
    return file.readAll();
  }();
  EXPECT_FALSE(window->exportCompletedScan(cut.path, false));
  QFile again(cut.path);
  ASSERT_TRUE(again.open(QIODevice::ReadOnly));
  EXPECT_EQ(again.readAll(), input);
  QFile blocker(dir.filePath("not_a_folder"));
  ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  const QString unwritable = dir.filePath("not_a_folder/completed.ply");
  EXPECT_FALSE(window->exportCompletedScan(unwritable, false));
  EXPECT_FALSE(QFileInfo::exists(unwritable));
  EXPECT_EQ(QDir(dir.path()).entryList({"*.tmp*", ".*completed*"}, QDir::Files | QDir::Hidden).size(), 0);
}

TEST_F(CompletionPanelTest, TheSessionKeepsThePaintedHolesAndTheAcceptedPoints) {
  // While a hole is painted the cloud is grey: no region colour can be taken for the hole.
  scene()->paintHoleAction()->trigger();
  const std::vector<int> painted = paintRim();
  ASSERT_FALSE(painted.empty());
  settle();
  const QColor elsewhere = scene()->pointColour(0);
  EXPECT_TRUE(elsewhere.red() == elsewhere.green() && elsewhere.green() == elsewhere.blue());
  EXPECT_TRUE(panel()->hasUnsavedWork());  // closing would ask

  // Saved: the session lists the hole; reopened, the hole is back on the same points.
  const QString first = dir.filePath("painted.symskel");
  ASSERT_TRUE(window->saveSessionTo(first));
  EXPECT_FALSE(panel()->hasUnsavedWork());
  const std::vector<core::Hole> holes = panel()->holes();
  panel()->removeHole(0);
  EXPECT_TRUE(panel()->hasUnsavedWork());
  ASSERT_TRUE(window->openSessionFrom(first));
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  settle();
  ASSERT_EQ(panel()->holes().size(), 1U);
  EXPECT_EQ(panel()->holes()[0].indices, holes[0].indices);
  EXPECT_FALSE(panel()->hasUnsavedWork());

  // Accepted points: the preview's pairs go with the preview, the new points stay, unhidden.
  panel()->preview();
  ASSERT_TRUE(waitForPreview());
  ASSERT_TRUE(panel()->previewResult().has_value()) << panel()->statusText().toStdString();
  EXPECT_FALSE(scene()->completionOverlay().sources.empty());
  ASSERT_TRUE(panel()->accept());
  EXPECT_TRUE(scene()->completionOverlay().sources.empty());
  EXPECT_TRUE(scene()->completionOverlay().preview.empty());
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  const core::PointCloud completed = doc.inputs().data->cloud;
  const std::vector<std::uint8_t> flags = doc.inputs().synthesized;
  ASSERT_GT(doc.inputs().synthesizedCount(), 0U);

  // A file of that name that is not the session's is left alone: the completed scan takes another name.
  const QString taken = dir.filePath("completed-session.completed.ply");
  {
    QFile keep(taken);
    ASSERT_TRUE(keep.open(QIODevice::WriteOnly));
    keep.write("not ours\n");
  }
  const QString second = dir.filePath("completed-session.symskel");
  ASSERT_TRUE(window->saveSessionTo(second));
  QFile kept(taken);
  ASSERT_TRUE(kept.open(QIODevice::ReadOnly));
  EXPECT_EQ(kept.readAll(), QByteArray("not ours\n"));
  const QString beside = dir.filePath("completed-session.completed-2.ply");
  ASSERT_TRUE(QFileInfo::exists(beside));
  ASSERT_TRUE(window->saveSessionTo(second));  // saved again: its own file rewritten, no new name
  EXPECT_FALSE(QFileInfo::exists(dir.filePath("completed-session.completed-3.ply")));
  EXPECT_EQ(io::readSynthesizedFlags(beside.toStdString()), flags);

  // Reopened elsewhere: the completed cloud with its flags.
  Document other;
  MainWindow otherWindow(&other);
  otherWindow.setInteractive(false);
  ASSERT_TRUE(otherWindow.openSessionFrom(second));
  ASSERT_TRUE(other.waitUntilIdle(120'000)) << other.lastError().toStdString();
  ASSERT_TRUE(other.inputs().hasCloud());
  ASSERT_EQ(other.inputs().data->cloud.size(), completed.size());
  EXPECT_EQ(other.inputs().synthesized, flags);
  for (std::size_t i = 0; i < completed.size(); i += 53)
    EXPECT_LT((other.inputs().data->cloud.points[i] - completed.points[i]).norm(), 1e-4);
  // Saved again from there, the session's own completed scan is rewritten, not duplicated.
  ASSERT_TRUE(otherWindow.saveSessionTo(second));
  EXPECT_FALSE(QFileInfo::exists(dir.filePath("completed-session.completed-3.ply")));
  other.cancel();
}

TEST_F(CompletionPanelTest, MouseStrokesPaintEraseAndSelectARectangleWithoutTurningTheCamera) {
  QWidget* view = scene()->vtkView();
  const auto& points = doc.inputs().data->cloud.points;
  int front = -1;  // the rim point nearest the camera (largest x, looking along −x)
  for (std::size_t i = 0; i < points.size(); ++i)
    if ((points[i] - kCentre).norm() <= kRadius + 3 && (front < 0 || points[i].x() > points[front].x()))
      front = static_cast<int>(i);
  ASSERT_GE(front, 0);
  const QPoint at = scene()->widgetPosition(points[static_cast<std::size_t>(front)]).toPoint();
  const QPoint next = at + QPoint(6, 0);
  const std::vector<int> underAt = scene()->pointsUnderBrush(at);
  const std::vector<int> underNext = scene()->pointsUnderBrush(next);
  ASSERT_FALSE(underAt.empty());
  const QJsonObject cameraBefore = scene()->viewState()["camera"].toObject();

  // Not in the paint mode: a press turns the camera, nothing is painted.
  QTest::mouseClick(view, Qt::LeftButton, {}, at);
  EXPECT_TRUE(panel()->holes().empty());

  scene()->paintHoleAction()->trigger();
  QTest::mousePress(view, Qt::LeftButton, {}, at);
  QTest::mouseMove(view, next);
  QTest::mouseRelease(view, Qt::LeftButton, {}, next);
  ASSERT_EQ(panel()->holes().size(), 1U);
  std::vector<int> stroke;
  std::set_union(underAt.begin(), underAt.end(), underNext.begin(), underNext.end(), std::back_inserter(stroke));
  EXPECT_EQ(panel()->holes()[0].indices, stroke);
  EXPECT_EQ(scene()->viewState()["camera"].toObject(), cameraBefore);  // the drag painted, it did not rotate

  // Shift: the press erases what is under the brush.
  QTest::mousePress(view, Qt::LeftButton, Qt::ShiftModifier, at);
  QTest::mouseRelease(view, Qt::LeftButton, Qt::ShiftModifier, at);
  std::vector<int> erased;
  std::set_difference(stroke.begin(), stroke.end(), underAt.begin(), underAt.end(), std::back_inserter(erased));
  EXPECT_EQ(panel()->holes()[0].indices, erased);

  // Ctrl: a rubber band adds the points drawn inside it.
  const QRect band(at - QPoint(25, 25), at + QPoint(25, 25));
  const std::vector<int> inBand = scene()->pointsInRectangle(QRectF(band.topLeft(), band.bottomRight()));
  ASSERT_FALSE(inBand.empty());
  QTest::mousePress(view, Qt::LeftButton, Qt::ControlModifier, band.topLeft());
  QTest::mouseMove(view, band.center());
  QTest::mouseRelease(view, Qt::LeftButton, Qt::ControlModifier, band.bottomRight());
  std::vector<int> banded;
  std::set_union(erased.begin(), erased.end(), inBand.begin(), inBand.end(), std::back_inserter(banded));
  EXPECT_EQ(panel()->holes()[0].indices, banded);
  EXPECT_EQ(scene()->viewState()["camera"].toObject(), cameraBefore);

  // Off again (the action, as its toolbar button): the panel keeps the hole, the view its camera.
  scene()->paintHoleAction()->trigger();
  EXPECT_FALSE(scene()->isPaintingHoles());
  EXPECT_EQ(panel()->holes().size(), 1U);
}

// Find Holes (issue 24): a click on the panel's button finds the cut shin from the symmetry, lists it as a ball that
// holds the cut, and its preview fills it; removing a found hole drops it.
TEST_F(CompletionPanelTest, FindHolesListsTheCutShinAndPreviewFillsIt) {
  auto* find = window->findChild<QPushButton*>("completion.find");
  ASSERT_NE(find, nullptr);
  QTest::mouseClick(find, Qt::LeftButton);
  ASSERT_GE(panel()->holes().size(), 1U) << panel()->statusText().toStdString();
  const core::Hole& found = panel()->holes().front();
  EXPECT_EQ(found.kind, core::Hole::Kind::Sphere);
  EXPECT_LE((found.centre - kCentre).norm(), found.radius);
  EXPECT_TRUE(panel()->statusText().contains("Found")) << panel()->statusText().toStdString();
  panel()->previewAction()->trigger();
  ASSERT_TRUE(waitForPreview());
  ASSERT_TRUE(panel()->previewResult().has_value());
  EXPECT_GT(panel()->previewResult()->points.size(), 40U);
  const std::size_t listed = panel()->holes().size();
  panel()->removeHole(0);
  EXPECT_EQ(panel()->holes().size(), listed - 1);
}

TEST_F(CompletionPanelTest, CancelDropsThePreviewAndAddsNothing) {
  panel()->addSphereHole(kCentre, kRadius);
  ASSERT_EQ(panel()->holes().size(), 1U);
  const std::size_t count = doc.inputs().data->cloud.size();
  panel()->previewAction()->trigger();
  ASSERT_TRUE(panel()->isRunning());
  EXPECT_TRUE(panel()->cancelAction()->isEnabled());
  panel()->cancelAction()->trigger();
  EXPECT_FALSE(panel()->isRunning());
  EXPECT_TRUE(panel()->statusText().contains("Cancelled")) << panel()->statusText().toStdString();
  QTest::qWait(1500);  // the job ends; its outcome must not come back as a preview
  EXPECT_FALSE(panel()->previewResult().has_value());
  EXPECT_FALSE(panel()->acceptAction()->isEnabled());
  EXPECT_FALSE(panel()->accept());
  EXPECT_EQ(doc.inputs().data->cloud.size(), count);
  // The hole stays: a second preview runs to the end.
  panel()->previewAction()->trigger();
  ASSERT_TRUE(waitForPreview());
  ASSERT_TRUE(panel()->previewResult().has_value());
  EXPECT_GT(panel()->previewResult()->points.size(), 40U);
  panel()->discardAction()->trigger();
  EXPECT_FALSE(panel()->previewResult().has_value());
  EXPECT_TRUE(scene()->completionOverlay().preview.empty());
  EXPECT_EQ(doc.inputs().data->cloud.size(), count);
}

TEST_F(CompletionPanelTest, WithoutACurrentResultThePreviewWaitsForTheDetection) {
  doc.setAutoRun(false);
  doc.setParameter("similarity.threshold", 0.06);  // the shown result is not current any more
  ASSERT_FALSE(doc.resultIsCurrent());
  panel()->addSphereHole(kCentre, kRadius);
  panel()->previewAction()->trigger();
  EXPECT_TRUE(panel()->isWaitingForDetection());
  EXPECT_TRUE(panel()->statusText().contains("detection")) << panel()->statusText().toStdString();
  ASSERT_TRUE(waitForPreview());
  EXPECT_TRUE(doc.resultIsCurrent());
  ASSERT_TRUE(panel()->previewResult().has_value()) << panel()->statusText().toStdString();
  EXPECT_GT(panel()->previewResult()->points.size(), 0U);
}

TEST(CompletionScripted, HoleAndCompleteAddThePointsAndSaveAScreenshot) {
  QTemporaryDir dir;
  const CutElephant cut = cutElephant(dir);
  const QString png = dir.filePath("completion.png");
  QProcess studio;
  studio.start(QStringLiteral(SYMSKEL_STUDIO_PATH),
               {"--cloud", cut.path, "--skeleton", sampleSkeleton(), "--hole", "sphere:13.9,14,-0.4,11", "--complete",
                "--screenshot", png, "--size", "1280x800", "--quit"});
  ASSERT_TRUE(studio.waitForFinished(180'000));
  const QString out = QString::fromLocal8Bit(studio.readAllStandardOutput());
  ASSERT_EQ(studio.exitCode(), 0) << studio.readAllStandardError().toStdString();
  EXPECT_TRUE(out.contains("hole 1: ")) << out.toStdString();
  EXPECT_FALSE(out.contains("hole 1: 0 points")) << out.toStdString();
  EXPECT_EQ(QImage(png).size(), QSize(1280, 800));
  // A malformed hole is a usage error.
  QProcess bad;
  bad.start(QStringLiteral(SYMSKEL_STUDIO_PATH),
            {"--cloud", cut.path, "--skeleton", sampleSkeleton(), "--hole", "sphere:1,2,3", "--complete", "--quit"});
  ASSERT_TRUE(bad.waitForFinished(60'000));
  EXPECT_EQ(bad.exitCode(), 2);
  EXPECT_TRUE(QString::fromLocal8Bit(bad.readAllStandardError()).contains("sphere:X,Y,Z,R"));
}

// --find-holes: the scripted Find Holes finds the cut shin and fills it; without --run it is a usage error.
TEST(CompletionScripted, FindHolesFindsAndFillsTheCut) {
  QTemporaryDir dir;
  const CutElephant cut = cutElephant(dir);
  QProcess studio;
  studio.start(QStringLiteral(SYMSKEL_STUDIO_PATH),
               {"--cloud", cut.path, "--skeleton", sampleSkeleton(), "--run", "--complete", "--find-holes", "--quit"});
  ASSERT_TRUE(studio.waitForFinished(180'000));
  const QString out = QString::fromLocal8Bit(studio.readAllStandardOutput());
  ASSERT_EQ(studio.exitCode(), 0) << studio.readAllStandardError().toStdString();
  EXPECT_TRUE(out.contains("find holes: Found")) << out.toStdString();
  EXPECT_TRUE(out.contains("hole 1: ")) << out.toStdString();
  EXPECT_FALSE(out.contains("hole 1: 0 points")) << out.toStdString();
  QProcess bad;
  bad.start(QStringLiteral(SYMSKEL_STUDIO_PATH),
            {"--cloud", cut.path, "--skeleton", sampleSkeleton(), "--complete", "--find-holes", "--quit"});
  ASSERT_TRUE(bad.waitForFinished(60'000));
  EXPECT_EQ(bad.exitCode(), 2);
  EXPECT_TRUE(QString::fromLocal8Bit(bad.readAllStandardError()).contains("--find-holes"));
}

}  // namespace
}  // namespace symskel::gui
