#pragma once
// The GUI's one adapter for long computations (COLMAP's controllers behind Slicer's job
// state): a core job runs on the QtConcurrent pool with a ProgressSink and a StopToken; the
// GUI thread only receives progress and the finished output (queued, through the watcher).
// Used for opening (prepare), solving, the report and the advisor. Never blocks: cancel
// requests a stop and returns; the job ends at its next check and delivers a Cancelled
// status, and the runner goes back to Idle (Done and Failed are for jobs that ran to an end).

#include "base/Progress.h"
#include "base/Status.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <any>
#include <functional>
#include <memory>

namespace hew::gui {

enum class JobState { Idle, Running, Cancelling, Done, Failed };
const char* jobStateName(JobState s);

struct JobOutput {
  Status status;   // ok, Cancelled, or the job's error
  std::any value;  // what the job made (its type is the caller's)
};

class JobRunner : public QObject {
  Q_OBJECT
 public:
  using Work = std::function<JobOutput(ProgressSink& progress, const StopToken& stop)>;

  explicit JobRunner(QObject* parent = nullptr);
  ~JobRunner() override;  // requests a stop; the worker finishes on its own (it owns its data)

  JobState state() const { return state_; }
  bool isBusy() const { return state_ == JobState::Running || state_ == JobState::Cancelling; }
  QString name() const { return name_; }
  // Starts `work` unless a job is running (then returns false).
  bool start(const QString& name, Work work);
  void cancel();
  // Tests and shutdown only: waits for the worker (never called from a view).
  void waitForFinished();

 signals:
  void stateChanged(hew::gui::JobState state);
  void progress(int percent, const QString& message);
  void finished(const hew::gui::JobOutput& output);

 private:
  void setState(JobState s);
  QFutureWatcher<std::shared_ptr<JobOutput>> watcher_;
  std::shared_ptr<StopSource> stop_;
  JobState state_ = JobState::Idle;
  QString name_;
};

}  // namespace hew::gui
