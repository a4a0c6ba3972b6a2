// The studio as a user drives it: the main window with every panel, on the bundled sample, under a real display.
#include "main_window.h"

#include "document.h"
#include "panels/vote_matrix_panel.h"
#include "parameter_editor.h"
#include "scene_view.h"
#include "studio_fixture.h"

#include <QAbstractItemModel>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cstdio>

namespace symskel::gui {
namespace {

using testing::CascadeCounts;
using testing::countsOf;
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
  ASSERT_TRUE(doc.waitUntilIdle(60'000));
  settle();

  EXPECT_DOUBLE_EQ(doc.params().similarity.threshold, 0.12);
  EXPECT_EQ(shownCounts(), countsOf(doc.result()));
  EXPECT_GT(shownCounts().similarity, before.similarity);
  EXPECT_NE(window->scene()->screenshot(), pictureBefore);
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

TEST_F(StudioWindow, CtrlZRestoresThePreviousParameterAndResult) {
  const CascadeCounts before = shownCounts();
  QDoubleSpinBox* threshold = spinBoxOf("profile.threshold");
  ASSERT_NE(threshold, nullptr);
  threshold->setValue(0.3);
  ASSERT_TRUE(doc.waitUntilIdle(60'000));
  settle();
  ASSERT_NE(shownCounts(), before);

  // As a user does, with the keyboard focus still in the spin box just edited.
  window->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
  threshold->setFocus();
  QTest::keyClick(threshold, Qt::Key_Z, Qt::ControlModifier);
  ASSERT_TRUE(doc.waitUntilIdle(60'000));
  settle();
  EXPECT_DOUBLE_EQ(doc.params().profile.threshold, 0.1);
  EXPECT_DOUBLE_EQ(threshold->value(), 0.1);
  EXPECT_EQ(shownCounts(), before);

  QTest::keyClick(threshold, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  ASSERT_TRUE(doc.waitUntilIdle(60'000));
  EXPECT_DOUBLE_EQ(doc.params().profile.threshold, 0.3);
}

TEST_F(StudioWindow, ASessionSavesAndReloadsToTheSameResultAndView) {
  doc.setParameter("vote.threshold", 0.4);
  window->scene()->setStandardView(StandardView::PlusX);
  window->scene()->setColourMode(ColourMode::Cluster);
  ASSERT_TRUE(doc.waitUntilIdle(60'000));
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

}  // namespace
}  // namespace symskel::gui
