#pragma once
// The servo on the simulated cell of core/acquisition (issue 7), set up eye-to-hand: the
// cell's camera is fixed and its target rides on the gripper, as in chapter 5. CellArm
// executes each twist as an incremental move base_from_gripper_{k+1} = base_from_gripper_k
// [R_d, V_O t_e] through SimulatedCell::moveTo (with the cell's repeatability, refusing a
// move that would lose the target); CellPointCamera reports the pixels of chosen target
// points at the pose the arm really reached (projection, no image processing).
// A separate library (hew_servo_cell) so that hew_servo does not depend on acquisition.

#include "acquisition/SimulatedCell.h"
#include "servo/ServoRobot.h"

#include <vector>

namespace hew::servo {

class CellArm final : public ServoRobot {
 public:
  explicit CellArm(acquisition::SimulatedCell& cell) : cell_(cell) {}
  Status applyTwist(const Twist& twistInGripper, double periodS) override;

 private:
  acquisition::SimulatedCell& cell_;
};

class CellPointCamera final : public FeatureSensor {
 public:
  CellPointCamera(const acquisition::SimulatedCell& cell,
                  std::vector<Eigen::Vector3d> pointsInTarget)
      : cell_(cell), pointsInTarget_(std::move(pointsInTarget)) {}
  Expected<std::vector<Eigen::Vector2d>> measure() override;

 private:
  const acquisition::SimulatedCell& cell_;
  std::vector<Eigen::Vector3d> pointsInTarget_;
};

// The cell's pinhole intrinsics (its distortion is ignored by the servo model).
pose::PinholeIntrinsics cellIntrinsics(const acquisition::SimulatedCell& cell);
// Target points in the gripper frame: gripper_from_target · p (the cell must be eye-to-hand).
std::vector<Eigen::Vector3d> cellPointsInGripper(
    const acquisition::SimulatedCell& cell, const std::vector<Eigen::Vector3d>& pointsInTarget);
// The 4 outer corners of the cell's target layout (its first and last rows' ends).
std::vector<Eigen::Vector3d> cellOuterCorners(const acquisition::SimulatedCell& cell);

}  // namespace hew::servo
