// Robot pose conventions: every preset and rotation format on a known pose.
#include "geometry/Rotation.h"
#include "session/RobotPoseFormat.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

using namespace hew;
using namespace hew::session;

namespace {
constexpr double kPi = std::numbers::pi;
Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double deg) {
  return geometry::rotationFromAxisAngle(axis, deg * kPi / 180.0);
}
void expectPose(const Expected<geometry::Rigid3>& p, const Eigen::Matrix3d& r,
                const Eigen::Vector3d& t) {
  ASSERT_TRUE(p) << p.status().message();
  EXPECT_LT((p->rotation() - r).norm(), 1e-9);
  EXPECT_LT((p->translation() - t).norm(), 1e-12);
}
const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                      Z = Eigen::Vector3d::UnitZ();
}  // namespace

TEST(RobotPoseFormat, UrRotationVectorInMetres) {
  const auto f = RobotPoseFormat::preset("ur");
  ASSERT_TRUE(f);
  // UR pendant: p[0.4, -0.1, 0.3, 0, 0, 1.5708]: 90° about z.
  expectPose(robotPoseFromNumbers({0.4, -0.1, 0.3, 0.0, 0.0, kPi / 2}, *f), rot(Z, 90),
             {0.4, -0.1, 0.3});
}

TEST(RobotPoseFormat, KukaAbcIsIntrinsicZyxInMillimetres) {
  const auto f = RobotPoseFormat::preset("kuka");
  ASSERT_TRUE(f);
  // A = 90 (about Z), B = 0, C = 180 (about X): R = Rz(90)·Rx(180).
  expectPose(robotPoseFromNumbers({500, 0, 800, 90, 0, 180}, *f), rot(Z, 90) * rot(X, 180),
             {0.5, 0.0, 0.8});
  expectPose(robotPoseFromNumbers({0, 0, 0, 10, 20, 30}, *f), rot(Z, 10) * rot(Y, 20) * rot(X, 30),
             {0, 0, 0});
}

TEST(RobotPoseFormat, FanucWprIsExtrinsicXyzInMillimetres) {
  const auto f = RobotPoseFormat::preset("fanuc");
  ASSERT_TRUE(f);
  // W about fixed X first, then P about fixed Y, then R about fixed Z: R = Rz(R)·Ry(P)·Rx(W).
  expectPose(robotPoseFromNumbers({100, 200, 300, 180, 0, 0}, *f), rot(X, 180), {0.1, 0.2, 0.3});
  expectPose(robotPoseFromNumbers({0, 0, 0, 10, 20, 30}, *f), rot(Z, 30) * rot(Y, 20) * rot(X, 10),
             {0, 0, 0});
}

TEST(RobotPoseFormat, AbbQuaternionWFirstInMillimetres) {
  const auto f = RobotPoseFormat::preset("abb");
  ASSERT_TRUE(f);
  // robtarget [[600,0,500],[0.7071068,0,0.7071068,0]]: 90° about y.
  expectPose(robotPoseFromNumbers({600, 0, 500, std::sqrt(0.5), 0, std::sqrt(0.5), 0}, *f),
             rot(Y, 90), {0.6, 0.0, 0.5});
}

TEST(RobotPoseFormat, FrankaOTEEColumnMajor) {
  const auto f = RobotPoseFormat::preset("franka");
  ASSERT_TRUE(f);
  // O_T_EE of a flange pointing down (180° about x) at (0.3, 0, 0.5): column-major.
  const std::vector<double> oTEE = {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0.3, 0, 0.5, 1};
  expectPose(robotPoseFromNumbers(oTEE, *f), rot(X, 180), {0.3, 0.0, 0.5});
  // The same numbers read row-major are not a rigid transform: a clear message.
  RobotPoseFormat rowMajor = *f;
  rowMajor.rotation = RotationFormat::Matrix4RowMajor;
  auto wrong = robotPoseFromNumbers(oTEE, rowMajor);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.status().message().find("column-major"), std::string::npos)
      << wrong.status().message();
}

TEST(RobotPoseFormat, DirectionAndOtherFormats) {
  RobotPoseFormat f;
  f.direction = PoseDirection::GripperFromBase;
  const geometry::Rigid3 baseFromGripper(rot(Eigen::Vector3d(1, 2, 3).normalized(), 40),
                                         Eigen::Vector3d(0.1, 0.2, 0.3));
  const geometry::Rigid3 g = baseFromGripper.inverse();
  const Eigen::Vector4d q = g.quaternionXyzw();
  expectPose(robotPoseFromNumbers({g.translation().x(), g.translation().y(), g.translation().z(),
                                   q(0), q(1), q(2), q(3)},
                                  f),
             baseFromGripper.rotation(), baseFromGripper.translation());
  f.direction = PoseDirection::BaseFromGripper;
  f.rotation = RotationFormat::EulerIntrinsicXyzDeg;
  expectPose(robotPoseFromNumbers({0, 0, 0, 10, 20, 30}, f), rot(X, 10) * rot(Y, 20) * rot(Z, 30),
             {0, 0, 0});
  f.rotation = RotationFormat::MatrixRowMajor;
  const Eigen::Matrix3d r = rot(Y, 30);
  expectPose(robotPoseFromNumbers({1, 2, 3, r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2),
                                   r(2, 0), r(2, 1), r(2, 2)},
                                  f),
             r, {1, 2, 3});
  EXPECT_FALSE(RobotPoseFormat::preset("motoman"));
}

TEST(RobotPoseFormat, ReadsAFileAndReportsTheBadLine) {
  const auto dir = std::filesystem::temp_directory_path() / "hew-robot-pose-format";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "kuka.csv")
      << "id,x,y,z,a,b,c\np1,500,0,800,90,0,180\np2,400,100,700,0,90,0\n";
  auto f = RobotPoseFormat::preset("kuka");
  auto poses = readRobotPoses((dir / "kuka.csv").string(), *f);
  ASSERT_TRUE(poses) << poses.status().message();
  ASSERT_EQ(poses->size(), 2u);
  EXPECT_NEAR((*poses)[1].pose.translation().y(), 0.1, 1e-15);
  std::ofstream(dir / "bad.csv") << "id,x,y,z,a,b,c\np1,500,0,800,90,0\n";
  auto bad = readRobotPoses((dir / "bad.csv").string(), *f);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.status().message().find("line 2"), std::string::npos);
}
