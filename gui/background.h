// Work off the GUI thread whose hand-offs ThreadSanitizer can see (CONTRIBUTING.md: Sanitizers).
//
// Debian's Qt is not built with TSan, so the mutexes of its thread pool, futures and event queue are invisible to
// it: a task's captures written by the GUI thread and read on the pool, or a result written on the pool and read
// after QFutureWatcher::finished, look like races although Qt orders them. BackgroundJob marks both hand-offs
// explicitly (an acquire/release pair on the job's state) and keeps Qt's own copies of anything instrumented out of
// the way: the pool only ever sees a function pointer and a pointer (background.cpp is compiled without TSan).
// In every other build the marks are empty functions and BackgroundJob is QtConcurrent::run with a QFuture<void>.
#pragma once

#include <QFuture>
#include <QFutureWatcher>
#include <QObject>

#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

namespace symskel::gui {

namespace detail {
/// Runs run(state) on Qt's global thread pool.
QFuture<void> startInPool(void (*run)(void*), void* state);
/// ThreadSanitizer's release / acquire on `key` (a happens-before edge from the one to the other); nothing in
/// builds without TSan.
void handOff(const void* key);
void takeOver(const void* key);
}  // namespace detail

/// A task run once on Qt's global thread pool. Start it, watch future() (QFutureWatcher<void>), and once that has
/// finished take() the result on the thread that started it. The task must not throw.
template <class Result>
class BackgroundJob {
 public:
  BackgroundJob() = default;
  template <class Task>
  explicit BackgroundJob(Task task) : m_state(std::make_shared<State>()) {
    m_state->task = std::move(task);
    m_state->self = m_state;  // the pool's reference: kept until the task has run, even if this job is dropped
    detail::handOff(m_state.get());
    m_future = detail::startInPool(&run, m_state.get());
  }

  [[nodiscard]] const QFuture<void>& future() const { return m_future; }
  [[nodiscard]] bool valid() const { return m_state != nullptr; }
  /// The result; only after future() has finished. Leaves the job without a result.
  [[nodiscard]] Result take() {
    detail::takeOver(m_state.get());
    Result result = std::move(*m_state->result);
    m_state.reset();
    return result;
  }

 private:
  struct State {
    std::function<Result()> task;
    std::optional<Result> result;
    std::shared_ptr<State> self;
  };
  static void run(void* pointer) {
    auto* state = static_cast<State*>(pointer);
    detail::takeOver(state);
    const std::shared_ptr<State> keep = std::move(state->self);
    state->result = state->task();
    state->task = nullptr;  // the captures go on this thread, as they would with QtConcurrent
    detail::handOff(state);
  }

  std::shared_ptr<State> m_state;
  QFuture<void> m_future;
};

/// Runs `task` on the thread pool and then `done(result)` on `context`'s thread (not at all if `context` was
/// destroyed meanwhile).
template <class Task, class Done>
void runInBackground(QObject* context, Task task, Done done) {
  using Result = std::invoke_result_t<Task&>;
  auto job = std::make_shared<BackgroundJob<Result>>(std::move(task));
  auto* watcher = new QFutureWatcher<void>(context);
  QObject::connect(watcher, &QFutureWatcher<void>::finished, context, [watcher, job, done = std::move(done)]() mutable {
    watcher->deleteLater();
    done(job->take());
  });
  watcher->setFuture(job->future());
}

}  // namespace symskel::gui
