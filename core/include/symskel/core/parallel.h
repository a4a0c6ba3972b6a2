// Exceptions and OpenMP: an exception that leaves a parallel region calls std::terminate (an abort, signal 6,
// without a message), so every region whose body can throw (std::bad_alloc above all: a vector that grows) runs
// it through ParallelFailure::run and rethrows the first exception after the region.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>

namespace symskel::core {

/// The first exception thrown by the iterations of one parallel region. After a failure the other iterations
/// are skipped (their results are not used); rethrow() after the region passes the exception on.
class ParallelFailure {
 public:
  /// Runs `body` unless an iteration failed already; keeps its exception instead of letting it escape.
  template <class Body>
  void run(Body&& body) noexcept {
    if (m_failed.load(std::memory_order_relaxed)) return;
    try {
      body();
    } catch (...) {
      keep(std::current_exception());
    }
  }

  [[nodiscard]] bool failed() const noexcept { return m_failed.load(std::memory_order_relaxed); }

  /// Rethrows the kept exception, if any. Call after the region, from the thread that started it.
  void rethrow() {
    if (!m_failed.load()) return;
    const std::lock_guard<std::mutex> lock(m_mutex);
    std::rethrow_exception(m_error);
  }

 private:
  void keep(std::exception_ptr error) noexcept {
    const std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_error) m_error = std::move(error);
    m_failed.store(true);
  }

  std::mutex m_mutex;
  std::exception_ptr m_error;
  std::atomic<bool> m_failed{false};
};

}  // namespace symskel::core
