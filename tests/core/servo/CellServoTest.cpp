// The servo driving acquisition's simulated cell (eye-to-hand) through incremental moves.
#include "geometry/Rotation.h"
#include "servo/CellServo.h"
#include "servo/Servo.h"

#include <gtest/gtest.h>

using namespace hew;
using namespace hew::servo;

namespace {

std::unique_ptr<acquisition::SimulatedCell> makeCell(double noiseDeg, double noiseM) {
  auto o = acquisition::defaultSimulatedCell(handeye::Setup::EyeToHand);
  o.robotNoiseDeg = noiseDeg, o.robotNoiseM = noiseM;
  auto cell = acquisition::SimulatedCell::create(o);
  EXPECT_TRUE(cell.hasValue()) << cell.status().toString();
  return cell ? std::move(*cell) : nullptr;
}

}  // namespace

TEST(CellServo, TheCellArmReachesATaughtGoal) {
  for (double noise : {0.0, 1.0}) {
    auto cell = makeCell(0.01 * noise, 0.0001 * noise);
    ASSERT_TRUE(cell);
    const geometry::Rigid3 home = cell->homePose();
    const geometry::Rigid3 goal =
        home * geometry::Rigid3(geometry::rotationFromRollPitchYaw({0.08, -0.05, 0.1}),
                                Eigen::Vector3d(0.02, -0.01, 0.03));
    const auto corners = cellOuterCorners(*cell);
    ASSERT_EQ(corners.size(), 4u);
    CellPointCamera camera(*cell, corners);
    CellArm arm(*cell);
    ASSERT_TRUE(cell->moveTo(goal).isOk());
    auto goalPx = camera.measure();  // teaching
    ASSERT_TRUE(goalPx.hasValue());
    ASSERT_TRUE(cell->moveTo(home).isOk());
    ServoModel model{cellIntrinsics(*cell), cellPointsInGripper(*cell, corners)};
    ServoOptions o;
    o.tolerancePx = noise > 0 ? 1.0 : 0.5;
    NullProgress quiet;
    auto run = runServo(o, model, *goalPx, camera, arm, quiet, StopToken());
    ASSERT_TRUE(run.hasValue()) << run.status().toString();
    EXPECT_TRUE(run->converged) << run->stopReason;
    auto at = cell->robot().currentPose();
    ASSERT_TRUE(at.hasValue());
    EXPECT_LT((at->baseFromGripper.translation() - goal.translation()).norm(), 0.003);
    EXPECT_GT(cell->moves(), 20u);
  }
}
