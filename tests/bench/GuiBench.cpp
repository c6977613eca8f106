// GUI benchmarks (run under Xvfb with llvmpipe: xvfb-run -a -s "-screen 0 1920x1080x24"
// ./GuiBench). Not tests: timings are reported, never asserted.
//   BM_SceneView200Samples     frames per second of the 3D view, 200 solved samples,
//                              1280×800, camera orbiting (counter fps; goal ≥ 30)
//   BM_StartupToFirstPaint     handeye-workbench process start → first frame of the 3D
//                              view on the sample session (counter ms; goal < 2000)
//   BM_GuiStallDuring1000SampleSolve
//                              longest gap between 2 ms GUI-thread timer ticks while a
//                              1000-sample solve runs and its result is shown (counter
//                              max_stall_ms; goal < 50); peer: OpenCV calibrateHandEye
//                              (Tsai) on the same 1000 samples, timed in the same run,
//                              ratio = our full 4-method solve / OpenCV's Tsai.
//   BM_GuiMemoryOfALargeSolve  the process's resident memory before, at its peak during, and
//                              after a solve and its display (1000 samples auto; 632 all pairs)
//   BM_GuiCancelLatency        Cancel pressed 100–1200 ms into a 632-sample all-pairs solve →
//                              the window's solveFinished (goal ≤ 200 ms)
#include "../widgets/SyntheticSamples.h"
#include "gui/DocumentCommands.h"
#include "gui/MainWindow.h"
#include "jobs/Calibration.h"
#include "study/OpenCvPeer.h"
#include "widgets/SceneView.h"
#include "widgets/SnapshotFactory.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>

#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>

using namespace hew;

namespace {

QApplication* app = nullptr;

widgets::SceneSnapshot solvedSnapshot(int count) {
  testdata::SyntheticOptions o;
  o.count = count;
  static session::Session s;
  static session::CalibrationResult result;
  s = testdata::syntheticSession(o);
  s.settings.motions = handeye::MotionSet::Consecutive;
  NullProgress progress;
  auto r = jobs::solveSession(s, s.settings, progress, StopToken());
  widgets::SnapshotInput in;
  in.session = &s;
  if (r) {
    result = *r;
    in.result = &result;
  }
  in.selectedSample = 3;
  return widgets::makeSnapshot(in);
}

// Frames per second of a shown 3D view with 200 solved samples at 1280×800: each iteration
// makes one change, waits for the render thread's frame and paints it (change → frame on
// screen).
template <class Change>
void sceneViewFps(benchmark::State& state, Change change) {
  widgets::SceneView view;
  view.resize(1280, 800);
  view.setSnapshot(solvedSnapshot(200));
  view.show();
  QElapsedTimer wait;
  wait.start();
  while (view.frameCount() == 0 && wait.elapsed() < 10000)
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  long long frames = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const long long before = view.frameCount();
    change(view, frames);
    while (view.frameCount() == before) QApplication::processEvents(QEventLoop::WaitForMoreEvents);
    view.repaint();
    ++frames;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["fps"] = frames / s;
  state.counters["samples"] = 200;
}

void BM_SceneView200Samples(benchmark::State& state) {
  // A selection change every frame (the highlight is rebuilt).
  sceneViewFps(state, [](widgets::SceneView& v, long long frame) {
    v.setSelectedSample(static_cast<int>(frame % 200));
  });
}
BENCHMARK(BM_SceneView200Samples)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_SceneView200SamplesCameraOnly(benchmark::State& state) {
  // Camera motion without a scene rebuild (what dragging in the view costs).
  sceneViewFps(state, [](widgets::SceneView& v, long long) { v.orbitCamera(2.0); });
}
BENCHMARK(BM_SceneView200SamplesCameraOnly)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_StartupToFirstPaint(benchmark::State& state) {
  double worst = 0, total = 0;
  int runs = 0;
  for (auto _ : state) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("HEW_EXIT_ON_FIRST_PAINT", "1");
    env.insert("HEW_NO_DIALOGS", "1");
    p.setProcessEnvironment(env);
    QElapsedTimer t;
    t.start();
    p.start(QString(HEW_WORKBENCH_EXE), {"--gui"});
    p.waitForFinished(30000);
    const double ms = t.nsecsElapsed() / 1e6;
    worst = std::max(worst, ms);
    total += ms;
    ++runs;
    if (p.exitCode() != 0) state.SkipWithError("the workbench did not paint");
  }
  state.counters["ms"] = total / std::max(runs, 1);
  state.counters["worst_ms"] = worst;
}
BENCHMARK(BM_StartupToFirstPaint)->Unit(benchmark::kMillisecond)->Iterations(5);

double opencvTsaiMs(const std::vector<handeye::PoseSample>& samples) {
  const auto d = peer::handEyeInput(samples);
  cv::Mat r, t;
  const auto t0 = std::chrono::steady_clock::now();
  cv::calibrateHandEye(d.rotationGripperToBase, d.translationGripperToBase,
                       d.rotationTargetToCamera, d.translationTargetToCamera, r, t,
                       cv::CALIB_HAND_EYE_TSAI);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void BM_GuiStallDuring1000SampleSolve(benchmark::State& state) {
  QTemporaryDir dir;
  testdata::SyntheticOptions o;
  o.count = 1000;
  const auto samples = testdata::syntheticSamples(o);
  testdata::writePoseCsv(samples, dir.filePath("robot_poses.csv").toStdString(),
                         dir.filePath("camera_poses.csv").toStdString());
  gui::MainWindow w;
  w.resize(1600, 1000);
  w.show();
  w.openPath(dir.path());
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 1500) QApplication::processEvents(QEventLoop::AllEvents, 20);
  double worstStall = 0, solveMs = 0;
  for (auto _ : state) {
    double maxGap = 0;
    QElapsedTimer clock;
    clock.start();
    qint64 last = clock.nsecsElapsed();
    QTimer tick;
    tick.setInterval(2);
    QObject::connect(&tick, &QTimer::timeout, [&] {
      const qint64 now = clock.nsecsElapsed();
      maxGap = std::max(maxGap, (now - last) / 1e6);
      last = now;
    });
    bool done = false;
    auto conn = QObject::connect(&w, &gui::MainWindow::solveFinished, [&](bool) { done = true; });
    tick.start();
    QElapsedTimer solveClock;
    solveClock.start();
    w.solve();
    while (!done) QApplication::processEvents(QEventLoop::AllEvents, 5);
    solveMs = solveClock.nsecsElapsed() / 1e6;
    // Include the repaint of the views that follows the result.
    QElapsedTimer after;
    after.start();
    while (after.elapsed() < 500) QApplication::processEvents(QEventLoop::AllEvents, 5);
    tick.stop();
    QObject::disconnect(conn);
    worstStall = std::max(worstStall, maxGap - 2.0);
  }
  const double cvMs = opencvTsaiMs(samples);
  state.counters["max_stall_ms"] = worstStall;
  state.counters["solve_ms"] = solveMs;
  state.counters["opencv_tsai_ms"] = cvMs;
  state.counters["ratio_vs_opencv"] = solveMs / std::max(cvMs, 1e-6);
}
BENCHMARK(BM_GuiStallDuring1000SampleSolve)->Unit(benchmark::kMillisecond)->Iterations(3);

// Resident memory of this process from /proc/self/status (kB): VmRSS now, VmHWM the peak since
// the last resetPeakRss().
long statusKb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::strlen(key));
  return -1;
}
bool resetPeakRss() { return static_cast<bool>(std::ofstream("/proc/self/clear_refs") << "5"); }

// A window with `count` synthetic samples open and its motion set chosen, settled.
std::unique_ptr<gui::MainWindow> windowWith(const QTemporaryDir& dir, int count,
                                            handeye::MotionSet motions) {
  testdata::SyntheticOptions o;
  o.count = count;
  o.corrupted = {};
  const auto samples = testdata::syntheticSamples(o);
  testdata::writePoseCsv(samples, dir.filePath("robot_poses.csv").toStdString(),
                         dir.filePath("camera_poses.csv").toStdString());
  auto w = std::make_unique<gui::MainWindow>();
  w->resize(1600, 1000);
  w->show();
  w->openPath(dir.path());
  auto settings = w->document()->settings();
  settings.calibration.motions = motions;
  w->document()->undoStack()->push(
      new gui::SetSettingsCommand(w->document(), settings, "Change motion set"));
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 1500) QApplication::processEvents(QEventLoop::AllEvents, 20);
  return w;
}

bool waitForSolve(gui::MainWindow& w, bool* ok) {
  bool done = false;
  auto conn = QObject::connect(&w, &gui::MainWindow::solveFinished, [&](bool r) {
    done = true;
    *ok = r;
  });
  QElapsedTimer clock;
  clock.start();
  while (!done && clock.elapsed() < 300000) QApplication::processEvents(QEventLoop::AllEvents, 5);
  QObject::disconnect(conn);
  return done;
}

// Peak memory of the GUI process during a solve and its display: arg 0 the samples, arg 1 all
// pairs (1) or auto (0). 1000 samples all pairs (499 500 motions) is refused by the solver's
// 200 000-motion limit, so the largest all-pairs solve is 632 samples (199 396 motions).
void BM_GuiMemoryOfALargeSolve(benchmark::State& state) {
  QTemporaryDir dir;
  auto w = windowWith(dir, static_cast<int>(state.range(0)),
                      state.range(1) ? handeye::MotionSet::AllPairs : handeye::MotionSet::Auto);
  const long before = statusKb("VmRSS:");
  long peak = 0, after = 0;
  bool ok = false;
  for (auto _ : state) {
    if (!resetPeakRss()) state.SkipWithError("cannot reset the peak RSS (/proc/self/clear_refs)");
    w->solve();
    if (!waitForSolve(*w, &ok) || !ok) state.SkipWithError("the solve did not finish");
    QElapsedTimer shown;
    shown.start();
    while (shown.elapsed() < 800) QApplication::processEvents(QEventLoop::AllEvents, 10);
    peak = std::max(peak, statusKb("VmHWM:"));
    after = statusKb("VmRSS:");
  }
  state.counters["rss_before_mb"] = before / 1024.0;
  state.counters["peak_mb"] = peak / 1024.0;
  state.counters["rss_after_mb"] = after / 1024.0;
}
BENCHMARK(BM_GuiMemoryOfALargeSolve)
    ->Args({1000, 0})
    ->Args({632, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// Cancel latency in the GUI: Cancel pressed `arg` ms into a 632-sample all-pairs solve, until
// the window says the solve ended (the event delivery included).
void BM_GuiCancelLatency(benchmark::State& state) {
  QTemporaryDir dir;
  auto w = windowWith(dir, 632, handeye::MotionSet::AllPairs);
  double worst = 0, sum = 0;
  int runs = 0;
  int finishedFirst = 0;
  for (auto _ : state) {
    bool done = false, ok = true;
    auto conn = QObject::connect(w.get(), &gui::MainWindow::solveFinished, [&](bool r) {
      done = true;
      ok = r;
    });
    w->solve();
    QElapsedTimer into;
    into.start();
    while (!done && into.elapsed() < state.range(0))
      QApplication::processEvents(QEventLoop::AllEvents, 2);
    QElapsedTimer clock;
    clock.start();
    w->cancelSolve();
    while (!done && clock.elapsed() < 300000) QApplication::processEvents(QEventLoop::AllEvents, 1);
    QObject::disconnect(conn);
    const double ms = clock.nsecsElapsed() / 1e6;
    if (ok) {  // it finished before the cancel: no latency
      ++finishedFirst;
      continue;
    }
    worst = std::max(worst, ms);
    sum += ms;
    ++runs;
  }
  state.counters["latency_ms_mean"] = runs > 0 ? sum / runs : 0.0;
  state.counters["latency_ms_worst"] = worst;
  state.counters["cancelled_runs"] = runs;
  state.counters["finished_first"] = finishedFirst;
}
BENCHMARK(BM_GuiCancelLatency)
    ->Arg(100)
    ->Arg(600)
    ->Arg(900)
    ->Arg(1200)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  qputenv("HEW_NO_DIALOGS", "1");
  QStandardPaths::setTestModeEnabled(true);
  QApplication a(argc, argv);
  app = &a;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
