#include "detection_worker.h"

#include "symskel/core/error.h"
#include "symskel/io/memory_limit.h"

#include <algorithm>
#include <chrono>
#include <exception>

namespace symskel::gui {

// Forwards the pipeline's progress as queued signals, at most every 40 ms (no flood of events for the GUI thread),
// and answers cancelled() from the worker's flag.
class DetectionWorker::Sink final : public core::ProgressSink {
 public:
  Sink(DetectionWorker& worker, int serial) : m_worker(worker), m_serial(serial) {}
  void report(double fraction, std::string_view stage) override {
    const auto now = std::chrono::steady_clock::now();
    if (fraction < 1.0 && stage == m_lastStage && now - m_last < std::chrono::milliseconds(40)) return;
    m_last = now;
    m_lastStage = stage;
    emit m_worker.progress(fraction, QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size())), m_serial);
  }
  [[nodiscard]] bool cancelled() const override { return m_worker.m_cancel.load(std::memory_order_relaxed); }

 private:
  DetectionWorker& m_worker;
  int m_serial;
  std::chrono::steady_clock::time_point m_last{};
  std::string m_lastStage;
};

DetectionWorker::DetectionWorker(QObject* parent) : QObject(parent) {
  m_thread = std::thread([this] { loop(); });
}

DetectionWorker::~DetectionWorker() {
  {
    std::lock_guard lock(m_mutex);
    m_stop = true;
    m_pending.reset();
  }
  m_cancel = true;
  m_wake.notify_all();
  m_thread.join();
}

void DetectionWorker::submit(DetectionRequest request) {
  {
    std::lock_guard lock(m_mutex);
    m_pending = std::move(request);
  }
  m_cancel = true;  // the run in flight, if any, stops at its next check
  m_wake.notify_all();
}

void DetectionWorker::cancel() {
  {
    std::lock_guard lock(m_mutex);
    m_pending.reset();
  }
  m_cancel = true;
}

bool DetectionWorker::waitForPartial(int serial, int timeoutMs) {
  std::unique_lock lock(m_mutex);
  return m_partialDone.wait_for(lock, std::chrono::milliseconds(timeoutMs), [&] { return m_partialSerial >= serial; });
}

core::DetectionResult DetectionWorker::takeResult() {
  std::lock_guard lock(m_mutex);
  if (m_results.empty()) return {};
  core::DetectionResult result = std::move(m_results.front());
  m_results.pop_front();
  return result;
}

void DetectionWorker::deliver(core::DetectionResult result, int serial) {
  {
    std::lock_guard lock(m_mutex);
    m_results.push_back(std::move(result));
  }
  emit resultReady(serial);
}

void DetectionWorker::loop() {
  for (;;) {
    DetectionRequest request;
    {
      std::unique_lock lock(m_mutex);
      m_wake.wait(lock, [this] { return m_stop || m_pending.has_value(); });
      if (m_stop) return;
      request = std::move(*m_pending);
      m_pending.reset();
      m_cancel = false;  // under the lock: a submit() after this point cancels this request
    }
    runOne(request);
  }
}

void DetectionWorker::partialDone(int serial) {
  {
    std::lock_guard lock(m_mutex);
    m_partialSerial = std::max(m_partialSerial, serial);
  }
  m_partialDone.notify_all();
}

void DetectionWorker::runOne(const DetectionRequest& request) {
  const core::PipelineInputs& in = *request.inputs;
  try {
    if (m_cloudVersion < 0) {
      m_pipeline.setInputs(request.inputs);
    } else {
      if (request.cloudVersion != m_cloudVersion) m_pipeline.setCloud(in.cloud, in.cloudName);
      if (request.skeletonVersion != m_skeletonVersion) m_pipeline.setSkeleton(in.skeleton, in.skeletonName);
      if (request.mapVersion != m_mapVersion) m_pipeline.setSurfaceMap(in.surfaceMap);
    }
    m_cloudVersion = request.cloudVersion;
    m_skeletonVersion = request.skeletonVersion;
    m_mapVersion = request.mapVersion;
    m_pipeline.setParams(request.params);
    m_pipeline.setMemoryLimit(io::availableMemory());  // an input too large fails with a message, not a kill

    Sink sink(*this, request.serial);
    core::DetectionResult partial = m_pipeline.run(&sink, core::Stage::Vote);
    if (partial.status == core::Status::Cancelled) {
      emit cancelled(request.serial);
      return;
    }
    deliver(partial, request.serial);
    partialDone(request.serial);
    core::DetectionResult full = m_pipeline.run(&sink);
    if (full.status == core::Status::Cancelled) {
      emit cancelled(request.serial);
      return;
    }
    full.recomputedStages += partial.recomputedStages;  // what this request computed, over both runs
    deliver(std::move(full), request.serial);
  } catch (const std::exception& error) {
    // The pipeline may hold inputs that failed validation; make the next request set them again.
    m_cloudVersion = -1;
    emit failed(QString::fromStdString(error.what()), request.serial);
  }
  partialDone(request.serial);  // also after a failure or cancellation: nobody waits for it any longer
}

}  // namespace symskel::gui
