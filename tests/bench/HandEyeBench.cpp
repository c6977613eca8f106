// Time per hand-eye solve for n = 10, 100, 1000 poses: our methods and OpenCV's
// calibrateHandEye on the same samples, in the same process. After the runs a table prints
// each of ours against OpenCV's fastest method at the same n (the ratio, not absolutes:
// the machines are shared and noisy).
//   ./build/tests/bench/HandEyeBench
#include "geometry/Rotation.h"
#include "handeye/HandEye.h"
#include "handeye/RobotWorld.h"
#include "study/OpenCvPeer.h"

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>

#include <iomanip>
#include <iostream>
#include <map>
#include <random>

using namespace hew;
using hew::geometry::Rigid3;

namespace {

std::vector<handeye::PoseSample> makeSamples(int n) {
  std::mt19937 rng(static_cast<unsigned>(n));
  std::normal_distribution<double> g;
  auto rot = [&](double sigma) {
    return geometry::rotationFromRotationVector(sigma * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  };
  const Rigid3 gripperFromCamera(rot(1.0), Eigen::Vector3d(0.05, -0.03, 0.1));
  const Rigid3 baseFromTarget(rot(1.0), Eigen::Vector3d(0.6, 0.1, 0.0));
  std::vector<handeye::PoseSample> s;
  for (int i = 0; i < n; ++i) {
    Rigid3 cameraFromTarget(rot(0.6),
                            Eigen::Vector3d(0.05 * g(rng), 0.05 * g(rng), 0.5 + 0.05 * g(rng)));
    Rigid3 baseFromGripper =
        baseFromTarget * cameraFromTarget.inverse() * gripperFromCamera.inverse();
    cameraFromTarget =
        Rigid3(rot(0.001) * cameraFromTarget.rotation(),
               cameraFromTarget.translation() + 0.0005 * Eigen::Vector3d(g(rng), g(rng), g(rng)));
    s.push_back({std::to_string(i), baseFromGripper, cameraFromTarget});
  }
  return s;
}

void BM_Ours(benchmark::State& state, handeye::Method method, handeye::MotionSet set) {
  const auto samples = makeSamples(static_cast<int>(state.range(0)));
  handeye::HandEyeOptions o;
  o.methods = {method};
  o.motions = set;
  o.computeUncertainty = false;
  o.validate = false;  // the solve alone (validation re-solves per sample or fold)
  for (auto _ : state) {
    auto r = handeye::solveHandEye(samples, o);
    benchmark::DoNotOptimize(r);
  }
}

// The nonlinear method with its uncertainty (the jackknife re-solves once per sample).
void BM_OursWithUncertainty(benchmark::State& state, handeye::Method method) {
  const auto samples = makeSamples(static_cast<int>(state.range(0)));
  handeye::HandEyeOptions o;
  o.methods = {method};
  for (auto _ : state) {
    auto r = handeye::solveHandEye(samples, o);
    benchmark::DoNotOptimize(r);
  }
}

// The maximum-likelihood estimate as a user gets it (consecutive motions for its closed-form
// start, noise levels estimated, no validation); n up to 10 000 shows it linear in n.
void BM_MaximumLikelihood(benchmark::State& state) {
  const auto samples = makeSamples(static_cast<int>(state.range(0)));
  handeye::HandEyeOptions o;
  o.methods = {handeye::Method::MaximumLikelihood};
  o.motions = handeye::MotionSet::Consecutive;
  o.validate = false;
  for (auto _ : state) {
    auto r = handeye::solveHandEye(samples, o);
    benchmark::DoNotOptimize(r);
  }
  state.SetComplexityN(state.range(0));
}

void BM_OpenCV(benchmark::State& state, cv::HandEyeCalibrationMethod method) {
  const auto d = peer::handEyeInput(makeSamples(static_cast<int>(state.range(0))));
  cv::Mat r, t;
  for (auto _ : state) {
    cv::calibrateHandEye(d.rotationGripperToBase, d.translationGripperToBase,
                         d.rotationTargetToCamera, d.translationTargetToCamera, r, t, method);
    benchmark::DoNotOptimize(r.data);
  }
}

void BM_RW_Ours(benchmark::State& state, handeye::RobotWorldMethod method) {
  const auto samples = makeSamples(static_cast<int>(state.range(0)));
  handeye::RobotWorldOptions o;
  o.methods = {method};
  o.computeUncertainty = false;
  for (auto _ : state) {
    auto r = handeye::solveRobotWorld(samples, o);
    benchmark::DoNotOptimize(r);
  }
}

void BM_RW_OpenCV(benchmark::State& state, cv::RobotWorldHandEyeCalibrationMethod method) {
  const auto d = peer::robotWorldInput(makeSamples(static_cast<int>(state.range(0))));
  cv::Mat rz, tz, rx, tx;
  for (auto _ : state) {
    cv::calibrateRobotWorldHandEye(d.rotationWorldToCamera, d.translationWorldToCamera,
                                   d.rotationBaseToGripper, d.translationBaseToGripper, rz, tz, rx,
                                   tx, method);
    benchmark::DoNotOptimize(rz.data);
  }
}

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs)
      if (run.run_type == Run::RT_Iteration)
        times[run.benchmark_name()] = run.GetAdjustedCPUTime();  // µs (the unit set below)
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double>
      times;  // CPU µs: on a shared machine CPU time is steadier than wall time
};

}  // namespace

#define OURS(name, method, set, ...)                                                 \
  BENCHMARK_CAPTURE(BM_Ours, name, handeye::Method::method, handeye::MotionSet::set) \
      ->Unit(benchmark::kMicrosecond)                                                \
      ->Arg(10)                                                                      \
      ->Arg(100)                                                                     \
      ->Arg(1000)
OURS(tsai_default, TsaiLenz, Auto);
OURS(quaternion_default, Quaternion, Auto);
OURS(nonlinear_default, Nonlinear, Auto);
OURS(nonlinear_reduced_default, NonlinearReduced, Auto);
BENCHMARK(BM_MaximumLikelihood)
    ->Name("BM_Ours/maximum_likelihood")
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Complexity(benchmark::oN);
BENCHMARK_CAPTURE(BM_OursWithUncertainty, nonlinear_with_jackknife, handeye::Method::Nonlinear)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100);
BENCHMARK_CAPTURE(BM_Ours, tsai_allpairs, handeye::Method::TsaiLenz, handeye::MotionSet::AllPairs)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100);
BENCHMARK_CAPTURE(BM_Ours, quaternion_allpairs, handeye::Method::Quaternion,
                  handeye::MotionSet::AllPairs)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100);
BENCHMARK_CAPTURE(BM_Ours, nonlinear_allpairs, handeye::Method::Nonlinear,
                  handeye::MotionSet::AllPairs)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100);
BENCHMARK_CAPTURE(BM_Ours, nonlinear_reduced_allpairs, handeye::Method::NonlinearReduced,
                  handeye::MotionSet::AllPairs)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100);
BENCHMARK_CAPTURE(BM_OpenCV, opencv_tsai, cv::CALIB_HAND_EYE_TSAI)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_OpenCV, opencv_park, cv::CALIB_HAND_EYE_PARK)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100);
BENCHMARK_CAPTURE(BM_OpenCV, opencv_horaud, cv::CALIB_HAND_EYE_HORAUD)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100);
BENCHMARK_CAPTURE(BM_OpenCV, opencv_andreff, cv::CALIB_HAND_EYE_ANDREFF)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100);
BENCHMARK_CAPTURE(BM_OpenCV, opencv_daniilidis, cv::CALIB_HAND_EYE_DANIILIDIS)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100);

BENCHMARK_CAPTURE(BM_RW_Ours, zhuang_linear, handeye::RobotWorldMethod::Linear)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000);
BENCHMARK_CAPTURE(BM_RW_Ours, nonlinear, handeye::RobotWorldMethod::Nonlinear)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000);
BENCHMARK_CAPTURE(BM_RW_OpenCV, opencv_shah, cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000);
BENCHMARK_CAPTURE(BM_RW_OpenCV, opencv_li, cv::CALIB_ROBOT_WORLD_HAND_EYE_LI)
    ->Unit(benchmark::kMicrosecond)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000);

// Prints each of ours against the fastest peer of the same group at the same n.
void printRatios(const std::map<std::string, double>& times, const std::string& oursPrefix,
                 const std::string& peerPrefix) {
  for (int n : {10, 100, 1000}) {
    const std::string suffix = "/" + std::to_string(n);
    auto endsWithN = [&](const std::string& name) {
      return name.size() > suffix.size() &&
             name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    double fastest = 1e300;
    std::string fastestName;
    for (const auto& [name, t] : times)
      if (name.rfind(peerPrefix, 0) == 0 && endsWithN(name) && t < fastest) {
        fastest = t;
        fastestName = name;
      }
    if (fastestName.empty()) continue;
    std::cout << "n = " << n << ": fastest peer " << fastestName << " " << std::fixed
              << std::setprecision(1) << fastest << " us CPU\n";
    for (const auto& [name, t] : times)
      if (name.rfind(oursPrefix, 0) == 0 && endsWithN(name))
        std::cout << "  " << std::left << std::setw(44) << name << std::right << std::setw(12)
                  << std::setprecision(1) << t << " us   ratio " << std::setprecision(1)
                  << fastest / t << "x\n";
  }
}

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::cout << "\nAX = XB. Ratio = CPU time of OpenCV's fastest calibrateHandEye method at the "
               "same n / ours\n";
  printRatios(reporter.times, "BM_Ours/", "BM_OpenCV/");
  std::cout << "\nMaximum likelihood, CPU time per sample (linear in n when constant):\n";
  for (int n : {10, 100, 1000, 10000}) {
    const auto it = reporter.times.find("BM_Ours/maximum_likelihood/" + std::to_string(n));
    if (it != reporter.times.end())
      std::cout << "  n = " << std::setw(5) << n << ": " << std::setprecision(3) << it->second / n
                << " us per sample\n";
  }
  std::cout << "\nAX = ZB. Ratio = CPU time of OpenCV's fastest calibrateRobotWorldHandEye method "
               "/ ours\n";
  printRatios(reporter.times, "BM_RW_Ours/", "BM_RW_OpenCV/");
  benchmark::Shutdown();
  return 0;
}
