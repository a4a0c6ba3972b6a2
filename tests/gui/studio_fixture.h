// Shared helpers of the GUI tests: the bundled sample, waiting on the event loop, a temporary folder.
#pragma once

#include "document.h"

#include <QString>
#include <QTemporaryDir>

#include <functional>

namespace symskel::gui::testing {

QString sampleCloud();     ///< resources/samples/elephant.obj
QString sampleSkeleton();  ///< resources/samples/elephant.tgf

/// Runs the event loop until `done()` or `timeoutMs`; returns done().
/// How long a test waits for the Document to go idle before calling it a hang: generous, because the sanitizer
/// builds run the same tests 5–20 times slower (a skeleton edit's re-run took over 60 s under TSan).
inline constexpr int kIdleTimeoutMs = 180'000;
bool waitFor(const std::function<bool()>& done, int timeoutMs = kIdleTimeoutMs);

/// Opens the bundled sample in `doc` and waits for the complete result; false on failure or timeout.
bool openSampleAndRun(Document& doc);

/// The counts of the Fig. 3 cascade, as one comparable tuple.
struct CascadeCounts {
  std::size_t similarity = 0, branch = 0, profile = 0, support = 0, electorPairs = 0, symmetric = 0;
  friend bool operator==(const CascadeCounts&, const CascadeCounts&) = default;
};
CascadeCounts countsOf(const core::DetectionResult& result);

}  // namespace symskel::gui::testing
