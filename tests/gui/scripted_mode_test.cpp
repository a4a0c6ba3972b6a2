// symskel-studio's scripted mode as documentation and CI use it: the real binary, run to completion.
#include "studio_fixture.h"

#include <QColor>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace symskel::gui {
namespace {

struct Outcome {
  int exitCode = -1;
  QString errors;
  QString output;
};

Outcome runStudio(const QStringList& arguments, const QProcessEnvironment& environment = {}) {
  QProcess studio;
  if (!environment.isEmpty()) studio.setProcessEnvironment(environment);
  studio.start(QStringLiteral(SYMSKEL_STUDIO_PATH), arguments);
  EXPECT_TRUE(studio.waitForFinished(180'000)) << "symskel-studio did not finish";
  Outcome outcome;
  outcome.exitCode = studio.exitStatus() == QProcess::NormalExit ? studio.exitCode() : -1;
  outcome.output = QString::fromLocal8Bit(studio.readAllStandardOutput());
  // Qt's own notes on stderr (e.g. about XDG_RUNTIME_DIR) are not ours.
  for (const QString& line : QString::fromLocal8Bit(studio.readAllStandardError()).split('\n', Qt::SkipEmptyParts)) {
    if (line.startsWith("symskel-studio:")) outcome.errors += line + '\n';
  }
  return outcome;
}

TEST(ScriptedMode, RunsTheSampleAndSavesAScreenshotOfTheWholeWindow) {
  QTemporaryDir dir;
  const QString png = dir.filePath("studio.png");
  const Outcome outcome = runStudio({"--cloud", testing::sampleCloud(), "--skeleton", testing::sampleSkeleton(),
                                     "--run", "--screenshot", png, "--size", "1280x800", "--quit"});
  ASSERT_EQ(outcome.exitCode, 0) << outcome.errors.toStdString();
  EXPECT_TRUE(outcome.errors.isEmpty());
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), QSize(1280, 800));
  // A rendered window, not a blank one: the region colours of the cloud give many distinct colours.
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 3) {
    for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
  }
  EXPECT_GT(colours.size(), 500);
}

// Without a display Qt's platform plugin aborts the process (exit 134 and five lines about plugins).
QProcessEnvironment withoutWindowSystem(const QString& display) {
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"QT_QPA_PLATFORM", "WAYLAND_DISPLAY", "XDG_SESSION_TYPE", "QT_FATAL_WARNINGS"})
    environment.remove(name);
  if (display.isEmpty()) {
    environment.remove("DISPLAY");
  } else {
    environment.insert("DISPLAY", display);
  }
  return environment;
}

TEST(ScriptedMode, WithoutADisplayItFailsWithOneLineAndExitCode1) {
  for (const QString& display : {QString(), QStringLiteral(":4093")}) {
    const Outcome outcome = runStudio({"--cloud", testing::sampleCloud(), "--quit"}, withoutWindowSystem(display));
    EXPECT_EQ(outcome.exitCode, 1) << display.toStdString();
    EXPECT_EQ(outcome.errors.count('\n'), 1) << outcome.errors.toStdString();
    EXPECT_TRUE(outcome.errors.contains("cannot open the window")) << outcome.errors.toStdString();
    EXPECT_TRUE(outcome.errors.contains(display.isEmpty() ? QStringLiteral("DISPLAY is not set") : display))
        << outcome.errors.toStdString();
  }
}

TEST(ScriptedMode, HelpAndVersionNeedNoDisplay) {
  const Outcome version = runStudio({"--version"}, withoutWindowSystem({}));
  EXPECT_EQ(version.exitCode, 0) << version.errors.toStdString();
  EXPECT_TRUE(version.output.startsWith("SymSkel Studio " SYMSKEL_PROJECT_VERSION)) << version.output.toStdString();
  const Outcome help = runStudio({"--help"}, withoutWindowSystem({}));
  EXPECT_EQ(help.exitCode, 0) << help.errors.toStdString();
  EXPECT_TRUE(help.output.contains("--cloud")) << help.output.toStdString();
}

TEST(ScriptedMode, AMissingInputIsOneLineAndExitCode2) {
  const Outcome outcome =
      runStudio({"--cloud", "/no/such/cloud.ply", "--skeleton", testing::sampleSkeleton(), "--quit"});
  EXPECT_EQ(outcome.exitCode, 2);
  EXPECT_EQ(outcome.errors.count('\n'), 1);
  EXPECT_TRUE(outcome.errors.contains("/no/such/cloud.ply")) << outcome.errors.toStdString();
}

// Qt claims `--session NAME` for X11 session management; the studio's own option must still reach the parser.
TEST(ScriptedMode, TheSessionOptionWithASpaceReachesTheStudio) {
  const Outcome outcome = runStudio({"--session", "/no/such/session.symskel", "--quit"});
  EXPECT_EQ(outcome.exitCode, 2);
  EXPECT_TRUE(outcome.errors.contains("/no/such/session.symskel")) << outcome.errors.toStdString();
}

TEST(ScriptedMode, ABadSizeIsRejected) {
  const Outcome outcome = runStudio({"--size", "1280by800", "--quit"});
  EXPECT_EQ(outcome.exitCode, 2);
  EXPECT_TRUE(outcome.errors.contains("--size 1280by800")) << outcome.errors.toStdString();
}

TEST(ScriptedMode, AnUnreadableCloudFailsWithTheReadersMessage) {
  QTemporaryDir dir;
  const QString bad = dir.filePath("truncated.ply");
  QFile file(bad);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write(
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "end_header\n0 0 0\n");
  file.close();
  const Outcome outcome = runStudio({"--cloud", bad, "--skeleton", testing::sampleSkeleton(), "--run", "--quit"});
  EXPECT_EQ(outcome.exitCode, 1);
  EXPECT_EQ(outcome.errors.count('\n'), 1);
  EXPECT_TRUE(outcome.errors.contains("truncated.ply")) << outcome.errors.toStdString();
}

TEST(ScriptedMode, RunWithoutASkeletonExtractsOne) {
  QTemporaryDir dir;
  const Outcome outcome = runStudio(
      {"--cloud", testing::sampleCloud(), "--run", "--panel-screenshots", dir.path(), "--size", "1280x800", "--quit"});
  ASSERT_EQ(outcome.exitCode, 0) << outcome.errors.toStdString();
  // No error; a warning may say that the map is unreliable (the bundled elephant's contraction stalls on its ear
  // sheets, docs/results.md: Real shapes; the confidence of the kept candidate's map is below 0.8).
  for (const QString& line : outcome.errors.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
    EXPECT_TRUE(line.startsWith(QLatin1String("symskel-studio: warning: the symmetric map looks unreliable")))
        << line.toStdString();
  EXPECT_FALSE(QImage(dir.filePath("clusters.png")).isNull());
}

TEST(ScriptedMode, RunWithoutACloudSaysWhatIsMissing) {
  const Outcome outcome = runStudio({"--skeleton", testing::sampleSkeleton(), "--run", "--quit"});
  EXPECT_EQ(outcome.exitCode, 1);
  EXPECT_TRUE(outcome.errors.contains("--cloud")) << outcome.errors.toStdString();
}

TEST(ScriptedMode, FrameTimesArePrintedForTheTurningAndTheStillView) {
  const Outcome outcome = runStudio({"--cloud", testing::sampleCloud(), "--skeleton", testing::sampleSkeleton(),
                                     "--run", "--frame-times", "4", "--size", "800x600", "--quit"});
  ASSERT_EQ(outcome.exitCode, 0) << outcome.errors.toStdString();
  const QRegularExpression line(
      R"(frames: 4 turning \(6034 of 6034 points drawn at the end\): mean ([0-9.]+) ms, slowest ([0-9.]+) ms, second half ([0-9.]+) ms; 4 still: mean ([0-9.]+) ms, slowest ([0-9.]+) ms)");
  const QRegularExpressionMatch match = line.match(outcome.output);
  ASSERT_TRUE(match.hasMatch()) << outcome.output.toStdString();
  for (int k = 1; k <= 5; ++k) EXPECT_GT(match.captured(k).toDouble(), 0.0);
  EXPECT_LE(match.captured(1).toDouble(), match.captured(2).toDouble());  // the mean is at most the slowest
  EXPECT_LE(match.captured(3).toDouble(), match.captured(2).toDouble());
  EXPECT_LE(match.captured(4).toDouble(), match.captured(5).toDouble());

  const Outcome bad = runStudio({"--frame-times", "zero", "--quit"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(bad.errors.contains("--frame-times zero")) << bad.errors.toStdString();
}

TEST(ScriptedMode, TheTuningBenchmarkTimesEachSliderStepToItsPicture) {
  // similarity.threshold's default is 0.05: the first step changes nothing, the other two rerun from the filters.
  const Outcome outcome =
      runStudio({"--cloud", testing::sampleCloud(), "--skeleton", testing::sampleSkeleton(), "--run", "--bench-tuning",
                 "similarity.threshold:0.05:0.15:3", "--size", "800x600", "--quit"});
  ASSERT_EQ(outcome.exitCode, 0) << outcome.errors.toStdString();
  EXPECT_TRUE(outcome.output.contains("   1  0.05          (unchanged)")) << outcome.output.toStdString();
  const QRegularExpression row(
      R"((?m)^ +([23])  (0\.1|0\.15) +([0-9.]+) +([0-9.]+) +([0-9.]+) +([0-9.]+) +([0-9.]+) +([0-9]+) +([0-9]+)$)");
  int rows = 0;
  for (auto it = row.globalMatch(outcome.output); it.hasNext(); ++rows) {
    const QRegularExpressionMatch match = it.next();
    const double first = match.captured(3).toDouble();
    const double picture = match.captured(4).toDouble();
    const double full = match.captured(5).toDouble();
    EXPECT_EQ(full, picture);  // 6,034 points are always drawn whole
    const double result = match.captured(6).toDouble();
    EXPECT_GT(first, 0.0);
    EXPECT_LE(first, picture);   // the voting result's picture comes first
    EXPECT_LT(result, picture);  // the complete result is drawn after it arrives
    const double computed = match.captured(7).toDouble();
    EXPECT_GT(computed, 0.0);
    EXPECT_LE(computed, result);  // the views rebuild after the result arrives
    EXPECT_GT(match.captured(8).toInt(), 0) << "stages rerun";
    EXPECT_GT(match.captured(9).toInt(), 0) << "regions";
  }
  EXPECT_EQ(rows, 2) << outcome.output.toStdString();
  EXPECT_TRUE(outcome.output.contains(
      QRegularExpression(R"(slider to picture: median [0-9.]+ ms, worst [0-9.]+ ms over 2 changes)")))
      << outcome.output.toStdString();

  const Outcome bad = runStudio({"--bench-tuning", "skeleton.level_set:0:1:3", "--run", "--quit"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(bad.errors.contains("is not a numeric parameter")) << bad.errors.toStdString();
  const Outcome outside = runStudio({"--bench-tuning", "vote.threshold:0:2:3", "--run", "--quit"});
  EXPECT_EQ(outside.exitCode, 2);
  EXPECT_TRUE(outside.errors.contains("outside vote.threshold's bounds")) << outside.errors.toStdString();
}

}  // namespace
}  // namespace symskel::gui
