#include "progress_line.h"

#include <algorithm>
#include <cmath>
#include <csignal>

namespace symskel::cli {
namespace {

// A signal handler can only reach a global; it is set by SIGINT and read by cancelled().
volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void onInterrupt(int /*signal*/) { g_interrupted = 1; }

}  // namespace

ProgressLine::ProgressLine(std::ostream& out, bool enabled, bool interactive)
    : m_out(out), m_enabled(enabled), m_interactive(interactive) {
  g_interrupted = 0;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  action.sa_flags = SA_RESTART;  // as std::signal gives: a write to a slow stderr is not cut by Ctrl-C
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, &m_previous);
}

ProgressLine::~ProgressLine() { (void)release(); }

bool ProgressLine::release() {
  finish();
  if (m_holding) {
    ::sigaction(SIGINT, &m_previous, nullptr);
    m_holding = false;
  }
  // Read after the previous action is back: an interrupt from here on is that action's, one before it is here.
  return g_interrupted != 0;
}

void ProgressLine::report(double fraction, std::string_view stage) {
  if (!m_enabled) return;
  const int percent = static_cast<int>(std::lround(100.0 * std::clamp(fraction, 0.0, 1.0)));
  const bool newStage = stage != m_stage;
  if (!newStage && percent == m_percent) return;
  if (newStage) m_stage = stage;
  m_percent = percent;
  if (!m_interactive) {
    if (newStage) m_out << "symskel: " << m_stage << '\n' << std::flush;
    return;
  }
  std::string line = "symskel: " + m_stage + " " + std::to_string(percent) + "%";
  const std::size_t width = line.size();
  if (width < m_width) line.append(m_width - width, ' ');
  m_width = width;
  m_out << '\r' << line << std::flush;
}

bool ProgressLine::cancelled() const { return g_interrupted != 0; }

void ProgressLine::finish() {
  if (!m_enabled || !m_interactive || m_width == 0) return;
  m_out << '\r' << std::string(m_width, ' ') << '\r' << std::flush;
  m_width = 0;
}

}  // namespace symskel::cli
