// A compact progress display on stderr for core::ProgressSink: on a terminal one line rewritten in place,
// otherwise (a log, a pipe) one line per stage. Ctrl-C requests cancellation.
#pragma once

#include "symskel/core/progress.h"

#include <ostream>
#include <string>

namespace symskel::cli {

class ProgressLine : public core::ProgressSink {
 public:
  /// `enabled` false: prints nothing (--quiet) but still reports Ctrl-C as cancellation.
  ProgressLine(std::ostream& out, bool enabled, bool interactive);
  ~ProgressLine() override;
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void report(double fraction, std::string_view stage) override;
  [[nodiscard]] bool cancelled() const override;

  /// Clears the in-place line (interactive mode) so that later output starts on a clean line.
  void finish();

 private:
  std::ostream& m_out;
  bool m_enabled;
  bool m_interactive;
  std::string m_stage;
  int m_percent = -1;
  std::size_t m_width = 0;  ///< length of the in-place line last printed
};

}  // namespace symskel::cli
