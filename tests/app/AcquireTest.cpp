// End-to-end `acquire`: the guided calibration in the simulated cell (15 samples, image
// noise 0.3 px, robot repeatability 0.1 mm / 0.01°, --auto-poses, then `calibrate`) recovers
// the hidden X within 0.1° / 1 mm; extending a session; a folder camera with the reference
// TCP robot server and with poses pasted on stdin; the error exits.
#ifndef HEW_PYTHON3
#define HEW_PYTHON3 "/usr/bin/python3"
#endif
#include "../core/acquisition/RobotServerProcess.h"
#include "CliTestSupport.h"
#include "geometry/Rotation.h"
#include "session/SessionJson.h"
#include "targets/TargetLayout.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace hew;

namespace {

const std::string kExe = HEW_CLI_EXE;

fs::path tempDir(const std::string& name) { return hew::testcli::tempDir("acquire", name); }

using hew::testcli::readJson;
using hew::testcli::readText;
using hew::testcli::run;

geometry::Rigid3 from16(const json& j) { return *session::rigidFromJson16(j, "t"); }

// Detected corners of the calibrated session against the truth projections (per axis).
double cornerSigmaPx(const fs::path& dir) {
  const json truth = readJson(dir / "ground_truth.json");
  auto s = session::loadSession((dir / "session.json").string());
  EXPECT_TRUE(s.hasValue());
  auto layout = targets::makeLayout(*s->target);
  double sum = 0;
  size_t n = 0;
  for (const auto& x : s->samples) {
    if (!x.detection || !x.detection->found) continue;
    geometry::Rigid3 a;
    for (const auto& t : truth["samples"])
      if (t["id"] == x.id) a = from16(t["camera_from_target"]);
    std::vector<Eigen::Vector3d> pc;
    for (int id : x.detection->pointIds) pc.push_back(a * *layout->point(id));
    const auto px = s->camera->intrinsics.project(pc);
    for (size_t i = 0; i < px.size(); ++i) {
      sum += std::pow(px[i].x - x.detection->imagePoints[i].x(), 2) +
             std::pow(px[i].y - x.detection->imagePoints[i].y(), 2);
      ++n;
    }
  }
  return std::sqrt(sum / std::max<size_t>(n, 1) / 2.0);
}

}  // namespace

TEST(Acquire, SimulatedGuidedCalibrationRecoversTheHiddenX) {
  for (const int seed : {1, 2}) {
    const fs::path dir = tempDir("sim" + std::to_string(seed));
    const std::string session = (dir / "session.json").string();
    ASSERT_EQ(run("acquire " + dir.string() +
                      " --camera sim --robot sim --count 15 --auto-poses --image-noise-px 0.3 "
                      "--robot-noise-mm 0.1 --robot-noise-deg 0.01 --sim-seed " +
                      std::to_string(seed),
                  (dir / "acquire.txt").string()),
              0)
        << readText(dir / "acquire.txt");
    const json truth = readJson(dir / "ground_truth.json");
    ASSERT_EQ(truth["samples"].size(), 15u);
    ASSERT_EQ(run("calibrate " + session + " --json " + (dir / "out.json").string(),
                  (dir / "calibrate.txt").string()),
              0)
        << readText(dir / "calibrate.txt");
    const json out = readJson(dir / "out.json");
    const auto trueX = from16(truth["gripper_from_camera"]);
    auto s = session::loadSession(session);
    ASSERT_TRUE(s.hasValue());
    EXPECT_EQ(s->samples.size(), 15u);
    EXPECT_EQ(s->count(session::SampleState::Detected), 15u);
    const double sigma = cornerSigmaPx(dir);
    EXPECT_GT(sigma, 0.25);  // the image noise asked for: corners of σ ≈ 0.3 px
    EXPECT_LT(sigma, 0.4);
    ASSERT_TRUE(out["selected_method"].is_string()) << readText(dir / "calibrate.txt");
    for (const auto& r : out["results"]) {
      if (!r["ok"].get<bool>()) continue;
      const auto x = from16(r["transforms"]["gripper_from_camera"]);
      const double rotDeg = geometry::angleBetween(x.rotation(), trueX.rotation()) * 180 / M_PI;
      const double transMm = (x.translation() - trueX.translation()).norm() * 1e3;
      const bool selected = r["method"] == out["selected_method"];
      std::printf("seed %d, corners %.3f px: %-18s X err %.4f deg %.3f mm%s\n", seed, sigma,
                  r["method"].get<std::string>().c_str(), rotDeg, transMm,
                  selected ? "  (selected)" : "");
      if (selected) {
        EXPECT_LT(rotDeg, 0.1);
        EXPECT_LT(transMm, 1.0);
      }
    }
  }
}

TEST(Acquire, ExtendsASessionAndRefusesBadInput) {
  const fs::path dir = tempDir("extend");
  const std::string session = (dir / "cell.json").string();
  ASSERT_EQ(run("acquire " + session + " --camera sim --robot sim --count 3 --auto-poses",
                (dir / "a.txt").string()),
            0)
      << readText(dir / "a.txt");
  ASSERT_EQ(run("acquire " + session + " --camera sim --robot sim --count 2 --auto-poses",
                (dir / "b.txt").string()),
            0)
      << readText(dir / "b.txt");
  auto s = session::loadSession(session);
  ASSERT_TRUE(s.hasValue());
  ASSERT_EQ(s->samples.size(), 5u);
  EXPECT_EQ(s->samples.back().id, "005");
  EXPECT_EQ(readJson(dir / "ground_truth.json")["samples"].size(), 5u);
  for (const auto& x : s->samples) EXPECT_TRUE(fs::exists(dir / x.image)) << x.image;
  // Another hidden truth cannot extend it; bad combinations are input errors (exit 2).
  EXPECT_EQ(run("acquire " + session +
                " --camera sim --robot sim --count 2 --auto-poses --intrinsics 700,700,320,240"),
            2);
  EXPECT_EQ(run("acquire " + session +
                " --camera sim --robot sim --count 2 --auto-poses --target chessboard --cols 7 "
                "--rows 5 --square 0.03"),
            2);
  EXPECT_EQ(run("acquire " + (dir / "x.json").string() + " --camera sim --robot manual"), 2);
  EXPECT_EQ(run("acquire " + (dir / "x.json").string() + " --camera sim --robot sim"),
            2);  // nobody moves the robot
  EXPECT_EQ(run("acquire " + (dir / "x.json").string() +
                " --camera sim --robot sim --auto-poses --count 0"),
            2);
  EXPECT_EQ(run("acquire " + (dir / "x.json").string() +
                " --camera sim --robot sim --auto-poses --setup eye-to-hand"),
            2);
  const std::string log = (dir / "v4l2.txt").string();
  EXPECT_EQ(
      run("acquire " + (dir / "x.json").string() + " --camera v4l2:/dev/video97 --robot manual",
          log),
      2);
  EXPECT_NE(readText(log).find("no V4L2 device"), std::string::npos) << readText(log);
  EXPECT_EQ(run("acquire " + (dir / "x.json").string() + " --camera webcam --robot manual"), 2);
  EXPECT_EQ(run("acquire " + (dir / "x.json").string() + " --camera folder:" + dir.string() +
                "/nothing --robot manual"),
            2);
  EXPECT_EQ(run("acquire " + (dir / "x.json").string() +
                " --camera aravis:Fake_1 --robot tcp://127.0.0.1:1"),
            2);
  EXPECT_FALSE(fs::exists(dir / "x.json"));
}

TEST(Acquire, FolderCameraWithTheTcpServerAndWithPastedPoses) {
  const fs::path dir = tempDir("tcp");
  fs::create_directories(dir / "frames");
  for (int i = 0; i < 3; ++i)
    cv::imwrite((dir / "frames" / ("f" + std::to_string(i) + ".png")).string(),
                cv::Mat(48, 64, CV_8UC1, cv::Scalar(40 * i)));
  const geometry::Rigid3 pose(
      geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 2, 3).normalized(), 0.7),
      Eigen::Vector3d(0.3, -0.2, 0.5));
  std::ostringstream arg;
  arg.precision(17);
  for (double v : pose.toRowMajor()) arg << v << " ";
  RobotServerProcess server({"--pose", arg.str(), "--send", "kuka"});
  ASSERT_GT(server.port(), 0);
  const std::string session = (dir / "live.json").string();
  ASSERT_EQ(run("acquire " + session + " --camera folder:" + (dir / "frames").string() +
                    " --robot " + server.uri() +
                    " --count 2 --interval 0 --target chessboard --cols 9 --rows 6 --square 0.025",
                (dir / "tcp.txt").string()),
            0)
      << readText(dir / "tcp.txt");
  auto s = session::loadSession(session);
  ASSERT_TRUE(s.hasValue());
  ASSERT_EQ(s->samples.size(), 2u);
  for (const auto& x : s->samples) {
    EXPECT_LT((x.baseFromGripper.matrix() - pose.matrix()).norm(), 1e-9);
    EXPECT_TRUE(fs::exists(dir / x.image));
  }
  EXPECT_EQ(s->notes["acquired_with"]["robot"], server.uri());
  // Manual: UR poses pasted on stdin, an empty line ends.
  const std::string manual = (dir / "manual.json").string();
  const std::string cmd =
      "printf '0.1 0.2 0.3 0 0 1.5707963267948966\\nnot a pose\\n0.4 0.5 0.6 0 0 0\\n\\n' | " +
      kExe + " acquire " + manual + " --camera folder:" + (dir / "frames").string() +
      " --robot manual --preset ur > " + (dir / "manual.txt").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << readText(dir / "manual.txt");
  auto m = session::loadSession(manual);
  ASSERT_TRUE(m.hasValue());
  ASSERT_EQ(m->samples.size(), 2u);
  EXPECT_LT((m->samples[0].baseFromGripper.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(),
            1e-12);
  EXPECT_LT(
      geometry::angleBetween(m->samples[0].baseFromGripper.rotation(),
                             geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), M_PI / 2)),
      1e-12);
  EXPECT_NE(readText(dir / "manual.txt").find("'not'"),
            std::string::npos);  // the bad line is explained, then skipped
}
