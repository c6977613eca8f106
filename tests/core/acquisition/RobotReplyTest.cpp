// The robot pose protocol's lines: every convention, error replies and malformed lines.
#include "acquisition/RobotReply.h"
#include "geometry/Rotation.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace hew;
using namespace hew::acquisition;

namespace {

geometry::Rigid3 samplePose() {
  return {geometry::rotationFromAxisAngle(Eigen::Vector3d(0.3, -0.5, 0.8).normalized(), 2.1),
          Eigen::Vector3d(0.41, -0.12, 0.53)};
}

std::string matrixLine(const geometry::Rigid3& t, double scale, const std::string& units) {
  nlohmann::json j;
  auto v = t.toRowMajor();
  v[3] *= scale;
  v[7] *= scale;
  v[11] *= scale;
  j["base_from_gripper"] = v;
  j["units"] = units;
  j["id"] = 4;
  j["stamp"] = 12.5;
  j["status"] = "ok";
  return j.dump();
}

void expectSame(const geometry::Rigid3& a, const geometry::Rigid3& b, double tol = 1e-9) {
  EXPECT_LT((a.matrix() - b.matrix()).norm(), tol);
}

}  // namespace

TEST(RobotReply, RequestLine) { EXPECT_EQ(poseRequestLine(7), "{\"get\":\"pose\",\"id\":7}\n"); }

TEST(RobotReply, MatrixInMetresAndMillimetres) {
  const auto t = samplePose();
  auto r = parseRobotReply(matrixLine(t, 1.0, "m"), {});
  ASSERT_TRUE(r.hasValue()) << r.status().toString();
  EXPECT_FALSE(r->isError);
  ASSERT_TRUE(r->id.has_value());
  EXPECT_EQ(*r->id, 4u);
  EXPECT_EQ(r->pose.status, "ok");
  ASSERT_TRUE(r->pose.robotStampS.has_value());
  EXPECT_DOUBLE_EQ(*r->pose.robotStampS, 12.5);
  expectSame(r->pose.baseFromGripper, t);
  auto mm = parseRobotReply(matrixLine(t, 1000.0, "mm"), {});
  ASSERT_TRUE(mm.hasValue()) << mm.status().toString();
  expectSame(mm->pose.baseFromGripper, t, 1e-9);
  // The client's convention flags do not apply to a base_from_gripper 4x4.
  session::RobotPoseFormat inverted;
  inverted.direction = session::PoseDirection::GripperFromBase;
  inverted.rotation = session::RotationFormat::EulerZyxDeg;
  auto same = parseRobotReply(matrixLine(t, 1.0, "m"), inverted);
  ASSERT_TRUE(same.hasValue());
  expectSame(same->pose.baseFromGripper, t);
}

TEST(RobotReply, PoseNumbersFollowTheFlags) {
  const auto t = samplePose();
  const Eigen::Vector3d rv = geometry::rotationVectorFromRotation(t.rotation());
  const Eigen::Vector3d p = t.translation();
  // UR: x y z rx ry rz in metres, flags sent by the server.
  nlohmann::json ur = {{"pose", {p.x(), p.y(), p.z(), rv.x(), rv.y(), rv.z()}},
                       {"rotation", "rotvec"},
                       {"units", "m"}};
  auto r = parseRobotReply(ur.dump(), {});
  ASSERT_TRUE(r.hasValue()) << r.status().toString();
  expectSame(r->pose.baseFromGripper, t, 1e-9);
  // The same numbers with the flags given by the client (--preset ur).
  nlohmann::json bare = {{"pose", {p.x(), p.y(), p.z(), rv.x(), rv.y(), rv.z()}}};
  auto preset = session::RobotPoseFormat::preset("ur");
  ASSERT_TRUE(preset.hasValue());
  r = parseRobotReply(bare.dump(), *preset);
  ASSERT_TRUE(r.hasValue()) << r.status().toString();
  expectSame(r->pose.baseFromGripper, t, 1e-9);
  // gripper_from_base in mm, quaternion xyzw.
  const geometry::Rigid3 inv = t.inverse();
  const Eigen::Vector4d q = inv.quaternionXyzw();
  nlohmann::json gfb = {{"pose",
                         {1e3 * inv.translation().x(), 1e3 * inv.translation().y(),
                          1e3 * inv.translation().z(), q[0], q[1], q[2], q[3]}},
                        {"units", "mm"},
                        {"direction", "gripper_from_base"},
                        {"rotation", "quaternion-xyzw"}};
  r = parseRobotReply(gfb.dump(), {});
  ASSERT_TRUE(r.hasValue()) << r.status().toString();
  expectSame(r->pose.baseFromGripper, t, 1e-9);
}

TEST(RobotReply, ErrorReplies) {
  auto r = parseRobotReply(R"({"id":3,"error":"robot not homed"})", {});
  ASSERT_TRUE(r.hasValue());
  EXPECT_TRUE(r->isError);
  EXPECT_EQ(r->error, "robot not homed");
  EXPECT_EQ(*r->id, 3u);
}

TEST(RobotReply, MalformedLinesAreClearErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"this is not JSON {", "not JSON"},
      {"[1,2,3]", "not a JSON object"},
      {R"({"status":"ok"})", "no \"base_from_gripper\""},
      {R"({"base_from_gripper":[1,0,0,0, 0,1,0,0, 0,0,1,0]})", "16 numbers"},
      {R"({"base_from_gripper":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,"x"]})", "non-number"},
      {R"({"base_from_gripper":[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]})", "rigid"},
      {R"({"base_from_gripper":"identity"})", "array"},
      {R"({"base_from_gripper":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1],"units":"inch"})", "\"units\""},
      {R"({"pose":[1,2,3,0,0,0],"rotation":"wobble"})", "\"rotation\""},
      {R"({"pose":[1,2,3,0,0,0],"preset":"acme"})", "acme"},
      {R"({"pose":[1,2,3]})", "columns"},
      {R"({"id":-1,"pose":[1,2,3,0,0,0,1]})", "\"id\""},
      {R"({"pose":[1,2,3,0,0,0,1],"stamp":"noon"})", "\"stamp\""},
  };
  for (const auto& [line, what] : cases) {
    auto r = parseRobotReply(line, {});
    ASSERT_FALSE(r.hasValue()) << line;
    EXPECT_EQ(r.status().code(), StatusCode::InvalidInput) << line;
    EXPECT_NE(r.status().message().find(what), std::string::npos)
        << line << " -> " << r.status().message();
    EXPECT_NE(r.status().message().find("malformed"), std::string::npos) << r.status().message();
  }
}

// Before: a finite but absurd reply (1e308 m) was recorded like any pose (review 2.4).
TEST(RobotReply, AbsurdTranslationIsRefusedWithItsUnit) {
  const geometry::Rigid3 t = samplePose();  // |t| = 0.68 m, scaled below
  for (const double far : {1e308, 1e5, 150.0}) {
    auto r = parseRobotReply(matrixLine(t, far, "m"), {});
    ASSERT_FALSE(r.hasValue()) << far;
    // Beyond 1 km the shared pose reader refuses it first (session/SessionJson), from 100 m to
    // 1 km the robot client does; both name the distance with its unit.
    EXPECT_NE(r.status().message().find(far < 1000.0 ? " m is beyond 100 m" : " m is beyond 1 km"),
              std::string::npos)
        << r.status().message();
  }
  EXPECT_TRUE(parseRobotReply(matrixLine(t, 100.0, "m"), {}).hasValue());  // 68 m away
}
