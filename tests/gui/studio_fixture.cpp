#include "studio_fixture.h"

#include <QCoreApplication>
#include <QDeadlineTimer>

namespace symskel::gui::testing {

QString sampleCloud() { return QStringLiteral(SYMSKEL_SAMPLES_DIR "/elephant.obj"); }
QString sampleSkeleton() { return QStringLiteral(SYMSKEL_SAMPLES_DIR "/elephant.tgf"); }

bool waitFor(const std::function<bool()>& done, int timeoutMs) {
  QDeadlineTimer deadline(timeoutMs);
  while (!done() && !deadline.hasExpired()) QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  return done();
}

bool openSampleAndRun(Document& doc) {
  doc.openPair(sampleCloud(), sampleSkeleton());
  return doc.waitUntilIdle(120'000) && doc.hasResult() && doc.result().complete;
}

CascadeCounts countsOf(const core::DetectionResult& result) {
  const core::DetectionStats& s = result.stats;
  return {s.afterSimilarity, s.afterBranch, s.afterProfile, s.afterSupport, s.electorPairs, s.symmetricPairs};
}

}  // namespace symskel::gui::testing
