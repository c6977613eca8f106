#pragma once
// Where the robot is: a source of base_from_gripper with a host-monotonic stamp
// (acquisition/Clock.h) and a one-line status. Implementations: the TCP JSON-line protocol
// of issue 7 (TcpRobot, README "Robot pose server protocol"), manual entry or paste
// (ManualRobot), the simulated cell (SimulatedCell::robot()). The workbench never commands
// the robot to move.

#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "session/RobotPoseFormat.h"

#include <memory>
#include <optional>
#include <string>

namespace hew::acquisition {

struct RobotPose {
  geometry::Rigid3 baseFromGripper;  // metres
  double stampS = 0;                 // host steady clock: the middle of the request's round trip
  std::string status;  // what the robot side says ("ok", "moving", ...; "" when it says nothing)
  std::optional<double> robotStampS;  // the robot's own "stamp" as sent (its clock, not compared)
  double roundTripS = 0;              // request to reply (TCP)
};

class RobotPoseSource {
 public:
  virtual ~RobotPoseSource();
  virtual std::string uri() const = 0;
  virtual Expected<RobotPose> currentPose() = 0;
  virtual bool connected() const = 0;
  virtual Status reconnect() = 0;
  virtual std::string status() const = 0;  // one line for the status bar
};

// "tcp://HOST:PORT" (the JSON-line protocol; `format`'s convention flags apply to a "pose"
// reply unless the reply carries its own, and a "base_from_gripper" reply is a row-major
// 4×4 in "units" (m by default)), "manual" (ManualRobot). "sim" is refused here: use
// SimulatedCell::robot().
Expected<std::unique_ptr<RobotPoseSource>> openRobot(const std::string& uri,
                                                     const session::RobotPoseFormat& format);

}  // namespace hew::acquisition
