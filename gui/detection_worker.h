// Runs the detection pipeline off the GUI thread (docs/design.md §6). One worker thread owns one core::Pipeline, so the
// stage cache persists between runs. Requests are "latest wins": submitting cancels the run in flight (through the
// pipeline's progress sink) and only the newest pending request is started. Each run first stops after voting
// and delivers that partial result (the filter counts and the vote matrix, within milliseconds), then completes.
// Progress and errors cross to the GUI thread by queued signals; a result waits in the worker's mailbox under its
// mutex and the queued resultReady only says that it is there (a DetectionResult copied through Qt's event queue
// would be a hand-off ThreadSanitizer cannot see, background.h).
#pragma once

#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace symskel::gui {

struct DetectionRequest {
  std::shared_ptr<const core::PipelineInputs> inputs;
  int cloudVersion = 0;
  int skeletonVersion = 0;
  int mapVersion = 0;
  core::Params params;
  int serial = 0;
};

class DetectionWorker : public QObject {
  Q_OBJECT

 public:
  explicit DetectionWorker(QObject* parent = nullptr);
  /// Cancels the run in flight and joins the thread.
  ~DetectionWorker() override;

  void submit(DetectionRequest request);
  /// Cancels the run in flight and drops a pending request.
  void cancel();
  /// Waits at most `timeoutMs` for the partial result of request `serial` to be emitted (it is then queued for
  /// the GUI thread); true if it was. See Document::run.
  bool waitForPartial(int serial, int timeoutMs);
  /// The oldest result not yet taken: one per resultReady, in the order of the signals (GUI thread).
  [[nodiscard]] core::DetectionResult takeResult();

 signals:
  void resultReady(int serial);
  void failed(const QString& message, int serial);
  void cancelled(int serial);
  void progress(double fraction, const QString& stage, int serial);

 private:
  class Sink;
  void loop();
  void runOne(const DetectionRequest& request);
  void partialDone(int serial);
  void deliver(core::DetectionResult result, int serial);

  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::optional<DetectionRequest> m_pending;
  std::deque<core::DetectionResult> m_results;  ///< delivered, not yet taken
  bool m_stop = false;
  std::atomic<bool> m_cancel{false};
  int m_partialSerial = 0;  ///< serial of the latest request whose partial result (or failure) was emitted
  std::condition_variable m_partialDone;
  core::Pipeline m_pipeline;  ///< used by the worker thread only
  int m_cloudVersion = -1;
  int m_skeletonVersion = -1;
  int m_mapVersion = -1;
  std::thread m_thread;  ///< last: started after every other member exists
};

}  // namespace symskel::gui
