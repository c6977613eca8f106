// Time per pose for 4–11 points (thesis table 4.1) for every method of core/pose and for
// OpenCV's solvePnP on the same inputs, with the accuracy of each on those inputs and the
// ratio to OpenCV's fastest method printed at the end.
//   ./build/tests/bench/PoseBench --benchmark_min_time=0.2
#include "geometry/Rotation.h"
#include "pose/NonlinearPose.h"
#include "pose/OpenCvPose.h"
#include "pose/ParaperspectivePose.h"
#include "pose/PoseSolver.h"
#include "pose/WeakPerspectivePose.h"

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>

namespace {

using namespace hew;
using namespace hew::pose;

constexpr int kProblems = 64;

struct Problem {
  std::vector<Eigen::Vector3d> model;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<cv::Point3d> cvModel;
  std::vector<cv::Point2d> cvPixels;
  geometry::Rigid3 truth;
};

PinholeIntrinsics intrinsics() {
  PinholeIntrinsics k;
  k.fx = k.fy = 800;
  k.cx = 320;
  k.cy = 240;
  return k;
}

// n random points in a 10 cm cube, 80 cm away (8× its size), up to 10° off axis, σ = 0.5 px.
const std::vector<Problem>& problems(int n) {
  static std::map<int, std::vector<Problem>> cache;
  auto& list = cache[n];
  if (!list.empty()) return list;
  std::mt19937 rng(1000 + n);
  std::uniform_real_distribution<double> u(-0.05, 0.05), angle(0, 2 * M_PI), off(-0.14, 0.14);
  std::normal_distribution<double> noise(0.0, 0.5);
  const PinholeIntrinsics k = intrinsics();
  for (int p = 0; p < kProblems; ++p) {
    Problem pr;
    for (int i = 0; i < n; ++i) pr.model.emplace_back(u(rng), u(rng), u(rng));
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    pr.truth = geometry::Rigid3(r, Eigen::Vector3d(0.8 * off(rng), 0.8 * off(rng), 0.8));
    for (const auto& x : pr.model) {
      const Eigen::Vector2d px =
          projectToPixel(k, pr.truth * x) + Eigen::Vector2d(noise(rng), noise(rng));
      pr.pixels.push_back(px);
      pr.cvModel.emplace_back(x.x(), x.y(), x.z());
      pr.cvPixels.emplace_back(px.x(), px.y());
    }
    list.push_back(std::move(pr));
  }
  return list;
}

enum class Method { Weak, Para, ParaOrth, ParaRefined, Nonlinear, CvIterative, CvEpnp, CvSqpnp };
const char* name(Method m) {
  switch (m) {
    case Method::Weak:
      return "weak-perspective";
    case Method::Para:
      return "paraperspective";
    case Method::ParaOrth:
      return "paraperspective-orthogonal";
    case Method::ParaRefined:
      return "paraperspective-refined";
    case Method::Nonlinear:
      return "nonlinear";
    case Method::CvIterative:
      return "opencv-iterative";
    case Method::CvEpnp:
      return "opencv-epnp";
    case Method::CvSqpnp:
      return "opencv-sqpnp";
  }
  return "?";
}
bool isOpenCv(Method m) {
  return m == Method::CvIterative || m == Method::CvEpnp || m == Method::CvSqpnp;
}

const cv::Matx33d kCamera(800, 0, 320, 0, 800, 240, 0, 0, 1);
PoseOptions benchOptions() {
  PoseOptions o;
  o.epsilonTolerance = 1e-8;  // well below the 0.5 px noise; see README
  return o;
}

// One pose; returns false on failure. `pose` gets the result when asked (accuracy pass).
bool solveOnce(Method m, const Problem& p, geometry::Rigid3* pose) {
  static const PinholeIntrinsics k = intrinsics();
  static PoseOptions options = benchOptions();
  static PoseOptions orth = [] {
    PoseOptions o = benchOptions();
    o.orthogonalizeEachIteration = true;
    return o;
  }();
  if (!isOpenCv(m)) {
    Expected<PoseResult> r = Status::internal("");
    switch (m) {
      case Method::Weak:
        r = estimateWeakPerspectivePose(p.model, p.pixels, k, options);
        break;
      case Method::Para:
        r = estimateParaperspectivePose(p.model, p.pixels, k, options);
        break;
      case Method::ParaOrth:
        r = estimateParaperspectivePose(p.model, p.pixels, k, orth);
        break;
      case Method::ParaRefined:
        r = estimateRefinedParaperspectivePose(p.model, p.pixels, k, options);
        break;
      default:
        r = estimateNonlinearPose(p.model, p.pixels, k, options);
        break;
    }
    if (r && pose) *pose = r->cameraFromObject;
    return r.hasValue();
  }
  cv::Vec3d rvec, tvec;
  const int flag = m == Method::CvIterative ? cv::SOLVEPNP_ITERATIVE
                   : m == Method::CvEpnp    ? cv::SOLVEPNP_EPNP
                                            : cv::SOLVEPNP_SQPNP;
  try {
    if (!cv::solvePnP(p.cvModel, p.cvPixels, kCamera, cv::noArray(), rvec, tvec, false, flag))
      return false;
  } catch (const cv::Exception&) {
    return false;
  }
  if (pose)
    *pose = geometry::Rigid3(
        geometry::rotationFromRotationVector(Eigen::Vector3d(rvec[0], rvec[1], rvec[2])),
        Eigen::Vector3d(tvec[0], tvec[1], tvec[2]));
  return true;
}

struct Accuracy {
  double orientationDeg = NAN, positionRel = NAN, medianOrientationDeg = NAN;
  int failures = 0;
};
std::map<std::pair<int, Method>, Accuracy> accuracy;
std::map<std::pair<int, Method>, double> timesUs, cpuUs;

void computeAccuracy(int n, Method m) {
  Accuracy a;
  double o = 0, t = 0;
  int ok = 0;
  std::vector<double> errors;
  for (const Problem& p : problems(n)) {
    geometry::Rigid3 pose;
    if (!solveOnce(m, p, &pose)) {
      ++a.failures;
      continue;
    }
    errors.push_back(geometry::angleBetween(pose.rotation(), p.truth.rotation()) * 180 / M_PI);
    o += errors.back();
    t += (pose.translation() - p.truth.translation()).norm() / p.truth.translation().norm();
    ++ok;
  }
  if (ok) {
    a.orientationDeg = o / ok;
    a.positionRel = t / ok;
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    a.medianOrientationDeg = errors[errors.size() / 2];
  }
  accuracy[{n, m}] = a;
}

void BM_Pose(benchmark::State& state, Method m) {
  const int n = static_cast<int>(state.range(0));
  const auto& list = problems(n);
  int failures = 0;
  for (const Problem& p : list) failures += solveOnce(m, p, nullptr) ? 0 : 1;
  if (failures == static_cast<int>(list.size())) {
    state.SkipWithError(
        "method fails on every input (OpenCV ITERATIVE needs >= 6 non-planar points)");
    return;
  }
  size_t i = 0;
  for (auto _ : state) {
    bool ok = solveOnce(m, list[i], nullptr);
    benchmark::DoNotOptimize(ok);
    i = (i + 1) % list.size();
  }
  computeAccuracy(n, m);
  state.counters["orient_err_deg"] = accuracy[{n, m}].orientationDeg;
}

class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred || r.run_type != Run::RT_Iteration) continue;
      const std::string full = r.benchmark_name();  // "BM_Pose/<method>/<n>"
      const size_t a = full.find('/'), b = full.rfind('/');
      const std::string method = full.substr(a + 1, b - a - 1);
      const int n = std::stoi(full.substr(b + 1));
      for (Method m : {Method::Weak, Method::Para, Method::ParaOrth, Method::ParaRefined,
                       Method::Nonlinear, Method::CvIterative, Method::CvEpnp, Method::CvSqpnp})
        if (method == name(m)) {
          timesUs[{n, m}] = r.GetAdjustedRealTime();  // microseconds
          cpuUs[{n, m}] = r.GetAdjustedCPUTime();
        }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  for (Method m : {Method::Weak, Method::Para, Method::ParaOrth, Method::ParaRefined,
                   Method::Nonlinear, Method::CvIterative, Method::CvEpnp, Method::CvSqpnp})
    benchmark::RegisterBenchmark((std::string("BM_Pose/") + name(m)).c_str(), BM_Pose, m)
        ->DenseRange(4, 11)
        ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::printf(
      "\nTime per pose (µs) and mean orientation error (deg) on the same %d inputs per n "
      "(σ = 0.5 px, 8× the object size); ratio = OpenCV's fastest CPU time / this method's\n",
      kProblems);
  std::printf("%3s %-28s %9s %9s %7s %11s %11s %10s\n", "n", "method", "cpu_us", "real_us", "ratio",
              "orient_mean", "orient_med", "pos_rel_%");
  for (int n = 4; n <= 11; ++n) {
    double fastest = INFINITY;
    for (Method m : {Method::CvIterative, Method::CvEpnp, Method::CvSqpnp})
      if (cpuUs.count({n, m})) fastest = std::min(fastest, cpuUs[{n, m}]);
    for (Method m : {Method::Weak, Method::Para, Method::ParaOrth, Method::ParaRefined,
                     Method::Nonlinear, Method::CvIterative, Method::CvEpnp, Method::CvSqpnp}) {
      if (!timesUs.count({n, m})) continue;
      const Accuracy& a = accuracy[{n, m}];
      std::printf("%3d %-28s %9.3f %9.3f %7.1f %11.4f %11.4f %10.4f%s\n", n, name(m), cpuUs[{n, m}],
                  timesUs[{n, m}], fastest / cpuUs[{n, m}], a.orientationDeg,
                  a.medianOrientationDeg, 100 * a.positionRel,
                  a.failures ? (" (" + std::to_string(a.failures) + " failures)").c_str() : "");
    }
  }
  return 0;
}
