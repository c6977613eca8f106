// MY = M'YB from projection matrices alone (thesis sections 2.2.3, 2.4).
#include "SyntheticScene.h"
#include "handeye/ProjectionHandEye.h"

#include <gtest/gtest.h>

using namespace hew;
using namespace hew::handeye;
using hew::geometry::Rigid3;

namespace {
Eigen::Matrix<double, 3, 4> projectionOf(const Eigen::Matrix3d& k, const Rigid3& cameraFromTarget) {
  return k * cameraFromTarget.matrix().topRows<3>();
}
}  // namespace

TEST(ProjectionHandEye, RecoversTargetFromGripperWithoutDecomposition) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> scale(-5.0, 5.0);
  Eigen::Matrix3d k;
  k << 800, 0.5, 320, 0, 790, 240, 0, 0, 1;
  for (int trial = 0; trial < 20; ++trial) {
    const Rigid3 x = synth::randomRigid(rng, 3.14159, 0.1);  // gripperFromCamera
    const auto scene = synth::makeScene(rng, 8, x);
    std::vector<ProjectionSample> samples;
    for (const auto& s : scene.samples) {
      double f = scale(rng);
      if (std::abs(f) < 0.1) f = 1.0;
      samples.push_back({s.id, s.baseFromGripper,
                         f * projectionOf(k, s.cameraFromTarget)});  // any scale, any sign
    }
    auto report = solveProjectionHandEye(samples, HandEyeOptions{});
    ASSERT_TRUE(report) << report.status().toString();
    // Y = targetFromGripper at the first sample = A_1⁻¹ X with X = cameraFromGripper.
    const Rigid3 expectedY = scene.samples[0].cameraFromTarget.inverse() * x.inverse();
    ASSERT_EQ(report->targetFromGripper.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
      ASSERT_TRUE(report->handEye.results[i].ok) << report->handEye.results[i].error;
      EXPECT_LT((report->targetFromGripper[i].matrix() - expectedY.matrix()).norm(), 1e-8) << i;
      EXPECT_LT((report->handEye.results[i].world.matrix() - scene.baseFromTarget.matrix()).norm(),
                1e-8);
    }
    EXPECT_EQ(report->firstSampleId, "s1");
    // Lines of sight: the projection of a target point, seen from the gripper frame, passes
    // through that point expressed in the gripper frame.
    const Eigen::Vector3d pointInTarget(0.03, -0.02, 0.0);
    const Eigen::Vector3d h = samples[0].projection * pointInTarget.homogeneous();
    const Line3 line =
        lineOfSightInGripper(samples[0].projection, expectedY, h(0) / h(2), h(1) / h(2));
    const Eigen::Vector3d pointInGripper = expectedY.inverse() * pointInTarget;
    const Eigen::Vector3d d = pointInGripper - line.point;
    EXPECT_LT((d - d.dot(line.direction) * line.direction).norm(), 1e-9);
  }
}

TEST(ProjectionHandEye, RefusesBadMatricesAndEyeToHand) {
  std::vector<ProjectionSample> samples(3);
  for (auto& s : samples) s.projection.setZero();
  auto r = solveProjectionHandEye(samples, HandEyeOptions{});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.status().code(), StatusCode::InvalidInput);
  HandEyeOptions o;
  o.setup = Setup::EyeToHand;
  r = solveProjectionHandEye(samples, o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("eye-in-hand"), std::string::npos);
}
