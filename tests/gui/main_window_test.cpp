// The studio as a user drives it: the main window with every panel, on the bundled sample, under a real display.
#include "main_window.h"

#include "colour_maps.h"
#include "document.h"
#include "panels/clusters_panel.h"
#include "panels/heatmap_widget.h"
#include "panels/log_panel.h"
#include "panels/vote_matrix_panel.h"
#include "parameter_editor.h"
#include "scene_view.h"
#include "studio_fixture.h"

#include "symskel/io/output.h"
#include "symskel/version.h"

#include <QAbstractItemModel>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QGroupBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>

namespace symskel::gui {
namespace {

using testing::CascadeCounts;
using testing::countsOf;
using testing::kIdleTimeoutMs;
using testing::openSampleAndRun;
using testing::waitFor;

class StudioWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    window = std::make_unique<MainWindow>(&doc);
    window->setInteractive(false);
    window->resize(1500, 950);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    ASSERT_TRUE(openSampleAndRun(doc)) << doc.lastError().toStdString();
    settle();
  }
  void TearDown() override {
    doc.cancel();
    window.reset();
  }

  // Lets the views take the newest result and repaint.
  void settle() {
    for (int i = 0; i < 5; ++i) {
      QApplication::processEvents();
      QTest::qWait(20);
    }
  }

  // What the Filters panel shows, read from its count labels.
  CascadeCounts shownCounts() const {
    auto count = [&](const char* name) -> std::size_t {
      const auto* label = window->findChild<QLabel*>(QString::fromLatin1(name));
      EXPECT_NE(label, nullptr) << name;
      return label != nullptr ? label->property("count").toULongLong() : 0;
    };
    return {count("count.similarity"), count("count.branch"),       count("count.profile"),
            count("count.support"),    count("count.electorPairs"), count("count.symmetric")};
  }

  QDoubleSpinBox* spinBoxOf(const char* parameter) const {
    auto* editor = window->findChild<ParameterEditor*>(QString::fromLatin1(parameter));
    return editor != nullptr ? editor->findChild<QDoubleSpinBox*>() : nullptr;
  }

  Document doc;
  std::unique_ptr<MainWindow> window;
};

TEST_F(StudioWindow, ThePanelsShowTheCoresCounts) {
  EXPECT_EQ(shownCounts(), countsOf(doc.result()));
  const core::DetectionStats& s = doc.result().stats;
  EXPECT_GT(s.symmetricPairs, 10u);
  EXPECT_GE(s.clusterCount, 2);
}

TEST_F(StudioWindow, AThresholdChangeUpdatesTheCountsAndThePicture) {
  const CascadeCounts before = shownCounts();
  const QImage pictureBefore = window->scene()->screenshot();
  QDoubleSpinBox* threshold = spinBoxOf("similarity.threshold");
  ASSERT_NE(threshold, nullptr);

  // Figures, not a timed assertion (timing targets belong in benchmarks): when the panel holds the new count,
  // and when the next frame of the window (which shows it) is done.
  QElapsedTimer clock;
  qint64 countsAt = -1;
  QObject::connect(&doc, &Document::resultChanged, window.get(), [&] {
    if (countsAt < 0 && shownCounts().similarity != before.similarity) countsAt = clock.elapsed();
  });
  clock.start();
  threshold->setValue(0.12);  // as typing in the box does
  ASSERT_TRUE(waitFor([&] { return countsAt >= 0; }, 10'000));
  std::printf(
      "[ figures  ] similarity threshold change: new counts in the panel after %lld ms, painted after %lld ms\n",
      static_cast<long long>(countsAt), static_cast<long long>(clock.elapsed()));
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  settle();

  EXPECT_DOUBLE_EQ(doc.params().similarity.threshold, 0.12);
  EXPECT_EQ(shownCounts(), countsOf(doc.result()));
  EXPECT_GT(shownCounts().similarity, before.similarity);
  EXPECT_NE(window->scene()->screenshot(), pictureBefore);
}

// Issue 27: a large cloud's frames took the cores its run needed (1M points: ~300 ms a frame on software OpenGL,
// slider to picture 813 ms). From a change until a pause after its run, the cloud is drawn from its subset.
TEST(StudioLargeCloud, IsDrawnThinnedWhileTuningAndWholeAfterAPause) {
  QTemporaryDir folder;
  ASSERT_TRUE(folder.isValid());
  // 42 copies of the elephant's 6,034 vertices, each moved by less than a thousandth of its size: 253,428 points.
  core::PointCloud elephant;
  {
    QFile obj(testing::sampleCloud());
    ASSERT_TRUE(obj.open(QIODevice::ReadOnly | QIODevice::Text));
    while (!obj.atEnd()) {
      const QList<QByteArray> words = obj.readLine().simplified().split(' ');
      if (words.size() == 4 && words[0] == "v")
        elephant.points.emplace_back(words[1].toDouble(), words[2].toDouble(), words[3].toDouble());
    }
  }
  ASSERT_EQ(elephant.points.size(), 6034u);
  core::PointCloud large;
  for (int copy = 0; copy < 42; ++copy) {
    for (const core::Vec3& p : elephant.points)
      large.points.push_back(p + 0.01 * core::Vec3(std::sin(copy * 1.3), std::cos(copy * 0.7), std::sin(copy * 2.1)));
  }
  const QString path = folder.filePath("large.ply");
  io::writePointCloudPly(path.toStdString(), large);

  Document doc;
  MainWindow window(&doc);
  window.setInteractive(false);
  window.resize(1200, 800);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  doc.openPair(path, testing::sampleSkeleton());
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  if (!doc.resultIsCurrent()) doc.run();
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  ASSERT_TRUE(waitFor([&] { return window.scene()->drawsFullDetail(); }, 5'000)) << "whole after the first run";

  // Read in the slots (after the scene's own, connected first): how it draws as the run starts and as it ends.
  int thinnedAtStart = -1;
  int thinnedAtEnd = -1;
  QObject::connect(&doc, &Document::busyChanged, &window, [&](bool busy) {
    (busy ? thinnedAtStart : thinnedAtEnd) = window.scene()->drawsFullDetail() ? 0 : 1;
  });
  doc.setParameter("similarity.threshold", 0.08);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_EQ(thinnedAtStart, 1);
  EXPECT_EQ(thinnedAtEnd, 1) << "the full cloud must wait for a pause after the run";
  EXPECT_TRUE(waitFor([&] { return window.scene()->drawsFullDetail(); }, 5'000));

  // Turning: the subset's point budget adapts to the frame times within its bounds; whole again afterwards.
  const SceneView::FrameTimes times = window.scene()->measureFrameTimes(12);
  EXPECT_EQ(times.points, large.points.size());
  EXPECT_GE(times.pointsWhileRotating, SceneView::kMinInteractionPoints);
  EXPECT_LE(times.pointsWhileRotating, SceneView::kInteractionPoints);
  EXPECT_TRUE(window.scene()->drawsFullDetail());
}

// Issue 23: while a slider is dragged, every partial result used to turn the view plain grey ("Region not computed
// yet") until the complete one arrived. The previous colouring now stays, dimmed, with an "updating" note.
TEST_F(StudioWindow, WhileANewResultIsComputedThePreviousColouringStays) {
  ASSERT_EQ(window->scene()->colourMode(), ColourMode::Region);
  int partialFrames = 0;
  int plainFrames = 0;
  QObject::connect(&doc, &Document::resultChanged, window.get(), [&] {
    if (doc.result().complete) return;
    ++partialFrames;
    const LegendContent& legend = window->scene()->legend();
    if (legend.title.isEmpty() || legend.entries.empty() || legend.notes.join(' ').contains("not computed"))
      ++plainFrames;
  });
  for (const double value : {0.06, 0.07, 0.08}) {
    doc.setParameter("similarity.threshold", value);  // each a filter change: counts first, then the regions
    ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  }
  EXPECT_GT(partialFrames, 0) << "no partial result came: the test measures nothing";
  EXPECT_EQ(plainFrames, 0) << "frames without the previous colouring during the update";
  settle();
  EXPECT_FALSE(window->scene()->legend().notes.join(' ').contains("updating")) << "the badge stayed after the run";
}

TEST_F(StudioWindow, ClickingAVoteMatrixCellSelectsItsNodePairAndListsItsElectors) {
  VoteMatrixPanel* votes = window->voteMatrixPanel();
  window->findChild<QDockWidget*>("dock.votes")->raise();
  settle();
  const core::NodePair pair = doc.result().votes->symmetricPairs.front().pair;
  const QPoint centre = votes->cellCentre(pair.a, pair.b);
  ASSERT_EQ(votes->cellAt(centre), QPoint(pair.a, pair.b));
  QTest::mouseClick(votes->heatmapWidget(), Qt::LeftButton, {}, centre);
  EXPECT_EQ(doc.selectedPair(), pair);
  const auto* electors = votes->findChild<QAbstractItemView*>("electors");
  ASSERT_NE(electors, nullptr);
  EXPECT_GT(electors->model()->rowCount(), 0);
}

TEST_F(StudioWindow, ClickingASkeletonNodeIn3DSelectsIt) {
  const auto& skeleton = doc.result().skeleton->refined.skeleton;
  const int node = doc.result().skeleton->topology.terminals.front();
  window->scene()->pickAt(window->scene()->widgetPosition(skeleton.nodes[node]));
  EXPECT_EQ(doc.selectedNode(), node);
}

// A sample of the result that the view draws in front at its own position (the click lands on it), or -1.
int frontSample(SceneView* scene, const core::DetectionResult& result) {
  const auto& sampling = *result.sampling;
  for (std::size_t s = 0; s < sampling.samples.size(); s += 7) {
    const QPointF at = scene->widgetPosition(sampling.positions[s]);
    if (!QRectF(scene->rect()).contains(at)) continue;
    if (scene->cloudPointAt(at) == sampling.samples[s] && result.pointMap->partnerPoint[s] >= 0)
      return static_cast<int>(s);
  }
  return -1;
}

TEST_F(StudioWindow, ClickingAPointShowsItsRegionPartnerAndDistance) {
  SceneView* scene = window->scene();
  scene->setLayerVisible(SceneLayer::Skeleton, false);  // the click goes to the cloud, not to a joint
  settle();
  const core::DetectionResult& result = doc.result();
  const int s = frontSample(scene, result);
  ASSERT_GE(s, 0);
  const int point = result.sampling->samples[static_cast<std::size_t>(s)];
  scene->pickAt(scene->widgetPosition(result.sampling->positions[static_cast<std::size_t>(s)]));
  EXPECT_EQ(scene->inspectedPoint(), point);
  const PointInspection inspection = scene->inspection();
  EXPECT_EQ(inspection.sample, s);
  EXPECT_EQ(inspection.partnerPoint, result.pointMap->partnerPoint[static_cast<std::size_t>(s)]);
  EXPECT_EQ(inspection.region, result.regions->regionOfSample[static_cast<std::size_t>(s)]);
  const auto& points = doc.inputs().data->cloud.points;
  EXPECT_NEAR(
      inspection.partnerDistance,
      (points[static_cast<std::size_t>(inspection.partnerPoint)] - points[static_cast<std::size_t>(point)]).norm(),
      1e-9);
  // The card names the point, its region and its partner; the region is selected as before.
  const LegendContent& card = scene->inspectorCard();
  EXPECT_EQ(card.title, QStringLiteral("Point %1").arg(QLocale().toString(point)));
  QStringList lines;
  for (const auto& entry : card.entries) lines << entry.text;
  const QString text = lines.join('\n');
  EXPECT_TRUE(text.contains(QStringLiteral("partner point %1").arg(QLocale().toString(inspection.partnerPoint))))
      << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("region %1").arg(inspection.region))) << text.toStdString();
  EXPECT_EQ(doc.selectedRegion(), inspection.region);
  EXPECT_FALSE(scene->pointTooltip(point).isEmpty());

  // Esc (Clear selection) takes the card away; so does another cloud.
  doc.clearSelection();
  EXPECT_EQ(scene->inspectedPoint(), -1);
  EXPECT_TRUE(scene->inspectorCard().title.isEmpty());
}

TEST_F(StudioWindow, TheMeasureToolGivesTheDistanceOfTwoPickedPoints) {
  SceneView* scene = window->scene();
  scene->setLayerVisible(SceneLayer::Skeleton, false);
  settle();
  const core::DetectionResult& result = doc.result();
  std::vector<int> picked;
  std::vector<QPointF> where;
  const auto& sampling = *result.sampling;
  for (std::size_t s = 0; s < sampling.samples.size() && picked.size() < 3; s += 97) {
    const QPointF at = scene->widgetPosition(sampling.positions[s]);
    if (QRectF(scene->rect()).contains(at) && scene->cloudPointAt(at) == sampling.samples[s]) {
      picked.push_back(sampling.samples[s]);
      where.push_back(at);
    }
  }
  ASSERT_EQ(picked.size(), 3U);
  scene->measureAction()->trigger();
  ASSERT_TRUE(scene->isMeasuring());
  scene->pickAt(where[0]);
  EXPECT_EQ(scene->measuredPoints(), std::vector<int>{picked[0]});
  EXPECT_EQ(doc.selectedRegion(), -1);  // measuring does not select
  scene->pickAt(where[1]);
  ASSERT_EQ(scene->measuredPoints(), (std::vector<int>{picked[0], picked[1]}));
  const auto& points = doc.inputs().data->cloud.points;
  const double distance =
      (points[static_cast<std::size_t>(picked[1])] - points[static_cast<std::size_t>(picked[0])]).norm();
  const LegendContent& card = scene->inspectorCard();
  ASSERT_EQ(card.entries.size(), 3U);
  EXPECT_TRUE(card.entries[2].text.contains(QLocale().toString(distance, 'g', 5)))
      << card.entries[2].text.toStdString();
  EXPECT_TRUE(card.entries[2].text.contains(QStringLiteral("of the diagonal")));
  // A third point starts a new distance; leaving the mode clears it.
  scene->pickAt(where[2]);
  EXPECT_EQ(scene->measuredPoints(), std::vector<int>{picked[2]});
  scene->measureAction()->trigger();
  EXPECT_FALSE(scene->isMeasuring());
  EXPECT_TRUE(scene->measuredPoints().empty());
  // The joints mode and the measure mode exclude each other.
  scene->setMeasuring(true);
  scene->moveJointsAction()->trigger();
  EXPECT_FALSE(scene->isMeasuring());
}

TEST_F(StudioWindow, CtrlZRestoresThePreviousParameterAndResult) {
  const CascadeCounts before = shownCounts();
  QDoubleSpinBox* threshold = spinBoxOf("profile.threshold");
  ASSERT_NE(threshold, nullptr);
  threshold->setValue(0.3);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  settle();
  ASSERT_NE(shownCounts(), before);

  // As a user does, with the keyboard focus still in the spin box just edited.
  window->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
  threshold->setFocus();
  QTest::keyClick(threshold, Qt::Key_Z, Qt::ControlModifier);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  settle();
  EXPECT_DOUBLE_EQ(doc.params().profile.threshold, 0.1);
  EXPECT_DOUBLE_EQ(threshold->value(), 0.1);
  EXPECT_EQ(shownCounts(), before);

  QTest::keyClick(threshold, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_DOUBLE_EQ(doc.params().profile.threshold, 0.3);
}

TEST_F(StudioWindow, ASessionSavesAndReloadsToTheSameResultAndView) {
  doc.setParameter("vote.threshold", 0.4);
  window->scene()->setStandardView(StandardView::PlusX);
  window->scene()->setColourMode(ColourMode::Cluster);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  QTemporaryDir dir;
  const QString path = dir.filePath("s.symskel");
  ASSERT_TRUE(window->saveSessionTo(path));
  const QJsonObject view = window->scene()->viewState();
  const CascadeCounts counts = shownCounts();
  const auto labels = doc.result().spectral->labels;

  Document other;
  MainWindow reopened(&other);
  reopened.setInteractive(false);
  reopened.show();
  ASSERT_TRUE(reopened.openSessionFrom(path));
  ASSERT_TRUE(other.waitUntilIdle(120'000));
  settle();
  EXPECT_EQ(other.params(), doc.params());
  EXPECT_EQ(countsOf(other.result()), counts);
  EXPECT_EQ(other.result().spectral->labels, labels);
  EXPECT_EQ(reopened.scene()->colourMode(), ColourMode::Cluster);
  EXPECT_EQ(reopened.scene()->viewState().value("camera"), view.value("camera"));
}

TEST_F(StudioWindow, CancelStopsALongComputationAndKeepsThePreviousResult) {
  const CascadeCounts before = shownCounts();
  const auto previous = doc.result().spectral;
  doc.setParameter("sampling.count", 6000LL);
  ASSERT_TRUE(waitFor([&] { return doc.isBusy(); }, 2000));
  auto* cancel = window->findChild<QPushButton*>("cancelRun");
  ASSERT_NE(cancel, nullptr);
  ASSERT_TRUE(waitFor([&] { return cancel->isEnabled(); }, 2000));
  QTest::mouseClick(cancel, Qt::LeftButton);
  EXPECT_FALSE(doc.isBusy());
  QTest::qWait(1000);  // whatever the cancelled run still delivers must not arrive
  settle();
  EXPECT_EQ(doc.result().spectral, previous);
  EXPECT_EQ(shownCounts(), before);
  EXPECT_FALSE(cancel->isEnabled());
}

TEST_F(StudioWindow, TheSfeScatterAndTheRegionListAreLinkedWithTheSelection) {
  window->findChild<QDockWidget*>("dock.clusters")->raise();
  settle();
  ClustersPanel* clusters = window->clustersPanel();
  int sample = -1;
  QPointF position;
  for (int s = 0; s < static_cast<int>(doc.result().sampling->samples.size()) && sample < 0; s += 37) {
    position = clusters->samplePosition(s);
    if (position.x() >= 0) sample = s;
  }
  ASSERT_GE(sample, 0) << "no sample is plotted";
  QTest::mouseClick(clusters->scatterWidget(), Qt::LeftButton, {}, position.toPoint());
  ASSERT_FALSE(doc.selectedSamples().empty());
  // The click picks the sample under the cursor (or one drawn on top of it at the same place).
  const QPointF picked = clusters->samplePosition(doc.selectedSamples().front());
  EXPECT_LT(std::hypot(picked.x() - position.x(), picked.y() - position.y()), 6.0);

  auto* regions = clusters->findChild<QTableWidget*>("regionsTable");
  ASSERT_NE(regions, nullptr);
  ASSERT_GT(regions->rowCount(), 1);
  regions->selectRow(1);
  EXPECT_GE(doc.selectedRegion(), 0);
  doc.selectRegion(doc.result().regions->regions.front().id);
  settle();
  EXPECT_FALSE(regions->selectedItems().isEmpty());
}

// The SFE components view starts past the eigenvalue-1 columns (constant on each connected part of the SCM: the
// bundled elephant's SCM has three parts), with the sparse path's component indicators and with the dense
// reference's whole-matrix basis of that eigenspace alike.
TEST_F(StudioWindow, TheSfeComponentsViewSkipsTheColumnsOfEigenvalueOne) {
  window->findChild<QDockWidget*>("dock.clusters")->raise();
  auto* projection = window->clustersPanel()->findChild<QComboBox*>("sfeProjection");
  ASSERT_NE(projection, nullptr);
  projection->setCurrentIndex(1);
  settle();
  const auto firstShown = [&] {
    const std::vector<double>& values = doc.result().spectral->eigenvalues;
    const auto ones = std::count_if(values.begin(), values.end(), [](double v) { return v >= 1.0 - 1e-9; });
    auto* x = window->clustersPanel()->findChild<QComboBox*>("sfeX");
    auto* y = window->clustersPanel()->findChild<QComboBox*>("sfeY");
    EXPECT_TRUE(x != nullptr && y != nullptr);
    if (x == nullptr || y == nullptr) return std::make_pair(-1, -1);
    EXPECT_GE(ones, 2) << "the sample's SCM is expected in several parts";
    EXPECT_GT(x->count(), ones + 1);
    for (int k = 0; k < x->count(); ++k)
      EXPECT_EQ(x->itemData(k, Qt::ToolTipRole).toString().contains(QStringLiteral("eigenvalue 1")), k < ones)
          << "column " << k;
    EXPECT_EQ(y->currentIndex(), x->currentIndex() + 1);
    return std::make_pair(x->currentIndex(), static_cast<int>(ones));
  };
  const auto [sparseFirst, sparseOnes] = firstShown();
  EXPECT_EQ(sparseFirst, sparseOnes);
  doc.setParameter(QStringLiteral("spectral.dense"), core::ParamValue{true});
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  settle();
  ASSERT_TRUE(doc.result().params.spectral.dense);
  const auto [denseFirst, denseOnes] = firstShown();
  EXPECT_EQ(denseOnes, sparseOnes);
  EXPECT_EQ(denseFirst, denseOnes);
}

TEST_F(StudioWindow, ThePlotsAndTheVoteMatrixExportAsPngAndSvg) {
  QTemporaryDir dir;
  for (const char* suffix : {"png", "svg"}) {
    const QString votes = dir.filePath(QStringLiteral("votes.") + suffix);
    const QString scatter = dir.filePath(QStringLiteral("sfe.") + suffix);
    const QString spectrum = dir.filePath(QStringLiteral("spectrum.") + suffix);
    ASSERT_TRUE(window->voteMatrixPanel()->exportImage(votes));
    ASSERT_TRUE(window->clustersPanel()->exportScatter(scatter));
    ASSERT_TRUE(window->clustersPanel()->exportEigenvalues(spectrum));
    for (const QString& path : {votes, scatter, spectrum}) {
      if (QLatin1String(suffix) == QLatin1String("png")) {
        EXPECT_FALSE(QImage(path).isNull()) << path.toStdString();
      } else {
        QSvgRenderer svg(path);
        EXPECT_TRUE(svg.isValid()) << path.toStdString();
      }
    }
  }
  ASSERT_TRUE(window->scene()->saveScreenshot(dir.filePath("view.png")));
  EXPECT_EQ(QImage(dir.filePath("view.png")).size(), window->scene()->size() * window->devicePixelRatio());
}

TEST_F(StudioWindow, TheVoteMatrixIsLabelledByBranchAndZoomsToABranchPair) {
  auto* votes = window->voteMatrixPanel();
  window->findChild<QDockWidget*>("dock.votes")->raise();
  settle();
  auto* heatmap = qobject_cast<HeatmapWidget*>(votes->heatmapWidget());
  ASSERT_NE(heatmap, nullptr);
  const auto& branches = doc.result().skeleton->topology.branches;
  const std::vector<HeatmapBlock>& blocks = heatmap->blocks();
  ASSERT_GE(blocks.size(), 2U);
  EXPECT_EQ(blocks.front().label, QStringLiteral("B0"));
  int covered = 0;
  for (const HeatmapBlock& block : blocks) covered += block.length;
  EXPECT_EQ(covered, heatmap->size());          // every node in one block
  EXPECT_EQ(blocks[0].colour, labelColour(0));  // the 3D view's branch colour
  EXPECT_LE(blocks[0].length, static_cast<int>(branches[0].size()));

  // B1 on top, then B0 on the left: the view shows branch 1's columns × branch 0's rows.
  const QPoint before = heatmap->cellAt(heatmap->rect().center());
  const QPoint top = heatmap->labelCentre(1, true);
  EXPECT_EQ(heatmap->labelAt(top), (std::pair<int, bool>{1, true}));
  QTest::mouseClick(heatmap, Qt::LeftButton, {}, top);
  heatmap->fitToView();  // branch 0's rows are out of view: Fit, then its label
  const QPoint left = heatmap->labelCentre(0, false);
  EXPECT_EQ(heatmap->labelAt(left), (std::pair<int, bool>{0, false}));
  QTest::mouseClick(heatmap, Qt::LeftButton, {}, left);
  const QPoint middle = heatmap->rect().center() + QPoint(HeatmapWidget::kAxisStrip, HeatmapWidget::kAxisStrip) / 2;
  const QPoint cell = heatmap->cellAt(middle);
  ASSERT_GE(cell.x(), 0);
  auto blockOf = [&](int node) {
    for (std::size_t b = 0; b < branches.size(); ++b)
      if (std::find(branches[b].begin(), branches[b].end(), node) != branches[b].end()) return static_cast<int>(b);
    return -1;
  };
  EXPECT_EQ(blockOf(cell.x()), 1);
  EXPECT_EQ(blockOf(cell.y()), 0);
  EXPECT_NE(cell, before);
  // A click on the labels does not select a pair.
  EXPECT_FALSE(doc.hasSelectedPair());

  // The exported figure carries the labels: the SVG names the branches, the PNG has their colours in the strips.
  QTemporaryDir dir;
  const QString svg = dir.filePath("votes.svg");
  ASSERT_TRUE(votes->exportImage(svg));
  QFile file(svg);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QByteArray text = file.readAll();
  EXPECT_TRUE(text.contains(">B0<") || text.contains("B0")) << "no branch label in the SVG";
  EXPECT_TRUE(text.contains("symmetric pair"));
  const QString png = dir.filePath("votes.png");
  ASSERT_TRUE(votes->exportImage(png));
  const QImage image(png);
  bool found = false;
  for (int x = 0; x < image.width() && !found; ++x)
    for (int y = 0; y < image.height() / 4 && !found; ++y) found = image.pixelColor(x, y) == blocks[0].colour;
  EXPECT_TRUE(found) << "branch 0's colour is not in the exported figure's top strip";
}

TEST(StudioSkeleton, ExtractingASkeletonFromTheDataPanelRunsTheDetectionAndIsUndoable) {
  Document doc;
  MainWindow window(&doc);
  window.setInteractive(false);
  window.show();
  doc.openCloud(testing::sampleCloud());
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  ASSERT_FALSE(doc.inputs().hasSkeleton());
  auto* extract = window.findChild<QPushButton*>("data.extract");
  ASSERT_NE(extract, nullptr);
  ASSERT_TRUE(extract->isEnabled());
  QTest::mouseClick(extract, Qt::LeftButton);
  ASSERT_TRUE(waitFor([&] { return doc.inputs().hasSkeleton(); }, 60'000)) << doc.lastError().toStdString();
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  EXPECT_EQ(doc.inputs().data->surfaceMap.size(), doc.inputs().data->cloud.size());
  EXPECT_TRUE(doc.hasResult() && doc.result().complete);

  QTemporaryDir dir;
  doc.saveSkeleton(dir.filePath("extracted.cg"));
  EXPECT_TRUE(QFileInfo::exists(dir.filePath("extracted.cg")));
  EXPECT_TRUE(QFileInfo::exists(dir.filePath("extracted.map.txt")));

  doc.undoStack()->undo();
  EXPECT_FALSE(doc.inputs().hasSkeleton());
}

TEST(StudioRecovery, AnAutosavedSessionIsRestoredAfterACrash) {
  QTemporaryDir dir;
  const QString autosave = dir.filePath("autosave.symskel");
  core::Params changed;
  {
    Document doc;
    MainWindow window(&doc, autosave);
    window.setInteractive(false);
    window.show();
    ASSERT_TRUE(openSampleAndRun(doc));
    doc.setParameter("vote.threshold", 0.35);
    changed = doc.params();
    // Saved for recovery within seconds of the change, without waiting for the periodic autosave.
    // The load's own autosave may come first: wait for the one that holds the change.
    ASSERT_TRUE(waitFor(
        [&] {
          QFile file(autosave);
          if (!file.open(QIODevice::ReadOnly)) return false;
          const QJsonObject params = QJsonDocument::fromJson(file.readAll()).object().value("params").toObject();
          return params.value("vote.threshold").toDouble() == 0.35;
        },
        10'000));
    doc.cancel();
    // The window goes without a close event, as in a crash: the autosave stays.
  }
  ASSERT_TRUE(QFileInfo::exists(autosave));
  Document doc;
  MainWindow window(&doc, autosave);
  window.setInteractive(false);
  window.show();
  ASSERT_TRUE(window.offerRecovery(false));
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  EXPECT_EQ(doc.params(), changed);
  EXPECT_TRUE(doc.inputs().hasCloud());
  EXPECT_TRUE(doc.resultIsCurrent());
  // A normal close removes it: there is nothing to recover next time.
  window.close();
  EXPECT_FALSE(QFileInfo::exists(autosave));
}

// Issue 8: closing the window while a computation runs stops it at once: the window closes without waiting for
// it, and the document (whose worker thread the computation runs on) goes within a few seconds.
TEST(StudioWindowClose, ClosingTheWindowMidComputationDoesNotWaitForIt) {
  QTemporaryDir dir;
  auto doc = std::make_unique<Document>();
  {
    MainWindow window(doc.get(), dir.filePath("autosave.symskel"));
    window.setInteractive(false);
    window.show();
    ASSERT_TRUE(openSampleAndRun(*doc));
    doc->setParameter("sampling.count", 6000LL);
    ASSERT_TRUE(waitFor([&] { return doc->isBusy(); }, 1000));
    QElapsedTimer closing;
    closing.start();
    EXPECT_TRUE(window.close());
    EXPECT_LT(closing.elapsed(), 1000);
    EXPECT_FALSE(doc->isBusy());
  }
  QElapsedTimer destroying;
  destroying.start();
  doc.reset();
  EXPECT_LT(destroying.elapsed(), 5000);
}

/// Limits the size of the files this process writes while it lives (RLIMIT_FSIZE; SIGXFSZ ignored, so a write
/// beyond it fails with EFBIG as on a full disk).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    m_handler = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &m_previous);
    rlimit limit = m_previous;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &m_previous);
    std::signal(SIGXFSZ, m_handler);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit m_previous{};
  void (*m_handler)(int) = nullptr;
};

// Issue 8: a full disk on export: the studio says so, writes no partial file and leaves the previous file as it
// was (the completed scan and the session, both through the same atomic writer).
TEST(StudioExport, AFullDiskLeavesThePreviousFileIntactAndSaysSo) {
  QTemporaryDir dir;
  Document doc;
  MainWindow window(&doc, QString());
  window.setInteractive(false);
  window.show();
  ASSERT_TRUE(openSampleAndRun(doc));
  const QString scan = dir.filePath("scan.ply");
  const QString session = dir.filePath("work.symskel");
  for (const QString& path : {scan, session}) {
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("the previous file\n");
  }
  {
    const FileSizeLimit full(4096);  // the elephant's PLY is 79 kB
    EXPECT_FALSE(window.exportCompletedScan(scan, false));
  }
  EXPECT_TRUE(window.logPanel()->logText().contains("writing failed (disk full?)"))
      << window.logPanel()->logText().toStdString();
  {
    const FileSizeLimit full(16);  // a session file is a few hundred bytes
    EXPECT_FALSE(window.saveSessionTo(session));
  }
  for (const QString& path : {scan, session}) {
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_EQ(file.readAll(), QByteArray("the previous file\n")) << path.toStdString();
  }
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 2) << "a partial or temporary file";
  // With room again both are written.
  EXPECT_TRUE(window.exportCompletedScan(scan, false));
  EXPECT_TRUE(window.saveSessionTo(session));
  EXPECT_GT(QFileInfo(scan).size(), 60'000);
}

TEST(StudioWindowOpen, DroppedFilesOpenAsCloudAndSkeleton) {
  Document doc;
  MainWindow window(&doc);
  window.setInteractive(false);
  window.openFiles({testing::sampleSkeleton(), testing::sampleCloud()});
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  EXPECT_EQ(doc.inputs().cloudPath, QFileInfo(testing::sampleCloud()).absoluteFilePath());
  EXPECT_EQ(doc.inputs().skeletonPath, QFileInfo(testing::sampleSkeleton()).absoluteFilePath());
  EXPECT_TRUE(doc.hasResult());
  // One load, one undo step: undo empties the document again.
  EXPECT_EQ(doc.undoStack()->count(), 1);
  doc.undoStack()->undo();
  EXPECT_FALSE(doc.inputs().hasCloud());
}

// Help ▸ About SymSkel Studio shows the version (CMake's project VERSION), the git revision the studio was built from
// and the paper.
TEST(StudioAbout, TheAboutBoxShowsTheVersionTheRevisionAndThePaper) {
  const QString revision = QString::fromUtf8(symskel::gitRevision());
  EXPECT_TRUE(QRegularExpression("^([0-9a-f]{7,}(-dirty)?|unknown)$").match(revision).hasMatch())
      << revision.toStdString();

  Document doc;
  MainWindow window(&doc);
  window.setInteractive(false);
  auto* about = window.findChild<QAction*>("action.about");
  ASSERT_NE(about, nullptr);
  // The box is modal: read and close it from inside its event loop; give up (closing it) after 10 s.
  QString title;
  QString shown;
  QElapsedTimer clock;
  clock.start();
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    for (QWidget* widget : QApplication::topLevelWidgets()) {
      auto* box = qobject_cast<QMessageBox*>(widget);
      if (box == nullptr || !box->isVisible()) continue;
      if (!clock.hasExpired(10'000) && box->text().isEmpty()) return;
      title = box->windowTitle();
      shown = box->text();
      box->accept();
    }
  });
  poll.start(50);
  about->trigger();
  poll.stop();

  EXPECT_EQ(title, "About SymSkel Studio");
  EXPECT_EQ(shown, MainWindow::aboutText());
  EXPECT_TRUE(shown.contains("SymSkel Studio " SYMSKEL_PROJECT_VERSION)) << shown.toStdString();
  EXPECT_TRUE(shown.contains("Git revision " + revision)) << shown.toStdString();
  EXPECT_TRUE(shown.contains("Skeleton-based intrinsic symmetry detection on point clouds")) << shown.toStdString();
  EXPECT_TRUE(shown.contains("Graphical Models 75(4), 2013")) << shown.toStdString();
  EXPECT_TRUE(shown.contains("taiya/cloudcontr")) << shown.toStdString();  // the bundled samples' source
}

}  // namespace
}  // namespace symskel::gui
