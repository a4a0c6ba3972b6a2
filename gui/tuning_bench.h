// The studio's tuning-latency benchmark (scripted mode, `--bench-tuning PARAM:FROM:TO:STEPS`): what a researcher
// feels when dragging a parameter slider, the time from a change to the first frame of the 3D view that shows its
// result.
#pragma once

#include <QString>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace symskel::gui {

class Document;
class SceneView;

struct TuningSweep {
  std::string parameter;  ///< a numeric parameter (core::findParameter), e.g. "similarity.threshold"
  double from = 0;
  double to = 0;
  int steps = 2;  ///< values from `from` to `to`, both included (integer parameters: rounded)
};

/// `PARAM:FROM:TO:STEPS`, checked against the parameter table (numeric type, FROM and TO within its bounds, STEPS
/// 2–1000); nullopt with `*error` saying what is wrong.
[[nodiscard]] std::optional<TuningSweep> parseTuningSweep(const QString& text, QString* error);

/// When each result of the Document reached the GUI thread, before any view rebuilt from it: watchResults() must
/// connect before the views do (call it before the MainWindow is made), so that runTuningSweep can split a step's
/// time into computing, rebuilding the views and drawing.
struct ResultArrivals {
  std::chrono::steady_clock::time_point last{};
  int count = 0;
};
[[nodiscard]] std::shared_ptr<ResultArrivals> watchResults(Document& document);

struct TuningStep {
  double value = 0;
  bool ok = false;            ///< false: the run failed (`message`) or timed out
  bool unchanged = false;     ///< the value equals the current one (an integer rounded to it): nothing to do
  double resultMs = 0;        ///< from the change to the complete result in the Document
  double firstPictureMs = 0;  ///< from the change to the first frame showing a result of it (the voting result)
  double pictureMs = 0;       ///< from the change to the first frame drawn after the complete result arrived
  double fullPictureMs = 0;   ///< the same, of the whole cloud (a large cloud is drawn thinned first: SceneView)
  double arrivalMs = -1;      ///< from the change to the complete result reaching the GUI thread (-1: not watched)
  int recomputedStages = 0;   ///< stages the change recomputed (core::DetectionResult::recomputedStages)
  int regions = 0;
  QString message;
};

/// Changes `sweep.parameter` step by step as the Parameters panel's slider does (Document::setParameter, one undo
/// step each), waiting for each step's picture (of the whole cloud) before the next; the Document must hold a
/// current result. tuningReport() words the steps.
std::vector<TuningStep> runTuningSweep(Document& document, SceneView& scene, const TuningSweep& sweep, int timeoutMs,
                                       const ResultArrivals* arrivals = nullptr);

/// The table and the summary lines of `steps` (what runTuningSweep prints).
[[nodiscard]] std::string tuningReport(const TuningSweep& sweep, const std::vector<TuningStep>& steps,
                                       const std::string& shape);

}  // namespace symskel::gui
