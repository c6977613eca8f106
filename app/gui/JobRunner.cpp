#include "gui/JobRunner.h"

#include <QPromise>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <chrono>

namespace hew::gui {

const char* jobStateName(JobState s) {
  switch (s) {
    case JobState::Idle:
      return "idle";
    case JobState::Running:
      return "running";
    case JobState::Cancelling:
      return "cancelling";
    case JobState::Done:
      return "done";
    case JobState::Failed:
      return "failed";
  }
  return "idle";
}

namespace {
// Progress from the worker to the promise (the watcher forwards it to the GUI thread), at most
// every 40 ms: a solve reports thousands of steps (motion batches, samples screened, Ceres
// iterations), and each one forwarded is an event the GUI thread paints before it can deliver
// the end of a cancelled job (GuiBench measured cancels of 260–540 ms before this throttle).
class PromiseProgress final : public ProgressSink {
 public:
  explicit PromiseProgress(QPromise<std::shared_ptr<JobOutput>>& p) : promise_(p) {}
  void report(double fraction, const std::string& message) override {
    const int value = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100);
    const auto now = std::chrono::steady_clock::now();
    if (sent_ && value < 100 && now - last_ < std::chrono::milliseconds(40)) return;
    sent_ = true;
    last_ = now;
    promise_.setProgressValueAndText(value, QString::fromStdString(message));
  }

 private:
  QPromise<std::shared_ptr<JobOutput>>& promise_;
  bool sent_ = false;
  std::chrono::steady_clock::time_point last_;
};
}  // namespace

JobRunner::JobRunner(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcherBase::progressValueChanged, this,
          [this](int v) { emit progress(v, watcher_.progressText()); });
  connect(&watcher_, &QFutureWatcherBase::finished, this, [this] {
    JobOutput out;
    if (watcher_.future().resultCount() > 0 && watcher_.future().result())
      out = std::move(*watcher_.future().result());
    else
      out.status = Status::cancelled("cancelled");
    stop_.reset();
    // A cancelled job made nothing and failed at nothing: the runner is idle again.
    const bool cancelled = out.status.code() == StatusCode::Cancelled;
    setState(out.status ? JobState::Done : cancelled ? JobState::Idle : JobState::Failed);
    emit finished(out);
  });
}

JobRunner::~JobRunner() {
  if (stop_) stop_->requestStop();
}

bool JobRunner::start(const QString& name, Work work) {
  if (isBusy()) return false;
  name_ = name;
  stop_ = std::make_shared<StopSource>();
  auto future = QtConcurrent::run(
      [work = std::move(work), stop = stop_](QPromise<std::shared_ptr<JobOutput>>& promise) {
        promise.setProgressRange(0, 100);
        PromiseProgress sink(promise);
        auto out = std::make_shared<JobOutput>();
        try {
          *out = work(sink, stop->token());
        } catch (const std::exception& e) {
          // Library exceptions (OpenCV, json) must not cross the thread boundary.
          out->status = Status::internal(std::string("unexpected error: ") + e.what());
        }
        promise.addResult(out);
      });
  watcher_.setFuture(future);
  setState(JobState::Running);
  return true;
}

void JobRunner::cancel() {
  if (state_ != JobState::Running || !stop_) return;
  stop_->requestStop();
  setState(JobState::Cancelling);
}

void JobRunner::waitForFinished() { watcher_.waitForFinished(); }

void JobRunner::setState(JobState s) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged(s);
}

}  // namespace hew::gui
