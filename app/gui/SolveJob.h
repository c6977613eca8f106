#pragma once
// Runs a hand-eye solve in a worker thread (QtConcurrent + QPromise + QFutureWatcher). The
// methods are solved one after the other so that progress is reported and cancel takes
// effect between methods; the GUI thread never waits: it receives the merged report (and
// the snapshot the views draw, built in the worker too) through finished().
// A cancelled solve delivers nothing and leaves the document as it was.

#include "gui/WorkbenchDocument.h"

#include <QFutureWatcher>
#include <QObject>

#include <memory>
#include <optional>

namespace hew::gui {

struct SolveOutcome {
  bool ok = false;
  bool cancelled = false;
  bool degenerate = false;
  QString error;
  handeye::HandEyeReport report;
  // What the views draw for this result, built in the worker (start() with a snapshot input).
  // Shared, not copied, on its way to the GUI thread (which alone touches it from then on).
  std::shared_ptr<widgets::SceneSnapshot> snapshot;
};

class SolveJob : public QObject {
  Q_OBJECT
 public:
  explicit SolveJob(QObject* parent = nullptr);
  ~SolveJob() override;
  bool isRunning() const;
  // Starts a solve of `samples` (those used) with `options`; ignored if one is running.
  // With `view`, the worker also builds the snapshot of the document with this result
  // (view.report is replaced by the new report), so the GUI thread only hands it on.
  bool start(std::vector<handeye::PoseSample> samples, handeye::HandEyeOptions options,
             std::optional<widgets::SnapshotInput> view = std::nullopt);
  void cancel();
  // Blocks until the worker is done (shutdown and tests only, never from a view).
  void waitForFinished();

 signals:
  void started();
  void progress(int percent, const QString& message);
  void finished(const hew::gui::SolveOutcome& outcome);

 private:
  QFutureWatcher<SolveOutcome> watcher_;
};

// The solve itself, reusable by the headless report: every method in turn, merged, the
// recommended result chosen like solveHandEye does (lowest rotation + translation spread,
// each relative to the best). `onProgress(fraction, message)`; `stop()` ends between methods.
SolveOutcome solveMethods(const std::vector<handeye::PoseSample>& samples, const handeye::HandEyeOptions& options,
                          const std::function<void(double, const std::string&)>& onProgress,
                          const std::function<bool()>& stop);

}  // namespace hew::gui

Q_DECLARE_METATYPE(hew::gui::SolveOutcome)
