#pragma once
// A pose the workbench suggests, in the robot's own terms: the numbers its controller takes
// (the inverse of robotPoseFromNumbers, for the vendor presets of RobotPoseFormat.h), and the
// move from where the tool is, in tool coordinates, for a technician jogging the arm.

#include "geometry/Rigid3.h"
#include "session/RobotPoseFormat.h"

#include <string>
#include <vector>

namespace hew::session {

// The numbers of `format` (without an id) for base_from_gripper: robotPoseFromNumbers of them
// gives the pose back. Euler angles in (−180°, 180°]; near gimbal lock the first and last angles
// share the rotation, as the controllers do.
std::vector<double> robotPoseToNumbers(const geometry::Rigid3& baseFromGripper,
                                       const RobotPoseFormat& format);

// "UR: x 331.6 y 208.8 z 371.5 mm, rx 2.1416 ry −0.3000 rz 0.4000 rad" for a preset ("ur",
// "kuka", "fanuc", "abb", "franka"); "" or an unknown name gives base_from_gripper as
// x y z (mm) and roll pitch yaw (°, REP-103).
std::string describeRobotPose(const geometry::Rigid3& baseFromGripper, const std::string& preset);

// The move from the tool's current pose to the target, both base_from_gripper, in the current
// tool's coordinates: "in tool coordinates: move x +12.0 y −40.0 z +5.0 mm, then rotate 25.0°
// about tool (+0.12, +0.98, −0.10) (≈ +Y)". "already there" within 0.05° and 0.05 mm.
std::string describeToolMove(const geometry::Rigid3& baseFromCurrent,
                             const geometry::Rigid3& baseFromTarget);

}  // namespace hew::session
