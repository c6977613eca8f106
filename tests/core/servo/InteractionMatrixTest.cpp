// Every interaction matrix of §5.4 and Θ of eq. 5.8 against central finite differences of
// the projection under a twist applied as in §5.7 (L exp(h T)), over random poses.
#include "geometry/Rotation.h"
#include "servo/InteractionMatrix.h"

#include <gtest/gtest.h>

#include <random>

using namespace hew;
using namespace hew::servo;

namespace {

constexpr double kH = 1e-6;

pose::PinholeIntrinsics intrinsics() {
  pose::PinholeIntrinsics k;
  k.fx = 1500, k.fy = 1000, k.cx = 256, k.cy = 256;
  return k;
}

// A random camera_from_gripper that keeps points within 20 cm of the gripper origin in front.
geometry::Rigid3 randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d rv(u(rng), u(rng), u(rng));
  return {geometry::rotationFromRotationVector(1.2 * rv),
          Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 1.0 + 0.5 * u(rng))};
}

Eigen::Vector3d randomPoint(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  return {u(rng), u(rng), u(rng)};
}

Twist unitTwist(int i) {
  Twist t = Twist::Zero();
  t(i) = 1.0;
  return t;
}

// Central differences of f(L exp(h e_i)) for i = 0..5.
template <typename F>
Eigen::MatrixXd numericJacobian(const geometry::Rigid3& pose, F f) {
  const Eigen::VectorXd f0 = f(pose);
  Eigen::MatrixXd j(f0.size(), 6);
  for (int i = 0; i < 6; ++i)
    j.col(i) = (f(moveByTwist(pose, unitTwist(i), kH)) - f(moveByTwist(pose, unitTwist(i), -kH))) /
               (2 * kH);
  return j;
}

void expectClose(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric,
                 double rel = 1e-6) {
  ASSERT_EQ(analytic.rows(), numeric.rows());
  EXPECT_LE((analytic - numeric).cwiseAbs().maxCoeff(),
            rel * std::max(1.0, analytic.cwiseAbs().maxCoeff()))
      << "analytic\n"
      << analytic << "\nnumeric\n"
      << numeric;
}

}  // namespace

TEST(Theta, CarriesTheGripperTwistToTheCameraFrame) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const geometry::Rigid3 l = randomPose(rng);
    const Matrix6d theta = twistToCamera(l);
    for (int i = 0; i < 6; ++i) {
      const geometry::Rigid3 plus = moveByTwist(l, unitTwist(i), kH),
                             minus = moveByTwist(l, unitTwist(i), -kH);
      // Ω_C from Ṙ Rᵀ = S(Ω_C); V_C from the motion of the point at the camera origin:
      // d/dt (L x₀) with x₀ = L⁻¹ 0, i.e. V_C = ṫ − S(Ω_C) t.
      const Eigen::Matrix3d rdot = (plus.rotation() - minus.rotation()) / (2 * kH);
      const Eigen::Matrix3d s = rdot * l.rotation().transpose();
      const Eigen::Vector3d omega(s(2, 1), s(0, 2), s(1, 0));
      const Eigen::Vector3d tdot = (plus.translation() - minus.translation()) / (2 * kH);
      const Eigen::Vector3d v = tdot - omega.cross(l.translation());
      EXPECT_LT((theta.col(i).tail<3>() - omega).norm(), 1e-6);
      EXPECT_LT((theta.col(i).head<3>() - v).norm(), 1e-6);
      EXPECT_LT((s + s.transpose()).norm(), 1e-6);  // Ṙ Rᵀ is skew
    }
  }
}

TEST(Theta, IsTheThesisFormAndItsIdentity) {
  // −R S(−Rᵀt) of eq. 5.8 equals S(t) R.
  std::mt19937 rng(2);
  const geometry::Rigid3 l = randomPose(rng);
  const Matrix6d theta = twistToCamera(l);
  const Eigen::Matrix3d st = geometry::skew(l.translation()) * l.rotation();
  EXPECT_LT((theta.topRightCorner(3, 3) - st).norm(), 1e-12);
  EXPECT_LT(theta.bottomLeftCorner(3, 3).norm(), 1e-15);
}

TEST(PointJacobian, PixelEq514MatchesFiniteDifferences) {
  std::mt19937 rng(3);
  const auto k = intrinsics();
  for (int trial = 0; trial < 100; ++trial) {
    const geometry::Rigid3 l = randomPose(rng);
    const Eigen::Vector3d b = randomPoint(rng);
    const auto f = [&](const geometry::Rigid3& p) -> Eigen::VectorXd {
      return pose::projectToPixel(k, p * b);
    };
    expectClose(pointJacobianPixel(l, b, k), numericJacobian(l, f));
  }
}

TEST(PointJacobian, NormalisedEq518MatchesFiniteDifferences) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const geometry::Rigid3 l = randomPose(rng);
    const Eigen::Vector3d b = randomPoint(rng);
    const auto f = [&](const geometry::Rigid3& p) -> Eigen::VectorXd {
      return (p * b).hnormalized();
    };
    expectClose(pointJacobianNormalised(l, b), numericJacobian(l, f));
  }
}

TEST(PointJacobian, StackedRowsAndObjectMotionSign) {
  const auto k = intrinsics();
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.1, 0}};
  const geometry::Rigid3 l(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1.5));
  const Eigen::MatrixXd j = pointsJacobianPixel(l, pts, k);
  ASSERT_EQ(j.rows(), 6);
  for (size_t i = 0; i < pts.size(); ++i)
    EXPECT_LT((j.middleRows<2>(2 * i) - pointJacobianPixel(l, pts[i], k)).norm(), 1e-12);
  // Object motion: moving the gripper along +x of the camera moves its image towards +u.
  EXPECT_GT(j(0, 0), 0);
  EXPECT_NEAR(j(0, 0), 1500 / 1.5, 1e-9);
}

TEST(SegmentJacobian, EndpointsAndMidpointLengthOrientationMatchFiniteDifferences) {
  std::mt19937 rng(5);
  const auto k = intrinsics();
  for (int trial = 0; trial < 100; ++trial) {
    const geometry::Rigid3 l = randomPose(rng);
    const Eigen::Vector3d b1 = randomPoint(rng), b2 = randomPoint(rng);
    const auto ends = [&](const geometry::Rigid3& p) -> Eigen::VectorXd {
      Eigen::Vector4d e;
      e << pose::projectToPixel(k, p * b1), pose::projectToPixel(k, p * b2);
      return e;
    };
    expectClose(segmentEndpointJacobian(l, b1, b2, k), numericJacobian(l, ends));
    const auto feats = [&](const geometry::Rigid3& p) -> Eigen::VectorXd {
      return segmentFeatures(pose::projectToPixel(k, p * b1), pose::projectToPixel(k, p * b2));
    };
    if ((pose::projectToPixel(k, l * b1) - pose::projectToPixel(k, l * b2)).norm() < 20) continue;
    expectClose(segmentJacobian(l, b1, b2, k), numericJacobian(l, feats));
  }
}

TEST(SegmentFeatures, AlphaIsArctanDuOverDv) {
  const Eigen::Vector4d f = segmentFeatures({10, 20}, {7, 16});
  EXPECT_DOUBLE_EQ(f(0), 8.5);
  EXPECT_DOUBLE_EQ(f(1), 18);
  EXPECT_DOUBLE_EQ(f(2), 5);
  EXPECT_NEAR(f(3), std::atan(3.0 / 4.0), 1e-15);
}

TEST(LineJacobian, Eq526To527MatchesFiniteDifferences) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const geometry::Rigid3 l = randomPose(rng);
    GripperLine line{randomPoint(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()};
    const auto f = [&](const geometry::Rigid3& p) -> Eigen::VectorXd {
      return lineFeatures(p, line);
    };
    const Eigen::Vector2d f0 = f(l);
    // The line must miss the camera centre by a margin and its image must not be at ρ → ∞.
    if (std::abs(f0(1)) > 2) continue;
    Eigen::MatrixXd num = numericJacobian(l, [&](const geometry::Rigid3& p) -> Eigen::VectorXd {
      Eigen::Vector2d d = f(p) - f0;
      d(0) = std::remainder(d(0), 2 * M_PI);  // θ − θ* modulo 2π (§5.4.3)
      return d;
    });
    expectClose(lineJacobian(l, line), num, 1e-6);
    ++tested;
  }
  EXPECT_GT(tested, 100);
}

TEST(LineFeatures, ImageLineEquationHolds) {
  std::mt19937 rng(7);
  const geometry::Rigid3 l = randomPose(rng);
  GripperLine line{{0.05, -0.02, 0.01}, Eigen::Vector3d(1, 0.3, 0.2).normalized()};
  const Eigen::Vector2d tr = lineFeatures(l, line);
  for (double s : {-0.1, 0.0, 0.2}) {
    const Eigen::Vector2d x =
        (l * (line.pointInGripper + s * line.directionInGripper)).hnormalized();
    EXPECT_NEAR(x.x() * std::cos(tr(0)) + x.y() * std::sin(tr(0)) - tr(1), 0.0, 1e-12);  // eq. 5.21
  }
}
