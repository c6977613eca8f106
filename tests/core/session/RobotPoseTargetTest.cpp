// The suggested pose in the robot's own terms: every rotation format and vendor preset gives
// numbers that read back to the same pose (gimbal lock included), and the move from the tool's
// pose is said in tool coordinates.
#include "RigidMatchers.h"
#include "geometry/Rotation.h"
#include "session/RobotPoseTarget.h"

#include <gtest/gtest.h>

#include <random>

using namespace hew;
using namespace hew::session;

namespace {

geometry::Rigid3 randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return {geometry::rotationFromAxisAngle(Eigen::Vector3d(u(rng), u(rng), u(rng)),
                                          M_PI * std::abs(u(rng))),
          Eigen::Vector3d(u(rng), u(rng), u(rng))};
}

}  // namespace

TEST(RobotPoseTarget, EveryFormatReadsBackToThePose) {
  std::mt19937 rng(21);
  std::vector<geometry::Rigid3> poses;
  for (int i = 0; i < 200; ++i) poses.push_back(randomPose(rng));
  // Gimbal lock of both Euler conventions, and the identity.
  for (double b : {M_PI / 2, -M_PI / 2}) {
    poses.emplace_back(geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitY(), b) *
                           geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitX(), 0.3),
                       Eigen::Vector3d(0.1, 0.2, 0.3));
    poses.emplace_back(geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.4) *
                           geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitY(), b),
                       Eigen::Vector3d(0.1, 0.2, 0.3));
  }
  poses.emplace_back();
  const RotationFormat rotations[] = {
      RotationFormat::QuaternionXyzw,    RotationFormat::QuaternionWxyz,
      RotationFormat::RotationVector,    RotationFormat::EulerXyzDeg,
      RotationFormat::EulerZyxDeg,       RotationFormat::EulerIntrinsicXyzDeg,
      RotationFormat::MatrixRowMajor,    RotationFormat::Matrix4RowMajor,
      RotationFormat::Matrix4ColumnMajor};
  for (const auto rotation : rotations)
    for (const auto direction : {PoseDirection::BaseFromGripper, PoseDirection::GripperFromBase})
      for (const auto units : {LengthUnit::Metre, LengthUnit::Millimetre}) {
        RobotPoseFormat f;
        f.rotation = rotation;
        f.direction = direction;
        f.units = units;
        for (const auto& pose : poses) {
          auto back = robotPoseFromNumbers(robotPoseToNumbers(pose, f), f);
          ASSERT_TRUE(back.hasValue()) << back.status().toString();
          ASSERT_RIGID_NEAR(*back, pose, 1e-7, 1e-9) << "format " << static_cast<int>(rotation);
        }
      }
  for (const char* preset : {"ur", "kuka", "fanuc", "abb", "franka"}) {
    auto f = RobotPoseFormat::preset(preset);
    ASSERT_TRUE(f.hasValue());
    for (const auto& pose : poses) {
      auto back = robotPoseFromNumbers(robotPoseToNumbers(pose, *f), *f);
      ASSERT_TRUE(back.hasValue());
      ASSERT_RIGID_NEAR(*back, pose, 1e-7, 1e-9) << preset;
    }
  }
}

TEST(RobotPoseTarget, KukaAbcAndUrRotationVectorAsTheControllersWriteThem) {
  // A = 90° about z, then B = 0, C = 180° about x: the tool pointing down, rotated.
  const Eigen::Matrix3d r = geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), M_PI / 2) *
                            geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitX(), M_PI);
  const geometry::Rigid3 pose(r, Eigen::Vector3d(0.5, -0.1, 0.4));
  auto kuka = RobotPoseFormat::preset("kuka");
  const auto v = robotPoseToNumbers(pose, *kuka);
  EXPECT_NEAR(v[0], 500.0, 1e-9);
  EXPECT_NEAR(v[3], 90.0, 1e-9);
  EXPECT_NEAR(v[4], 0.0, 1e-9);
  EXPECT_NEAR(std::abs(v[5]), 180.0, 1e-9);
  const std::string k = describeRobotPose(pose, "kuka");
  EXPECT_NE(k.find("KUKA (X Y Z A B C): X 500.0 Y -100.0 Z 400.0 mm, A 90.00 B"), std::string::npos)
      << k;
  const std::string ur = describeRobotPose(pose, "ur");
  const Eigen::Vector3d w = geometry::rotationVectorFromRotation(r);
  EXPECT_NE(ur.find("x 500.0 y -100.0 z 400.0 mm"), std::string::npos) << ur;
  char rx[32];
  std::snprintf(rx, sizeof rx, "rx %.4f", w.x());
  EXPECT_NE(ur.find(rx), std::string::npos) << ur;
  EXPECT_NE(describeRobotPose(pose, "").find("base_from_gripper: x 500.0"), std::string::npos);
}

TEST(RobotPoseTarget, TheMoveIsSaidInToolCoordinates) {
  std::mt19937 rng(4);
  const geometry::Rigid3 current = randomPose(rng);
  // 25° about the tool's own Y after a move of (12, −40, 5) mm along the tool's axes.
  const geometry::Rigid3 move(
      geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitY(), 25.0 * M_PI / 180.0),
      Eigen::Vector3d(0.012, -0.040, 0.005));
  const std::string text = describeToolMove(current, current * move);
  EXPECT_EQ(text,
            "in tool coordinates: move x +12.0 y -40.0 z +5.0 mm, then rotate 25.0° about tool "
            "(+0.00, +1.00, +0.00) (≈ +Y)");
  EXPECT_EQ(describeToolMove(current, current), "already there");
}
