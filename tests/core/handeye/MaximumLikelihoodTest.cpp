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

TEST(MaximumLikelihood, ChiSquareQuantile) {
  EXPECT_NEAR(chiSquare6Quantile(0.05), 12.592, 1e-3);
  EXPECT_NEAR(chiSquare6Quantile(0.0027), 20.062, 2e-2);
}

}  // namespace
}  // namespace hew::handeye
