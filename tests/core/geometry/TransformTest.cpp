// Property tests of rigid transforms, screws and dual quaternions (thesis sections 1.4, 1.5).
#include "geometry/DualQuaternion.h"
#include "geometry/Rigid3.h"
#include "geometry/Rotation.h"
#include "geometry/RotationMean.h"
#include "geometry/Screw.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

using namespace hew::geometry;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Rigid3> randomTransforms(int count) {
  std::mt19937 rng(99);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, kPi);
  std::vector<Rigid3> out;
  const double special[] = {0.0, 1e-9, kPi - 1e-9, kPi};
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double a = i < 400 ? special[i % 4] : u(rng);
    Eigen::Vector3d t(g(rng), g(rng), g(rng));
    if (i % 50 == 1) t.setZero();
    if (i % 50 == 2) t = 0.7 * n;  // pure screw along the axis
    out.emplace_back(rotationFromAxisAngle(n, a), t);
  }
  return out;
}

double distance(const Rigid3& a, const Rigid3& b) {
  return (a.rotation() - b.rotation()).norm() + (a.translation() - b.translation()).norm();
}

}  // namespace

TEST(Rigid3, CompositionInverseAndFrameNames) {
  const auto ts = randomTransforms(3000);
  for (size_t i = 0; i + 1 < ts.size(); ++i) {
    const Rigid3& baseFromGripper = ts[i];
    const Rigid3& gripperFromCamera = ts[i + 1];
    const Rigid3 baseFromCamera = baseFromGripper * gripperFromCamera;
    const Eigen::Vector3d pointInCamera(0.1, -0.2, 0.5);
    EXPECT_LT(
        (baseFromCamera * pointInCamera - baseFromGripper * (gripperFromCamera * pointInCamera))
            .norm(),
        1e-12);
    EXPECT_LT(distance(baseFromCamera.inverse() * baseFromCamera, Rigid3::identity()), 1e-12);
    EXPECT_LT(distance(Rigid3::fromRowMajor(baseFromCamera.toRowMajor()), baseFromCamera),
              0.0 + 1e-15);
    const Eigen::Vector4d q = baseFromCamera.quaternionXyzw();
    EXPECT_LT(distance(Rigid3::fromTranslationQuaternionXyzw(baseFromCamera.translation(), q(0),
                                                             q(1), q(2), q(3)),
                       baseFromCamera),
              1e-13);
  }
}

TEST(Rigid3, ValidationSaysWhatIsWrong) {
  std::string why;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  EXPECT_TRUE(isValidRigid(m, 1e-6, &why));
  m(0, 0) = 2.0;
  EXPECT_FALSE(isValidRigid(m, 1e-6, &why));
  EXPECT_NE(why.find("not a rotation"), std::string::npos);
  m = Eigen::Matrix4d::Identity();
  m(1, 3) = std::nan("");
  EXPECT_FALSE(isValidRigid(m, 1e-6, &why));
  EXPECT_NE(why.find("NaN"), std::string::npos);
}

TEST(Screw, RoundTripAndThesisSignConvention) {
  for (const auto& motion : randomTransforms(5000)) {
    const Screw s = screwFromRigid(motion);
    EXPECT_GE(s.d, 0.0);  // r points along the translation
    EXPECT_GE(s.phi, 0.0);
    EXPECT_LT(s.phi, 2 * kPi + 1e-12);
    EXPECT_NEAR(s.r.norm(), 1.0, 1e-12);
    EXPECT_NEAR(s.c.dot(s.r), 0.0, 1e-6 * (1.0 + s.c.norm()));
    const Rigid3 back = rigidFromScrew(s);
    // The axis point c grows as |t|/θ for θ → 0, and rounding of R (1e-16) is multiplied by
    // |c|: an inherent limit of the screw parametrisation, not of the conversion.
    EXPECT_LT((back.rotation() - motion.rotation()).norm(), 1e-12);
    EXPECT_LT((back.translation() - motion.translation()).norm(),
              1e-12 * (1.0 + motion.translation().norm()) + 1e-15 * s.c.norm());
  }
}

TEST(Screw, InvariantsAreConjugationInvariant) {
  // AX = XB: A = X B X⁻¹ has the same rotation angle and pitch as B (eq. 2.22–2.23).
  const auto ts = randomTransforms(2000);
  for (size_t i = 0; i + 1 < ts.size(); ++i) {
    const Rigid3& b = ts[i];
    const Rigid3& x = ts[i + 1];
    const Rigid3 a = x * b * x.inverse();
    const auto ia = screwInvariants(a), ib = screwInvariants(b);
    EXPECT_NEAR(ia.angle, ib.angle, 1e-9);
    // The pitch needs a defined axis: near θ = 0 the axis is lost in rounding (its error is
    // eps/θ), and at π its sign, hence the pitch's sign, is arbitrary.
    if (ib.angle < 1e-6) {
      EXPECT_LE(std::abs(ia.pitch), b.translation().norm() + 1e-12);
    } else if (ib.angle < kPi - 1e-6) {
      EXPECT_NEAR(ia.pitch, ib.pitch, 1e-9 * (1.0 + b.translation().norm()));
    } else {
      EXPECT_NEAR(std::abs(ia.pitch), std::abs(ib.pitch), 1e-6 * (1.0 + b.translation().norm()));
    }
  }
}

TEST(DualQuaternion, RoundTripEquivalenceWithScrewAndProduct) {
  const auto ts = randomTransforms(4000);
  for (size_t i = 0; i + 1 < ts.size(); ++i) {
    const Rigid3& m = ts[i];
    const DualQuaternion dq = dualQuaternionFromRigid(m);
    EXPECT_NEAR(dq.real.norm(), 1.0, 1e-14);
    EXPECT_NEAR(dq.real.dot(dq.dual), 0.0, 1e-12 * (1.0 + m.translation().norm()));
    EXPECT_LT(distance(rigidFromDualQuaternion(dq), m), 1e-12 * (1.0 + m.translation().norm()));
    // Eq. (1.21) from the screw gives the same dual quaternion up to the common sign ±.
    const Screw screw = screwFromRigid(m);
    const DualQuaternion fromScrew = dualQuaternionFromScrew(screw);
    const double sign = fromScrew.real.dot(dq.real) < 0 ? -1.0 : 1.0;
    EXPECT_LT((sign * fromScrew.real - dq.real).norm(), 1e-9);
    // As for the screw round trip, the axis error eps/θ of tiny rotations shows through |c|.
    EXPECT_LT((sign * fromScrew.dual - dq.dual).norm(),
              1e-12 * (1.0 + m.translation().norm()) + 1e-15 * screw.c.norm());
    // The dual-quaternion product composes displacements.
    const Rigid3& m2 = ts[i + 1];
    const Rigid3 viaDq = rigidFromDualQuaternion(dq * dualQuaternionFromRigid(m2));
    EXPECT_LT(distance(viaDq, m * m2),
              1e-11 * (1.0 + m.translation().norm() + m2.translation().norm()));
  }
}

TEST(RotationMean, ChordalMeanOfSymmetricSpreadIsTheCentre) {
  const Eigen::Matrix3d centre = rotationFromAxisAngle(Eigen::Vector3d(0.3, -1, 2), 2.0);
  std::vector<Eigen::Matrix3d> rs;
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()}) {
    rs.push_back(centre * rotationFromAxisAngle(axis, 0.1));
    rs.push_back(centre * rotationFromAxisAngle(axis, -0.1));
  }
  EXPECT_LT(angleBetween(chordalMean(rs), centre), 1e-12);
}
