// Cancel latency of a long solve: 632 samples, every pair (199 396 motions: the largest
// all-pairs set under the solver's motion limit of 200 000; 1000 samples all-pairs, 499 500
// motions, is refused up front since review D11), all four methods, through the calibration
// job of core/jobs (what the GUI's Cancel stops). The stop
// is requested after `delay` ms of work (in the motion build, the closed forms, or the
// nonlinear iterations, depending on the delay); the time from the request to the job's
// return is the latency the issue bounds at 200 ms. Reported: latency_ms per delay, and
// how far the solve had come (its last progress message).
//   ./build/default/tests/bench/CancelBench --benchmark_counters_tabular=true
#include "../widgets/SyntheticSamples.h"
#include "geometry/Rotation.h"
#include "jobs/Calibration.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <iostream>
#include <mutex>
#include <random>
#include <thread>

using namespace hew;
using Clock = std::chrono::steady_clock;

namespace {

session::Session makeSession(int n) {
  std::mt19937 rng(static_cast<unsigned>(n));
  std::normal_distribution<double> g;
  auto rot = [&](double sigma) {
    return geometry::rotationFromRotationVector(sigma * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  };
  const geometry::Rigid3 gripperFromCamera(rot(1.0), Eigen::Vector3d(0.05, -0.03, 0.1));
  const geometry::Rigid3 baseFromTarget(rot(1.0), Eigen::Vector3d(0.6, 0.1, 0.0));
  session::Session s;
  s.settings.motions = handeye::MotionSet::AllPairs;
  for (int i = 0; i < n; ++i) {
    geometry::Rigid3 cameraFromTarget(
        rot(0.6), Eigen::Vector3d(0.05 * g(rng), 0.05 * g(rng), 0.5 + 0.05 * g(rng)));
    session::Sample x;
    x.id = std::to_string(i);
    x.baseFromGripper = baseFromTarget * cameraFromTarget.inverse() * gripperFromCamera.inverse();
    x.state = session::SampleState::Detected;
    x.pose =
        session::SamplePose{geometry::Rigid3(rot(0.001) * cameraFromTarget.rotation(),
                                             cameraFromTarget.translation() +
                                                 0.0005 * Eigen::Vector3d(g(rng), g(rng), g(rng))),
                            "given"};
    s.samples.push_back(x);
  }
  return s;
}

class LastMessage final : public ProgressSink {
 public:
  void report(double, const std::string& m) override {
    std::lock_guard lock(mutex_);
    last_ = m;
  }
  std::string last() {
    std::lock_guard lock(mutex_);
    return last_;
  }

 private:
  std::mutex mutex_;
  std::string last_;
};

void BM_CancelLatency(benchmark::State& state) {
  // Arg 1 chooses the data: 0 this file's poses, 1 the widget tests' synthetic samples (the
  // GUI's GuiBench session: noise on both poses, the same 632 samples all pairs).
  static const session::Session own = makeSession(632);
  static const session::Session gui = [] {
    testdata::SyntheticOptions o;
    o.count = 632;
    o.corrupted = {};
    session::Session x = testdata::syntheticSession(o);
    x.settings.motions = handeye::MotionSet::AllPairs;
    return x;
  }();
  const session::Session& s = state.range(1) == 0 ? own : gui;
  const auto delay = std::chrono::milliseconds(state.range(0));
  double worstMs = 0.0, sumMs = 0.0;
  int runs = 0;
  std::string where;
  for (auto _ : state) {
    StopSource stop;
    LastMessage progress;
    Clock::time_point requested;
    std::thread stopper([&] {
      std::this_thread::sleep_for(delay);
      requested = Clock::now();
      stop.requestStop();
    });
    auto r = jobs::solveSession(s, s.settings, progress, stop.token());
    const auto returned = Clock::now();
    stopper.join();
    if (r.hasValue()) {
      state.SkipWithError("the solve finished before the stop: raise the sample count");
      break;
    }
    if (r.status().code() != StatusCode::Cancelled) {  // refused, not stopped: no latency
      state.SkipWithError(("the solve failed: " + r.status().message()).c_str());
      break;
    }
    const double ms = std::chrono::duration<double, std::milli>(returned - requested).count();
    worstMs = std::max(worstMs, ms);
    sumMs += ms;
    ++runs;
    where = progress.last();
  }
  state.counters["latency_ms_mean"] = runs > 0 ? sumMs / runs : 0.0;
  state.counters["latency_ms_worst"] = worstMs;
  state.SetLabel("stopped during: " + where);
}

}  // namespace

BENCHMARK(BM_CancelLatency)
    ->ArgsProduct({{50, 200, 400, 800, 1000, 1200}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

BENCHMARK_MAIN();
