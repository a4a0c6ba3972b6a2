// A compact progress display on stderr for core::ProgressSink: on a terminal one line rewritten in place,
// otherwise (a log, a pipe) one line per stage. Ctrl-C requests cancellation while it lives.
#pragma once

#include "symskel/core/progress.h"

#include <signal.h>

#include <ostream>
#include <string>

namespace symskel::cli {

class ProgressLine : public core::ProgressSink {
 public:
  /// `enabled` false: prints nothing (--quiet) but still reports Ctrl-C as cancellation. SIGINT's previous action
  /// (io's removal of temporaries, for one) is put back by release() or the destructor.
  ProgressLine(std::ostream& out, bool enabled, bool interactive);
  ~ProgressLine() override;
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void report(double fraction, std::string_view stage) override;
  [[nodiscard]] bool cancelled() const override;

  /// Clears the in-place line (interactive mode) so that later output starts on a clean line.
  void finish();

  /// Ends the computation's hold on Ctrl-C before the outputs are written: clears the line and gives SIGINT its
  /// previous action back, so that an interrupt while writing ends the run with nothing written (io's handler)
  /// instead of setting a flag no one reads. True when Ctrl-C came before: the caller then writes nothing.
  [[nodiscard]] bool release();

 private:
  std::ostream& m_out;
  bool m_enabled;
  bool m_interactive;
  std::string m_stage;
  int m_percent = -1;
  std::size_t m_width = 0;  ///< length of the in-place line last printed
  struct sigaction m_previous {};
  bool m_holding = true;  ///< SIGINT is this object's until release()
};

}  // namespace symskel::cli
