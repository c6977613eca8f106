#include "servo/Servo.h"

#include "geometry/Rotation.h"
#include "servo/InteractionMatrix.h"

#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace hew::servo {

const char* jacobianModeName(JacobianMode mode) {
  return mode == JacobianMode::Variable ? "variable" : "constant";
}

bool ServoModel::check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (pointsInGripper.size() < 4)
    return fail(
        "servo model: at least 4 gripper points (3 give a singular Ĵ at infinitely many poses, "
        "§5.5)");
  for (const auto& p : pointsInGripper)
    if (!p.allFinite()) return fail("servo model: a gripper point is not finite");
  if (!(intrinsics.fx != 0 && intrinsics.fy != 0) || !std::isfinite(intrinsics.fx) ||
      !std::isfinite(intrinsics.fy) || !std::isfinite(intrinsics.cx) ||
      !std::isfinite(intrinsics.cy))
    return fail("servo model: α_u, α_v must be finite and nonzero, u_c, v_c finite");
  if (!geometry::isRotation(poseRotationError, 1e-6))
    return fail("servo model: the case-e rotation error is not a rotation");
  if (!(poseTranslationScale > 0) || !std::isfinite(poseTranslationScale))
    return fail("servo model: the case-e translation scale must be > 0");
  return true;
}

geometry::Rigid3 ServoModel::jacobianPose(const geometry::Rigid3& estimated) const {
  return {poseRotationError * estimated.rotation(), poseTranslationScale * estimated.translation()};
}

bool ServoOptions::check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(gain > 0) || !std::isfinite(gain)) return fail("servo: the gain g must be > 0 (eq. 5.32)");
  if (!(periodS > 0) || !std::isfinite(periodS)) return fail("servo: the period t_e must be > 0 s");
  if (!(gain * periodS < 2.0))
    return fail("servo: g·t_e must be below 2 or the sampled loop oscillates (§5.7 uses 0.05)");
  if (!(tolerancePx > 0)) return fail("servo: the stop tolerance must be > 0 px");
  if (maxIterations < 1) return fail("servo: maxIterations must be >= 1");
  if (!(divergenceErrorPx > tolerancePx))
    return fail("servo: divergenceErrorPx must exceed the tolerance");
  if (!(singularRatio > 0 && singularRatio < 1))
    return fail("servo: singularRatio must be in (0, 1)");
  return poseOptions.check(why);
}

pose::PoseOptions ServoOptions::defaultPoseOptions() {
  pose::PoseOptions o;
  o.epsilonTolerance = 1e-8;
  return o;
}

namespace {

Eigen::VectorXd stack(const std::vector<Eigen::Vector2d>& pixels) {
  Eigen::VectorXd s(2 * pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i) s.segment<2>(2 * i) = pixels[i];
  return s;
}

}  // namespace

Servo::Servo(const ServoOptions& options, const ServoModel& model,
             std::vector<Eigen::Vector2d> goalPx, FeatureSensor& sensor, ServoRobot& robot)
    : options_(options),
      model_(model),
      goalPx_(std::move(goalPx)),
      goal_(stack(goalPx_)),
      sensor_(sensor),
      robot_(robot) {}

Expected<std::unique_ptr<Servo>> Servo::create(const ServoOptions& options, const ServoModel& model,
                                               std::vector<Eigen::Vector2d> goalPx,
                                               FeatureSensor& sensor, ServoRobot& robot) {
  std::string why;
  if (!options.check(&why) || !model.check(&why)) return Status::invalidInput(why);
  if (goalPx.size() != model.pointsInGripper.size())
    return Status::invalidInput("servo: the goal pattern s* has " + std::to_string(goalPx.size()) +
                                " points, the model " +
                                std::to_string(model.pointsInGripper.size()));
  for (const auto& g : goalPx)
    if (!g.allFinite()) return Status::invalidInput("servo: the goal pattern s* is not finite");
  std::unique_ptr<Servo> servo(new Servo(options, model, std::move(goalPx), sensor, robot));
  // The pose s* stands for: the constant Jacobian's linearisation point (§5.5 (ii)).
  auto goalPose = servo->estimatePose(servo->goalPx_);
  if (!goalPose)
    return Status(goalPose.status().code(), "servo: no gripper pose fits the goal pattern s*: " +
                                                goalPose.status().message());
  servo->goalPose_ = *goalPose;
  servo->constantJacobian_ =
      pointsJacobianPixel(model.jacobianPose(*goalPose), model.pointsInGripper, model.intrinsics);
  return servo;
}

Expected<geometry::Rigid3> Servo::estimatePose(const std::vector<Eigen::Vector2d>& pixels) const {
  auto pose = pose::estimatePose(options_.poseMethod, model_.pointsInGripper, pixels,
                                 model_.intrinsics, options_.poseOptions);
  if (!pose) return pose.status();
  if (!hasPrevious_ || pose->solutions.size() < 2) return pose->cameraFromObject;
  // Coplanar points have two poses (fig. 4.8). Of those that fit the image about as well as
  // the best, keep the one nearest the previous estimate: the gripper moved by one step.
  const double best = pose->solutions.front().reprojectionRmsPx;
  geometry::Rigid3 chosen = pose->cameraFromObject;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& s : pose->solutions) {
    if (s.reprojectionRmsPx > std::max(2.0 * best, best + 0.5)) continue;
    const double angle =
        geometry::angleBetween(s.cameraFromObject.rotation(), previousPose_.rotation());
    if (angle < nearest) {
      nearest = angle;
      chosen = s.cameraFromObject;
    }
  }
  return chosen;
}

Expected<Twist> Servo::command(const Eigen::MatrixXd& jacobian,
                               const Eigen::VectorXd& error) const {
  if (!jacobian.allFinite()) return Status::degenerate("servo: the image Jacobian is not finite");
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  if (!(sv(sv.size() - 1) > options_.singularRatio * sv(0)))
    return Status::degenerate(
        "servo: the image Jacobian is singular here (rank < 6): add points or move off the "
        "singular pose");
  // Eq. 5.34: the least-squares, minimum-norm twist, J⁺ = (JᵀJ)⁻¹Jᵀ.
  return Twist(options_.gain * svd.solve(error));
}

Expected<ServoState> Servo::step() {
  auto pixels = sensor_.measure();
  if (!pixels) return pixels.status();
  if (pixels->size() != goalPx_.size())
    return Status::invalidInput("servo: the sensor returned " + std::to_string(pixels->size()) +
                                " points, the goal has " + std::to_string(goalPx_.size()));
  ServoState state;
  state.iteration = iterations_;
  state.featuresPx = *pixels;
  state.errorPx = goal_ - stack(*pixels);
  state.errorNormPx = state.errorPx.norm();
  state.estimatedCameraFromGripper = goalPose_;
  if (state.errorNormPx < options_.tolerancePx) {
    converged_ = true;
    state.converged = true;
    history_.push_back(state);
    return state;
  }
  converged_ = false;
  if (!(state.errorNormPx < options_.divergenceErrorPx) || !std::isfinite(state.errorNormPx)) {
    history_.push_back(state);
    return Status::notConverged("servo: diverged, ‖s* − s‖ = " + std::to_string(state.errorNormPx) +
                                " px");
  }
  if (iterations_ >= options_.maxIterations) {
    history_.push_back(state);
    return Status::notConverged("servo: not converged after " + std::to_string(iterations_) +
                                " iterations, ‖s* − s‖ = " + std::to_string(state.errorNormPx) +
                                " px");
  }
  Eigen::MatrixXd jacobian = constantJacobian_;
  if (options_.jacobian == JacobianMode::Variable) {
    auto pose = estimatePose(*pixels);  // §5.5 step 4
    if (!pose) {
      history_.push_back(state);
      return Status(pose.status().code(), "servo: gripper pose: " + pose.status().message());
    }
    state.estimatedCameraFromGripper = *pose;
    previousPose_ = *pose;
    hasPrevious_ = true;
    jacobian = pointsJacobianPixel(model_.jacobianPose(*pose), model_.pointsInGripper,
                                   model_.intrinsics);  // step 5, eq. 5.14
  }
  auto twist = command(jacobian, state.errorPx);  // step 6, eq. 5.34
  if (!twist) {
    history_.push_back(state);
    return twist.status();
  }
  state.twistInGripper = *twist;
  // §5.9.2: the points are expected to move by d = g (s* − s) t_e.
  std::vector<Eigen::Vector2d> displacement(goalPx_.size());
  for (size_t i = 0; i < goalPx_.size(); ++i)
    displacement[i] = options_.gain * options_.periodS * state.errorPx.segment<2>(2 * i);
  double depth = 0;
  const geometry::Rigid3& at = state.estimatedCameraFromGripper;
  for (const auto& p : model_.pointsInGripper) depth += (at * p).z();
  sensor_.expectMotion(displacement, depth / static_cast<double>(model_.pointsInGripper.size()));
  history_.push_back(state);
  if (Status s = robot_.applyTwist(*twist, options_.periodS); !s) return s;
  ++iterations_;
  return state;
}

Expected<ServoRun> runServo(const ServoOptions& options, const ServoModel& model,
                            const std::vector<Eigen::Vector2d>& goalPx, FeatureSensor& sensor,
                            ServoRobot& robot, ProgressSink& progress, const StopToken& stop) {
  auto servo = Servo::create(options, model, goalPx, sensor, robot);
  if (!servo) return servo.status();
  ServoRun run;
  double firstError = -1;
  while (true) {
    if (stop.stopRequested()) return Status::cancelled("servo: stopped by the user");
    auto state = (*servo)->step();
    if (!state) {
      run.stopReason = state.status().toString();
      break;
    }
    if (firstError < 0) firstError = state->errorNormPx;
    if (state->converged) {
      run.stopReason = "converged";
      break;
    }
    if (state->iteration % 10 == 0 && firstError > 0)
      progress.report(std::clamp(std::log(firstError / state->errorNormPx) /
                                     std::log(firstError / options.tolerancePx),
                                 0.0, 1.0),
                      "servo: ‖s* − s‖ = " + std::to_string(state->errorNormPx) + " px");
  }
  run.history = (*servo)->history();
  run.converged = (*servo)->converged();
  run.iterations = (*servo)->iterations();
  run.finalErrorPx = run.history.empty() ? 0.0 : run.history.back().errorNormPx;
  return run;
}

}  // namespace hew::servo
