// The maximum-likelihood hand-eye estimate (MaximumLikelihood.h): exact on exact data in both
// setups, its noise levels recovered from the data, its leave-one-out downdate equal to a
// re-solve, and its reported 1σ honest (Monte-Carlo coverage).
#include "geometry/Rotation.h"
#include "handeye/HandEye.h"
#include "handeye/MaximumLikelihood.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hew::handeye {
namespace {

using geometry::Rigid3;

Rigid3 randomPose(std::mt19937& rng, double maxAngle, double t) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.2 * maxAngle, maxAngle);
  const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  return {geometry::rotationFromAxisAngle(axis, u(rng)),
          t * Eigen::Vector3d(g(rng), g(rng), g(rng))};
}

struct Truth {
  Rigid3 handEye, world;
  std::vector<PoseSample> samples;
};

// Noise with the model's frames: robot R·Exp(ε), t + ρ; camera Exp(ε)·R, t + ρ.
Truth scene(unsigned seed, int n, Setup setup, double sr, double st) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Truth t;
  t.handEye = setup == Setup::EyeInHand ? randomPose(rng, 0.8, 0.1) : randomPose(rng, 2.5, 0.8);
  t.world = setup == Setup::EyeInHand ? randomPose(rng, 2.5, 0.6) : randomPose(rng, 0.8, 0.1);
  auto v = [&](double s) { return Eigen::Vector3d(s * g(rng), s * g(rng), s * g(rng)); };
  for (int i = 0; i < n; ++i) {
    const Rigid3 baseFromGripper = randomPose(rng, 0.9, 0.4);
    // eye-in-hand: A = G⁻¹ B⁻¹ W; eye-to-hand: A = G⁻¹ B W (W = gripper_from_target).
    const Rigid3 robot = setup == Setup::EyeInHand ? baseFromGripper : baseFromGripper.inverse();
    const Rigid3 camera = (robot * t.handEye).inverse() * t.world;
    t.samples.push_back(
        {"s" + std::to_string(i),
         Rigid3(baseFromGripper.rotation() * geometry::rotationFromRotationVector(v(sr)),
                baseFromGripper.translation() + v(st)),
         Rigid3(geometry::rotationFromRotationVector(v(sr)) * camera.rotation(),
                camera.translation() + v(st))});
  }
  return t;
}

double angleDeg(const Rigid3& a, const Rigid3& b) {
  return geometry::angleBetween(a.rotation(), b.rotation()) * 180.0 / M_PI;
}

TEST(MaximumLikelihood, ExactOnExactDataInBothSetups) {
  for (handeye::Setup setup : {handeye::Setup::EyeInHand, handeye::Setup::EyeToHand}) {
    const Truth t = scene(7, 12, setup, 0.0, 0.0);
    const Rigid3 start(geometry::rotationFromRotationVector(Eigen::Vector3d(0.02, -0.01, 0.03)) *
                           t.handEye.rotation(),
                       t.handEye.translation() + Eigen::Vector3d(0.01, 0.0, -0.01));
    MaximumLikelihoodOptions o;
    o.setup = setup;
    auto r = solveMaximumLikelihood(t.samples, start, o);
    ASSERT_TRUE(r) << r.status().message();
    EXPECT_LT(angleDeg(r->handEye, t.handEye), 1e-6);
    EXPECT_LT((r->handEye.translation() - t.handEye.translation()).norm(), 1e-8);
    EXPECT_LT(angleDeg(r->world, t.world), 1e-6);
    EXPECT_LT((r->world.translation() - t.world.translation()).norm(), 1e-8);
  }
}

TEST(MaximumLikelihood, RecoversTheNoiseLevelOfBothPoses) {
  // 200 samples, 0.1° and 0.5 mm per axis on both poses: the tied estimate finds both.
  const double sr = 0.1 * M_PI / 180.0, st = 0.0005;
  for (handeye::Setup setup : {handeye::Setup::EyeInHand, handeye::Setup::EyeToHand}) {
    const Truth t = scene(11, 200, setup, sr, st);
    MaximumLikelihoodOptions o;
    o.setup = setup;
    auto r = solveMaximumLikelihood(t.samples, t.handEye, o);
    ASSERT_TRUE(r) << r.status().message();
    EXPECT_NEAR(r->noise.robot.rotationRad / sr, 1.0, 0.1);
    EXPECT_NEAR(r->noise.robot.translationM / st, 1.0, 0.1);
    EXPECT_NEAR(r->chi2 / r->redundancy, 1.0, 0.1);
  }
}

TEST(MaximumLikelihood, LeaveOneOutDowndateMatchesAReSolve) {
  const Truth t = scene(5, 15, Setup::EyeInHand, 0.003, 0.001);
  MaximumLikelihoodOptions o;
  o.estimate = NoiseEstimation::None;  // same weights in both solves
  o.noise.robot = {0.003, 0.001};
  o.noise.camera = {0.003, 0.001};
  auto full = solveMaximumLikelihood(t.samples, t.handEye, o);
  ASSERT_TRUE(full);
  ASSERT_EQ(full->leaveOneOut.size(), t.samples.size());
  for (size_t i = 0; i < t.samples.size(); i += 4) {
    auto others = t.samples;
    others.erase(others.begin() + static_cast<long>(i));
    auto re = solveMaximumLikelihood(others, full->handEye, o);
    ASSERT_TRUE(re);
    const auto& p = full->leaveOneOut[i];
    EXPECT_LT(angleDeg(p.handEye, re->handEye), 2e-3);
    EXPECT_LT((p.handEye.translation() - re->handEye.translation()).norm(), 2e-5);
  }
}

// 500 trials: the true hand-eye transform within the reported 1σ of each of its 6 axes in
// 68 % ± 5 % of the cases (estimated noise levels, n = 12).
TEST(MaximumLikelihood, ReportedSigmaCoversTheTruth) {
  int hits = 0, total = 0;
  for (unsigned trial = 0; trial < 500; ++trial) {
    const Truth t = scene(1000 + trial, 12, Setup::EyeInHand, 0.004, 0.001);
    MaximumLikelihoodOptions o;
    o.leaveOneOut = false;
    auto r = solveMaximumLikelihood(t.samples, t.handEye, o);
    ASSERT_TRUE(r);
    const Eigen::Vector3d w = geometry::rotationVectorFromRotation(
        t.handEye.rotation() * r->handEye.rotation().transpose());
    const Eigen::Vector3d dt = t.handEye.translation() - r->handEye.translation();
    for (int k = 0; k < 6; ++k) {
      const double e = k < 3 ? w(k) : dt(k - 3);
      hits += std::abs(e) <= std::sqrt(r->covariance(k, k)) ? 1 : 0;
      ++total;
    }
  }
  const double coverage = static_cast<double>(hits) / total;
  std::printf("1σ coverage over 500 trials: %.3f\n", coverage);
  EXPECT_NEAR(coverage, 0.683, 0.05);
}

// Förstner's equations at the estimate, recomputed here independently of the solver (numeric
// Jacobians, general inverses): each estimated factor's weighted residual equals its
// redundancy, yᵀ D_f y = tr(D_f P), and the Gauss–Newton gradient vanishes. The solver reaches
// this fixed point by Helmert's equations and the residuals after the step; this checks that
// it is the same fixed point as Förstner's update's. Tolerances: the solver's Jacobians are
// first order in the residual (Log's Jacobian as I + ½[r]×, r ≈ 3e-3 rad here), these exact.
using Matrix6x12 = Eigen::Matrix<double, 6, 12>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

Vector6d chainResidual(const Rigid3& robot, const Rigid3& camera, const Rigid3& handEye,
                       const Rigid3& world, Setup setup) {
  const Rigid3 p = setup == Setup::EyeInHand ? robot : robot.inverse();
  const Rigid3 chain = p * handEye * camera;
  Vector6d e;
  e << geometry::rotationVectorFromRotation(world.rotation().transpose() * chain.rotation()),
      world.rotation().transpose() * (chain.translation() - world.translation());
  return e;
}

// Central differences of the residual in 6 perturbation coordinates (rotation, translation).
template <class Perturbed>
Eigen::Matrix<double, 6, 6> numericJacobian(const Perturbed& residualAt) {
  constexpr double h = 1e-6;
  Eigen::Matrix<double, 6, 6> j;
  for (int k = 0; k < 6; ++k) {
    Vector6d d = Vector6d::Zero();
    d(k) = h;
    j.col(k) = (residualAt(d) - residualAt(-d)) / (2.0 * h);
  }
  return j;
}

Rigid3 rightPerturbed(const Rigid3& x, const Vector6d& d) {
  return {x.rotation() * geometry::rotationFromRotationVector(d.head<3>()),
          x.translation() + d.tail<3>()};
}

Rigid3 leftPerturbed(const Rigid3& x, const Vector6d& d) {
  return {geometry::rotationFromRotationVector(d.head<3>()) * x.rotation(),
          x.translation() + d.tail<3>()};
}

struct FixedPointCheck {
  double ratio[2] = {0.0, 0.0};  // yᵀ D_f y / r_f of the rotation and translation factors
  double gradientStep = 0.0;     // |N⁻¹ g|
};

FixedPointCheck forstnerAtEstimate(const Truth& t, const MaximumLikelihoodResult& r, Setup setup,
                                   bool tied, const std::vector<Matrix6d>& cameraAtOnePx) {
  const double vr = std::pow(r.noise.robot.rotationRad, 2),
               vt = std::pow(r.noise.robot.translationM, 2);
  const double vc = cameraAtOnePx.empty() ? std::pow(r.noise.camera.rotationRad, 2)
                                          : std::pow(r.noise.cornerSigmaPx, 2);
  const double vct = cameraAtOnePx.empty() ? std::pow(r.noise.camera.translationM, 2) : 0.0;
  std::vector<Matrix6x12> js;
  std::vector<Matrix6d> cs, ds[2];
  std::vector<Vector6d> es;
  Matrix12d n = Matrix12d::Zero();
  Eigen::Matrix<double, 12, 1> g = Eigen::Matrix<double, 12, 1>::Zero();
  for (size_t i = 0; i < t.samples.size(); ++i) {
    const Rigid3& b = t.samples[i].baseFromGripper;
    const Rigid3& a = t.samples[i].cameraFromTarget;
    Matrix6x12 j;
    j.leftCols<6>() = numericJacobian([&](const Vector6d& d) {
      return chainResidual(b, a, rightPerturbed(r.handEye, d), r.world, setup);
    });
    j.rightCols<6>() = numericJacobian([&](const Vector6d& d) {
      return chainResidual(b, a, r.handEye, rightPerturbed(r.world, d), setup);
    });
    const Eigen::Matrix<double, 6, 6> jb = numericJacobian([&](const Vector6d& d) {
      return chainResidual(rightPerturbed(b, d), a, r.handEye, r.world, setup);
    });
    const Eigen::Matrix<double, 6, 6> ja = numericJacobian([&](const Vector6d& d) {
      return chainResidual(b, leftPerturbed(a, d), r.handEye, r.world, setup);
    });
    Matrix6d camera = Matrix6d::Zero();
    if (cameraAtOnePx.empty()) {
      camera.diagonal() << vc, vc, vc, vct, vct, vct;
      camera = ja * camera * ja.transpose();
    } else {
      camera = vc * ja * cameraAtOnePx[i] * ja.transpose();
    }
    const Matrix6d robotRotation = vr * jb.leftCols<3>() * jb.leftCols<3>().transpose();
    const Matrix6d robotTranslation = vt * jb.rightCols<3>() * jb.rightCols<3>().transpose();
    const Matrix6d cameraTranslation =
        cameraAtOnePx.empty() ? Matrix6d(vct * ja.rightCols<3>() * ja.rightCols<3>().transpose())
                              : Matrix6d(Matrix6d::Zero());
    cs.push_back(robotRotation + robotTranslation + camera);
    ds[0].push_back(tied ? Matrix6d(cs.back() - robotTranslation - cameraTranslation)
                         : robotRotation);
    ds[1].push_back(tied ? Matrix6d(robotTranslation + cameraTranslation) : robotTranslation);
    es.push_back(chainResidual(b, a, r.handEye, r.world, setup));
    js.push_back(j);
    const Matrix6d cInv = cs.back().inverse();
    n += j.transpose() * cInv * j;
    g += j.transpose() * cInv * es.back();
  }
  const Matrix12d nInv = n.inverse();
  FixedPointCheck out;
  out.gradientStep = (nInv * g).norm();
  for (int f = 0; f < 2; ++f) {
    double num = 0.0, trace = 0.0;
    Matrix12d k = Matrix12d::Zero();
    for (size_t i = 0; i < es.size(); ++i) {
      const Matrix6d cInv = cs[i].inverse();
      const Vector6d y = cInv * es[i];
      const Matrix6x12 w = cInv * js[i];
      num += y.dot(ds[f][i] * y);
      trace += (ds[f][i] * cInv).trace();
      k += w.transpose() * ds[f][i] * w;
    }
    out.ratio[f] = num / (trace - (nInv * k).trace());
  }
  return out;
}

TEST(MaximumLikelihood, EstimatedLevelsSolveForstnersEquations) {
  for (handeye::Setup setup : {handeye::Setup::EyeInHand, handeye::Setup::EyeToHand}) {
    for (int n : {12, 60}) {
      const Truth t = scene(300 + n, n, setup, 0.002, 0.0007);
      std::mt19937 rng(n);
      std::normal_distribution<double> u;
      std::vector<Matrix6d> pnp;
      for (int i = 0; i < n; ++i) {
        Matrix6d a;
        for (int k = 0; k < 36; ++k) a(k) = u(rng) * (k % 6 < 3 ? 1e-3 : 5e-4);
        pnp.push_back(a * a.transpose() + 1e-9 * Matrix6d::Identity());
      }
      for (const bool tied : {true, false}) {
        MaximumLikelihoodOptions o;
        o.setup = setup;
        o.estimate = tied ? NoiseEstimation::Tied : NoiseEstimation::RobotOnly;
        o.leaveOneOut = false;
        if (!tied) o.noise.cameraAtOnePx = pnp, o.noise.cornerSigmaPx = 0.5;
        auto r = solveMaximumLikelihood(t.samples, t.handEye, o);
        ASSERT_TRUE(r) << r.status().message();
        const FixedPointCheck c = forstnerAtEstimate(t, *r, setup, tied, o.noise.cameraAtOnePx);
        EXPECT_NEAR(c.ratio[0], 1.0, 1e-4) << n << (tied ? " tied" : " robot only");
        EXPECT_NEAR(c.ratio[1], 1.0, 1e-4) << n << (tied ? " tied" : " robot only");
        EXPECT_LT(c.gradientStep, 1e-5) << n << (tied ? " tied" : " robot only");
      }
    }
  }
}

TEST(MaximumLikelihood, ChiSquareQuantile) {
  EXPECT_NEAR(chiSquare6Quantile(0.05), 12.592, 1e-3);
  EXPECT_NEAR(chiSquare6Quantile(0.0027), 20.062, 2e-2);
}

}  // namespace
}  // namespace hew::handeye
