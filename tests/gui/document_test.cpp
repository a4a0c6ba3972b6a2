// The Document without any window: loading, the worker's partial-then-complete results, undo, sessions, cancel.
#include "document.h"

#include "studio_fixture.h"

#include "symskel/core/error.h"
#include "symskel/core/pipeline.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/skeleton_io.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

namespace symskel::gui {
namespace {

using testing::countsOf;
using testing::kIdleTimeoutMs;
using testing::openSampleAndRun;
using testing::sampleCloud;
using testing::sampleSkeleton;
using testing::waitFor;

TEST(Document, RunsTheBundledSampleAndAgreesWithTheCore) {
  Document doc;
  ASSERT_TRUE(openSampleAndRun(doc)) << doc.lastError().toStdString();
  core::PipelineInputs inputs;
  inputs.cloud = io::readPointCloud(sampleCloud().toStdString());
  inputs.skeleton = io::readSkeleton(sampleSkeleton().toStdString());
  const core::DetectionResult direct = core::detectSymmetry(inputs, doc.params());
  EXPECT_EQ(countsOf(doc.result()), countsOf(direct));
  EXPECT_EQ(doc.result().stats.clusterCount, direct.stats.clusterCount);
  EXPECT_EQ(doc.result().spectral->labels, direct.spectral->labels);
  EXPECT_TRUE(doc.resultIsCurrent());
}

TEST(Document, DeliversThePartialResultBeforeTheCompleteOne) {
  Document doc;
  ASSERT_TRUE(openSampleAndRun(doc));
  std::vector<bool> complete;
  QObject::connect(&doc, &Document::resultChanged, [&] { complete.push_back(doc.result().complete); });
  doc.setParameter("profile.threshold", 0.2);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  // The filter stages changed, so the run first delivers the counts, then the SCM and the clusters.
  ASSERT_EQ(complete.size(), 2u);
  EXPECT_FALSE(complete[0]);
  EXPECT_TRUE(complete[1]);
}

TEST(Document, AParameterChangeIsUndoneAndRedone) {
  Document doc;
  ASSERT_TRUE(openSampleAndRun(doc));
  const auto before = countsOf(doc.result());
  const double threshold = doc.params().similarity.threshold;

  doc.setParameter("similarity.threshold", 0.15);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_DOUBLE_EQ(doc.params().similarity.threshold, 0.15);
  const auto changed = countsOf(doc.result());
  EXPECT_NE(changed, before);
  EXPECT_GT(changed.similarity, before.similarity);  // a looser threshold keeps more pairs

  doc.undoStack()->undo();
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_DOUBLE_EQ(doc.params().similarity.threshold, threshold);
  EXPECT_EQ(countsOf(doc.result()), before);

  doc.undoStack()->redo();
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_EQ(countsOf(doc.result()), changed);
}

TEST(Document, ASliderDragIsOneUndoStep) {
  Document doc;
  const int start = doc.undoStack()->count();
  for (double t = 0.06; t < 0.1; t += 0.01) doc.setParameter("similarity.threshold", t);
  EXPECT_EQ(doc.undoStack()->count(), start + 1);
  doc.setParameter("profile.threshold", 0.2);
  EXPECT_EQ(doc.undoStack()->count(), start + 2);
  doc.undoStack()->undo();
  doc.undoStack()->undo();
  EXPECT_EQ(doc.params(), core::Params{});
}

TEST(Document, ABadValueChangesNothing) {
  Document doc;
  EXPECT_THROW(doc.setParameter("similarity.threshold", -1.0), ParameterError);
  EXPECT_THROW(doc.setParameter("no.such.parameter", 1.0), ParameterError);
  EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST(Document, AnUnreadableFileIsReportedAndNothingChanges) {
  QTemporaryDir dir;
  const QString bad = dir.filePath("broken.ply");
  QFile file(bad);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n");
  file.close();
  Document doc;
  QSignalSpy failed(&doc, &Document::loadFailed);
  doc.openCloud(bad);
  ASSERT_TRUE(doc.waitUntilIdle(10'000));
  ASSERT_EQ(failed.count(), 1);
  EXPECT_TRUE(failed.at(0).at(0).toString().contains("broken.ply"));
  EXPECT_FALSE(doc.inputs().hasCloud());
  EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST(Document, ASessionSavesAndReopensToTheSameResult) {
  QTemporaryDir dir;
  const QString path = dir.filePath("elephant.symskel");
  QJsonObject view;
  view.insert("colour_mode", "region");
  core::DetectionResult saved;
  {
    Document doc;
    ASSERT_TRUE(openSampleAndRun(doc));
    doc.setParameter("vote.threshold", 0.4);
    ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
    doc.saveSession(path, view);
    EXPECT_FALSE(doc.isModified());
    saved = doc.result();
  }
  Document doc;
  const QJsonObject reopened = doc.openSession(path).view;
  EXPECT_EQ(reopened, view);
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  ASSERT_TRUE(doc.hasResult() && doc.result().complete);
  EXPECT_DOUBLE_EQ(doc.params().vote.threshold, 0.4);
  EXPECT_EQ(doc.params(), saved.params);
  EXPECT_EQ(countsOf(doc.result()), countsOf(saved));
  EXPECT_EQ(doc.result().spectral->labels, saved.spectral->labels);
  EXPECT_EQ(doc.inputs().cloudPath, QFileInfo(sampleCloud()).absoluteFilePath());
}

TEST(Document, ABrokenSessionNamesTheFileAndWhatIsWrong) {
  QTemporaryDir dir;
  auto write = [&](const QString& name, const QByteArray& bytes) {
    QFile file(dir.filePath(name));
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(bytes);
    return dir.filePath(name);
  };
  Document doc;
  auto message = [&](const QString& path) {
    try {
      doc.openSession(path);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(write("a.symskel", "{ not json")).find("a.symskel: byte"), std::string::npos);
  EXPECT_NE(message(write("b.symskel", R"({"format": "other"})")).find("not a SymSkel session"), std::string::npos);
  EXPECT_NE(message(write("c.symskel", R"({"format": "symskel-session", "version": 1,
      "params": {"similarity.threshold": "high"}})"))
                .find("params.similarity.threshold: expected a number"),
            std::string::npos);
  EXPECT_NE(message(write("d.symskel", R"({"format": "symskel-session", "version": 1,
      "inputs": {"cloud": "gone.ply", "skeleton": "gone.cg"}})"))
                .find("does not exist"),
            std::string::npos);
  EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST(Document, CancelStopsALongRunAndKeepsThePreviousResult) {
  Document doc;
  ASSERT_TRUE(openSampleAndRun(doc));
  const core::DetectionResult previous = doc.result();
  // Every sample point of the elephant: the SCM and spectral stages take seconds.
  doc.setParameter("sampling.count", 6000LL);
  ASSERT_TRUE(waitFor([&] { return doc.isBusy(); }, 1000));
  QSignalSpy finished(&doc, &Document::runFinished);
  doc.cancel();
  EXPECT_FALSE(doc.isBusy());
  ASSERT_EQ(finished.count(), 1);
  EXPECT_FALSE(finished.at(0).at(0).toBool());
  // Nothing the cancelled run still delivers replaces the result.
  waitFor([] { return false; }, 1500);
  EXPECT_EQ(doc.result().spectral, previous.spectral);
  EXPECT_TRUE(doc.result().complete);
  EXPECT_FALSE(doc.resultIsCurrent());
  // Undoing the change brings back the parameters of the kept result, all from the stage cache.
  doc.undoStack()->undo();
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_TRUE(doc.resultIsCurrent());
  EXPECT_EQ(doc.result().stats.samples, previous.stats.samples);
  EXPECT_EQ(doc.result().spectral, previous.spectral);
}

// Issue 8: opening other files while a long computation runs drops it; what arrives is the new files' result.
TEST(Document, OpeningOtherFilesWhileAComputationRunsGivesTheirResult) {
  Document doc;
  ASSERT_TRUE(openSampleAndRun(doc));
  doc.setParameter("sampling.count", 6000LL);
  ASSERT_TRUE(waitFor([&] { return doc.isBusy(); }, 1000));
  doc.openPair(QStringLiteral(SYMSKEL_SAMPLES_DIR "/test_animation.off"),
               QStringLiteral(SYMSKEL_SAMPLES_DIR "/test_animation.skeleton"));
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  ASSERT_TRUE(doc.hasResult());
  EXPECT_TRUE(doc.resultIsCurrent());
  EXPECT_EQ(doc.inputs().data->cloud.size(), 919u);
  EXPECT_EQ(doc.result().stats.samples, 919u);  // 6,000 asked, the new cloud's 919 points
  EXPECT_EQ(doc.result().stats.nodes, doc.result().skeleton->refined.skeleton.nodes.size());
  // Undo goes back to the elephant, whose 6,000-sample result is then computed in full.
  doc.undoStack()->undo();
  ASSERT_TRUE(doc.waitUntilIdle(120'000));
  EXPECT_EQ(doc.inputs().data->cloud.size(), 6034u);
  EXPECT_TRUE(doc.resultIsCurrent());
}

// Issue 23: the elephant's skeleton must not stay, floating beside another cloud, and be detected with it.
TEST(Document, OpeningAnotherCloudDropsTheSkeletonOfThePreviousOneInOneUndoStep) {
  Document doc;
  ASSERT_TRUE(openSampleAndRun(doc));
  doc.openCloud(QStringLiteral(SYMSKEL_SAMPLES_DIR "/test_animation.off"));
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_EQ(doc.inputs().data->cloud.size(), 919u);
  EXPECT_FALSE(doc.inputs().hasSkeleton()) << "the elephant's skeleton stayed with another cloud";
  EXPECT_TRUE(doc.inputs().skeletonPath.isEmpty());
  EXPECT_FALSE(doc.hasResult()) << "a result of the elephant's skeleton on the new cloud";
  doc.undoStack()->undo();  // both come back
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_EQ(doc.inputs().data->cloud.size(), 6034u);
  EXPECT_TRUE(doc.inputs().hasSkeleton());
  // Reopening the same cloud keeps its skeleton.
  doc.openCloud(sampleCloud());
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_TRUE(doc.inputs().hasSkeleton());
}

TEST(Document, ASkeletonThatDoesNotFitTheCloudIsRefusedAndNothingChanges) {
  Document doc;
  ASSERT_TRUE(openSampleAndRun(doc));
  const core::Skeleton kept = doc.inputs().data->skeleton;
  const int undoSteps = doc.undoStack()->count();
  // The elephant's skeleton in other units (×50) and elsewhere: another shape's, as far as the cloud can tell.
  core::Skeleton other = kept;
  for (core::Vec3& node : other.nodes) node = node * 50.0 + core::Vec3(1000, 0, 0);
  QTemporaryDir dir;
  const QString path = dir.filePath("other.cg");
  io::writeSkeleton(path.toStdString(), other);
  QSignalSpy refused(&doc, &Document::inputRefused);
  doc.openSkeleton(path);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  ASSERT_EQ(refused.count(), 1);
  const QString message = refused.front().front().toString();
  EXPECT_TRUE(message.contains("other.cg") && message.contains("does not fit")) << message.toStdString();
  EXPECT_EQ(doc.inputs().data->skeleton.nodes, kept.nodes);  // the fitting skeleton stays
  EXPECT_EQ(doc.undoStack()->count(), undoSteps);            // nothing to undo: nothing changed
  EXPECT_TRUE(doc.resultIsCurrent());

  // Opened with another cloud: the cloud comes in alone, without the refused skeleton nor the previous one.
  doc.openPair(QStringLiteral(SYMSKEL_SAMPLES_DIR "/test_animation.off"), path);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_EQ(refused.count(), 2);
  EXPECT_EQ(doc.inputs().data->cloud.size(), 919u);
  EXPECT_FALSE(doc.inputs().hasSkeleton()) << "a skeleton stayed with a cloud it does not belong to";
}

TEST(Document, ASessionThatFailsToLoadLeavesNothingForTheNextCloud) {
  QTemporaryDir dir;
  const QString broken = dir.filePath("broken.ply");
  {
    QFile file(broken);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n");
  }
  const QString session = dir.filePath("broken.symskel");
  {
    QFile file(session);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QStringLiteral("{\"format\": \"symskel-session\", \"version\": 1, \"inputs\": {\"cloud\": \"%1\", "
                              "\"extracted_skeleton\": true}, \"params\": {}}")
                   .arg(broken)
                   .toUtf8());
  }
  Document doc;
  QSignalSpy failed(&doc, &Document::loadFailed);
  doc.openSession(session);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  ASSERT_EQ(failed.count(), 1);
  EXPECT_TRUE(doc.sessionPath().isEmpty()) << "a session that did not open is the open one";
  // The next cloud is not extracted for, nor marked as that session's.
  doc.openCloud(sampleCloud());
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_FALSE(doc.inputs().hasSkeleton()) << "the failed session's extraction ran on the next cloud";
  EXPECT_TRUE(doc.sessionPath().isEmpty());
}

TEST(Document, ASkeletonOpenedBeforeItsCloudIsKept) {
  Document doc;
  doc.openSkeleton(sampleSkeleton());
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  doc.openCloud(sampleCloud());
  ASSERT_TRUE(waitFor([&] { return doc.resultIsCurrent() && doc.result().complete; })) << doc.lastError().toStdString();
  EXPECT_TRUE(doc.inputs().hasSkeleton());
  // Another cloud opened during a run: the skeleton goes and the Document does not stay busy.
  doc.setParameter("sampling.count", 6000LL);
  doc.openCloud(QStringLiteral(SYMSKEL_SAMPLES_DIR "/test_animation.off"));
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs)) << "busy with a run of the previous inputs";
  EXPECT_FALSE(doc.inputs().hasSkeleton());
  EXPECT_FALSE(doc.isBusy());
}

TEST(Document, DetectWithoutASkeletonExtractsOneFirstAndThenDetects) {
  Document doc;
  doc.openCloud(QStringLiteral(SYMSKEL_SAMPLES_DIR "/test_animation.off"));
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  ASSERT_FALSE(doc.inputs().hasSkeleton());
  EXPECT_FALSE(doc.hasResult()) << "opening a cloud alone must not start an extraction";
  QStringList log;
  QObject::connect(&doc, &Document::logMessage, [&](LogLevel, const QString& message) { log << message; });
  doc.detect();
  ASSERT_TRUE(waitFor([&] { return doc.inputs().hasSkeleton() && doc.resultIsCurrent() && doc.result().complete; }))
      << doc.lastError().toStdString();
  EXPECT_TRUE(log.join('\n').contains(QStringLiteral("has no skeleton: extracting one first")))
      << log.join('\n').toStdString();
}

TEST(Document, SkeletonEditsAreUndoableAndAnEditedSkeletonTravelsInTheSession) {
  Document doc;
  ASSERT_TRUE(openSampleAndRun(doc));
  const core::Skeleton original = doc.inputs().data->skeleton;
  const int terminal = doc.result().skeleton->topology.terminals.front();
  const int node = doc.inputNodeOf(terminal);
  ASSERT_GE(node, 0);  // the terminals of the refined skeleton are input nodes

  doc.deleteSkeletonNode(node);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_EQ(doc.inputs().data->skeleton.nodeCount(), original.nodeCount() - 1);
  EXPECT_TRUE(doc.resultIsCurrent());
  // A terminal has one bone: the detection ran on the skeleton without it.
  EXPECT_EQ(doc.result().skeleton->refined.inputEdges.size(), original.edges.size() - 1);
  EXPECT_THROW(doc.addSkeletonEdge(0, 0), ParameterError);

  QTemporaryDir dir;
  doc.saveSession(dir.filePath("edited.symskel"), {});
  Document reopened;
  reopened.openSession(dir.filePath("edited.symskel"));
  ASSERT_TRUE(reopened.waitUntilIdle(120'000));
  EXPECT_EQ(reopened.inputs().data->skeleton.nodes, doc.inputs().data->skeleton.nodes);
  EXPECT_EQ(reopened.inputs().data->skeleton.edges, doc.inputs().data->skeleton.edges);
  EXPECT_EQ(countsOf(reopened.result()), countsOf(doc.result()));

  doc.undoStack()->undo();
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_EQ(doc.inputs().data->skeleton.nodes, original.nodes);
}

TEST(Document, ANewRequestSupersedesTheOneInFlight) {
  Document doc;
  ASSERT_TRUE(openSampleAndRun(doc));
  for (int step = 1; step <= 4; ++step) doc.setParameter("similarity.threshold", 0.05 + 0.02 * step);
  ASSERT_TRUE(doc.waitUntilIdle(kIdleTimeoutMs));
  EXPECT_TRUE(doc.resultIsCurrent());
  EXPECT_NEAR(doc.result().params.similarity.threshold, 0.13, 1e-12);
}

}  // namespace
}  // namespace symskel::gui
