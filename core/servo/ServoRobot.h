#pragma once
// What the servo loop (§5.5) talks to: a sensor that returns the image points b_j of the
// gripper points (steps 1–3) and a robot that executes the gripper twist T_O (step 6).
// SimulatedArm is the plant of the §5.7 simulations (incremental moves, with the robot-
// model error of case b); SimulatedCamera projects through it exactly. TwistStream writes
// the commanded twists as JSON lines for a real arm's controller: only when the user asks.

#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "pose/PinholeIntrinsics.h"
#include "servo/Twist.h"

#include <Eigen/Core>

#include <ostream>
#include <vector>

namespace hew::servo {

class FeatureSensor {
 public:
  virtual ~FeatureSensor();
  // The pixels of the gripper points in the current image, in the model's order.
  virtual Expected<std::vector<Eigen::Vector2d>> measure() = 0;
  // The loop's prediction for the next image (§5.9.2): each point is expected to move by
  // displacementPx = g (s* − s) t_e, the gripper being at depthM. Trackers use it.
  virtual void expectMotion(const std::vector<Eigen::Vector2d>& displacementPx, double depthM);
};

class ServoRobot {
 public:
  virtual ~ServoRobot();
  // Executes T_O (gripper frame) for periodS seconds.
  virtual Status applyTwist(const Twist& twistInGripper, double periodS) = 0;
};

// The simulated arm of §5.7: the true camera_from_gripper L_k, moved by
// L_{k+1} = L_k [R_d, V t_e] with the executed twist Diag(twistScale) T_O (error case b
// uses Diag[0.9, 1.2, 0.8, 1.1, 1.2, 0.7]). Velocity commands and incremental moves are the
// same thing here: a twist held for one period.
class SimulatedArm final : public ServoRobot {
 public:
  explicit SimulatedArm(const geometry::Rigid3& cameraFromGripper,
                        const Twist& twistScale = Twist::Ones())
      : cameraFromGripper_(cameraFromGripper), twistScale_(twistScale) {}
  Status applyTwist(const Twist& twistInGripper, double periodS) override;
  // An incremental move given as a displacement gripper_k_from_gripper_k+1.
  Status applyIncrement(const geometry::Rigid3& gripperFromMovedGripper);
  const geometry::Rigid3& cameraFromGripper() const { return cameraFromGripper_; }
  void setCameraFromGripper(const geometry::Rigid3& pose) { cameraFromGripper_ = pose; }

 private:
  geometry::Rigid3 cameraFromGripper_;
  Twist twistScale_;
};

// Exact pinhole projection of the true gripper points at the arm's true pose; refuses
// (Degenerate) when a point is behind the camera.
class SimulatedCamera final : public FeatureSensor {
 public:
  SimulatedCamera(const SimulatedArm& arm, const pose::PinholeIntrinsics& intrinsics,
                  std::vector<Eigen::Vector3d> pointsInGripper)
      : arm_(arm), intrinsics_(intrinsics), pointsInGripper_(std::move(pointsInGripper)) {}
  Expected<std::vector<Eigen::Vector2d>> measure() override;

 private:
  const SimulatedArm& arm_;
  pose::PinholeIntrinsics intrinsics_;
  std::vector<Eigen::Vector3d> pointsInGripper_;
};

// One JSON line per command: {"step", "period_s", "v_gripper_m_per_s": [3],
// "omega_gripper_rad_per_s": [3]}, then forwards to `next` when given (the simulation).
class TwistStream final : public ServoRobot {
 public:
  explicit TwistStream(std::ostream& out, ServoRobot* next = nullptr) : out_(out), next_(next) {}
  Status applyTwist(const Twist& twistInGripper, double periodS) override;

 private:
  std::ostream& out_;
  ServoRobot* next_;
  int step_ = 0;
};

}  // namespace hew::servo
