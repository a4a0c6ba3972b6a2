// Progress reporting and cancellation (CCCoreLib style): long work takes a nullable sink and checks it between
// stages and inside long loops. The sink must be thread-safe if work runs in parallel; report() is only ever
// called from the thread that called the stage function.
#pragma once

#include <string_view>

namespace symskel::core {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// fraction in [0, 1] of the named stage.
  virtual void report(double fraction, std::string_view stage) = 0;
  /// True once the caller wants the work to stop; the stage returns with Status::Cancelled.
  [[nodiscard]] virtual bool cancelled() const = 0;
};

/// Outcome of a stage that can stop early.
enum class Status { Ok, Cancelled };

/// Null-safe helpers so stage code reads simply.
inline void report(ProgressSink* sink, double fraction, std::string_view stage) {
  if (sink != nullptr) sink->report(fraction, stage);
}
[[nodiscard]] inline bool isCancelled(const ProgressSink* sink) { return sink != nullptr && sink->cancelled(); }

}  // namespace symskel::core
