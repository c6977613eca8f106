// The whole headless calibrate of the 8-image ViSP Franka session (import, detect, target
// poses, every hand-eye solver, write) against the same pipeline made of OpenCV calls alone
// (imread, findChessboardCorners + cornerSubPix, solvePnP, calibrateHandEye with its five
// methods, FileStorage), timed in the same process. The summary prints the ratio.
#include "camera/TargetPose.h"
#include "handeye/HandEye.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

namespace {

const std::string kDir = std::string(HEW_DATASETS_DIR) + "/visp-franka-eye-in-hand";

std::map<std::string, double> gMeanMs;

void recordMean(const std::string& name, benchmark::State& state, double totalMs) {
  if (state.iterations() > 0) gMeanMs[name] = totalMs / static_cast<double>(state.iterations());
}

void BM_WorkbenchCalibrate(benchmark::State& state) {
  const auto tmp = std::filesystem::temp_directory_path() / "hew_bench_session.json";
  double total = 0;
  int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    hew::targets::TargetSpec t;
    t.rows = 6;
    t.cols = 9;
    t.squareSize = 0.0236;
    auto s = hew::session::importVispFolder(kDir, tmp.string(), hew::handeye::Setup::EyeInHand, t);
    hew::session::PipelineOptions o;
    o.threads = threads;
    o.allowOutsideImages = true;  // the images stay in the dataset folder
    hew::session::PipelineReport r;
    hew::NullProgress progress;
    (void)hew::session::detectSession(*s, tmp.string(), o, r, progress, hew::StopToken());
    (void)hew::session::estimatePoses(*s, o, r);
    hew::handeye::HandEyeOptions ho;
    ho.computeUncertainty = false;
    auto rep = hew::handeye::solveHandEye(hew::session::poseSamples(*s), ho);
    benchmark::DoNotOptimize(rep);
    hew::session::CalibrationResult result;
    if (rep) result.report = *rep;
    s->result = result;
    (void)hew::session::saveSession(tmp.string(), *s);
    total +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  recordMean("workbench (" + std::to_string(threads) + " threads)", state, total);
}
BENCHMARK(BM_WorkbenchCalibrate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_OpenCvOnlyCalibrate(benchmark::State& state) {
  double total = 0;
  const auto out = std::filesystem::temp_directory_path() / "hew_bench_opencv.yaml";
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    cv::FileStorage cam;
    const cv::Mat k = (cv::Mat_<double>(3, 3) << 607.5931396484375, 0, 323.46282958984375, 0,
                       607.574951171875, 243.25529479980469, 0, 0, 1);
    std::vector<cv::Point3f> obj;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 9; ++c) obj.emplace_back(c * 0.0236f, r * 0.0236f, 0.f);
    std::vector<cv::Mat> rg, tg, rc, tc;
    for (int i = 1; i <= 8; ++i) {
      YAML::Node y = YAML::LoadFile(kDir + "/franka_pose_rPe_" + std::to_string(i) + ".yaml");
      std::vector<double> v;
      for (const auto& e : y["data"]) v.push_back(e[0].as<double>());
      cv::Mat rvec = (cv::Mat_<double>(3, 1) << v[3], v[4], v[5]), rm;
      cv::Rodrigues(rvec, rm);
      cv::Mat img =
          cv::imread(kDir + "/franka_image-" + std::to_string(i) + ".png", cv::IMREAD_GRAYSCALE);
      std::vector<cv::Point2f> corners;
      if (!cv::findChessboardCorners(img, cv::Size(9, 6), corners,
                                     cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
        continue;
      cv::cornerSubPix(
          img, corners, cv::Size(11, 11), cv::Size(-1, -1),
          cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
      cv::Mat r, t;
      cv::solvePnP(obj, corners, k, cv::noArray(), r, t, false, cv::SOLVEPNP_IPPE);
      cv::Mat rr;
      cv::Rodrigues(r, rr);
      rg.push_back(rm);
      tg.push_back((cv::Mat_<double>(3, 1) << v[0], v[1], v[2]));
      rc.push_back(rr);
      tc.push_back(t);
    }
    cv::FileStorage fs(out.string(), cv::FileStorage::WRITE);
    for (auto m : {cv::CALIB_HAND_EYE_TSAI, cv::CALIB_HAND_EYE_PARK, cv::CALIB_HAND_EYE_HORAUD,
                   cv::CALIB_HAND_EYE_ANDREFF, cv::CALIB_HAND_EYE_DANIILIDIS}) {
      cv::Mat r, t;
      cv::calibrateHandEye(rg, tg, rc, tc, r, t, m);
      fs << ("R_" + std::to_string(static_cast<int>(m))) << r
         << ("t_" + std::to_string(static_cast<int>(m))) << t;
    }
    total +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  recordMean("opencv only", state, total);
}
BENCHMARK(BM_OpenCvOnlyCalibrate)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nwhole calibrate of the 8-image ViSP session, mean per run:\n");
  const double ref = gMeanMs.count("opencv only") ? gMeanMs["opencv only"] : 0.0;
  for (const auto& [name, ms] : gMeanMs)
    std::printf("  %-26s %8.1f ms  (%.2fx the OpenCV-only pipeline)\n", name.c_str(), ms,
                ref > 0 ? ms / ref : 0.0);
  return 0;
}
