// Manual entry: a pasted pose in the session's convention or as a 4x4.
#include "acquisition/ManualRobot.h"
#include "geometry/Rotation.h"

#include <gtest/gtest.h>

using namespace hew;
using namespace hew::acquisition;

TEST(ManualRobot, NoPoseYetIsAnError) {
  ManualRobot r;
  auto p = r.currentPose();
  ASSERT_FALSE(p.hasValue());
  EXPECT_NE(p.status().message().find("no robot pose entered"), std::string::npos);
  EXPECT_NE(r.status().find("no pose"), std::string::npos);
  EXPECT_TRUE(r.connected());
  EXPECT_EQ(r.uri(), "manual");
}

TEST(ManualRobot, KukaPresetAndMatrixPaste) {
  auto kuka = session::RobotPoseFormat::preset("kuka");
  ASSERT_TRUE(kuka.hasValue());
  ManualRobot r(*kuka);
  // X Y Z A B C (mm, deg), R = Rz(A) Ry(B) Rx(C).
  ASSERT_TRUE(r.setPoseText("X 512.5, Y -20.0, Z 300.25, A 90, B 0, C 180").isOk() ==
              false);  // words are refused
  ASSERT_TRUE(r.setPoseText("512.5, -20.0, 300.25, 90, 0, 180").isOk());
  auto p = r.currentPose();
  ASSERT_TRUE(p.hasValue());
  const Eigen::Matrix3d expected =
      geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), M_PI / 2) *
      geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitX(), M_PI);
  EXPECT_LT((p->baseFromGripper.rotation() - expected).norm(), 1e-12);
  EXPECT_LT((p->baseFromGripper.translation() - Eigen::Vector3d(0.5125, -0.02, 0.30025)).norm(),
            1e-12);
  // 16 numbers are a row-major 4x4 (in the format's units: mm here).
  ASSERT_TRUE(r.setPoseText("[[1 0 0 100] [0 1 0 200] [0 0 1 300] [0 0 0 1]]").isOk());
  p = r.currentPose();
  ASSERT_TRUE(p.hasValue());
  EXPECT_LT((p->baseFromGripper.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-12);
}

TEST(ManualRobot, BadPastesChangeNothing) {
  ManualRobot r;  // x y z qx qy qz qw, metres
  ASSERT_TRUE(r.setPoseText("0.1 0.2 0.3 0 0 0 1").isOk());
  const Status count = r.setPoseText("0.1 0.2 0.3");
  EXPECT_FALSE(count.isOk());
  EXPECT_NE(count.message().find("3 numbers"), std::string::npos) << count.message();
  const Status norm = r.setPoseText("0.1 0.2 0.3 0 0 0 2");
  EXPECT_FALSE(norm.isOk());
  EXPECT_NE(norm.message().find("quaternion"), std::string::npos) << norm.message();
  const Status token = r.setPoseText("0.1 0.2 zero 0 0 0 1");
  EXPECT_NE(token.message().find("'zero'"), std::string::npos) << token.message();
  auto p = r.currentPose();
  ASSERT_TRUE(p.hasValue());
  EXPECT_LT((p->baseFromGripper.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-15);
}
