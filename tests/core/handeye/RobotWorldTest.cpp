// AX = ZB (thesis section 2.10): both methods, both setups, Z and A near π.
#include "SyntheticScene.h"
#include "handeye/RobotWorld.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace hew;
using namespace hew::handeye;
using hew::geometry::Rigid3;

namespace {
constexpr double kPi = std::numbers::pi;

void expectRecovered(const RobotWorldReport& report, const Rigid3& handEye, const Rigid3& world,
                     bool inHand, double tol) {
  ASSERT_EQ(report.results.size(), 2u);
  for (const auto& r : report.results) {
    ASSERT_TRUE(r.ok) << robotWorldMethodName(r.method) << ": " << r.error;
    const Rigid3& he = r.handEye;
    const Rigid3& w = r.world;
    EXPECT_LT((he.matrix() - handEye.matrix()).norm(), tol) << robotWorldMethodName(r.method);
    EXPECT_LT((w.matrix() - world.matrix()).norm(), tol) << robotWorldMethodName(r.method);
    EXPECT_LT(r.axzb.translationMMax, tol);
    EXPECT_LT(r.spread.translationMMax, tol);
  }
}
}  // namespace

TEST(RobotWorld, NoiseFreeEyeInHandIncludingZAtHalfATurn) {
  std::mt19937 rng(101);
  for (int trial = 0; trial < 30; ++trial) {
    const Rigid3 gripperFromCamera = synth::randomRigid(rng, kPi, 0.1);
    auto scene = synth::makeScene(rng, 4 + trial % 8, gripperFromCamera);
    if (trial % 3 == 0) {
      // base_from_target rotating by π (as in the ViSP eye-in-hand set): z0 = 0.
      scene.baseFromTarget =
          Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d(1, -1, 0.01), kPi),
                 Eigen::Vector3d(0.54, 0.12, 0.09));
      for (auto& s : scene.samples)
        s.baseFromGripper =
            scene.baseFromTarget * s.cameraFromTarget.inverse() * gripperFromCamera.inverse();
    }
    auto report = solveRobotWorld(scene.samples, RobotWorldOptions{});
    ASSERT_TRUE(report) << report.status().toString();
    expectRecovered(*report, gripperFromCamera, scene.baseFromTarget, true, 1e-9);
  }
}

TEST(RobotWorld, CameraRotationsNearHalfATurn) {
  // a0 = cos(θ_A/2) ≈ 0 for camera rotations near π: the pre-rotation keeps the linear
  // method usable.
  std::mt19937 rng(103);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20; ++trial) {
    const Rigid3 gripperFromCamera = synth::randomRigid(rng, kPi, 0.1);
    const Rigid3 baseFromTarget = synth::randomRigid(rng, kPi, 0.6);
    std::vector<PoseSample> samples;
    for (int i = 0; i < 7; ++i) {
      const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const Rigid3 cameraFromTarget(
          geometry::rotationFromAxisAngle(axis, i == 3 ? kPi : kPi - 0.01 * i),
          Eigen::Vector3d(0.1 * g(rng), 0.1 * g(rng), 0.6));
      samples.push_back({std::to_string(i),
                         baseFromTarget * cameraFromTarget.inverse() * gripperFromCamera.inverse(),
                         cameraFromTarget});
    }
    auto report = solveRobotWorld(samples, RobotWorldOptions{});
    ASSERT_TRUE(report) << report.status().toString();
    expectRecovered(*report, gripperFromCamera, baseFromTarget, true, 1e-8);
  }
}

TEST(RobotWorld, EyeToHandSceneWithoutUserInversion) {
  // Camera fixed in the cell, target on the flange: the user gives base_from_gripper and
  // camera_from_target as measured and gets base_from_camera and gripper_from_target.
  std::mt19937 rng(107);
  for (int trial = 0; trial < 20; ++trial) {
    const Rigid3 baseFromCamera(geometry::rotationFromAxisAngle(Eigen::Vector3d(0.2, 1, 0.1), 2.4),
                                Eigen::Vector3d(1.2, -0.3, 0.9));
    const Rigid3 gripperFromTarget = synth::randomRigid(rng, kPi, 0.08);
    std::vector<PoseSample> samples;
    for (int i = 0; i < 9; ++i) {
      const Rigid3 baseFromGripper =
          synth::randomRigid(rng, 1.5, 0.3) *
          Rigid3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.5, 0, 0.4));
      samples.push_back({std::to_string(i), baseFromGripper,
                         baseFromCamera.inverse() * baseFromGripper * gripperFromTarget});
    }
    RobotWorldOptions o;
    o.setup = Setup::EyeToHand;
    auto report = solveRobotWorld(samples, o);
    ASSERT_TRUE(report) << report.status().toString();
    expectRecovered(*report, baseFromCamera, gripperFromTarget, false, 1e-9);
  }
}

TEST(RobotWorld, QuaternionSignsAreChosenPerSample) {
  // Without a per-sample sign choice, q_A q_X = −q_Z q_B samples break the linear system;
  // with arbitrary rotations about half of them are of that kind.
  std::mt19937 rng(109);
  const Rigid3 gripperFromCamera = synth::randomRigid(rng, kPi, 0.1);
  const auto scene = synth::makeScene(rng, 12, gripperFromCamera);
  std::vector<Rigid3> a, b;
  for (const auto& s : scene.samples) {
    a.push_back(s.cameraFromTarget.inverse());
    b.push_back(s.baseFromGripper);
  }
  // A rough first estimate (5° and 2 cm off) is enough to choose the signs.
  const Rigid3 off(geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 2, 3), 5.0 * kPi / 180.0),
                   Eigen::Vector3d(0.02, 0, 0));
  auto r = detail::solveZhuangLinear(a, b, off * gripperFromCamera.inverse(),
                                     scene.baseFromTarget.inverse() * off);
  ASSERT_TRUE(r) << r.status().toString();
  EXPECT_LT((r->x.matrix() - gripperFromCamera.inverse().matrix()).norm(), 1e-9);
  EXPECT_LT((r->z.matrix() - scene.baseFromTarget.inverse().matrix()).norm(), 1e-9);
}

TEST(RobotWorld, NoisyDataUncertaintyAndDegenerateInput) {
  std::mt19937 rng(113);
  std::normal_distribution<double> g;
  const Rigid3 gripperFromCamera = synth::randomRigid(rng, kPi, 0.1);
  auto scene = synth::makeScene(rng, 15, gripperFromCamera);
  for (auto& s : scene.samples)
    s.cameraFromTarget = Rigid3(
        geometry::rotationFromRotationVector(0.002 * Eigen::Vector3d(g(rng), g(rng), g(rng))) *
            s.cameraFromTarget.rotation(),
        s.cameraFromTarget.translation() + 0.001 * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  auto report = solveRobotWorld(scene.samples, RobotWorldOptions{});
  ASSERT_TRUE(report) << report.status().toString();
  const auto& nl = report->results[1];
  ASSERT_TRUE(nl.ok && nl.uncertaintyHandEye.available && nl.uncertaintyWorld.available)
      << nl.uncertaintyHandEye.note;
  EXPECT_LT(synth::rotationErrorDeg(nl.handEye, gripperFromCamera),
            6 * nl.uncertaintyHandEye.rotationDeg);
  EXPECT_LT(synth::translationError(nl.handEye, gripperFromCamera),
            6 * nl.uncertaintyHandEye.translationM);
  EXPECT_LT(synth::translationError(nl.world, scene.baseFromTarget),
            6 * nl.uncertaintyWorld.translationM);
  EXPECT_GT(nl.axzb.rotationDegMean, 0.0);
  // Degenerate: two samples.
  scene.samples.resize(2);
  auto bad = solveRobotWorld(scene.samples, RobotWorldOptions{});
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.status().code(), StatusCode::Degenerate);
}
