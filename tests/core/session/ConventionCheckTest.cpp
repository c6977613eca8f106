// The convention check names the usual input mistake when the data as given fit badly
// (issue 17), and stays silent on good data.
#include "HandEyeProtocol.h"
#include "geometry/Units.h"
#include "session/ConventionCheck.h"

#include <gtest/gtest.h>

#include <functional>

namespace hew::session {
namespace {

using geometry::Rigid3;
using handeye::PoseSample;
using handeye::Setup;

constexpr double kSigmaRotation = 0.05 * geometry::kRadPerDeg;
constexpr double kSigmaTranslation = 0.0005;

// Camera poses as a PnP gives them: the target 0.3–0.7 m in front, tilted up to 45°; the robot
// pose follows from the two constant transforms. Eye-in-hand: the camera 5–20 cm from the
// flange, the target 0.2–0.8 m from the base; eye-to-hand: the camera 0.5–0.9 m from the base,
// the target 5–12 cm from the flange.
std::vector<PoseSample> scene(unsigned seed, Setup setup, int n = 12) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> lateral(-0.1, 0.1), depth(0.3, 0.7);
  const double deg = geometry::kRadPerDeg;
  const bool inHand = setup == Setup::EyeInHand;
  const Rigid3 handEye = inHand ? protocol::randomPose(rng, 10 * deg, 50 * deg, 0.05, 0.2)
                                : protocol::randomPose(rng, 10 * deg, 170 * deg, 0.5, 0.9);
  const Rigid3 world = inHand ? protocol::randomPose(rng, 10 * deg, 170 * deg, 0.2, 0.8)
                              : protocol::randomPose(rng, 10 * deg, 50 * deg, 0.05, 0.12);
  auto noise = [&](double sigma) {
    return Eigen::Vector3d(sigma * g(rng), sigma * g(rng), sigma * g(rng));
  };
  std::vector<PoseSample> out;
  for (int i = 0; i < n; ++i) {
    const Rigid3 tilt = protocol::randomPose(rng, 5 * deg, 45 * deg, 0.0, 0.0);
    const Rigid3 cameraFromTarget(tilt.rotation(),
                                  Eigen::Vector3d(lateral(rng), lateral(rng), depth(rng)));
    // eye-in-hand: B X A = Z; eye-to-hand: A = C⁻¹ B G.
    const Rigid3 baseFromGripper = inHand ? world * cameraFromTarget.inverse() * handEye.inverse()
                                          : handEye * cameraFromTarget * world.inverse();
    out.push_back({"s" + std::to_string(i + 1),
                   Rigid3(baseFromGripper.rotation() *
                              geometry::rotationFromRotationVector(noise(kSigmaRotation)),
                          baseFromGripper.translation() + noise(kSigmaTranslation)),
                   Rigid3(geometry::rotationFromRotationVector(noise(kSigmaRotation)) *
                              cameraFromTarget.rotation(),
                          cameraFromTarget.translation() + noise(kSigmaTranslation))});
  }
  return out;
}

std::vector<PoseSample> eyeInHand(unsigned seed) { return scene(seed, Setup::EyeInHand); }
std::vector<PoseSample> eyeToHand(unsigned seed) { return scene(seed, Setup::EyeToHand); }

std::vector<PoseSample> changed(std::vector<PoseSample> samples,
                                const std::function<void(PoseSample&)>& f) {
  for (auto& s : samples) f(s);
  return samples;
}

// The rotation read when a file holding quaternion q as qw qx qy qz is read as qx qy qz qw.
Rigid3 readWFirstAsLast(const Rigid3& t) {
  const Eigen::Vector4d q = t.quaternionXyzw();
  return Rigid3::fromTranslationQuaternionXyzw(t.translation(), q[3], q[0], q[1], q[2]);
}

Eigen::Matrix3d axis(int i, double a) {
  return geometry::rotationFromAxisAngle(Eigen::Vector3d::Unit(i), a);
}

void expectNamed(const ConventionCheck& c, const std::string& fragment) {
  ASSERT_FALSE(c.better.empty()) << "nothing named; as given: " << c.asGiven.rotationDegRms
                                 << "° / " << c.asGiven.translationMmRms << " mm";
  EXPECT_NE(c.better.front().name.find(fragment), std::string::npos) << c.message;
  EXPECT_NE(c.message.find(fragment), std::string::npos);
  EXPECT_NE(c.message.find("Not switched"), std::string::npos);
}

TEST(ConventionCheckTest, GoodDataNameNothing) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto c = checkConventions(eyeInHand(seed), Setup::EyeInHand);
    EXPECT_TRUE(c.better.empty()) << "seed " << seed << ": " << c.message;
    EXPECT_TRUE(c.message.empty());
    const auto e = checkConventions(eyeToHand(seed), Setup::EyeToHand);
    EXPECT_TRUE(e.better.empty()) << "seed " << seed << ": " << e.message;
  }
}

TEST(ConventionCheckTest, NamesTheOtherSetupWithItsEquivalent) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto c = checkConventions(eyeToHand(seed), Setup::EyeInHand);
    expectNamed(c, "eye-to-hand setup");
    EXPECT_NE(c.better.front().equivalent.find("robot poses inverted"), std::string::npos);
    EXPECT_NE(c.message.find("--setup eye-to-hand"), std::string::npos);
    const auto d = checkConventions(eyeInHand(seed), Setup::EyeToHand);
    expectNamed(d, "eye-in-hand setup");
  }
}

TEST(ConventionCheckTest, NamesInvertedRobotPosesRatherThanTheOtherSetup) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto c = checkConventions(
        changed(eyeInHand(seed),
                [](PoseSample& s) { s.baseFromGripper = s.baseFromGripper.inverse(); }),
        Setup::EyeInHand);
    expectNamed(c, "robot poses inverted");
    EXPECT_NE(c.better.front().equivalent.find("setup"), std::string::npos) << c.message;
  }
}

TEST(ConventionCheckTest, NamesInvertedCameraPoses) {
  const auto c = checkConventions(
      changed(eyeInHand(3),
              [](PoseSample& s) { s.cameraFromTarget = s.cameraFromTarget.inverse(); }),
      Setup::EyeInHand);
  expectNamed(c, "camera poses inverted");
}

TEST(ConventionCheckTest, NamesMillimetresReadAsMetres) {
  const auto c = checkConventions(
      changed(eyeInHand(4), [](PoseSample& s) { s.baseFromGripper.translation() *= 1e3; }),
      Setup::EyeInHand);
  expectNamed(c, "robot translations in millimetres read as metres");
  EXPECT_NE(c.message.find("--units mm"), std::string::npos);
  const auto d = checkConventions(
      changed(eyeInHand(5), [](PoseSample& s) { s.cameraFromTarget.translation() *= 1e3; }),
      Setup::EyeInHand);
  expectNamed(d, "camera translations in millimetres read as metres");
}

TEST(ConventionCheckTest, NamesQuaternionOrder) {
  const auto c = checkConventions(
      changed(eyeInHand(6),
              [](PoseSample& s) { s.baseFromGripper = readWFirstAsLast(s.baseFromGripper); }),
      Setup::EyeInHand);
  expectNamed(c, "robot quaternions in w-first order");
}

TEST(ConventionCheckTest, NamesTheEulerOrderOfThePreset) {
  // The robot printed FANUC-style W P R (extrinsic x, y, z); the file was read as KUKA A B C.
  const auto truth = eyeInHand(7);
  auto read = changed(truth, [](PoseSample& s) {
    const auto rpy = geometry::rollPitchYawFromRotation(s.baseFromGripper.rotation());
    s.baseFromGripper.rotation() = axis(2, rpy.roll) * axis(1, rpy.pitch) * axis(0, rpy.yaw);
  });
  ConventionCheckOptions o;
  o.robotEuler = EulerConvention::IntrinsicZyx;
  const auto c = checkConventions(read, Setup::EyeInHand, o);
  expectNamed(c, "euler-xyz-deg order read as euler-zyx-deg");
  // Without the declared order, no Euler reading is tried (the others may still be named).
  const auto d = checkConventions(read, Setup::EyeInHand);
  for (const auto& f : d.better) EXPECT_EQ(f.name.find("euler"), std::string::npos);
}

TEST(ConventionCheckTest, RoundTripsThroughJson) {
  const auto c = checkConventions(eyeToHand(2), Setup::EyeInHand);
  ASSERT_FALSE(c.better.empty());
  const auto back = conventionCheckFromJson(conventionCheckToJson(c));
  EXPECT_EQ(back.checked, c.checked);
  EXPECT_EQ(back.message, c.message);
  ASSERT_EQ(back.better.size(), c.better.size());
  EXPECT_EQ(back.better.front().name, c.better.front().name);
  EXPECT_EQ(back.better.front().setup, c.better.front().setup);
  EXPECT_DOUBLE_EQ(back.better.front().rotationDegRms, c.better.front().rotationDegRms);
  EXPECT_TRUE(conventionCheckFromJson(nlohmann::json()).better.empty());
  EXPECT_TRUE(
      conventionCheckFromJson(nlohmann::json{{"better", 5}, {"message", 3}}).message.empty());
}

}  // namespace
}  // namespace hew::session
