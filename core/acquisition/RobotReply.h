#pragma once
// One line of the robot pose protocol (README "Robot pose server protocol"), both ways:
//   request  {"get":"pose","id":7}
//   reply    {"id":7,"base_from_gripper":[16 numbers,
//   row-major],"units":"m","stamp":12.5,"status":"ok"} or
//   {"id":7,"pose":[numbers],"units":"mm","rotation":"euler-zyx-deg","direction":"base_from_gripper"}
//            (or "preset":"kuka"): the numbers read with the convention flags of
//            session/RobotPoseFormat, the reply's own flags over the client's
//   or       {"id":7,"error":"robot not homed"}
// Pure functions: no socket here, so that every malformed case is unit-tested.

#include "acquisition/RobotPoseSource.h"

#include <cstdint>
#include <optional>
#include <string>

namespace hew::acquisition {

struct RobotReply {
  std::optional<uint64_t> id;  // echoed request id, when the server sends it
  bool isError = false;
  std::string error;  // the server's "error" text
  RobotPose pose;     // when !isError (stampS left 0: the caller stamps it)
};

std::string poseRequestLine(uint64_t id);  // with the trailing newline

// A malformed line (not JSON, not an object, wrong field types, bad numbers, not a rigid
// transform) is an InvalidInput Status naming the problem and quoting the line's start.
Expected<RobotReply> parseRobotReply(const std::string& line,
                                     const session::RobotPoseFormat& format);

}  // namespace hew::acquisition
