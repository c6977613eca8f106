// AX = XB solvers (thesis section 2.5–2.7): noise-free recovery, X and motions near π,
// eye-to-hand, degeneracy messages, the exact reduced form, the covariance.
#include "SyntheticScene.h"
#include "geometry/Quaternion.h"
#include "handeye/HandEye.h"
#include "handeye/NonlinearSolver.h"
#include "handeye/RotationSolvers.h"
#include "handeye/detail/HandEyeMethods.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace hew;
using namespace hew::handeye;
using hew::geometry::Rigid3;

namespace {

constexpr double kPi = std::numbers::pi;

void expectAllRecover(const HandEyeReport& report, const Rigid3& gripperFromCamera,
                      double tolerance) {
  ASSERT_EQ(report.results.size(), 4u);
  for (const auto& r : report.results) {
    ASSERT_TRUE(r.ok) << methodName(r.method) << ": " << r.error;
    EXPECT_LT((r.handEye.rotation() - gripperFromCamera.rotation()).norm(), tolerance)
        << methodName(r.method);
    EXPECT_LT(synth::translationError(r.handEye, gripperFromCamera), tolerance)
        << methodName(r.method);
    EXPECT_LT(r.spread.rotationDegMax, 1e-6);
    EXPECT_LT(r.spread.translationMMax, 1e-9);
  }
  EXPECT_GE(report.selected, 0);
}

}  // namespace

TEST(HandEye, NoiseFreeRecoveryEveryMethodEveryMotionSet) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 40; ++trial) {
    const Rigid3 x = synth::randomRigid(rng, kPi, 0.1);
    const auto scene = synth::makeScene(rng, 3 + trial % 10, x);
    for (MotionSet set :
         {MotionSet::First, MotionSet::Consecutive, MotionSet::AllPairs, MotionSet::Auto}) {
      HandEyeOptions o;
      o.motions = set;
      auto report = solveHandEye(scene.samples, o);
      ASSERT_TRUE(report) << report.status().toString();
      expectAllRecover(*report, x, 1e-9);
      EXPECT_LT(synth::translationError(report->results[0].world, scene.baseFromTarget), 1e-9);
    }
  }
}

// The thesis' Tab. 2.1 metrics (residuals_thesis): zero on exact data; on a perturbed X the
// rotation sum equals Σ 2(3 − tr((R_A R_X)ᵀ R_X R_B)) (‖P − Q‖²_F for rotations), and the
// relative translation does not depend on the unit of length.
TEST(HandEye, ThesisResidualMetrics) {
  std::mt19937 rng(7);
  const Rigid3 x = synth::randomRigid(rng, kPi, 0.1);
  const auto scene = synth::makeScene(rng, 8, x);
  HandEyeOptions o;
  o.motions = MotionSet::First;
  o.methods = {Method::TsaiLenz};
  const auto exact = solveHandEye(scene.samples, o);
  ASSERT_TRUE(exact) << exact.status().toString();
  const auto& t = exact->results[0].motionResiduals.thesis;
  ASSERT_TRUE(t.available);
  EXPECT_LT(t.rotationSumSq, 1e-18);
  EXPECT_LT(t.translationRelative, 1e-18);

  // X off by 1° about some axis: the metric as the thesis defines it, from the motions.
  const Rigid3 cameraFromGripper =
      Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d(0.6, 0.0, 0.8), kPi / 180.0),
             Eigen::Vector3d(0.001, 0.0, 0.0)) *
      x.inverse();
  std::vector<Motion> motions;
  double expected = 0.0;
  for (size_t i = 1; i < scene.samples.size(); ++i) {
    Motion m;
    m.from = 0;
    m.to = i;
    m.camera2FromCamera1 =
        scene.samples[i].cameraFromTarget * scene.samples[0].cameraFromTarget.inverse();
    m.gripper2FromGripper1 =
        scene.samples[i].baseFromGripper.inverse() * scene.samples[0].baseFromGripper;
    const Eigen::Matrix3d ax = m.camera2FromCamera1.rotation() * cameraFromGripper.rotation();
    const Eigen::Matrix3d xb = cameraFromGripper.rotation() * m.gripper2FromGripper1.rotation();
    expected += 2.0 * (3.0 - (ax.transpose() * xb).trace());
    motions.push_back(m);
  }
  const auto perturbed = detail::motionResidualsOf(motions, cameraFromGripper);
  EXPECT_NEAR(perturbed.thesis.rotationSumSq, expected, 1e-12);
  EXPECT_GT(perturbed.thesis.rotationSumSq, 1e-5);
  for (auto& m : motions) {
    m.camera2FromCamera1 =
        Rigid3(m.camera2FromCamera1.rotation(), 1000.0 * m.camera2FromCamera1.translation());
    m.gripper2FromGripper1 =
        Rigid3(m.gripper2FromGripper1.rotation(), 1000.0 * m.gripper2FromGripper1.translation());
  }
  const Rigid3 inMm(cameraFromGripper.rotation(), 1000.0 * cameraFromGripper.translation());
  EXPECT_NEAR(detail::motionResidualsOf(motions, inMm).thesis.translationRelative,
              perturbed.thesis.translationRelative, 1e-12);
}

TEST(HandEye, CameraMountedHalfATurnAboutTheFlangeAxis) {
  // X rotating by exactly π (and π − 1e-9): Tsai–Lenz's m = tan(θ/2) n is singular there.
  std::mt19937 rng(5);
  for (double angle : {kPi, kPi - 1e-9, kPi - 1e-3, 0.0, 1e-9}) {
    for (const Eigen::Vector3d axis : std::vector<Eigen::Vector3d>{
             Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, -2, 0.5).normalized()}) {
      const Rigid3 x(geometry::rotationFromAxisAngle(axis, angle),
                     Eigen::Vector3d(0.05, -0.03, 0.12));
      const auto scene = synth::makeScene(rng, 8, x);
      auto report = solveHandEye(scene.samples, HandEyeOptions{});
      ASSERT_TRUE(report) << report.status().toString();
      expectAllRecover(*report, x, 1e-9);
    }
  }
}

TEST(HandEye, MotionsNearHalfATurnWithArbitraryAxisSigns) {
  // Every motion rotates by 175–180°: the axis sign extracted from each rotation is
  // arbitrary; the solver must orient them (screw convention, then a first estimate).
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> nearPi(kPi - 5.0 * kPi / 180.0, kPi);
  for (int trial = 0; trial < 30; ++trial) {
    const Rigid3 x = synth::randomRigid(rng, kPi, 0.1);
    synth::Scene scene;
    scene.baseFromTarget = synth::randomRigid(rng, kPi, 0.5);
    Rigid3 cameraFromTarget(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 0.6));
    for (int i = 0; i < 6; ++i) {
      const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const double angle = (i == 2) ? kPi : nearPi(rng);
      cameraFromTarget = Rigid3(geometry::rotationFromAxisAngle(axis, angle),
                                Eigen::Vector3d(g(rng), g(rng), 0.6)) *
                         cameraFromTarget;
      const Rigid3 baseFromGripper =
          scene.baseFromTarget * cameraFromTarget.inverse() * x.inverse();
      scene.samples.push_back({"s" + std::to_string(i), baseFromGripper, cameraFromTarget});
    }
    HandEyeOptions o;
    o.motions = MotionSet::Consecutive;
    auto report = solveHandEye(scene.samples, o);
    ASSERT_TRUE(report) << report.status().toString();
    EXPECT_TRUE(report->diagnostics.nearPiMotions);
    expectAllRecover(*report, x, 1e-8);
  }
}

TEST(HandEye, EyeToHandNeedsNoInversionByTheUser) {
  // Camera fixed in the cell, target on the flange. The user passes base_from_gripper and
  // camera_from_target as measured; outputs are base_from_camera and gripper_from_target.
  std::mt19937 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const Rigid3 baseFromCamera = synth::randomRigid(rng, kPi, 1.0);
    const Rigid3 gripperFromTarget = synth::randomRigid(rng, kPi, 0.1);
    std::vector<PoseSample> samples;
    for (int i = 0; i < 10; ++i) {
      const Rigid3 baseFromGripper = synth::randomRigid(rng, kPi, 0.5);
      const Rigid3 cameraFromTarget =
          baseFromCamera.inverse() * baseFromGripper * gripperFromTarget;
      samples.push_back({std::to_string(i), baseFromGripper, cameraFromTarget});
    }
    HandEyeOptions o;
    o.setup = Setup::EyeToHand;
    auto report = solveHandEye(samples, o);
    ASSERT_TRUE(report) << report.status().toString();
    for (const auto& r : report->results) {
      ASSERT_TRUE(r.ok) << r.error;
      EXPECT_LT((r.handEye.matrix() - baseFromCamera.matrix()).norm(), 1e-9)
          << methodName(r.method);
      EXPECT_LT((r.world.matrix() - gripperFromTarget.matrix()).norm(), 1e-9)
          << methodName(r.method);
      EXPECT_LT(r.spread.translationMMax, 1e-9);
    }
  }
}

TEST(HandEye, DegenerateDataIsRefusedWithAnActionableMessage) {
  std::mt19937 rng(3);
  const Rigid3 x = synth::randomRigid(rng, kPi, 0.1);
  // Too few samples.
  auto scene = synth::makeScene(rng, 2, x);
  auto r = solveHandEye(scene.samples, HandEyeOptions{});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.status().code(), StatusCode::Degenerate);
  EXPECT_NE(r.status().message().find("at least 3"), std::string::npos);
  // Parallel axes: every motion about the same axis.
  std::vector<PoseSample> parallel;
  const Rigid3 baseFromTarget = synth::randomRigid(rng, kPi, 0.5);
  for (int i = 0; i < 6; ++i) {
    const Rigid3 cameraFromTarget(
        geometry::rotationFromAxisAngle(Eigen::Vector3d(0, 0.3, 1), 0.3 * i),
        Eigen::Vector3d(0.01 * i, 0, 0.6));
    parallel.push_back({std::to_string(i),
                        baseFromTarget * cameraFromTarget.inverse() * x.inverse(),
                        cameraFromTarget});
  }
  r = solveHandEye(parallel, HandEyeOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("rotate the gripper about a different axis"),
            std::string::npos)
      << r.status().message();
  // Pure translations (angles too small).
  std::vector<PoseSample> translations;
  for (int i = 0; i < 6; ++i) {
    const Rigid3 cameraFromTarget(
        geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 0, 0), 0.001 * i),
        Eigen::Vector3d(0.05 * i, 0.02 * i * i, 0.6));
    translations.push_back({std::to_string(i),
                            baseFromTarget * cameraFromTarget.inverse() * x.inverse(),
                            cameraFromTarget});
  }
  r = solveHandEye(translations, HandEyeOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("rotation angles too small"), std::string::npos)
      << r.status().message();
  // Duplicate ids and invalid poses are invalid input.
  scene = synth::makeScene(rng, 5, x);
  scene.samples[3].id = scene.samples[1].id;
  r = solveHandEye(scene.samples, HandEyeOptions{});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.status().code(), StatusCode::InvalidInput);
  scene = synth::makeScene(rng, 5, x);
  scene.samples[2].baseFromGripper.rotation()(0, 0) = std::nan("");
  r = solveHandEye(scene.samples, HandEyeOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("NaN"), std::string::npos);
}

TEST(HandEye, ScrewInvariantsFlagTheInconsistentSample) {
  std::mt19937 rng(21);
  const Rigid3 x = synth::randomRigid(rng, kPi, 0.1);
  auto scene = synth::makeScene(rng, 10, x);
  // Sample 7's robot pose is off by 5° and 3 cm (a wrong pose pasted into the file).
  scene.samples[6].baseFromGripper =
      scene.samples[6].baseFromGripper *
      Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 1, 0), 5.0 * kPi / 180.0),
             Eigen::Vector3d(0.03, 0, 0));
  auto report = solveHandEye(scene.samples, HandEyeOptions{});
  ASSERT_TRUE(report) << report.status().toString();
  ASSERT_EQ(report->diagnostics.inconsistentSamples.size(), 1u);
  EXPECT_EQ(report->diagnostics.inconsistentSamples[0], "s7");
  // Its spread residual stands out too.
  const auto& spread = report->results[static_cast<size_t>(report->selected)].spread;
  const auto worst = std::max_element(spread.translationM.begin(), spread.translationM.end()) -
                     spread.translationM.begin();
  EXPECT_EQ(worst, 6);
}

TEST(NonlinearSolver, ReducedFormEqualsTheFullSumAtArbitraryPoints) {
  // The thesis' eq. 2.44 is exact only at the solution; our reduction must be exact anywhere.
  std::mt19937 rng(17);
  for (int trial = 0; trial < 50; ++trial) {
    RotationTranslationProblem pr;
    const int n = 2 + trial;
    for (int i = 0; i < n; ++i) {
      const Rigid3 m = synth::randomRigid(rng, kPi, 0.3);
      const Rigid3 m2 = synth::randomRigid(rng, kPi, 0.3);
      pr.v.push_back(synth::randomRigid(rng, kPi, 1).translation().normalized());
      pr.vPrime.push_back(synth::randomRigid(rng, kPi, 1).translation().normalized());
      pr.k.push_back(m.rotation());
      pr.p.push_back(m.translation());
      pr.pPrime.push_back(m2.translation());
      pr.angle.push_back(1.0);
      pr.useAxis.push_back(i % 5 != 3);
    }
    for (int point = 0; point < 5; ++point) {
      const Rigid3 at = synth::randomRigid(rng, kPi, 0.5);
      const double s1 = 0.01 + 0.01 * point, s2 = 0.002 * (1 + trial % 3);
      const double full = weightedFullCost(pr, at.rotation(), at.translation(), s1, s2);
      const double reduced = reducedCost(pr, at.rotation(), at.translation(), s1, s2);
      EXPECT_NEAR(reduced, full, 1e-9 * full) << "trial " << trial;
    }
  }
}

TEST(NonlinearSolver, NoisyDataFullAndReducedAgreeAndCovarianceIsSane) {
  std::mt19937 rng(23);
  std::normal_distribution<double> g;
  const Rigid3 x = synth::randomRigid(rng, kPi, 0.1);
  auto scene = synth::makeScene(rng, 12, x);
  for (auto& s : scene.samples) {
    s.cameraFromTarget =
        s.cameraFromTarget * Rigid3(geometry::rotationFromRotationVector(
                                        0.002 * Eigen::Vector3d(g(rng), g(rng), g(rng))),
                                    0.001 * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  }
  HandEyeOptions o;
  o.methods = {Method::Nonlinear, Method::NonlinearReduced};
  auto report = solveHandEye(scene.samples, o);
  ASSERT_TRUE(report);
  const auto& full = report->results[0];
  const auto& reduced = report->results[1];
  ASSERT_TRUE(full.ok && reduced.ok);
  EXPECT_LT((full.handEye.matrix() - reduced.handEye.matrix()).norm(), 1e-7);
  ASSERT_TRUE(full.uncertainty.available) << full.uncertainty.note;
  EXPECT_GT(full.uncertainty.rotationDeg, 0.0);
  EXPECT_LT(full.uncertainty.rotationDeg, 2.0);
  EXPECT_GT(full.uncertainty.translationM, 0.0);
  EXPECT_LT(full.uncertainty.translationM, 0.05);
  EXPECT_NEAR(full.uncertainty.rotationDeg, reduced.uncertainty.rotationDeg,
              1e-3 * full.uncertainty.rotationDeg);
  // The estimate is close to the truth (a few σ).
  EXPECT_LT(synth::rotationErrorDeg(full.handEye, x), 6 * full.uncertainty.rotationDeg);
  EXPECT_LT(synth::translationError(full.handEye, x), 6 * full.uncertainty.translationM);
  for (const auto& r : report->results) {
    EXPECT_TRUE(r.handEye.allFinite());
    EXPECT_GT(r.spread.translationMMean, 0.0);
  }
}

TEST(RotationSolvers, SolversAgreeOnNoiseFreeAxesIncludingLargeRotations) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 200; ++trial) {
    const Rigid3 x = synth::randomRigid(rng, kPi, 0.2);
    RotationTranslationProblem pr;
    for (int i = 0; i < 4; ++i) {
      const Rigid3 b = synth::randomRigid(rng, 0.9 * kPi, 0.3);
      const Rigid3 a = x * b * x.inverse();
      const auto ab = geometry::axisAngleFromRotation(b.rotation());
      pr.v.push_back(ab.axis);
      pr.vPrime.push_back(x.rotation() * ab.axis);
      pr.k.push_back(a.rotation());
      pr.p.push_back(b.translation());
      pr.pPrime.push_back(a.translation());
      pr.angle.push_back(ab.angle);
      pr.useAxis.push_back(true);
    }
    auto tsai = solveRotationTsaiLenz(pr);
    auto quat = solveRotationQuaternion(pr);
    ASSERT_TRUE(tsai && quat);
    EXPECT_LT((*tsai - x.rotation()).norm(), 1e-10);
    EXPECT_LT((*quat - x.rotation()).norm(), 1e-10);
    auto t = solveTranslationLinear(pr, *quat);
    ASSERT_TRUE(t);
    EXPECT_LT((*t - x.translation()).norm(), 1e-10);
  }
}
