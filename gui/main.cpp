// symskel-studio: the interactive workstation, and its scripted mode for documentation, tests and reproducible
// figures: `symskel-studio --cloud A [--skeleton B] [--truth T] [--params P.json] [--session S] [--run]
// [--hole sphere:X,Y,Z,R ... --complete] [--screenshot OUT.png] [--size WxH] [--quit]` opens, runs, saves a
// screenshot of the whole window and quits, non-zero if anything failed. With --truth the screenshot shows the
// Evaluation panel and the error colouring; with --complete the holes are previewed and accepted in the
// Completion panel (§4.6) and the screenshot shows the synthesized points.
#include "data_folders.h"
#include "document.h"
#include "image_files.h"
#include "main_window.h"
#include "panels/completion_panel.h"
#include "scene_view.h"
#include "tuning_bench.h"
#include "ui_map.h"
#include "vtk_view.h"

#include "symskel/io/memory_limit.h"
#include "symskel/io/result_io.h"
#include "symskel/version.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDeadlineTimer>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QStandardPaths>
#include <QThread>
#include <QTimer>
#include <QTranslator>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace {

using symskel::gui::Document;
using symskel::gui::MainWindow;

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;
constexpr int kRunTimeoutMs = 30 * 60 * 1000;

/// `sphere:X,Y,Z,R` (as `symskel complete --hole`), or nothing.
std::optional<std::pair<symskel::core::Vec3, double>> parseSphere(const QString& text) {
  if (!text.startsWith(QLatin1String("sphere:"))) return std::nullopt;
  const QStringList parts = text.mid(7).split(',');
  if (parts.size() != 4) return std::nullopt;
  double values[4];
  for (int i = 0; i < 4; ++i) {
    bool ok = false;
    values[i] = parts[i].trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(values[i])) return std::nullopt;
  }
  if (!(values[3] > 0)) return std::nullopt;
  return std::make_pair(symskel::core::Vec3(values[0], values[1], values[2]), values[3]);
}

int fail(int code, const QString& message) {
  std::fprintf(stderr, "symskel-studio: %s\n", message.toLocal8Bit().constData());
  return code;
}

void installTranslations(QApplication& app, const QString& language) {
  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  QLocale::setDefault(locale);
  auto* own = new QTranslator(&app);
  if (own->load(locale, "symskel", "_", symskel::gui::sharedDataFolder(QStringLiteral("translations"))))
    app.installTranslator(own);
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, "qtbase", "_", QLibraryInfo::path(QLibraryInfo::TranslationsPath))) app.installTranslator(qt);
}

// Qt's platform plugin ends the process with abort() when it cannot open a display (exit 134 and five lines of
// plugin diagnostics). While the application object is made its messages are held back; a fatal one becomes
// one line and exit 1, the others are passed on once it exists.
struct HeldMessage {
  QtMsgType type;
  QByteArray file;
  int line;
  QByteArray function;
  QByteArray category;
  QString text;
};
struct StartupMessages {
  std::mutex mutex;  // Qt calls the handler from any thread (the xcb event thread starts in the constructor)
  QtMessageHandler previous = nullptr;
  std::vector<HeldMessage> held;
};
StartupMessages& startupMessages() {
  static StartupMessages messages;
  return messages;
}
void holdStartupMessage(QtMsgType type, const QMessageLogContext& context, const QString& text) {
  StartupMessages& messages = startupMessages();
  const std::lock_guard<std::mutex> lock(messages.mutex);
  if (type != QtFatalMsg) {
    messages.held.push_back({type, QByteArray(context.file), context.line, QByteArray(context.function),
                             QByteArray(context.category), text});
    return;
  }
  // The platform plugin's first warning names the cause ("could not connect to display :1"); the fatal message
  // suggests reinstalling.
  QString cause = text.section('\n', 0, 0);
  for (const HeldMessage& message : messages.held) {
    if (message.type != QtDebugMsg && message.type != QtInfoMsg && message.category.startsWith("qt.qpa")) {
      cause = message.text.trimmed();
      break;
    }
  }
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
    cause = QStringLiteral("no display (DISPLAY is not set)");
  std::fprintf(stderr,
               "symskel-studio: cannot open the window: %s (run it in a desktop session, or under xvfb-run for "
               "the scripted mode)\n",
               cause.toLocal8Bit().constData());
  std::_Exit(kExitFailure);
}
// Holding is skipped where the user asked Qt to abort on warnings (the held warning would then abort silently).
bool holdStartupMessages() {
  if (!qEnvironmentVariableIsEmpty("QT_FATAL_WARNINGS") || !qEnvironmentVariableIsEmpty("QT_FATAL_CRITICALS"))
    return false;
  startupMessages().previous = qInstallMessageHandler(holdStartupMessage);
  return true;
}
void passOnStartupMessages() {
  StartupMessages& messages = startupMessages();
  qInstallMessageHandler(messages.previous);
  const std::lock_guard<std::mutex> lock(messages.mutex);
  for (const HeldMessage& message : messages.held) {
    const QMessageLogContext context(message.file.isEmpty() ? nullptr : message.file.constData(), message.line,
                                     message.function.isEmpty() ? nullptr : message.function.constData(),
                                     message.category.isEmpty() ? nullptr : message.category.constData());
    if (messages.previous != nullptr) messages.previous(message.type, context, message.text);
  }
  messages.held.clear();
}

// --help and --version print and exit: they need no display.
bool onlyPrints(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument(argv[i]);
    if (argument == "--help" || argument == "-h" || argument == "-?" || argument == "--help-all" ||
        argument == "--version" || argument == "-v")
      return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  symskel::io::reuseFreedMemory();
  symskel::gui::VtkView::setDefaultSurfaceFormat();  // before the QApplication exists (docs/studio-vtk.md)
  // Qt takes `-session NAME` / `--session NAME` for X11 session management and removes it before the parser sees
  // it; the studio's own --session is handed over under a second name.
  std::string sessionFlag = "--open-session";
  std::vector<char*> arguments(argv, argv + argc);
  for (char*& argument : arguments) {
    if (std::strcmp(argument, "--session") == 0 || std::strcmp(argument, "-session") == 0) {
      argument = sessionFlag.data();
    }
  }
  arguments.push_back(nullptr);
  int argumentCount = argc;
  if (onlyPrints(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  const bool holding = holdStartupMessages();
  QApplication app(argumentCount, arguments.data());
  if (holding) passOnStartupMessages();
  QApplication::setOrganizationName("SymSkel");
  QApplication::setApplicationName("SymSkel Studio");
  QApplication::setApplicationVersion(
      QStringLiteral("%1 (git %2)")
          .arg(QString::fromUtf8(symskel::version()), QString::fromUtf8(symskel::gitRevision())));
  QApplication::setWindowIcon(QIcon(":/icons/symskel.svg"));
  QApplication::setDesktopFileName("symskel-studio");

  QCommandLineParser parser;
  parser.setApplicationDescription(QApplication::translate(
      "main", "SymSkel Studio: skeleton-based intrinsic symmetry detection on point clouds (Jiang et al. 2013)"));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption cloud("cloud", QApplication::translate("main", "Point cloud or mesh to open."), "file");
  const QCommandLineOption skeleton("skeleton", QApplication::translate("main", "Its curve skeleton."), "file");
  const QCommandLineOption params("params", QApplication::translate("main", "Parameter file (JSON)."), "file");
  const QCommandLineOption session(QStringList{"session", "open-session"},
                                   QApplication::translate("main", "Session to open (.symskel)."), "file");
  const QCommandLineOption truth(
      "truth",
      QApplication::translate("main",
                              "Ground-truth symmetric map of the cloud (X.vts with X.sym.vts, or a partner list): "
                              "the Evaluation panel scores the detection, points are coloured by their error."),
      "file");
  const QCommandLineOption run(
      "run", QApplication::translate(
                 "main", "Run the detection and wait for it (extracting a skeleton first if none is given)."));
  const QCommandLineOption screenshot(
      "screenshot", QApplication::translate("main", "Save a screenshot of the window (PNG) when done."), "png");
  const QCommandLineOption size("size", QApplication::translate("main", "Window size, e.g. 1600x1000."), "WxH");
  const QCommandLineOption quit("quit", QApplication::translate("main", "Quit when done (non-zero exit on failure)."));
  const QCommandLineOption lang("lang", QApplication::translate("main", "Interface language, e.g. zh_CN or en."),
                                "code");
  const QCommandLineOption panelShots(
      "panel-screenshots",
      QApplication::translate("main", "Also save each panel alone as DIR/<panel>.png when done (documentation)."),
      "dir");
  const QCommandLineOption hole(
      "hole",
      QApplication::translate("main",
                              "A hole of the scan for --complete, sphere:X,Y,Z,R in the cloud's units "
                              "(repeatable)."),
      "sphere:X,Y,Z,R");
  const QCommandLineOption complete(
      "complete", QApplication::translate("main",
                                          "Fill the --hole regions from their symmetric counterparts "
                                          "(Completion panel: preview, then accept), after the detection."));
  const QCommandLineOption findHoles(
      "find-holes", QApplication::translate("main",
                                            "With --complete (and --run): also find the holes from the symmetry, as "
                                            "the Completion panel's Find Holes does, and fill them."));
  const QCommandLineOption frameTimes(
      "frame-times",
      QApplication::translate("main", "Print the 3D view's frame times: N frames turning once around, N still."), "N");
  const QCommandLineOption benchTuning(
      "bench-tuning",
      QApplication::translate("main",
                              "After the run, change a numeric parameter step by step as its slider would and print "
                              "each step's time from the change to the first frame showing its result."),
      "PARAM:FROM:TO:STEPS");
  const QCommandLineOption inspect(
      "inspect",
      QApplication::translate("main",
                              "Inspect this cloud point when done, as a click on it would (its partner, error)."),
      "point");
  const QCommandLineOption measure(
      "measure", QApplication::translate("main", "Measure the distance between two cloud points when done."), "A,B");
  const QCommandLineOption viewShot(
      "view-screenshot",
      QApplication::translate("main", "Save the 3D view alone (PNG) when done: see --scale, --transparent."), "png");
  const QCommandLineOption shotScale(
      "scale", QApplication::translate("main", "--view-screenshot at N times the view's size (1 to 4, default 1)."),
      "N");
  const QCommandLineOption transparent(
      "transparent", QApplication::translate("main", "--view-screenshot without its background (PNG with alpha)."));
  const QCommandLineOption noRecovery("no-recovery",
                                      QApplication::translate("main", "Do not offer to recover an autosaved session."));
  parser.addOptions({cloud,   skeleton, truth,      params,     session,   run,         hole,       complete,
                     inspect, measure,  screenshot, viewShot,   shotScale, transparent, panelShots, frameTimes,
                     size,    quit,     lang,       noRecovery, findHoles, benchTuning});
  parser.addPositionalArgument("files", QApplication::translate("main", "Files to open (clouds, skeletons, sessions)."),
                               "[files...]");
  parser.process(app);
  installTranslations(app, parser.value(lang));

  const bool scripted = parser.isSet(quit) || parser.isSet(screenshot) || parser.isSet(run) ||
                        parser.isSet(panelShots) || parser.isSet(complete) || parser.isSet(frameTimes) ||
                        parser.isSet(inspect) || parser.isSet(measure) || parser.isSet(viewShot) ||
                        parser.isSet(benchTuning);
  std::vector<std::pair<symskel::core::Vec3, double>> spheres;
  for (const QString& text : parser.values(hole)) {
    const auto sphere = parseSphere(text);
    if (!sphere) {
      return fail(kExitUsage, QApplication::translate("main", "--hole %1: expected sphere:X,Y,Z,R (R > 0)").arg(text));
    }
    spheres.push_back(*sphere);
  }
  if (parser.isSet(complete) && spheres.empty() && !parser.isSet(findHoles))
    return fail(kExitUsage,
                QApplication::translate("main", "--complete needs at least one --hole sphere:X,Y,Z,R or --find-holes"));
  if (parser.isSet(findHoles) && !(parser.isSet(complete) && parser.isSet(run)))
    return fail(kExitUsage, QApplication::translate("main", "--find-holes is used with --run and --complete"));
  if (!spheres.empty() && !parser.isSet(complete))
    return fail(kExitUsage, QApplication::translate("main", "--hole is used by --complete"));
  for (const QCommandLineOption* option : {&cloud, &skeleton, &truth, &params, &session}) {
    const QString path = parser.value(*option);
    if (!path.isEmpty() && !QFileInfo(path).isFile()) {
      return fail(kExitUsage,
                  QApplication::translate("main", "%1: no such file (--%2)").arg(path, option->names().front()));
    }
  }
  QSize windowSize(1600, 1000);
  if (parser.isSet(size)) {
    const QStringList parts = parser.value(size).split('x');
    bool okWidth = false;
    bool okHeight = false;
    if (parts.size() == 2) windowSize = QSize(parts[0].toInt(&okWidth), parts[1].toInt(&okHeight));
    if (!okWidth || !okHeight || windowSize.width() < 320 || windowSize.height() < 240 || windowSize.width() > 8192 ||
        windowSize.height() > 8192) {
      return fail(kExitUsage, QApplication::translate(
                                  "main", "--size %1: expected WIDTHxHEIGHT, e.g. 1600x1000 (320x240 to 8192x8192)")
                                  .arg(parser.value(size)));
    }
  }

  std::optional<symskel::gui::TuningSweep> tuning;
  if (parser.isSet(benchTuning)) {
    QString error;
    tuning = symskel::gui::parseTuningSweep(parser.value(benchTuning), &error);
    if (!tuning) return fail(kExitUsage, error);
    if (!parser.isSet(run))
      return fail(kExitUsage, QApplication::translate("main", "--bench-tuning is used with --run"));
  }

  int frames = 0;
  if (parser.isSet(frameTimes)) {
    bool ok = false;
    frames = parser.value(frameTimes).toInt(&ok);
    if (!ok || frames < 1 || frames > 10000) {
      return fail(kExitUsage,
                  QApplication::translate("main", "--frame-times %1: expected a frame count from 1 to 10000")
                      .arg(parser.value(frameTimes)));
    }
  }

  // Point indices are checked against the cloud once it is loaded.
  auto parsePoints = [](const QString& text, int count) -> std::optional<std::vector<int>> {
    const QStringList parts = text.split(',');
    if (parts.size() != count) return std::nullopt;
    std::vector<int> points;
    for (const QString& part : parts) {
      bool ok = false;
      const int point = part.trimmed().toInt(&ok);
      if (!ok || point < 0) return std::nullopt;
      points.push_back(point);
    }
    return points;
  };
  int scale = 1;
  if (parser.isSet(shotScale)) {
    bool ok = false;
    scale = parser.value(shotScale).toInt(&ok);
    if (!ok || scale < 1 || scale > 4)
      return fail(kExitUsage,
                  QApplication::translate("main", "--scale %1: expected 1, 2, 3 or 4").arg(parser.value(shotScale)));
  }
  if ((parser.isSet(shotScale) || parser.isSet(transparent)) && !parser.isSet(viewShot))
    return fail(kExitUsage, QApplication::translate("main", "--scale and --transparent are used by --view-screenshot"));
  std::vector<int> inspected;
  std::vector<int> measured;
  if (parser.isSet(inspect)) {
    const auto points = parsePoints(parser.value(inspect), 1);
    if (!points)
      return fail(
          kExitUsage,
          QApplication::translate("main", "--inspect %1: expected a point index (0, 1, …)").arg(parser.value(inspect)));
    inspected = *points;
  }
  if (parser.isSet(measure)) {
    const auto points = parsePoints(parser.value(measure), 2);
    if (!points)
      return fail(
          kExitUsage,
          QApplication::translate("main", "--measure %1: expected two point indices, A,B").arg(parser.value(measure)));
    measured = *points;
  }

  Document doc;
  // Before the window's views connect to the Document: the tuning benchmark's record of when results arrive.
  const auto arrivals = tuning ? symskel::gui::watchResults(doc) : nullptr;
  const QString autosave = scripted ? QString()
                                    : QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                                          QStringLiteral("/autosave.symskel");
  MainWindow window(&doc, autosave);
  window.setInteractive(!scripted);
  symskel::gui::startUiMap(qEnvironmentVariable("SYMSKEL_STUDIO_UI_MAP"), &window, &doc);
  if (scripted || parser.isSet(size)) window.resize(windowSize);
  window.show();

  QString failure;
  QObject::connect(&doc, &Document::loadFailed, [&](const QString& message) { failure = message; });
  QObject::connect(&doc, &Document::inputRefused, [&](const QString& message) { failure = message; });
  if (scripted) {  // no one reads the log panel of a scripted run: warnings go to stderr (errors end the run)
    QObject::connect(&doc, &Document::logMessage, [](symskel::gui::LogLevel level, const QString& message) {
      if (level == symskel::gui::LogLevel::Warning) {
        std::fprintf(stderr, "symskel-studio: warning: %s\n", message.toLocal8Bit().constData());
      }
    });
  }
  if (!scripted && !parser.isSet(noRecovery) && !parser.isSet(session) && !parser.isSet(cloud)) {
    window.offerRecovery();
  }
  if (parser.isSet(session) && !window.openSessionFrom(parser.value(session))) failure = window.lastSessionError();
  if (parser.isSet(cloud) && parser.isSet(skeleton)) {
    doc.openPair(parser.value(cloud), parser.value(skeleton));
  } else if (parser.isSet(cloud)) {
    doc.openCloud(parser.value(cloud));
  } else if (parser.isSet(skeleton)) {
    doc.openSkeleton(parser.value(skeleton));
  }
  if (!parser.positionalArguments().isEmpty()) window.openFiles(parser.positionalArguments());
  if (parser.isSet(params)) {
    try {
      doc.setParams(symskel::io::readParamsJson(parser.value(params).toStdString(), doc.params()),
                    QApplication::translate("main", "Load parameters %1").arg(parser.value(params)));
    } catch (const std::exception& error) {
      failure = QString::fromStdString(error.what());
    }
  }
  if (parser.isSet(truth)) {
    // The truth names the cloud's points: it is read once the cloud is in.
    const QString truthPath = parser.value(truth);
    const auto openTruth = [&doc, &window, truthPath] {
      doc.openTruth(truthPath);
      window.scene()->setColourMode(symskel::gui::ColourMode::Error);
      window.showEvaluationPanel();
    };
    if (doc.isLoading()) {
      QObject::connect(&doc, &Document::inputsChanged, &window, openTruth, Qt::SingleShotConnection);
    } else {
      openTruth();
    }
  }
  if (!scripted) return app.exec();

  // Scripted: wait for the loads and the run, then report.
  if (failure.isEmpty() && !doc.waitUntilIdle(kRunTimeoutMs)) failure = QApplication::translate("main", "timed out");
  if (failure.isEmpty() && parser.isSet(run)) {
    if (doc.inputs().hasCloud() && !doc.inputs().hasSkeleton()) {
      doc.extractSkeleton();  // as `symskel detect` without --skeleton does
      if (!doc.waitUntilIdle(kRunTimeoutMs)) failure = QApplication::translate("main", "timed out");
      if (failure.isEmpty() && !doc.inputs().hasSkeleton()) failure = doc.lastError();
    }
    if (failure.isEmpty() && !doc.inputs().hasCloud()) {
      failure = QApplication::translate("main", "--run needs a cloud (--cloud or --session)");
    } else if (failure.isEmpty()) {
      if (!doc.resultIsCurrent()) doc.run();
      if (!doc.waitUntilIdle(kRunTimeoutMs)) failure = QApplication::translate("main", "timed out");
      if (failure.isEmpty() && !(doc.resultIsCurrent() && doc.result().complete)) failure = doc.lastError();
      if (failure.isEmpty() && !doc.resultIsCurrent())
        failure = QApplication::translate("main", "the detection did not finish");
    }
  }
  if (failure.isEmpty() && tuning) {
    for (int i = 0; i < 5; ++i) QApplication::processEvents();  // the run's own picture first
    const std::vector<symskel::gui::TuningStep> steps =
        symskel::gui::runTuningSweep(doc, *window.scene(), *tuning, kRunTimeoutMs, arrivals.get());
    const std::size_t points = doc.inputs().hasCloud() ? doc.inputs().data->cloud.size() : 0;
    const std::string shape = QFileInfo(doc.inputs().cloudPath).fileName().toStdString() + ", " +
                              std::to_string(points) + " points, " + std::to_string(doc.params().sampling.sampleCount) +
                              " samples";
    std::fputs(symskel::gui::tuningReport(*tuning, steps, shape).c_str(), stdout);
    std::fflush(stdout);
  }
  if (failure.isEmpty() && parser.isSet(complete)) {
    symskel::gui::CompletionPanel* panel = window.completionPanel();
    window.showCompletionPanel();
    for (const auto& [centre, radius] : spheres) panel->addSphereHole(centre, radius);
    bool fill = true;
    if (parser.isSet(findHoles)) {
      const int found = panel->findHoles();
      std::fprintf(stdout, "find holes: %s\n", panel->statusText().toLocal8Bit().constData());
      fill = found > 0 || !spheres.empty();  // no hole found is an outcome, not a failure
    }
    if (fill) panel->preview();  // runs the detection first when there is no current result
    QDeadlineTimer deadline(kRunTimeoutMs);
    while ((panel->isRunning() || panel->isWaitingForDetection()) && !deadline.hasExpired())
      QApplication::processEvents(QEventLoop::WaitForMoreEvents, 20);
    if (panel->isRunning() || panel->isWaitingForDetection()) {
      failure = QApplication::translate("main", "timed out");
    } else if (!fill) {
    } else if (!panel->previewResult()) {
      failure = panel->statusText();
    } else {
      const symskel::core::CompletionResult& result = *panel->previewResult();
      for (std::size_t h = 0; h < result.holes.size(); ++h) {
        std::fprintf(stdout, "hole %zu: %zu points added, %zu node pairs, ICP residual %g\n", h + 1,
                     result.holes[h].pointsAdded, result.holes[h].pairs.size(), result.holes[h].icpResidual);
        for (const symskel::core::CompletionNote note : result.holes[h].notes) {
          std::fprintf(stdout, "  note: %s\n", symskel::gui::CompletionPanel::noteText(note).toLocal8Bit().constData());
        }
      }
      // Nothing to add is an outcome, not a failure: the notes say why.
      if (!result.points.empty() && !panel->accept()) failure = panel->statusText();
      if (failure.isEmpty() && !doc.waitUntilIdle(kRunTimeoutMs))
        failure = QApplication::translate("main", "timed out");
    }
  }
  if (failure.isEmpty() && (!inspected.empty() || !measured.empty())) {
    const std::size_t cloudSize = doc.inputs().hasCloud() ? doc.inputs().data->cloud.size() : 0;
    for (const std::vector<int>* points : {&inspected, &measured})
      for (const int point : *points)
        if (static_cast<std::size_t>(point) >= cloudSize && failure.isEmpty())
          failure = QApplication::translate("main", "point %1: the cloud has %2 points (--inspect, --measure)")
                        .arg(point)
                        .arg(cloudSize);
    if (failure.isEmpty() && !inspected.empty()) window.scene()->setInspectedPoint(inspected.front());
    if (failure.isEmpty() && !measured.empty()) {
      window.scene()->setMeasuring(true);
      for (const int point : measured) window.scene()->addMeasuredPoint(point);
    }
  }
  // A large cloud stays thinned for a moment after a run (SceneView::drawsFullDetail): the pictures and timings
  // below are of the whole cloud.
  window.scene()->showFullDetail();
  if (failure.isEmpty() && frames > 0) {
    for (int i = 0; i < 5; ++i) QApplication::processEvents();  // the last result drawn
    const auto t = window.scene()->measureFrameTimes(frames);
    std::fprintf(stdout,
                 "frames: %d turning (%zu of %zu points drawn at the end): mean %.1f ms, slowest %.1f ms, second half "
                 "%.1f ms; %d still: mean %.1f ms, slowest %.1f ms\n",
                 t.frames, t.pointsWhileRotating, t.points, t.rotatingMeanMs, t.rotatingMaxMs, t.rotatingSettledMeanMs,
                 t.frames, t.stillMeanMs, t.stillMaxMs);
  }
  if (parser.isSet(screenshot)) {
    // Let the views take the last result and render before grabbing.
    for (int i = 0; i < 5; ++i) {
      QApplication::processEvents();
      QThread::msleep(20);
    }
    try {
      symskel::gui::writeImageFile(parser.value(screenshot), window.grabWindow());
    } catch (const std::exception& error) {
      if (failure.isEmpty()) failure = QString::fromStdString(error.what());
    }
  }
  if (parser.isSet(viewShot) && failure.isEmpty()) {
    for (int i = 0; i < 5; ++i) {
      QApplication::processEvents();
      QThread::msleep(20);
    }
    try {
      symskel::gui::writeImageFile(parser.value(viewShot),
                                   window.scene()->renderImage(scale, parser.isSet(transparent)));
    } catch (const std::exception& error) {
      failure = QString::fromStdString(error.what());
    }
  }
  if (parser.isSet(panelShots) && failure.isEmpty()) {
    const QDir folder(parser.value(panelShots));
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
      dock->raise();  // a tabbed panel is painted only while its tab is in front
      for (int i = 0; i < 3; ++i) QApplication::processEvents();
      const QString name = dock->objectName().section('.', -1);  // dock.filters -> filters
      try {
        symskel::gui::writeImageFile(folder.filePath(name + ".png"), dock->widget()->grab().toImage());
      } catch (const std::exception& error) {
        failure = QString::fromStdString(error.what());
        break;
      }
    }
  }
  if (!failure.isEmpty()) return fail(kExitFailure, failure);
  if (parser.isSet(quit)) return 0;
  return app.exec();
}
