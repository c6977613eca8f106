// §5.9.2: centroid tracking of rendered blobs in fixed and depth-adapted windows, and the
// end-to-end servo through rendered images and the tracker.
#include "servo/BlobRenderer.h"
#include "servo/BlobTracker.h"
#include "servo/RenderedBlobCamera.h"
#include "servo/Servo.h"
#include "servo/ServoScenario.h"
#include "servo/ServoStudy.h"

#include <gtest/gtest.h>

using namespace hew;
using namespace hew::servo;

namespace {

std::vector<Eigen::Vector2d> project(const ServoSetup& s, const geometry::Rigid3& pose) {
  std::vector<Eigen::Vector2d> px;
  for (const auto& p : s.pointsInGripper)
    px.push_back(pose::projectToPixel(s.intrinsics, pose * p));
  return px;
}

}  // namespace

// The §5.7 goals put points beyond the thesis' 512 × 512 image (exp 1: u ≈ 512, exp 2:
// u ≈ 606 with the centre at 256): the rendered runs use 768 × 768 with the same α and centre.
BlobRenderOptions wideImage() {
  BlobRenderOptions r;
  r.width = r.height = 768;
  return r;
}

TEST(BlobTracker, CentroidsAreWithinATenthOfAPixel) {
  const ServoSetup s;
  BlobRenderOptions r = wideImage();
  r.noiseSigma = 2.0;
  std::mt19937 rng(3);
  for (const auto& ex : thesisExperiments()) {
    const cv::Mat image =
        renderBlobs(r, s.intrinsics, ex.goalCameraFromGripper, s.pointsInGripper, &rng);
    auto truth = project(s, ex.goalCameraFromGripper);
    std::vector<Eigen::Vector2d> guess;
    for (const auto& t : truth) guess.push_back(t + Eigen::Vector2d(5, -4));
    BlobTracker tracker(BlobTrackerOptions{}, s.intrinsics, guess);
    auto c = tracker.track(image);
    ASSERT_TRUE(c.hasValue()) << c.status().toString();
    // The centroid of a tilted disk's image is not the image of its centre: at exp 2's 30°
    // and 80 cm the perspective bias reaches ~0.17 px; elsewhere the thesis' ~0.1 px holds.
    const double tolerance = ex.id == 2 ? 0.25 : 0.1;
    for (size_t i = 0; i < truth.size(); ++i)
      EXPECT_LT(((*c)[i] - truth[i]).norm(), tolerance) << "exp " << ex.id;
  }
}

TEST(BlobTracker, LosesABlobThatLeftItsWindow) {
  const ServoSetup s;
  const cv::Mat image =
      renderBlobs(BlobRenderOptions{}, s.intrinsics, s.startCameraFromGripper, s.pointsInGripper);
  auto truth = project(s, s.startCameraFromGripper);
  BlobTrackerOptions o;
  o.fixedHalfSizePx = 14;  // the blob's image radius is 10 px
  truth[2] += Eigen::Vector2d(40, 0);
  BlobTracker tracker(o, s.intrinsics, truth);
  auto c = tracker.track(image);
  ASSERT_FALSE(c.hasValue());
  EXPECT_NE(c.status().message().find("blob 3 lost"), std::string::npos);
}

TEST(BlobTracker, DepthAdaptedWindowsFollowThePredictionAndTheDepth) {
  pose::PinholeIntrinsics k = ServoSetup::thesisIntrinsics();
  BlobTrackerOptions o;
  o.mode = WindowMode::DepthAdapted;
  BlobTracker tracker(o, k, {{100, 100}});
  tracker.predict({{3, -2}}, 1.5);
  EXPECT_EQ(tracker.windows()[0].centrePx, Eigen::Vector2d(103, 98));
  const int far = tracker.windows()[0].halfSizePx;
  tracker.predict({{0, 0}}, 0.75);
  EXPECT_GT(tracker.windows()[0].halfSizePx, far);
  EXPECT_EQ(far, static_cast<int>(std::ceil(1.5 * 1500 * 0.01 / 1.5)) + 4);
}

TEST(EndToEnd, RenderedImagesAndTheTrackerDriveTheServoToTheGoal) {
  // Experiment 1 through images: s* taught through the tracker at the goal, the variable
  // Jacobian, both window modes.
  const ServoSetup s;
  const auto goal = thesisExperiments()[0].goalCameraFromGripper;
  BlobRenderOptions r = wideImage();
  r.noiseSigma = 1.0;
  for (WindowMode mode : {WindowMode::Fixed, WindowMode::DepthAdapted}) {
    BlobTrackerOptions t;
    t.mode = mode;
    SimulatedArm arm(goal);
    std::vector<Eigen::Vector2d> goalPx;
    {
      RenderedBlobCamera teach(arm, s.intrinsics, s.pointsInGripper, r, t, project(s, goal), 7);
      auto g = teach.measure();
      ASSERT_TRUE(g.hasValue()) << g.status().toString();
      goalPx = *g;
    }
    arm.setCameraFromGripper(s.startCameraFromGripper);
    auto guess = project(s, s.startCameraFromGripper);
    for (auto& g : guess) g += Eigen::Vector2d(3, 3);
    RenderedBlobCamera camera(arm, s.intrinsics, s.pointsInGripper, r, t, guess, 8);
    NullProgress quiet;
    auto run = runServo(ServoOptions{}, ServoModel{s.intrinsics, s.pointsInGripper}, goalPx, camera,
                        arm, quiet, StopToken());
    ASSERT_TRUE(run.hasValue()) << run.status().toString();
    EXPECT_TRUE(run->converged) << windowModeName(mode) << ": " << run->stopReason;
    EXPECT_LT((arm.cameraFromGripper().translation() - goal.translation()).norm(), 0.005)
        << windowModeName(mode);
    EXPECT_GT(camera.framesRendered(), 50);
    const ServoRunSummary sum = summariseRun(*run);
    EXPECT_NEAR(sum.medianDecay, 0.95, 0.01);
  }
}
