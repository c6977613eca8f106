// §5.6: s* from the projective basis of the object, with an uncalibrated camera.
#include "geometry/Rotation.h"
#include "servo/GoalPattern.h"
#include "servo/ServoScenario.h"

#include <gtest/gtest.h>

#include <random>

using namespace hew;
using namespace hew::servo;

namespace {

std::vector<Eigen::Vector3d> objectPoints() {
  // A box-like object: 5 points with no 4 coplanar first, then 4 more (9 as in §5.9.1).
  return {{0, 0, 0},      {0.2, 0, 0},   {0, 0.15, 0},   {0, 0, 0.1},      {0.2, 0.15, 0.1},
          {0.2, 0.15, 0}, {0.2, 0, 0.1}, {0, 0.15, 0.1}, {0.1, 0.075, 0.1}};
}

}  // namespace

TEST(ProjectiveBasis, MapsTheFiveBasisPointsToTheCanonicalBasis) {
  const auto pts = objectPoints();
  auto p = projectiveBasis(pts);
  ASSERT_TRUE(p.hasValue()) << p.status().toString();
  EXPECT_NEAR(p->sum(), 1.0, 1e-9);
  const Eigen::Vector4d canonical[5] = {
      {0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector4d q = *p * pts[i].homogeneous();
    EXPECT_LT((q / q(3) - canonical[i]).norm(), 1e-9) << i;  // eq. 5.35 up to λ_i
  }
}

TEST(ProjectiveBasis, RefusesFourCoplanarPoints) {
  std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                                      {1, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  EXPECT_EQ(projectiveBasis(pts).status().code(), StatusCode::Degenerate);
}

TEST(Alignment, PredictsTheGripperPointsAtTheGraspWithinTheNoise) {
  // An unknown camera (not the controller's model) looks at the object; the grasp D puts the
  // gripper 5 cm above the object's top face.
  pose::PinholeIntrinsics camera;
  camera.fx = 1480, camera.fy = 1020, camera.cx = 250, camera.cy = 262;
  const geometry::Rigid3 cameraFromObject = poseFromDegCm({-20, 10, 5}, {-5, 3, 120});
  const geometry::Rigid3 objectFromGripper = poseFromDegCm({180, 0, 0}, {5, 2, 15});
  const auto gripper = ServoSetup::thesisPoints();
  for (double noisePx : {0.0, 0.3}) {
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0.0, noisePx);
    AlignmentInput in;
    in.pointsInObject = objectPoints();
    for (const auto& a : in.pointsInObject)
      in.objectPixels.push_back(
          pose::projectToPixel(camera, cameraFromObject * a) +
          (noisePx > 0 ? Eigen::Vector2d(n(rng), n(rng)) : Eigen::Vector2d::Zero()));
    in.objectFromGripperAtGoal = objectFromGripper;
    in.pointsInGripper = gripper;
    auto r = goalByAlignment(in);
    ASSERT_TRUE(r.hasValue()) << r.status().toString();
    double worst = 0;
    for (size_t j = 0; j < gripper.size(); ++j) {
      const Eigen::Vector2d truth =
          pose::projectToPixel(camera, cameraFromObject * objectFromGripper * gripper[j]);
      worst = std::max(worst, (r->goalPx[j] - truth).norm());
    }
    if (noisePx == 0) {
      EXPECT_LT(worst, 1e-6);
      EXPECT_LT(r->objectResidualMaxPx, 1e-6);
    } else {
      EXPECT_LT(worst, 6 * noisePx) << "s* within the noise";
      EXPECT_GT(worst, 0.0);
    }
  }
}

TEST(Alignment, NeedsSixObjectPoints) {
  AlignmentInput in;
  const auto all = objectPoints();
  in.pointsInObject = {all.begin(), all.begin() + 5};
  in.objectPixels.assign(5, Eigen::Vector2d::Zero());
  in.pointsInGripper = ServoSetup::thesisPoints();
  EXPECT_EQ(goalByAlignment(in).status().code(), StatusCode::InvalidInput);
}

TEST(GoalFromModel, IsTheProjectionAtTheGoalPose) {
  const ServoSetup s;
  auto g = goalFromModel(s.intrinsics, s.startCameraFromGripper, s.pointsInGripper);
  ASSERT_TRUE(g.hasValue());
  EXPECT_NEAR((*g)[0].x(), 256, 1e-12);
  EXPECT_NEAR((*g)[1].x(), 256 + 1500 * 0.1 / 1.5, 1e-9);
  EXPECT_NEAR((*g)[3].y(), 256 + 1000 * 0.1 / 1.5, 1e-9);
}
