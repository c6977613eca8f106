#include "servo/ServoRobot.h"

#include <iomanip>
#include <sstream>

namespace hew::servo {

FeatureSensor::~FeatureSensor() = default;
void FeatureSensor::expectMotion(const std::vector<Eigen::Vector2d>&, double) {}
ServoRobot::~ServoRobot() = default;

Status SimulatedArm::applyTwist(const Twist& twistInGripper, double periodS) {
  if (!twistInGripper.allFinite() || !(periodS > 0))
    return Status::invalidInput("simulated arm: the twist is not finite or the period is not > 0");
  cameraFromGripper_ =
      moveByTwist(cameraFromGripper_, twistScale_.cwiseProduct(twistInGripper), periodS);
  return Status::ok();
}

Status SimulatedArm::applyIncrement(const geometry::Rigid3& gripperFromMovedGripper) {
  if (!gripperFromMovedGripper.allFinite())
    return Status::invalidInput("simulated arm: the increment is not a finite transform");
  cameraFromGripper_ = cameraFromGripper_ * gripperFromMovedGripper;
  return Status::ok();
}

Expected<std::vector<Eigen::Vector2d>> SimulatedCamera::measure() {
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(pointsInGripper_.size());
  for (const auto& p : pointsInGripper_) {
    const Eigen::Vector3d q = arm_.cameraFromGripper() * p;
    if (!(q.z() > 1e-6))
      return Status::degenerate("simulated camera: a gripper point went behind the camera");
    pixels.push_back(pose::projectToPixel(intrinsics_, q));
  }
  return pixels;
}

Status TwistStream::applyTwist(const Twist& twistInGripper, double periodS) {
  std::ostringstream line;
  line << std::setprecision(9) << "{\"step\": " << step_++ << ", \"period_s\": " << periodS
       << ", \"v_gripper_m_per_s\": [" << twistInGripper(0) << ", " << twistInGripper(1) << ", "
       << twistInGripper(2) << "], \"omega_gripper_rad_per_s\": [" << twistInGripper(3) << ", "
       << twistInGripper(4) << ", " << twistInGripper(5) << "]}\n";
  out_ << line.str() << std::flush;
  return next_ ? next_->applyTwist(twistInGripper, periodS) : Status::ok();
}

}  // namespace hew::servo
