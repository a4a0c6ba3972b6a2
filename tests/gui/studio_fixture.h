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
bool waitFor(const std::function<bool()>& done, int timeoutMs = 60'000);

/// Opens the bundled sample in `doc` and waits for the complete result; false on failure or timeout.
bool openSampleAndRun(Document& doc);

/// The counts of the Fig. 3 cascade, as one comparable tuple.
struct CascadeCounts {
  std::size_t similarity = 0, branch = 0, profile = 0, support = 0, electorPairs = 0, symmetric = 0;
  friend bool operator==(const CascadeCounts&, const CascadeCounts&) = default;
};
CascadeCounts countsOf(const core::DetectionResult& result);

}  // namespace symskel::gui::testing
