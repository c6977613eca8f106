#include "gui/SolveJob.h"

#include <QPromise>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace hew::gui {

SolveOutcome solveMethods(const std::vector<handeye::PoseSample>& samples, const handeye::HandEyeOptions& options,
                          const std::function<void(double, const std::string&)>& onProgress,
                          const std::function<bool()>& stop) {
  SolveOutcome out;
  std::string why;
  if (!options.check(&why)) {
    out.error = QString::fromStdString("invalid solver settings: " + why);
    return out;
  }
  if (options.methods.empty()) {
    out.error = QObject::tr("choose at least one method in the solver panel");
    return out;
  }
  const size_t n = options.methods.size();
  for (size_t k = 0; k < n; ++k) {
    if (stop && stop()) {
      out.cancelled = true;
      return out;
    }
    if (onProgress)
      onProgress(static_cast<double>(k) / n, std::string("solving with ") + handeye::methodName(options.methods[k]));
    handeye::HandEyeOptions one = options;
    one.methods = {options.methods[k]};
    auto r = handeye::solveHandEye(samples, one);
    if (!r) {
      out.error = QString::fromStdString(r.status().message());
      out.degenerate = r.status().code() == StatusCode::Degenerate;
      return out;
    }
    if (k == 0) {
      out.report = *r;
    } else {
      for (auto& res : r->results) out.report.results.push_back(std::move(res));
    }
  }
  // Same recommendation rule as solveHandEye.
  double bestR = 1e300, bestT = 1e300;
  for (const auto& r : out.report.results)
    if (r.ok) {
      bestR = std::min(bestR, r.spread.rotationDegMean);
      bestT = std::min(bestT, r.spread.translationMMean);
    }
  out.report.selected = -1;
  double bestScore = 1e300;
  for (size_t i = 0; i < out.report.results.size(); ++i) {
    const auto& r = out.report.results[i];
    if (!r.ok) continue;
    const double score =
        r.spread.rotationDegMean / std::max(bestR, 1e-12) + r.spread.translationMMean / std::max(bestT, 1e-15);
    if (score < bestScore - 1e-9) {
      bestScore = score;
      out.report.selected = static_cast<int>(i);
    }
  }
  if (onProgress) onProgress(1.0, "done");
  out.ok = true;
  return out;
}

SolveJob::SolveJob(QObject* parent) : QObject(parent) {
  qRegisterMetaType<SolveOutcome>("hew::gui::SolveOutcome");
  connect(&watcher_, &QFutureWatcher<SolveOutcome>::progressValueChanged, this,
          [this](int v) { emit progress(v, watcher_.progressText()); });
  connect(&watcher_, &QFutureWatcher<SolveOutcome>::finished, this, [this] {
    SolveOutcome o;
    if (watcher_.future().isCanceled() || watcher_.future().resultCount() == 0) {
      o.cancelled = true;
    } else {
      o = watcher_.future().result();
    }
    emit finished(o);
  });
}

SolveJob::~SolveJob() {
  if (isRunning()) {
    cancel();
    watcher_.waitForFinished();
  }
}

bool SolveJob::isRunning() const { return watcher_.isRunning(); }

bool SolveJob::start(std::vector<handeye::PoseSample> samples, handeye::HandEyeOptions options,
                     std::optional<widgets::SnapshotInput> view) {
  if (isRunning()) return false;
  auto future = QtConcurrent::run([samples = std::move(samples), options = std::move(options),
                                   view = std::move(view)](QPromise<SolveOutcome>& promise) mutable {
    promise.setProgressRange(0, 100);
    SolveOutcome o = solveMethods(
        samples, options,
        [&](double f, const std::string& m) {
          promise.setProgressValueAndText(static_cast<int>(f * 100), QString::fromStdString(m));
        },
        [&] { return promise.isCanceled(); });
    if (o.cancelled || promise.isCanceled()) return;  // no result: the watcher reports cancelled
    if (view && o.ok) {
      view->report = &o.report;
      o.snapshot = std::make_shared<widgets::SceneSnapshot>(widgets::makeSnapshot(*view));
    }
    promise.addResult(std::move(o));
  });
  watcher_.setFuture(future);
  emit started();
  return true;
}

void SolveJob::cancel() {
  if (isRunning()) watcher_.cancel();
}

void SolveJob::waitForFinished() { watcher_.waitForFinished(); }

}  // namespace hew::gui
