#pragma once
// A robot pose typed or pasted by the technician (a teach pendant's display, a controller
// log): the numbers of one pose in the session's convention flags (session/RobotPoseFormat:
// UR x y z rx ry rz, KUKA X Y Z A B C in mm and degrees, ...) or, whatever the flags, 16
// numbers of a row-major 4×4. Separators: spaces, commas, semicolons, brackets.

#include "acquisition/RobotPoseSource.h"

#include <mutex>
#include <optional>

namespace hew::acquisition {

class ManualRobot final : public RobotPoseSource {
 public:
  explicit ManualRobot(const session::RobotPoseFormat& format = {});

  // Parses `text` with the robot's format; nothing changes on error.
  Status setPoseText(const std::string& text);
  Status setPoseText(const std::string& text, const session::RobotPoseFormat& format);
  void setPose(const geometry::Rigid3& baseFromGripper);
  void clear();
  session::RobotPoseFormat format() const { return format_; }

  std::string uri() const override { return "manual"; }
  // The pose entered last, stamped now (the technician vouches the robot is there).
  Expected<RobotPose> currentPose() override;
  bool connected() const override { return true; }
  Status reconnect() override { return Status::ok(); }
  std::string status() const override;

 private:
  session::RobotPoseFormat format_;
  std::optional<geometry::Rigid3> pose_;
  double enteredS_ = 0;
  mutable std::mutex mutex_;
};

// The numbers of a pasted pose; a token that is not a number is an InvalidInput naming it.
Expected<std::vector<double>> numbersFromText(const std::string& text);

}  // namespace hew::acquisition
