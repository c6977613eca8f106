// Property tests of the rotation parametrisations (thesis section 1.2–1.3): round trips over
// thousands of random rotations, with the angles 0, 1e-9, π − 1e-9 and π included exactly.
#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>
#include <vector>

using namespace hew::geometry;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<std::pair<Eigen::Vector3d, double>> axisAngleCases(int randomCount) {
  std::mt19937 rng(1234);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, kPi);
  std::vector<std::pair<Eigen::Vector3d, double>> cases;
  const std::vector<double> special = {0.0, 1e-9, 1e-6, kPi / 2, kPi - 1e-6, kPi - 1e-9, kPi};
  std::vector<Eigen::Vector3d> specialAxes = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                              Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ(),
                                              Eigen::Vector3d(1, 1, 1).normalized()};
  for (int i = 0; i < 20; ++i)
    specialAxes.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  for (double a : special)
    for (const auto& n : specialAxes) cases.emplace_back(n, a);
  for (int i = 0; i < randomCount; ++i)
    cases.emplace_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized(), u(rng));
  return cases;
}

}  // namespace

TEST(Rotation, RodriguesIsARotationAndRotatesAboutTheAxis) {
  for (const auto& [n, a] : axisAngleCases(2000)) {
    const Eigen::Matrix3d r = rotationFromAxisAngle(n, a);
    EXPECT_TRUE(isRotation(r, 1e-12));
    EXPECT_LT((r * n - n).norm(), 1e-14);
    EXPECT_NEAR(rotationAngle(r), a, 1e-12);
  }
}

TEST(Rotation, AxisAngleRoundTrip) {
  for (const auto& [n, a] : axisAngleCases(5000)) {
    const Eigen::Matrix3d r = rotationFromAxisAngle(n, a);
    const AxisAngle back = axisAngleFromRotation(r);
    EXPECT_NEAR(back.angle, a, 1e-12) << "angle " << a;
    EXPECT_NEAR(back.axis.norm(), 1.0, 1e-14);
    // The matrix round trip holds everywhere, including θ = π and θ = 0.
    EXPECT_LT((rotationFromAxisAngle(back) - r).norm(), 1e-13) << "angle " << a;
    if (a > 1e-9 && a < kPi - 1e-6) {
      // Away from π the axis is unique (θ in [0, π]); near θ = 0 precision degrades as 1/θ.
      EXPECT_LT((back.axis - n).norm(), 1e-12 / std::min(1.0, a)) << "angle " << a;
    } else if (a >= kPi - 1e-6) {
      EXPECT_GT(std::abs(back.axis.dot(n)), 1.0 - 1e-12);
    }
  }
}

TEST(Rotation, AtPiTheLargestAxisComponentIsPositive) {
  // sgn(0) = +1: at θ = π exactly both ±n describe R; we return a definite one.
  const Eigen::Vector3d n = Eigen::Vector3d(-0.2, 0.9, -0.3).normalized();
  const AxisAngle aa = axisAngleFromRotation(rotationFromAxisAngle(n, kPi));
  EXPECT_NEAR(aa.angle, kPi, 1e-15);
  EXPECT_GT(aa.axis.y(), 0.0);
  EXPECT_LT((aa.axis - n).norm(), 1e-14);
}

TEST(Rotation, RotationVectorRoundTripAndTinyAngles) {
  for (const auto& [n, a] : axisAngleCases(3000)) {
    const Eigen::Vector3d v = a * n;
    const Eigen::Matrix3d r = rotationFromRotationVector(v);
    const Eigen::Vector3d back = rotationVectorFromRotation(r);
    EXPECT_LT((rotationFromRotationVector(back) - r).norm(), 1e-13);
    if (a < kPi - 1e-6) EXPECT_LT((back - v).norm(), 1e-12);
  }
  const Eigen::Vector3d tiny(1e-12, -2e-12, 3e-12);
  EXPECT_LT((rotationVectorFromRotation(rotationFromRotationVector(tiny)) - tiny).norm(), 1e-20);
}

// The series used near the identity (θ < 2.9°) and the general formula (atan2) agree to
// rounding on both sides of the switch, relative to θ.
TEST(Rotation, RotationVectorSeriesNearTheIdentityMatchesTheGeneralFormula) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double a =
        std::pow(10.0, -6.0 + 5.5 * (0.5 + 0.5 * u(rng))) * kPi / 180.0;  // 1e-6..3e-1°
    const Eigen::Matrix3d r = rotationFromAxisAngle(n, a);
    const AxisAngle general = axisAngleFromRotation(r);
    const Eigen::Vector3d v = rotationVectorFromRotation(r);
    EXPECT_LT((v - general.angle * general.axis).norm(), 4e-15 * a + 1e-22) << a;
    EXPECT_LT((v - a * n).norm(), 1e-14 * a + 1e-22) << a;
    EXPECT_NEAR(rotationAngle(r), general.angle, 4e-15 * a + 1e-22) << a;
  }
  for (const double deg : {2.8, 2.86, 2.87, 2.9, 3.0}) {
    const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    const double a = deg * kPi / 180.0;
    EXPECT_LT((rotationVectorFromRotation(rotationFromAxisAngle(n, a)) - a * n).norm(), 1e-15)
        << deg;
    EXPECT_NEAR(rotationAngle(rotationFromAxisAngle(n, a)), a, 1e-15) << deg;
  }
}

TEST(Rotation, RollPitchYawFollowsRep103) {
  // Pure roll rotates about x, pure pitch about y, pure yaw about z.
  EXPECT_LT(
      (rotationFromRollPitchYaw({0.3, 0, 0}) - rotationFromAxisAngle(Eigen::Vector3d::UnitX(), 0.3))
          .norm(),
      1e-15);
  EXPECT_LT(
      (rotationFromRollPitchYaw({0, 0.3, 0}) - rotationFromAxisAngle(Eigen::Vector3d::UnitY(), 0.3))
          .norm(),
      1e-15);
  EXPECT_LT(
      (rotationFromRollPitchYaw({0, 0, 0.3}) - rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.3))
          .norm(),
      1e-15);
  // Fixed-axis order: R = Rz(yaw) Ry(pitch) Rx(roll).
  const RollPitchYaw rpy{0.1, -0.4, 2.5};
  const Eigen::Matrix3d expected = rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), rpy.yaw) *
                                   rotationFromAxisAngle(Eigen::Vector3d::UnitY(), rpy.pitch) *
                                   rotationFromAxisAngle(Eigen::Vector3d::UnitX(), rpy.roll);
  EXPECT_LT((rotationFromRollPitchYaw(rpy) - expected).norm(), 1e-15);
}

TEST(Rotation, RollPitchYawRoundTripIncludingGimbalLock) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-kPi, kPi), pit(-kPi / 2, kPi / 2);
  for (int i = 0; i < 5000; ++i) {
    RollPitchYaw rpy{ang(rng), pit(rng), ang(rng)};
    if (i % 100 == 0) rpy.pitch = (i % 200 == 0) ? kPi / 2 : -kPi / 2;
    const Eigen::Matrix3d r = rotationFromRollPitchYaw(rpy);
    const RollPitchYaw back = rollPitchYawFromRotation(r);
    EXPECT_LT((rotationFromRollPitchYaw(back) - r).norm(), 1e-12);
    if (std::abs(std::abs(rpy.pitch) - kPi / 2) > 1e-3) {
      EXPECT_NEAR(back.roll, rpy.roll, 1e-9);
      EXPECT_NEAR(back.pitch, rpy.pitch, 1e-9);
      EXPECT_NEAR(back.yaw, rpy.yaw, 1e-9);
    }
  }
}

TEST(Quaternion, ProductMatricesMatchTheProduct) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < 2000; ++i) {
    const Quat r(g(rng), g(rng), g(rng), g(rng)), q(g(rng), g(rng), g(rng), g(rng));
    // eq. (1.4): r*q = Q(r) q ; eq. (1.5): q*r = W(r) q
    EXPECT_LT((quaternionLeftMatrix(r) * q - quaternionProduct(r, q)).norm(), 1e-12);
    EXPECT_LT((quaternionRightMatrix(r) * q - quaternionProduct(q, r)).norm(), 1e-12);
    // Q(r)ᵀQ(r) = rᵀr I, Q(r) W(q)ᵀ = W(q)ᵀ Q(r)
    EXPECT_LT((quaternionLeftMatrix(r).transpose() * quaternionLeftMatrix(r) -
               r.squaredNorm() * Eigen::Matrix4d::Identity())
                  .norm(),
              1e-11);
    EXPECT_LT((quaternionLeftMatrix(r) * quaternionRightMatrix(q).transpose() -
               quaternionRightMatrix(q).transpose() * quaternionLeftMatrix(r))
                  .norm(),
              1e-11);
  }
}

TEST(Quaternion, WtQIsTheRotation) {
  for (const auto& [n, a] : axisAngleCases(2000)) {
    const Quat q = quaternionFromAxisAngle(n, a);
    const Eigen::Matrix4d wq = quaternionRightMatrix(q).transpose() * quaternionLeftMatrix(q);
    const Eigen::Matrix3d r = rotationFromAxisAngle(n, a);
    EXPECT_LT((wq.bottomRightCorner<3, 3>() - r).norm(), 1e-14);
    EXPECT_LT((rotationFromQuaternion(q) - r).norm(), 1e-14);
    EXPECT_NEAR(wq(0, 0), 1.0, 1e-14);
  }
}

TEST(Quaternion, MatrixRoundTripAndComposition) {
  const auto cases = axisAngleCases(5000);
  for (size_t i = 0; i < cases.size(); ++i) {
    const auto& [n, a] = cases[i];
    const Eigen::Matrix3d r = rotationFromAxisAngle(n, a);
    const Quat q = quaternionFromRotation(r);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_LT((rotationFromQuaternion(q) - r).norm(), 1e-14);
    const Quat expected = quaternionFromAxisAngle(n, a);
    EXPECT_GT(std::abs(q.dot(expected)), 1.0 - 1e-14);
    const auto& [n2, a2] = cases[(i * 7 + 3) % cases.size()];
    const Eigen::Matrix3d r2 = rotationFromAxisAngle(n2, a2);
    // The quaternion of a product of rotations is the product of the quaternions.
    const Quat q12 = quaternionProduct(q, quaternionFromRotation(r2));
    EXPECT_LT((rotationFromQuaternion(q12) - r * r2).norm(), 1e-13);
  }
}

TEST(Rotation, ChordalProjectionFixesReflections) {
  Eigen::Matrix3d m = rotationFromAxisAngle(Eigen::Vector3d(1, 2, 3), 0.7);
  EXPECT_LT((projectToRotation(1.3 * m) - m).norm(), 1e-13);
  EXPECT_NEAR(projectToRotation(-m).determinant(), 1.0, 1e-13);
}
