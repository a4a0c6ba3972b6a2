#include "tuning_bench.h"

#include "document.h"
#include "scene_view.h"

#include "symskel/core/error.h"
#include "symskel/core/params.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QObject>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace symskel::gui {
namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t m = values.size() / 2;
  return values.size() % 2 == 1 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

}  // namespace

std::optional<TuningSweep> parseTuningSweep(const QString& text, QString* error) {
  const QStringList parts = text.split(':');
  const auto refuse = [&](const QString& what) -> std::optional<TuningSweep> {
    *error = QStringLiteral("--bench-tuning %1: %2").arg(text, what);
    return std::nullopt;
  };
  if (parts.size() != 4)
    return refuse(QStringLiteral("expected PARAM:FROM:TO:STEPS, e.g. similarity.threshold:0.02:0.2:10"));
  TuningSweep sweep;
  sweep.parameter = parts[0].trimmed().toStdString();
  core::ParamInfo info;
  try {
    info = core::findParameter(sweep.parameter);
  } catch (const Error& e) {
    return refuse(QString::fromStdString(e.what()));
  }
  if (info.type != core::ParamType::Int && info.type != core::ParamType::Double)
    return refuse(QStringLiteral("%1 is not a numeric parameter (a slider's)").arg(parts[0]));
  bool okFrom = false;
  bool okTo = false;
  bool okSteps = false;
  sweep.from = parts[1].toDouble(&okFrom);
  sweep.to = parts[2].toDouble(&okTo);
  sweep.steps = parts[3].toInt(&okSteps);
  if (!okFrom || !okTo || !std::isfinite(sweep.from) || !std::isfinite(sweep.to))
    return refuse(QStringLiteral("FROM and TO must be numbers"));
  for (const double value : {sweep.from, sweep.to}) {
    if (value < info.min || value > info.max)
      return refuse(
          QStringLiteral("%1 is outside %2's bounds [%3, %4]").arg(value).arg(parts[0]).arg(info.min).arg(info.max));
  }
  if (!okSteps || sweep.steps < 2 || sweep.steps > 1000) return refuse(QStringLiteral("STEPS must be 2 to 1000"));
  return sweep;
}

std::shared_ptr<ResultArrivals> watchResults(Document& document) {
  auto arrivals = std::make_shared<ResultArrivals>();
  QObject::connect(&document, &Document::resultChanged, [arrivals] {
    arrivals->last = std::chrono::steady_clock::now();
    ++arrivals->count;
  });
  return arrivals;
}

std::vector<TuningStep> runTuningSweep(Document& document, SceneView& scene, const TuningSweep& sweep, int timeoutMs,
                                       const ResultArrivals* arrivals) {
  const core::ParamInfo info = core::findParameter(sweep.parameter);
  const QString name = QString::fromStdString(sweep.parameter);

  // What each step waits for, set by the signals: the results of the new parameters (the voting result first, then
  // the complete one: DetectionWorker delivers both), each followed by a frame drawn after it.
  QElapsedTimer clock;
  int requiredSerial = 0;
  bool haveFirst = false;
  bool haveComplete = false;
  int framesSinceFirst = 0;
  int framesSinceComplete = 0;
  bool failed = false;
  QString failure;
  double resultMs = 0;
  double arrivalMs = -1;
  std::chrono::steady_clock::time_point start;
  double firstPictureMs = 0;
  double pictureMs = 0;
  double fullPictureMs = 0;
  bool haveFull = false;
  // SceneView connected to resultChanged in its constructor, so it has rebuilt the scene when this runs.
  const QMetaObject::Connection onResult = QObject::connect(&document, &Document::resultChanged, [&] {
    if (!document.resultIsCurrent() || document.resultSerial() < requiredSerial) return;
    if (!haveFirst) {
      haveFirst = true;
      framesSinceFirst = 0;
    }
    if (!haveComplete && document.result().complete) {
      haveComplete = true;
      framesSinceComplete = 0;
      resultMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
      if (arrivals != nullptr && arrivals->count > 0)
        arrivalMs = std::chrono::duration<double, std::milli>(arrivals->last - start).count();
    }
  });
  const QMetaObject::Connection onFinished =
      QObject::connect(&document, &Document::runFinished, [&](bool ok, const QString& message) {
        if (!ok && !haveComplete) {
          failed = true;
          failure = message;
        }
      });
  const QMetaObject::Connection onFrame = QObject::connect(&scene, &SceneView::rendered, [&] {
    const double now = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    if (haveFirst && framesSinceFirst++ == 0) firstPictureMs = now;
    if (haveComplete && framesSinceComplete++ == 0) pictureMs = now;
    if (haveComplete && !haveFull && scene.drawsFullDetail()) {
      haveFull = true;
      fullPictureMs = now;
    }
  });

  std::vector<TuningStep> steps;
  for (int k = 0; k < sweep.steps; ++k) {
    TuningStep step;
    step.value = sweep.from + (sweep.to - sweep.from) * k / (sweep.steps - 1);
    const bool integer = info.type == core::ParamType::Int;
    if (integer) step.value = std::round(step.value);
    const core::ParamValue value =
        integer ? core::ParamValue(static_cast<long long>(step.value)) : core::ParamValue(step.value);
    core::Params next = document.params();
    core::setParameter(next, info, value);
    if (next == document.params() && document.resultIsCurrent()) {
      step.ok = true;
      step.unchanged = true;
      steps.push_back(step);
      continue;
    }
    haveFirst = haveComplete = haveFull = false;
    failed = false;
    failure.clear();
    requiredSerial = document.resultSerial() + 1;
    arrivalMs = -1;
    start = std::chrono::steady_clock::now();
    clock.start();
    document.setParameter(name, value);
    // The step ends with the whole cloud drawn (a large cloud's thinned frames come first: SceneView).
    while (!failed && !(haveComplete && framesSinceComplete > 0 && haveFull) && clock.elapsed() < timeoutMs)
      QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    step.ok = haveComplete && framesSinceComplete > 0 && haveFull;
    step.fullPictureMs = fullPictureMs;
    step.resultMs = resultMs;
    step.arrivalMs = arrivalMs;
    step.firstPictureMs = firstPictureMs;
    step.pictureMs = pictureMs;
    if (step.ok) {
      step.recomputedStages = document.result().recomputedStages;
      const auto& regions = document.result().regions;
      step.regions = regions ? static_cast<int>(regions->regions.size()) : 0;
    } else {
      step.message = failed ? failure : QStringLiteral("timed out");
      // Let a failed step's run end before the next change.
      document.waitUntilIdle(timeoutMs);
    }
    steps.push_back(step);
  }
  QObject::disconnect(onResult);
  QObject::disconnect(onFinished);
  QObject::disconnect(onFrame);
  return steps;
}

std::string tuningReport(const TuningSweep& sweep, const std::vector<TuningStep>& steps, const std::string& shape) {
  std::ostringstream out;
  out << "tuning " << sweep.parameter << " from " << sweep.from << " to " << sweep.to << " in " << sweep.steps
      << " steps on " << shape << " (each step waits for its picture)\n";
  out << "step  value         first picture ms  picture ms  full detail ms  result ms  computed ms  stages rerun  "
         "regions\n";
  std::vector<double> firsts;
  std::vector<double> pictures;
  std::vector<double> fulls;
  std::vector<double> results;
  std::vector<double> computed;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const TuningStep& s = steps[k];
    char line[160];
    if (s.unchanged) {
      std::snprintf(line, sizeof line, "%4zu  %-12.6g  (unchanged)\n", k + 1, s.value);
    } else if (!s.ok) {
      std::snprintf(line, sizeof line, "%4zu  %-12.6g  failed: %s\n", k + 1, s.value, s.message.toStdString().c_str());
    } else {
      std::snprintf(line, sizeof line, "%4zu  %-12.6g  %16.1f  %10.1f  %14.1f  %9.1f  %11.1f  %12d  %7d\n", k + 1,
                    s.value, s.firstPictureMs, s.pictureMs, s.fullPictureMs, s.resultMs, s.arrivalMs,
                    s.recomputedStages, s.regions);
      firsts.push_back(s.firstPictureMs);
      pictures.push_back(s.pictureMs);
      fulls.push_back(s.fullPictureMs);
      results.push_back(s.resultMs);
      if (s.arrivalMs >= 0) computed.push_back(s.arrivalMs);
    }
    out << line;
  }
  if (pictures.empty()) {
    out << "no step reached a picture\n";
  } else {
    const auto worst = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
    out << "slider to picture: median " << fixed(median(pictures), 1) << " ms, worst " << fixed(worst(pictures), 1)
        << " ms over " << pictures.size() << " changes; first picture (the voting result): median "
        << fixed(median(firsts), 1) << " ms, worst " << fixed(worst(firsts), 1) << " ms; complete result: median "
        << fixed(median(results), 1) << " ms, worst " << fixed(worst(results), 1) << " ms\n";
    if (median(fulls) > median(pictures)) {
      out << "the whole cloud drawn (after the thinned frames of a large cloud, " << SceneView::kFullDetailDelayMs
          << " ms after the run): median " << fixed(median(fulls), 1) << " ms, worst " << fixed(worst(fulls), 1)
          << " ms\n";
    }
    if (!computed.empty()) {
      out << "of which computing (the change to the complete result reaching the views): median "
          << fixed(median(computed), 1) << " ms; rebuilding the views: median "
          << fixed(median(results) - median(computed), 1) << " ms; drawing: median "
          << fixed(median(pictures) - median(results), 1) << " ms\n";
    }
  }
  return out.str();
}

}  // namespace symskel::gui
