#pragma once
// The image-based servo loop of thesis §5.5 with a fixed camera: each step takes an image
// (the sensor's points s), stops when ‖s* − s‖ < tolerance, otherwise sends
// T_O = g Ĵ⁺ (s* − s) (eq. 5.34) to the robot, Ĵ being either recomputed every step from
// the gripper pose estimated by the chapter-4 paraperspective pose (variable Jacobian) or
// computed once at the goal (constant Jacobian, from the pose that s* gives).
// Servo is steppable (a GUI runs, pauses and steps it in a worker); runServo is the
// controller form for the CLI and the study.

#include "base/Progress.h"
#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "pose/PinholeIntrinsics.h"
#include "pose/PoseSolver.h"
#include "servo/ServoRobot.h"
#include "servo/Twist.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace hew::servo {

enum class JacobianMode {
  Variable,  // (i) of §5.5: Ĵ from the current estimated pose, every step
  Constant,  // (ii): Ĵ once, at the final (desired) pose
};
const char* jacobianModeName(JacobianMode mode);  // "variable", "constant"

// What the controller believes. The calibration errors of §5.7 (cases c–e) are put here;
// the plant (sensor and robot) stays exact.
struct ServoModel {
  pose::PinholeIntrinsics intrinsics;            // α_u, α_v, u_c, v_c (no distortion)
  std::vector<Eigen::Vector3d> pointsInGripper;  // B_j, at least 4
  // Case e: the gripper–camera pose used in Θ and J is (R_err R̂, scale · t̂), R̂, t̂ the
  // estimated (or goal) camera_from_gripper.
  Eigen::Matrix3d poseRotationError = Eigen::Matrix3d::Identity();
  double poseTranslationScale = 1.0;

  bool check(std::string* why) const;
  // The pose the Jacobian is built from, with the case-e error applied.
  geometry::Rigid3 jacobianPose(const geometry::Rigid3& estimatedCameraFromGripper) const;
};

struct ServoOptions {
  double gain = 0.5;               // g of eq. 5.32–5.34 (§5.7: 0.5)
  double periodS = 0.1;            // t_e (§5.7: 100 ms)
  double tolerancePx = 0.5;        // stop at ‖s* − s‖ < this (§5.8)
  int maxIterations = 1000;        // commands sent before giving up
  double divergenceErrorPx = 1e5;  // ‖s* − s‖ above this: diverged
  JacobianMode jacobian = JacobianMode::Variable;
  pose::PoseMethod poseMethod = pose::PoseMethod::Paraperspective;  // chapter 4, §4.5.2
  pose::PoseOptions poseOptions = defaultPoseOptions();
  // Ĵ whose smallest/largest singular value falls below this is refused as singular.
  double singularRatio = 1e-9;

  bool check(std::string* why) const;
  // ε tolerance 1e-8 instead of 1e-10: at the fronto-parallel start of §5.7 the coplanar
  // iteration of §4.5.3 stalls just above 1e-10 (it meets 1e-8 in one iteration there).
  static pose::PoseOptions defaultPoseOptions();
};

struct ServoState {
  int iteration = 0;                        // commands sent before this image
  std::vector<Eigen::Vector2d> featuresPx;  // s
  Eigen::VectorXd errorPx;                  // s* − s, (u_1 v_1 … u_n v_n)
  double errorNormPx = 0.0;
  Twist twistInGripper = Twist::Zero();  // T_O sent after this image (0 when converged)
  // The pose Ĵ was built from (before the case-e error): estimated now (variable) or at
  // the goal (constant).
  geometry::Rigid3 estimatedCameraFromGripper;
  bool converged = false;
};

class Servo {
 public:
  // goalPx = s*, in the model's point order (servo/GoalPattern.h computes it).
  static Expected<std::unique_ptr<Servo>> create(const ServoOptions& options,
                                                 const ServoModel& model,
                                                 std::vector<Eigen::Vector2d> goalPx,
                                                 FeatureSensor& sensor, ServoRobot& robot);
  // One pass of the §5.5 loop. After convergence it measures again and sends nothing.
  // NotConverged once maxIterations commands were sent or the error diverged; the error of
  // the sensor, the pose or the robot otherwise.
  Expected<ServoState> step();

  bool converged() const { return converged_; }
  int iterations() const { return iterations_; }
  const std::vector<ServoState>& history() const { return history_; }
  const std::vector<Eigen::Vector2d>& goalPx() const { return goalPx_; }
  const ServoOptions& options() const { return options_; }
  const ServoModel& model() const { return model_; }
  const geometry::Rigid3& goalCameraFromGripper() const { return goalPose_; }

 private:
  Servo(const ServoOptions& options, const ServoModel& model, std::vector<Eigen::Vector2d> goalPx,
        FeatureSensor& sensor, ServoRobot& robot);
  Expected<geometry::Rigid3> estimatePose(const std::vector<Eigen::Vector2d>& pixels) const;
  Expected<Twist> command(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error) const;

  ServoOptions options_;
  ServoModel model_;
  std::vector<Eigen::Vector2d> goalPx_;
  Eigen::VectorXd goal_;
  FeatureSensor& sensor_;
  ServoRobot& robot_;
  geometry::Rigid3 goalPose_;  // chapter-4 pose of s*
  Eigen::MatrixXd constantJacobian_;
  bool hasPrevious_ = false;
  geometry::Rigid3 previousPose_;
  std::vector<ServoState> history_;
  int iterations_ = 0;
  bool converged_ = false;
};

struct ServoRun {
  std::vector<ServoState> history;  // one state per image, the last one converged or not
  bool converged = false;
  int iterations = 0;  // commands sent
  double finalErrorPx = 0.0;
  std::string stopReason;  // "converged", or the status that ended the run
};

// Runs a servo to convergence; NotConverged/Degenerate/… end the run without an error
// (stopReason says why, converged = false). Errors: bad options, model or goal; Cancelled.
Expected<ServoRun> runServo(const ServoOptions& options, const ServoModel& model,
                            const std::vector<Eigen::Vector2d>& goalPx, FeatureSensor& sensor,
                            ServoRobot& robot, ProgressSink& progress, const StopToken& stop);

}  // namespace hew::servo
