// The simulated cell: home view, refused moves, repeatability noise, truth, threads.
#include "acquisition/SimulatedCell.h"
#include "camera/TargetPose.h"
#include "geometry/Rotation.h"
#include "session/SessionJson.h"
#include "targets/TargetDetector.h"

#include <gtest/gtest.h>

#include <thread>

using namespace hew;
using namespace hew::acquisition;

namespace {

std::unique_ptr<SimulatedCell> makeCell(double noiseDeg = 0.0, double noiseM = 0.0,
                                        double imageNoisePx = 0.0) {
  SimulatedCellOptions o = defaultSimulatedCell(handeye::Setup::EyeInHand);
  o.robotNoiseDeg = noiseDeg;
  o.robotNoiseM = noiseM;
  o.imageNoisePx = imageNoisePx;
  auto c = SimulatedCell::create(o);
  EXPECT_TRUE(c.hasValue()) << c.status().toString();
  return c ? std::move(*c) : nullptr;
}

}  // namespace

TEST(SimulatedCell, HomeViewShowsTheBoardWhereTheTruthSays) {
  auto cell = makeCell();
  ASSERT_TRUE(cell);
  auto frame = cell->camera().grab(1.0);
  ASSERT_TRUE(frame.hasValue());
  EXPECT_EQ(frame->image.cols, 640);
  EXPECT_EQ(frame->image.type(), CV_8UC1);
  auto det = targets::TargetDetector::create(cell->options().target);
  ASSERT_TRUE(det.hasValue());
  const auto d = (*det)->detect(frame->image);
  ASSERT_TRUE(d.found) << d.reason;
  auto pose = camera::estimateTargetPose(d, cell->intrinsics());
  ASSERT_TRUE(pose.hasValue());
  const auto truth = cell->truthSample("x");
  const auto a = *session::rigidFromJson16(truth["camera_from_target"], "a");
  EXPECT_LT(geometry::angleBetween(pose->cameraFromTarget.rotation(), a.rotation()) * 180 / M_PI,
            0.1);
  EXPECT_LT((pose->cameraFromTarget.translation() - a.translation()).norm(), 0.001);
  // The reported pose is the home pose; eye-in-hand: A = X⁻¹ B⁻¹ Z.
  auto p = cell->robot().currentPose();
  ASSERT_TRUE(p.hasValue());
  const auto& o = cell->options();
  EXPECT_LT(
      ((o.handEye.inverse() * p->baseFromGripper.inverse() * o.world).matrix() - a.matrix()).norm(),
      1e-12);
  const auto gt = cell->groundTruth();
  EXPECT_EQ(gt["format"], "handeye-workbench-ground-truth");
  EXPECT_TRUE(gt.contains("gripper_from_camera"));
  EXPECT_TRUE(gt.contains("base_from_target"));
}

TEST(SimulatedCell, RefusesMovesThatLoseTheBoardAndStays) {
  auto cell = makeCell();
  ASSERT_TRUE(cell);
  const geometry::Rigid3 home = cell->homePose();
  // Turn the camera 90° away from the board.
  const geometry::Rigid3 away =
      home * cell->options().handEye *
      geometry::Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitX(), M_PI / 2),
                       Eigen::Vector3d::Zero()) *
      cell->options().handEye.inverse();
  const Status st = cell->moveTo(away);
  EXPECT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("lose the target"), std::string::npos) << st.message();
  auto p = cell->robot().currentPose();
  ASSERT_TRUE(p.hasValue());
  EXPECT_LT((p->baseFromGripper.matrix() - home.matrix()).norm(), 1e-12);
  Eigen::Matrix3d notRotation = Eigen::Matrix3d::Identity() * 2;
  EXPECT_FALSE(cell->moveTo(geometry::Rigid3(notRotation, Eigen::Vector3d::Zero())).isOk());
  EXPECT_EQ(cell->moves(), 0u);
  // A small move is accepted.
  const geometry::Rigid3 near =
      home * geometry::Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.1),
                              Eigen::Vector3d(0.01, 0, 0));
  EXPECT_TRUE(cell->moveTo(near).isOk());
  EXPECT_EQ(cell->moves(), 1u);
}

TEST(SimulatedCell, RepeatabilityNoiseHasTheConfiguredSigma) {
  auto cell = makeCell(0.05, 0.001);
  ASSERT_TRUE(cell);
  const geometry::Rigid3 home = cell->homePose();
  double sumRot = 0, sumT = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(cell->moveTo(home).isOk());
    const auto actual =
        *session::rigidFromJson16(cell->truthSample("x")["base_from_gripper_true"], "b");
    const Eigen::Vector3d dr =
        geometry::rotationVectorFromRotation(home.rotation().transpose() * actual.rotation());
    sumRot += dr.squaredNorm();
    sumT += (actual.translation() - home.translation()).squaredNorm();
    auto p = cell->robot().currentPose();
    ASSERT_TRUE(p.hasValue());
    EXPECT_LT((p->baseFromGripper.matrix() - home.matrix()).norm(),
              1e-15);  // it reports the commanded pose
  }
  // σ per axis: E|dr|² = 3σ².
  EXPECT_NEAR(std::sqrt(sumRot / (3 * n)) * 180 / M_PI, 0.05, 0.005);
  EXPECT_NEAR(std::sqrt(sumT / (3 * n)), 0.001, 0.0001);
}

TEST(SimulatedCell, GrabWhileMovingFromAnotherThread) {
  auto cell = makeCell(0.01, 0.0001, 0.3);
  ASSERT_TRUE(cell);
  const geometry::Rigid3 home = cell->homePose();
  std::thread mover([&] {
    for (int i = 0; i < 50; ++i) {
      const double a = 0.02 * (i % 5);
      (void)cell->moveTo(
          home * geometry::Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), a),
                                  Eigen::Vector3d::Zero()));
    }
  });
  double last = 0;
  uint64_t index = 0;
  for (int i = 0; i < 10; ++i) {
    auto f = cell->camera().grab(1.0);
    ASSERT_TRUE(f.hasValue());
    EXPECT_GT(f->stampS, last);
    if (i > 0) EXPECT_EQ(f->index, index + 1);
    last = f->stampS;
    index = f->index;
  }
  mover.join();
}

TEST(SimulatedCell, CameraSettings) {
  auto cell = makeCell();
  ASSERT_TRUE(cell);
  CameraSettings dark;
  dark.exposureUs = 2500;  // a quarter of the nominal 10 ms
  ASSERT_TRUE(cell->camera().configure(dark).isOk());
  auto f = cell->camera().grab(1.0);
  ASSERT_TRUE(f.hasValue());
  CameraSettings bright;
  bright.exposureUs = 10000;
  ASSERT_TRUE(cell->camera().configure(bright).isOk());
  auto g = cell->camera().grab(1.0);
  ASSERT_TRUE(g.hasValue());
  EXPECT_LT(cv::mean(f->image)[0], cv::mean(g->image)[0]);
  CameraSettings region;
  region.region = cv::Rect(0, 0, 100, 100);
  EXPECT_FALSE(cell->camera().configure(region).isOk());
  CameraSettings colour;
  colour.pixelFormat = "RGB8";
  EXPECT_FALSE(cell->camera().configure(colour).isOk());
  SimulatedCellOptions bad = defaultSimulatedCell(handeye::Setup::EyeInHand);
  bad.robotNoiseM = -1;
  EXPECT_FALSE(SimulatedCell::create(bad).hasValue());
}

TEST(SimulatedCell, EyeToHand) {
  SimulatedCellOptions o = defaultSimulatedCell(handeye::Setup::EyeToHand);
  auto cell = SimulatedCell::create(o);
  ASSERT_TRUE(cell.hasValue()) << cell.status().toString();
  auto f = (*cell)->camera().grab(1.0);
  ASSERT_TRUE(f.hasValue());
  auto det = targets::TargetDetector::create(o.target);
  EXPECT_TRUE((*det)->detect(f->image).found);
  EXPECT_TRUE((*cell)->groundTruth().contains("base_from_camera"));
}
