#include "geometry/Rotation.h"
#include "selfcalib/SelfCalibration.h"
#include "selfcalib/SyntheticScene.h"
#include "selfcalib/Uniqueness.h"

#include <gtest/gtest.h>

#include <random>

namespace hew::selfcalib {
namespace {

TEST(Uniqueness, GeneralMotionsAccepted) {
  const SyntheticScene s = makeScene({});
  UniquenessReport r;
  EXPECT_TRUE(checkUniqueness(s.gripperMotions, {}, &r).isOk());
  EXPECT_GT(r.axisSpreadDeg, 5.0);
  EXPECT_GT(r.largestPitchM, 0.002);
}

TEST(Uniqueness, TwoEqualMotionsGiveTheirAxisAngle) {
  // Two 30° motions about axes 40° apart: the weighted spread is exactly 40°.
  const Eigen::Vector3d a = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d b =
      geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitX(), 40.0 * M_PI / 180.0) * a;
  const std::vector<geometry::Rigid3> m = {
      {geometry::rotationFromAxisAngle(a, 0.5), Eigen::Vector3d(0, 0, 0.1)},
      {geometry::rotationFromAxisAngle(b, 0.5), Eigen::Vector3d(0.1, 0, 0)}};
  EXPECT_NEAR(analyseMotions(m, {}).axisSpreadDeg, 40.0, 1e-9);
  EXPECT_NEAR(analyseMotions(m, {}).largestPitchM, 0.1, 1e-12);
}

TEST(Uniqueness, SmallWiggleDoesNotRescueParallelAxes) {
  // Large rotations about z and one 3° rotation about x: the largest pairwise axis angle is
  // 90°, but the data hardly determine a second axis.
  const std::vector<geometry::Rigid3> m = {
      {geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 1.0), Eigen::Vector3d(0, 0, 0.1)},
      {geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), -1.2),
       Eigen::Vector3d(0.1, 0, 0.05)},
      {geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitX(), 3.0 * M_PI / 180.0),
       Eigen::Vector3d(0.1, 0, 0)}};
  const Status st = checkUniqueness(m, {});
  EXPECT_EQ(st.code(), StatusCode::Degenerate);
  EXPECT_NE(st.message().find("condition i"), std::string::npos) << st.message();
}

// Review D3 for self-calibration: robot motions all about one axis with 0.05° of noise on
// each pose, half of them 0.5–2° small (their axes mostly noise). The weighted axes (eq. 3.9
// weighs a motion by (2 sin θ/2)²) stay within the 5° of condition i in every trial, where the
// largest angle between two axes above 0.5° would open to tens of degrees.
TEST(Uniqueness, NoisyOneAxisMotionsAreRefusedInEveryTrial) {
  std::mt19937 rng(17);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double sigma = 0.05 * M_PI / 180.0;
  // The return type is spelled out: `auto` would return Eigen's product expression, which
  // refers to the temporary rotation and dangles (a Debug build then saw 20° "noise").
  auto noisy = [&](const Eigen::Matrix3d& r) -> Eigen::Matrix3d {
    const Eigen::Vector3d w(g(rng) * sigma, g(rng) * sigma, g(rng) * sigma);
    return geometry::rotationFromAxisAngle(w.normalized(), w.norm()) * r;
  };
  int refused = 0;
  for (int t = 0; t < 1000; ++t) {
    const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    std::vector<geometry::Rigid3> motions;
    for (int i = 0; i < 8; ++i) {
      const double angle =
          i % 2 == 0 ? (0.5 + 1.5 * u(rng)) * M_PI / 180.0 : (20.0 + 160.0 * u(rng)) * M_PI / 180.0;
      // B_1i = B_1⁻¹ B_i: the noise of both poses.
      motions.push_back({noisy(noisy(geometry::rotationFromAxisAngle(axis, angle))),
                         Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.05 + 0.1 * u(rng))});
    }
    const Status st = checkUniqueness(motions, {});
    if (st.code() == StatusCode::Degenerate &&
        st.message().find("condition i)") != std::string::npos)
      ++refused;
  }
  EXPECT_EQ(refused, 1000);
}

TEST(Uniqueness, ParallelAxesRefusedWithTheMotionToAdd) {
  SceneOptions o;
  o.motions = SceneMotions::ParallelAxes;
  const SyntheticScene s = makeScene(o);
  const Status st = checkUniqueness(s.gripperMotions, {});
  ASSERT_EQ(st.code(), StatusCode::Degenerate);
  EXPECT_NE(st.message().find("rotation axes of all motions are within"), std::string::npos)
      << st.message();
  EXPECT_NE(st.message().find("add a motion that rotates the gripper about"), std::string::npos)
      << st.message();
}

TEST(Uniqueness, ZeroPitchRefusedWithTheMotionToAdd) {
  SceneOptions o;
  o.motions = SceneMotions::Spherical;
  const SyntheticScene s = makeScene(o);
  UniquenessReport r;
  const Status st = checkUniqueness(s.gripperMotions, {}, &r);
  ASSERT_EQ(st.code(), StatusCode::Degenerate) << r.largestPitchM;
  EXPECT_TRUE(r.axesDiffer);
  EXPECT_NE(st.message().find("orthogonal to its rotation axis"), std::string::npos)
      << st.message();
  EXPECT_NE(st.message().find("translating the gripper along that axis"), std::string::npos)
      << st.message();
}

TEST(Uniqueness, ControllerRefusesBothDegenerateSets) {
  for (SceneMotions kind : {SceneMotions::ParallelAxes, SceneMotions::Spherical}) {
    SceneOptions so;
    so.motions = kind;
    const SyntheticScene s = makeScene(so);
    SelfCalibOptions o;
    o.initialIntrinsics = tab31Initialisation();
    NullProgress progress;
    auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
    ASSERT_FALSE(r.hasValue());
    EXPECT_EQ(r.status().code(), StatusCode::Degenerate);
    EXPECT_NE(r.status().message().find("uniqueness (thesis §3.4.1"), std::string::npos)
        << r.status().message();
  }
}

}  // namespace
}  // namespace hew::selfcalib
