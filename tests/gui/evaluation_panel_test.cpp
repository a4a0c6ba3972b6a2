// The studio's evaluation against a ground truth: the Evaluation panel shows what core::evaluateCorrespondence
// computes for the Document's result, a truth that does not fit is refused, the 3D view colours by error, a new
// cloud drops the truth, sessions keep it, and the scripted mode's --truth.
#include "panels/evaluation_panel.h"
#include "colour_maps.h"
#include "document.h"
#include "main_window.h"
#include "panels/plot_widgets.h"
#include "scene_view.h"
#include "studio_fixture.h"

#include "symskel/core/evaluation.h"
#include "symskel/core/point_index.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/symmetry_truth.h"

#include <QAction>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace symskel::gui {
namespace {

using testing::kIdleTimeoutMs;
using testing::openSampleAndRun;
using testing::sampleCloud;
using testing::sampleSkeleton;
using testing::waitFor;

/// A ground truth of the bundled elephant (mirror-symmetric in x): each vertex's partner is the vertex nearest
/// to its mirror image across the bounding box's middle plane. Written as a per-point partner list; with
/// `lines` < the vertex count, a list that does not fit the cloud.
QString writeMirrorTruth(const QTemporaryDir& dir, const QString& name, std::size_t lines = 0) {
  const core::PointCloud cloud = io::readPointCloud(sampleCloud().toStdString());
  const core::BoundingBox box = core::boundingBox(cloud.points);
  const double middle = 0.5 * (box.min.x() + box.max.x());
  const core::PointIndex index(cloud.points);
  const QString path = dir.filePath(name);
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Text));
  QTextStream out(&file);
  out << "# partner of each vertex of elephant.obj: nearest to its mirror image in x\n";
  const std::size_t count = lines == 0 ? cloud.size() : lines;
  for (std::size_t i = 0; i < count; ++i) {
    core::Vec3 mirrored = cloud.points[i];
    mirrored.x() = 2 * middle - mirrored.x();
    out << index.nearest(mirrored) << '\n';
  }
  return path;
}

/// The same mirror truth as a TOSCA/BCICP pair: line i of NAME.vts and of NAME.sym.vts name 1-based partners.
QString writeMirrorVtsPair(const QTemporaryDir& dir, const QString& name) {
  const QString list = writeMirrorTruth(dir, name + ".partners.txt");
  QFile in(list);
  EXPECT_TRUE(in.open(QIODevice::ReadOnly | QIODevice::Text));
  QFile vts(dir.filePath(name + ".vts"));
  QFile sym(dir.filePath(name + ".sym.vts"));
  EXPECT_TRUE(vts.open(QIODevice::WriteOnly | QIODevice::Text) && sym.open(QIODevice::WriteOnly | QIODevice::Text));
  QTextStream vtsOut(&vts);
  QTextStream symOut(&sym);
  int point = 0;
  for (const QByteArray& line : in.readAll().split('\n')) {
    if (line.isEmpty() || line.startsWith('#')) continue;
    vtsOut << point + 1 << '\n';
    symOut << line.toInt() + 1 << '\n';
    ++point;
  }
  return vts.fileName();
}

/// What `symskel eval` computes for the Document's result, built here independently of the studio's code.
core::CorrespondenceEvaluation expectedEvaluation(const Document& doc, const QString& truthPath,
                                                  core::EvaluationDistance distance) {
  const core::DetectionResult& r = doc.result();
  core::EvaluatedDetection detection;
  detection.samples = r.sampling->samples;
  detection.detectedPartner = r.pointMap->partnerPoint;
  const std::size_t m = detection.samples.size();
  detection.sampleRegion.assign(m, -1);
  detection.sampleOrbit.assign(m, -1);
  int maxId = -1;
  for (const core::Region& region : r.regions->regions) maxId = std::max({maxId, region.id, region.partner});
  detection.regionCounterpart.assign(static_cast<std::size_t>(maxId + 1), -1);
  for (const core::Region& region : r.regions->regions) {
    detection.regionCounterpart[static_cast<std::size_t>(region.id)] =
        region.kind == core::RegionKind::Self ? region.id : region.partner;
    for (const int s : region.samples) {
      detection.sampleRegion[static_cast<std::size_t>(s)] = region.id;
      detection.sampleOrbit[static_cast<std::size_t>(s)] = region.cluster;
    }
  }
  const io::TriangleMesh mesh = io::readTriangleMesh(sampleCloud().toStdString());
  const io::SymmetryTruth truth = io::readSymmetryTruth(truthPath.toStdString(), mesh.vertices.size());
  core::EvaluationOptions options;
  options.distance = distance;
  return core::evaluateCorrespondence(mesh.vertices.points, detection, truth.partners, mesh.triangles, options);
}

struct Studio {
  Document doc;
  MainWindow window{&doc};
  Studio() { window.setInteractive(false); }
};

/// Opens the sample, runs it and loads the mirror truth; false on failure.
bool openWithTruth(Studio& studio, const QString& truth) {
  if (!openSampleAndRun(studio.doc)) return false;
  studio.doc.openTruth(truth);
  return studio.doc.waitUntilIdle(kIdleTimeoutMs) && studio.doc.evaluation() != nullptr;
}

void expectPanelShows(const EvaluationPanel& panel, const core::CorrespondenceEvaluation& expected) {
  using Figure = EvaluationPanel::Figure;
  ASSERT_NE(panel.curve()->data(), nullptr);
  const core::CorrespondenceEvaluation& shown = *panel.curve()->data();
  EXPECT_EQ(shown.thresholds, expected.thresholds);
  EXPECT_EQ(shown.diagonal.rate, expected.diagonal.rate);
  EXPECT_EQ(shown.sqrtArea.rate, expected.sqrtArea.rate);
  EXPECT_EQ(shown.sampleError, expected.sampleError);
  ASSERT_TRUE(expected.hasArea);  // elephant.obj is a mesh: both normalisations
  EXPECT_TRUE(panel.figureText(Figure::RateAtReport).startsWith(EvaluationPanel::share(expected.diagonal.atReport)))
      << panel.figureText(Figure::RateAtReport).toStdString();
  EXPECT_TRUE(panel.figureText(Figure::RateAtReport).contains(EvaluationPanel::share(expected.sqrtArea.atReport)));
  EXPECT_TRUE(panel.figureText(Figure::RateAtSecond).startsWith(EvaluationPanel::share(expected.diagonal.atSecond)));
  EXPECT_TRUE(panel.figureText(Figure::Coverage).startsWith(EvaluationPanel::share(expected.coverage)));
  ASSERT_TRUE(expected.hasRegions);
  EXPECT_EQ(panel.figureText(Figure::OrbitConsistency), EvaluationPanel::share(expected.orbitConsistency));
  EXPECT_EQ(panel.figureText(Figure::RegionConsistency), EvaluationPanel::share(expected.regionConsistency));
  EXPECT_TRUE(panel.figureText(Figure::Evaluated)
                  .startsWith(QLocale().toString(static_cast<qulonglong>(expected.evaluatedCount))))
      << panel.figureText(Figure::Evaluated).toStdString();
}

TEST(EvaluationPanel, ShowsTheCoresFiguresAndFollowsTheDetection) {
  QTemporaryDir dir;
  const QString truth = writeMirrorTruth(dir, "elephant.partners.txt");
  Studio studio;
  ASSERT_TRUE(openWithTruth(studio, truth)) << studio.doc.lastError().toStdString();
  const auto evaluation = studio.doc.evaluation();
  EXPECT_EQ(evaluation->pointMap, studio.doc.result().pointMap);
  const core::CorrespondenceEvaluation expected =
      expectedEvaluation(studio.doc, truth, core::EvaluationDistance::Euclidean);
  expectPanelShows(*studio.window.evaluationPanel(), expected);
  // The detection finds the elephant's mirror symmetry: most samples land near their true partner.
  EXPECT_GT(expected.diagonal.atSecond, 0.5);
  EXPECT_GT(expected.coverage, 0.5);

  // A threshold change re-runs the detection; the scoring follows the new result.
  const auto pointMap = studio.doc.result().pointMap;
  studio.doc.setParameter("profile.threshold", 0.2);
  ASSERT_TRUE(studio.doc.waitUntilIdle(kIdleTimeoutMs));
  ASSERT_NE(studio.doc.evaluation(), nullptr);
  EXPECT_EQ(studio.doc.evaluation()->pointMap, studio.doc.result().pointMap);
  EXPECT_NE(studio.doc.result().pointMap, pointMap);
  EXPECT_NE(studio.doc.evaluation(), evaluation);
  expectPanelShows(*studio.window.evaluationPanel(),
                   expectedEvaluation(studio.doc, truth, core::EvaluationDistance::Euclidean));

  // Along the mesh: other errors, the same figures as the core's geodesic scoring.
  studio.doc.setEvaluationDistance(core::EvaluationDistance::MeshGeodesic);
  ASSERT_TRUE(studio.doc.waitUntilIdle(kIdleTimeoutMs));
  ASSERT_NE(studio.doc.evaluation(), nullptr);
  EXPECT_EQ(studio.doc.evaluation()->distance, core::EvaluationDistance::MeshGeodesic);
  expectPanelShows(*studio.window.evaluationPanel(),
                   expectedEvaluation(studio.doc, truth, core::EvaluationDistance::MeshGeodesic));
}

TEST(EvaluationPanel, ATruthThatDoesNotFitIsRefusedAndNothingChanges) {
  QTemporaryDir dir;
  const QString good = writeMirrorTruth(dir, "good.txt");
  Studio studio;
  ASSERT_TRUE(openWithTruth(studio, good));
  const auto before = studio.doc.evaluation();
  const int undoSteps = studio.doc.undoStack()->count();
  const int serial = studio.doc.resultSerial();
  QSignalSpy failed(&studio.doc, &Document::loadFailed);

  const QString shortList = writeMirrorTruth(dir, "short.txt", 100);
  studio.doc.openTruth(shortList);
  ASSERT_TRUE(studio.doc.waitUntilIdle(kIdleTimeoutMs));
  ASSERT_EQ(failed.count(), 1);
  const QString message = failed.front().front().toString();
  EXPECT_TRUE(message.contains("short.txt")) << message.toStdString();
  EXPECT_TRUE(message.contains(QString::number(studio.doc.inputs().data->cloud.size()))) << message.toStdString();
  EXPECT_EQ(studio.doc.inputs().truth->path, QFileInfo(good).absoluteFilePath());
  EXPECT_EQ(studio.doc.evaluation(), before);
  EXPECT_EQ(studio.doc.undoStack()->count(), undoSteps);
  EXPECT_EQ(studio.doc.resultSerial(), serial);

  // No cloud at all: said so, nothing loaded.
  Document empty;
  QSignalSpy emptyFailed(&empty, &Document::loadFailed);
  empty.openTruth(good);
  ASSERT_TRUE(empty.waitUntilIdle(10'000));
  EXPECT_EQ(emptyFailed.count(), 1);
  EXPECT_FALSE(empty.hasTruth());
}

TEST(EvaluationPanel, TheErrorColouringShowsEachSamplesError) {
  QTemporaryDir dir;
  const QString truth = writeMirrorTruth(dir, "truth.txt");
  Studio studio;
  SceneView* scene = studio.window.scene();
  const qsizetype errorMode = static_cast<qsizetype>(ColourMode::Error);
  ASSERT_TRUE(openSampleAndRun(studio.doc));
  EXPECT_FALSE(scene->isColourModeAvailable(ColourMode::Error));
  EXPECT_FALSE(scene->colourModeActions()[errorMode]->isEnabled());
  studio.doc.openTruth(truth);
  ASSERT_TRUE(studio.doc.waitUntilIdle(kIdleTimeoutMs));
  ASSERT_NE(studio.doc.evaluation(), nullptr);
  EXPECT_TRUE(scene->isColourModeAvailable(ColourMode::Error));
  scene->colourModeActions()[errorMode]->trigger();
  EXPECT_EQ(scene->colourMode(), ColourMode::Error);
  EXPECT_TRUE(scene->legend().colourBar);
  EXPECT_EQ(scene->legend().barMap, SequentialMap::Inferno);

  const auto evaluation = studio.doc.evaluation();
  const auto& samples = evaluation->sampling->samples;
  const auto& error = evaluation->figures.sampleError;
  const double limit = studio.doc.errorColourLimit();
  EXPECT_DOUBLE_EQ(limit, 0.1);
  int checked = 0;
  int saturated = 0;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const QColor shown = scene->pointColour(static_cast<std::size_t>(samples[s]));
    if (error[s] < 0) {
      EXPECT_EQ(shown.rgb(), labelColour(-1).rgb());
    } else if (evaluation->detectedPartner[s] >= 0) {
      EXPECT_EQ(shown.rgb(), sequentialColour(std::min(error[s] / limit, 1.0), SequentialMap::Inferno).rgb())
          << "sample " << s;
      saturated += error[s] >= limit ? 1 : 0;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  // A lower limit saturates more samples.
  studio.doc.setErrorColourLimit(0.01);
  int saturatedNow = 0;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    if (error[s] < 0 || evaluation->detectedPartner[s] < 0) continue;
    EXPECT_EQ(scene->pointColour(static_cast<std::size_t>(samples[s])).rgb(),
              sequentialColour(std::min(error[s] / 0.01, 1.0), SequentialMap::Inferno).rgb());
    saturatedNow += error[s] >= 0.01 ? 1 : 0;
  }
  EXPECT_GT(saturatedNow, saturated);
  EXPECT_TRUE(scene->legend().barMax.contains(QLocale().toString(0.01, 'f', 3)));

  // Clicking a point tells its sample's detected and true partners and the error.
  studio.window.resize(1200, 800);
  studio.window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&studio.window));
  scene->setLayerVisible(SceneLayer::Skeleton, false);  // the click goes to the cloud, not to a joint
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
  QSignalSpy status(scene, &SceneView::statusMessage);
  std::size_t mapped = 0;
  while (mapped < samples.size() && (error[mapped] < 0 || evaluation->detectedPartner[mapped] < 0)) ++mapped;
  ASSERT_LT(mapped, samples.size());
  scene->pickAt(scene->widgetPosition(evaluation->sampling->positions[mapped]));
  ASSERT_EQ(status.count(), 1);
  const QString message = status.front().front().toString();
  EXPECT_TRUE(message.startsWith("Sample ")) << message.toStdString();
  EXPECT_TRUE(message.contains("partner")) << message.toStdString();
  // The card has the true partner and the error too, the same the evaluation gives.
  const PointInspection inspection = scene->inspection();
  ASSERT_GE(inspection.sample, 0);  // the front-most point under the click: its own nearest sample
  const auto shown = static_cast<std::size_t>(inspection.sample);
  EXPECT_EQ(inspection.truePartners, studio.doc.inputs().truth->map.partners[samples[shown]]);
  EXPECT_DOUBLE_EQ(inspection.error, error[shown]);
  bool hasTruePartner = false;
  for (const auto& entry : scene->inspectorCard().entries)
    hasTruePartner = hasTruePartner || entry.text.startsWith(QStringLiteral("true partner"));
  EXPECT_TRUE(hasTruePartner);
}

TEST(EvaluationPanel, ANewCloudDropsTheTruthAndUndoBringsItBack) {
  QTemporaryDir dir;
  const QString truth = writeMirrorTruth(dir, "truth.txt");
  Studio studio;
  ASSERT_TRUE(openWithTruth(studio, truth));
  studio.window.scene()->setColourMode(ColourMode::Error);
  QSignalSpy truthChanged(&studio.doc, &Document::truthChanged);
  studio.doc.openCloud(sampleCloud());  // the same file, read again: another cloud for the Document
  ASSERT_TRUE(studio.doc.waitUntilIdle(120'000));
  EXPECT_FALSE(studio.doc.hasTruth());
  EXPECT_EQ(studio.doc.evaluation(), nullptr);
  EXPECT_GE(truthChanged.count(), 1);
  EXPECT_FALSE(studio.window.scene()->isColourModeAvailable(ColourMode::Error));
  EXPECT_EQ(studio.window.evaluationPanel()->figureText(EvaluationPanel::Figure::Coverage), QStringLiteral("—"));

  studio.doc.undoStack()->undo();
  ASSERT_TRUE(studio.doc.waitUntilIdle(120'000));
  ASSERT_TRUE(studio.doc.hasTruth());
  ASSERT_NE(studio.doc.evaluation(), nullptr);
  EXPECT_TRUE(studio.window.scene()->isColourModeAvailable(ColourMode::Error));

  // Clearing is one undo step too, and keeps the result.
  const int serial = studio.doc.resultSerial();
  studio.window.findChild<QPushButton*>("evaluation.clear")->click();
  EXPECT_FALSE(studio.doc.hasTruth());
  EXPECT_EQ(studio.doc.evaluation(), nullptr);
  EXPECT_EQ(studio.doc.resultSerial(), serial);
}

TEST(EvaluationPanel, DroppingACloudWithItsVtsTruthLoadsBothPartnerLists) {
  QTemporaryDir dir;
  const QString vts = writeMirrorVtsPair(dir, "elephant");
  Studio studio;
  studio.window.openFiles({sampleCloud(), sampleSkeleton(), vts});
  ASSERT_TRUE(studio.doc.waitUntilIdle(120'000)) << studio.doc.lastError().toStdString();
  ASSERT_TRUE(studio.doc.hasTruth()) << studio.doc.lastError().toStdString();
  const io::SymmetryTruth& truth = studio.doc.inputs().truth->map;
  ASSERT_EQ(truth.files.size(), 2u);  // the .sym.vts was found next to the .vts
  EXPECT_TRUE(QString::fromStdString(truth.files[1]).endsWith("elephant.sym.vts"));
  EXPECT_EQ(truth.pairCount, studio.doc.inputs().data->cloud.size());
  EXPECT_NE(studio.doc.evaluation(), nullptr);
  EXPECT_TRUE(studio.window.evaluationPanel()->figureText(EvaluationPanel::Figure::Coverage).contains("%"));
}

TEST(EvaluationPanel, ASessionKeepsTheTruthAndTheDistance) {
  QTemporaryDir dir;
  const QString truth = writeMirrorTruth(dir, "truth.txt");
  const QString session = dir.filePath("with-truth.symskel");
  {
    Studio studio;
    ASSERT_TRUE(openWithTruth(studio, truth));
    studio.doc.setEvaluationDistance(core::EvaluationDistance::MeshGeodesic);
    studio.doc.setErrorColourLimit(0.05);
    ASSERT_TRUE(studio.window.saveSessionTo(session));
  }
  Studio reopened;
  ASSERT_TRUE(reopened.window.openSessionFrom(session));
  ASSERT_TRUE(reopened.doc.waitUntilIdle(120'000));
  ASSERT_TRUE(reopened.doc.hasTruth());
  EXPECT_EQ(reopened.doc.inputs().truth->path, QFileInfo(truth).absoluteFilePath());
  EXPECT_EQ(reopened.doc.evaluationDistance(), core::EvaluationDistance::MeshGeodesic);
  EXPECT_DOUBLE_EQ(reopened.doc.errorColourLimit(), 0.05);
  ASSERT_NE(reopened.doc.evaluation(), nullptr);
  EXPECT_EQ(reopened.doc.evaluation()->distance, core::EvaluationDistance::MeshGeodesic);
}

TEST(EvaluationPanel, TheScriptedModeLoadsTheTruthAndShowsThePanel) {
  QTemporaryDir dir;
  const QString truth = writeMirrorTruth(dir, "truth.txt");
  const QString png = dir.filePath("studio.png");
  QProcess studio;
  studio.start(QStringLiteral(SYMSKEL_STUDIO_PATH),
               {"--cloud", sampleCloud(), "--skeleton", sampleSkeleton(), "--truth", truth, "--run", "--screenshot",
                png, "--panel-screenshots", dir.path(), "--size", "1280x800", "--quit"});
  ASSERT_TRUE(studio.waitForFinished(180'000));
  EXPECT_EQ(studio.exitCode(), 0) << studio.readAllStandardError().toStdString();
  EXPECT_FALSE(QImage(png).isNull());
  EXPECT_FALSE(QImage(dir.filePath("evaluation.png")).isNull());

  // A truth for another cloud fails the run with the reader's message.
  const QString shortList = writeMirrorTruth(dir, "short.txt", 10);
  QProcess failing;
  failing.start(QStringLiteral(SYMSKEL_STUDIO_PATH),
                {"--cloud", sampleCloud(), "--skeleton", sampleSkeleton(), "--truth", shortList, "--quit"});
  ASSERT_TRUE(failing.waitForFinished(180'000));
  EXPECT_EQ(failing.exitCode(), 1);
  EXPECT_TRUE(QString::fromLocal8Bit(failing.readAllStandardError()).contains("short.txt"));
}

}  // namespace
}  // namespace symskel::gui
