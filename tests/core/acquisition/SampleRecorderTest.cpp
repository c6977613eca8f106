// Take sample: a frame after the pose read, refusal when the robot moved, atomic writes.
#include "acquisition/FolderCamera.h"
#include "acquisition/SampleRecorder.h"
#include "acquisition/SimulatedCell.h"
#include "geometry/Rotation.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <filesystem>

using namespace hew;
using namespace hew::acquisition;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hew_acq_rec_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::unique_ptr<SimulatedCell> makeCell() {
  auto c = SimulatedCell::create(defaultSimulatedCell(handeye::Setup::EyeInHand));
  EXPECT_TRUE(c.hasValue()) << c.status().toString();
  return c ? std::move(*c) : nullptr;
}

// A robot that turns by `stepDeg` between consecutive reads.
class DriftingRobot final : public RobotPoseSource {
 public:
  explicit DriftingRobot(double stepDeg) : stepDeg_(stepDeg) {}
  std::string uri() const override { return "drift"; }
  Expected<RobotPose> currentPose() override {
    RobotPose p;
    p.baseFromGripper = geometry::Rigid3(
        geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), reads_ * stepDeg_ * M_PI / 180),
        Eigen::Vector3d(0.5, 0, 0.4));
    ++reads_;
    p.stampS = steadyNow();
    return p;
  }
  bool connected() const override { return true; }
  Status reconnect() override { return Status::ok(); }
  std::string status() const override { return "drifting"; }

 private:
  static double steadyNow() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  double stepDeg_;
  int reads_ = 0;
};

}  // namespace

TEST(SampleRecorder, WritesImageAndSessionTogether) {
  auto cell = makeCell();
  ASSERT_TRUE(cell);
  const fs::path dir = freshDir("ok");
  const std::string path = (dir / "session.json").string();
  session::Session s;
  s.target = cell->options().target;
  for (int i = 0; i < 3; ++i) {
    auto r = takeSample(s, path, cell->camera(), cell->robot(), {});
    ASSERT_TRUE(r.hasValue()) << r.status().toString();
    EXPECT_GT(r->frameStampS, r->poseStampS);
    EXPECT_EQ(r->motionDeg, 0.0);
    EXPECT_TRUE(fs::exists(r->imagePath));
    EXPECT_FALSE(r->image.empty());
    // The same pose again: taken, with a warning naming the sample it repeats.
    if (i == 0) EXPECT_EQ(r->warning, "");
    if (i > 0) EXPECT_NE(r->warning.find("of sample 00"), std::string::npos) << r->warning;
  }
  ASSERT_EQ(s.samples.size(), 3u);
  EXPECT_EQ(s.samples[0].id, "001");
  EXPECT_EQ(s.samples[2].id, "003");
  EXPECT_EQ(s.samples[2].image, "images/003.png");
  auto loaded = session::loadSession(path);
  ASSERT_TRUE(loaded.hasValue()) << loaded.status().toString();
  ASSERT_EQ(loaded->samples.size(), 3u);
  EXPECT_LT((loaded->samples[1].baseFromGripper.matrix() - cell->homePose().matrix()).norm(),
            1e-12);
  for (const auto& x : loaded->samples) EXPECT_TRUE(fs::exists(dir / x.image)) << x.image;
  // No temporary files left behind.
  for (const auto& e : fs::directory_iterator(dir / "images"))
    EXPECT_EQ(e.path().extension(), ".png") << e.path();
}

TEST(SampleRecorder, RefusesWhenTheRobotMoved) {
  auto cell = makeCell();
  ASSERT_TRUE(cell);
  const fs::path dir = freshDir("moved");
  const std::string path = (dir / "session.json").string();
  session::Session s;
  DriftingRobot robot(0.2);
  auto r = takeSample(s, path, cell->camera(), robot, {});
  ASSERT_FALSE(r.hasValue());
  EXPECT_NE(r.status().message().find("moved by 0.200 deg"), std::string::npos)
      << r.status().message();
  EXPECT_TRUE(s.samples.empty());
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir / "images" / "001.png"));
  // Within the tolerance it is taken.
  DriftingRobot slow(0.01);
  auto ok = takeSample(s, path, cell->camera(), slow, {});
  ASSERT_TRUE(ok.hasValue()) << ok.status().toString();
  EXPECT_NEAR(ok->motionDeg, 0.01, 1e-9);
}

TEST(SampleRecorder, FailuresAddNothing) {
  auto cell = makeCell();
  ASSERT_TRUE(cell);
  const fs::path dir = freshDir("fail");
  // The session file cannot be written (a folder is in the way): the image is removed again.
  const fs::path blocked = dir / "blocked.json";
  fs::create_directories(blocked);
  session::Session s;
  auto r = takeSample(s, blocked.string(), cell->camera(), cell->robot(), {});
  ASSERT_FALSE(r.hasValue());
  EXPECT_TRUE(s.samples.empty());
  EXPECT_FALSE(fs::exists(dir / "images" / "001.png"));
  // A camera that has no frame left.
  cv::imwrite((dir / "one.png").string(), cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)));
  fs::create_directories(dir / "frames");
  fs::rename(dir / "one.png", dir / "frames" / "one.png");
  auto folder = FolderCamera::open((dir / "frames").string());
  ASSERT_TRUE(folder.hasValue());
  const std::string path = (dir / "session.json").string();
  ASSERT_TRUE(takeSample(s, path, **folder, cell->robot(), {}).hasValue());
  auto none = takeSample(s, path, **folder, cell->robot(), {});
  ASSERT_FALSE(none.hasValue());
  EXPECT_NE(none.status().message().find("sample not taken"), std::string::npos);
  EXPECT_EQ(s.samples.size(), 1u);
  auto loaded = session::loadSession(path);
  ASSERT_TRUE(loaded.hasValue());
  EXPECT_EQ(loaded->samples.size(), 1u);
  // A robot without a pose.
  class NoPose final : public RobotPoseSource {
   public:
    std::string uri() const override { return "none"; }
    Expected<RobotPose> currentPose() override {
      return Status::ioError("robot server tcp://x:1 is disconnected");
    }
    bool connected() const override { return false; }
    Status reconnect() override { return Status::ioError("still down"); }
    std::string status() const override { return "down"; }
  } down;
  auto noPose = takeSample(s, path, cell->camera(), down, {});
  ASSERT_FALSE(noPose.hasValue());
  EXPECT_NE(noPose.status().message().find("disconnected"), std::string::npos);
  EXPECT_EQ(s.samples.size(), 1u);
  RecorderOptions bad;
  bad.frameTimeoutS = 0;
  EXPECT_FALSE(takeSample(s, path, cell->camera(), cell->robot(), bad).hasValue());
}

TEST(SampleRecorder, NextIdSkipsTakenOnes) {
  session::Session s;
  EXPECT_EQ(nextSampleId(s), "001");
  s.samples.push_back({});
  s.samples.back().id = "007";
  s.samples.push_back({});
  s.samples.back().id = "calib_a";
  EXPECT_EQ(nextSampleId(s), "008");
}

// Review of the GUI: three identical poses were accepted without a word. A pose within
// 1° / 2 mm of an existing sample is now taken with a warning that names it; a pose moved
// by more is not.
TEST(SampleRecorder, WarnsAboutAPoseThatRepeatsASample) {
  session::Session s;
  session::Sample a;
  a.id = "007";
  a.baseFromGripper = geometry::Rigid3(
      geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitX(), 0.3), Eigen::Vector3d(0.4, 0, 0.5));
  s.samples.push_back(a);
  const auto near = geometry::Rigid3(
      a.baseFromGripper.rotation() *
          geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.5 * M_PI / 180),
      a.baseFromGripper.translation() + Eigen::Vector3d(0.001, 0, 0));
  const std::string w = duplicatePoseWarning(s, near, 1.0, 2.0);
  EXPECT_NE(w.find("within 0.50 deg / 1.0 mm of sample 007"), std::string::npos) << w;
  EXPECT_NE(w.find("move the robot"), std::string::npos) << w;
  const auto turned = geometry::Rigid3(
      a.baseFromGripper.rotation() *
          geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 1.5 * M_PI / 180),
      a.baseFromGripper.translation());
  EXPECT_EQ(duplicatePoseWarning(s, turned, 1.0, 2.0), "");
  const auto shifted = geometry::Rigid3(
      a.baseFromGripper.rotation(), a.baseFromGripper.translation() + Eigen::Vector3d(0, 0.003, 0));
  EXPECT_EQ(duplicatePoseWarning(s, shifted, 1.0, 2.0), "");
  RecorderOptions o;
  o.duplicateMm = 0.0;
  std::string why;
  EXPECT_FALSE(o.check(&why));
}
