// The control law of §5.5 on the §5.7 protocol: convergence of both Jacobians in the three
// experiments, the exponential decrease of ‖e‖ with the variable Jacobian, decoupling in
// experiment 3, the error cases, and the steppable loop.
#include "servo/Servo.h"
#include "servo/ServoScenario.h"
#include "servo/ServoStudy.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace hew;
using namespace hew::servo;

namespace {

SimulatedServo simulate(int experiment, JacobianMode mode, ErrorCase c = ErrorCase::A) {
  ServoOptions o;
  o.jacobian = mode;
  NullProgress quiet;
  auto sim = simulateServo(ServoSetup{}, thesisExperiments()[experiment - 1].goalCameraFromGripper,
                           perturbationFor(c), o, quiet, StopToken());
  EXPECT_TRUE(sim.hasValue()) << sim.status().toString();
  return sim ? *sim : SimulatedServo{};
}

}  // namespace

TEST(Servo, BothJacobiansConvergeInTheThreeExperimentsWithoutPerturbation) {
  for (int ex = 1; ex <= 3; ++ex)
    for (JacobianMode mode : {JacobianMode::Variable, JacobianMode::Constant}) {
      const SimulatedServo sim = simulate(ex, mode);
      EXPECT_TRUE(sim.run.converged)
          << "exp " << ex << " " << jacobianModeName(mode) << ": " << sim.run.stopReason;
      EXPECT_LT(sim.run.finalErrorPx, 0.5);
      // The gripper really is at the goal: s = s* fixes the pose for 4 points.
      const auto goal = thesisExperiments()[ex - 1].goalCameraFromGripper;
      EXPECT_LT((sim.trueCameraFromGripper.back().translation() - goal.translation()).norm(),
                0.005);
    }
}

TEST(Servo, VariableJacobianDecreasesTheErrorMonotonicallyAtOneMinusGTe) {
  for (int ex = 1; ex <= 3; ++ex) {
    const SimulatedServo sim = simulate(ex, JacobianMode::Variable);
    const ServoRunSummary s = summariseRun(sim.run);
    ASSERT_TRUE(s.converged);
    EXPECT_TRUE(s.monotonic) << "exp " << ex << ", max ratio " << s.maxDecay;
    EXPECT_NEAR(s.medianDecay, 1 - 0.5 * 0.1, 0.005) << "exp " << ex;
    EXPECT_LT(s.maxDecay, 0.97) << "exp " << ex;
    // Exponential: ln(‖e₀‖/0.5)/−ln(0.95) iterations, give or take a few.
    const double expected = std::log(s.initialErrorPx / 0.5) / -std::log(0.95);
    EXPECT_NEAR(s.iterations, expected, 0.1 * expected) << "exp " << ex;
  }
}

// Claim 3 (decoupling). The strict form of the acceptance check, "< 1e-6 px with the
// variable J", does not hold for eq. 5.34: s* − s is not in the range of J (8 features, 6
// DOF), so J J⁺ (s* − s) has nonzero on-axis components (3.2 and 4.8 px at the start of
// experiment 3) and the point drifts by up to 0.40 px before coming back. What holds, and
// is tested: it stays below the 0.5 px stop tolerance with the variable J, while the
// constant J moves it by ~92 px (docs/servo.md).
TEST(Servo, Experiment3OnAxisPointStaysWithVariableJacobianNotWithConstant) {
  const SimulatedServo var = simulate(3, JacobianMode::Variable);
  const SimulatedServo cst = simulate(3, JacobianMode::Constant);
  ASSERT_TRUE(var.run.converged);
  ASSERT_TRUE(cst.run.converged);
  const double varMax = summariseRun(var.run).onAxisMaxPx,
               cstMax = summariseRun(cst.run).onAxisMaxPx;
  EXPECT_LT(varMax, 0.5);
  EXPECT_GT(cstMax, 50.0);
  EXPECT_LT(varMax, cstMax / 100);
  // It starts and ends on the optical axis, at the image centre.
  EXPECT_LT((var.run.history.front().featuresPx[0] - Eigen::Vector2d(256, 256)).norm(), 1e-9);
  EXPECT_LT((var.run.history.back().featuresPx[0] - Eigen::Vector2d(256, 256)).norm(), 0.5);
}

TEST(Servo, VariableJacobianConvergesInEveryErrorCase) {
  // The thesis runs the error cases in experiments 1 and 2 (figs. 5.11, 5.16).
  for (int ex = 1; ex <= 2; ++ex)
    for (ErrorCase c : allErrorCases()) {
      const SimulatedServo sim = simulate(ex, JacobianMode::Variable, c);
      EXPECT_TRUE(sim.run.converged)
          << "exp " << ex << " case " << errorCaseLetter(c) << ": " << sim.run.stopReason;
    }
}

TEST(Servo, IsSteppableAndStopsSendingOnceConverged) {
  const ServoSetup setup;
  SimulatedArm arm(setup.startCameraFromGripper);
  SimulatedCamera camera(arm, setup.intrinsics, setup.pointsInGripper);
  const geometry::Rigid3 goal = poseFromDegCm({5, 0, 0}, {2, 0, 140});
  std::vector<Eigen::Vector2d> goalPx;
  for (const auto& p : setup.pointsInGripper)
    goalPx.push_back(pose::projectToPixel(setup.intrinsics, goal * p));
  ServoModel model{setup.intrinsics, setup.pointsInGripper};
  auto servo = Servo::create(ServoOptions{}, model, goalPx, camera, arm);
  ASSERT_TRUE(servo.hasValue()) << servo.status().toString();
  auto first = (*servo)->step();
  ASSERT_TRUE(first.hasValue());
  EXPECT_EQ(first->iteration, 0);
  EXPECT_GT(first->twistInGripper.norm(), 0);
  int steps = 1;
  while (!(*servo)->converged() && steps < 500) {
    ASSERT_TRUE((*servo)->step().hasValue());
    ++steps;
  }
  ASSERT_TRUE((*servo)->converged());
  const geometry::Rigid3 at = arm.cameraFromGripper();
  auto again = (*servo)->step();
  ASSERT_TRUE(again.hasValue());
  EXPECT_TRUE(again->converged);
  EXPECT_EQ(again->twistInGripper.norm(), 0);
  EXPECT_EQ((arm.cameraFromGripper().translation() - at.translation()).norm(), 0);
  EXPECT_EQ((*servo)->history().size(), static_cast<size_t>(steps + 1));
}

TEST(Servo, RefusesBadInputAndReportsNonConvergence) {
  const ServoSetup setup;
  SimulatedArm arm(setup.startCameraFromGripper);
  SimulatedCamera camera(arm, setup.intrinsics, setup.pointsInGripper);
  ServoModel model{setup.intrinsics, setup.pointsInGripper};
  std::vector<Eigen::Vector2d> goal(3, Eigen::Vector2d(256, 256));
  EXPECT_EQ(Servo::create(ServoOptions{}, model, goal, camera, arm).status().code(),
            StatusCode::InvalidInput);
  ServoOptions bad;
  bad.gain = -1;
  std::string why;
  EXPECT_FALSE(bad.check(&why));
  ServoModel three{setup.intrinsics, {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}}};
  EXPECT_FALSE(three.check(&why));
  // Two iterations are not enough for experiment 1.
  ServoOptions few;
  few.maxIterations = 2;
  NullProgress quiet;
  auto sim = simulateServo(setup, thesisExperiments()[0].goalCameraFromGripper, {}, few, quiet,
                           StopToken());
  ASSERT_TRUE(sim.hasValue());
  EXPECT_FALSE(sim->run.converged);
  EXPECT_EQ(sim->run.iterations, 2);
  EXPECT_NE(sim->run.stopReason.find("not converged"), std::string::npos);
}

TEST(Servo, RunServoCancelsOnStop) {
  const ServoSetup setup;
  SimulatedArm arm(setup.startCameraFromGripper);
  SimulatedCamera camera(arm, setup.intrinsics, setup.pointsInGripper);
  const auto goal = thesisExperiments()[0].goalCameraFromGripper;
  std::vector<Eigen::Vector2d> goalPx;
  for (const auto& p : setup.pointsInGripper)
    goalPx.push_back(pose::projectToPixel(setup.intrinsics, goal * p));
  StopSource stop;
  stop.requestStop();
  NullProgress quiet;
  auto run = runServo(ServoOptions{}, ServoModel{setup.intrinsics, setup.pointsInGripper}, goalPx,
                      camera, arm, quiet, stop.token());
  EXPECT_EQ(run.status().code(), StatusCode::Cancelled);
}

TEST(Servo, RobotModelErrorIsExecutedByThePlant) {
  // Case b: the arm executes Diag[0.9, 1.2, 0.8, 1.1, 1.2, 0.7] T_O.
  const Perturbation p = perturbationFor(ErrorCase::B);
  SimulatedArm arm(geometry::Rigid3::identity(), p.twistScale);
  Twist t;
  t << 1, 1, 1, 0, 0, 0;
  ASSERT_TRUE(arm.applyTwist(t, 0.1).isOk());
  EXPECT_NEAR(arm.cameraFromGripper().translation().x(), 0.09, 1e-12);
  EXPECT_NEAR(arm.cameraFromGripper().translation().y(), 0.12, 1e-12);
  EXPECT_NEAR(arm.cameraFromGripper().translation().z(), 0.08, 1e-12);
}

TEST(TwistStream, PrintsOneJsonLinePerCommandAndForwards) {
  std::ostringstream out;
  SimulatedArm arm(geometry::Rigid3::identity());
  TwistStream stream(out, &arm);
  Twist t;
  t << 0.01, 0, 0, 0, 0, 0.1;
  ASSERT_TRUE(stream.applyTwist(t, 0.1).isOk());
  ASSERT_TRUE(stream.applyTwist(t, 0.1).isOk());
  const std::string s = out.str();
  EXPECT_NE(s.find("\"step\": 1"), std::string::npos);
  EXPECT_NE(s.find("\"v_gripper_m_per_s\": [0.01, 0, 0]"), std::string::npos);
  EXPECT_NEAR(arm.cameraFromGripper().translation().x(), 0.002, 1e-6);
}
