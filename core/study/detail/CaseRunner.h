#pragma once
// Runs the independent cases of a study on a few threads. Each case owns its slot of the
// output and its own random stream (caseGenerator), so the result does not depend on the
// number of threads or on the order the cases finish in.

#include "base/Progress.h"
#include "base/Status.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace hew::study::detail {

// Whether `figure` names a case of `cases` (each with a `figure` member), and the names of
// them all ("2.16, 2.17, …"), for the message that refuses an unknown one.
template <typename Case>
bool hasFigure(const std::vector<Case>& cases, const std::string& figure) {
  return std::any_of(cases.begin(), cases.end(), [&](const Case& c) { return c.figure == figure; });
}
template <typename Case>
std::string figureNames(const std::vector<Case>& cases) {
  std::vector<std::string> names;
  for (const auto& c : cases)
    if (std::find(names.begin(), names.end(), c.figure) == names.end()) names.push_back(c.figure);
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// runCase(k) computes case k (k < count) and returns false when it stopped on `stop`.
template <typename RunCase>
Status runCases(size_t count, int threads, const std::string& label, ProgressSink& progress,
                const StopToken& stop, RunCase runCase) {
  const size_t workers = std::max<size_t>(
      1, std::min<size_t>(count, threads > 0 ? static_cast<size_t>(threads)
                                             : std::max(1u, std::thread::hardware_concurrency())));
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stopped{false};
  std::mutex mutex;  // guards `failure` and serialises progress reports
  std::string failure;
  auto work = [&] {
    for (size_t k = next++; k < count && !stopped; k = next++) {
      try {
        if (!runCase(k)) {
          stopped = true;
          return;
        }
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(mutex);
        failure = e.what();
        stopped = true;
        return;
      }
      const size_t finished = ++done;
      const std::lock_guard<std::mutex> lock(mutex);
      progress.report(static_cast<double>(finished) / static_cast<double>(count),
                      label + " " + std::to_string(finished) + "/" + std::to_string(count));
    }
  };
  std::vector<std::thread> pool;
  for (size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (!failure.empty()) return Status::internal(label + ": " + failure);
  if (stop.stopRequested()) return Status::cancelled(label + " was cancelled");
  return Status::ok();
}

}  // namespace hew::study::detail
