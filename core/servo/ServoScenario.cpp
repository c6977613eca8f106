#include "servo/ServoScenario.h"

#include "geometry/Rotation.h"
#include "servo/GoalPattern.h"

#include <cmath>

namespace hew::servo {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

geometry::Rigid3 poseFromDegCm(const Eigen::Vector3d& a, const Eigen::Vector3d& cm) {
  return {geometry::rotationFromRollPitchYaw({a.x() * kDeg, a.y() * kDeg, a.z() * kDeg}),
          0.01 * cm};
}

pose::PinholeIntrinsics ServoSetup::thesisIntrinsics() {
  pose::PinholeIntrinsics k;
  k.fx = 1500, k.fy = 1000, k.cx = 256, k.cy = 256;
  return k;
}

std::vector<Eigen::Vector3d> ServoSetup::thesisPoints() {
  return {{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.1, 0}, {0, 0.1, 0}};
}

std::vector<Experiment> thesisExperiments() {
  return {
      {1, "small offset", poseFromDegCm({15, 15, 15}, {10, 10, 115})},
      {2, "large offset", poseFromDegCm({30, 30, 30}, {10, 10, 80})},
      {3, "medium offset, a point on the optical axis", poseFromDegCm({20, 20, 20}, {0, 0, 100})}};
}

const std::vector<ErrorCase>& allErrorCases() {
  static const std::vector<ErrorCase> all = {ErrorCase::A, ErrorCase::B, ErrorCase::C,
                                             ErrorCase::D, ErrorCase::E, ErrorCase::F};
  return all;
}

char errorCaseLetter(ErrorCase c) { return static_cast<char>('a' + static_cast<int>(c)); }

const char* errorCaseDescription(ErrorCase c) {
  switch (c) {
    case ErrorCase::A:
      return "ideal";
    case ErrorCase::B:
      return "robot model: twist x Diag[0.9,1.2,0.8,1.1,1.2,0.7]";
    case ErrorCase::C:
      return "gripper points: +2 cm, 5 deg about each axis";
    case ErrorCase::D:
      return "camera: alpha_v +20 %";
    case ErrorCase::E:
      return "gripper-camera pose: 8 deg, +10 % translation";
    case ErrorCase::F:
      return "all together";
  }
  return "";
}

Perturbation perturbationFor(ErrorCase c) {
  Perturbation p;
  const bool all = c == ErrorCase::F;
  if (all || c == ErrorCase::B) p.twistScale << 0.9, 1.2, 0.8, 1.1, 1.2, 0.7;
  if (all || c == ErrorCase::C) p.pointsError = poseFromDegCm({5, 5, 5}, {2, 2, 2});
  if (all || c == ErrorCase::D) p.alphaVScale = 1.2;
  if (all || c == ErrorCase::E) {
    p.poseRotationError =
        geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 1, 1).normalized(), 8 * kDeg);
    p.poseTranslationScale = 1.1;
  }
  return p;
}

ServoModel perturbedModel(const ServoSetup& setup, const Perturbation& p) {
  ServoModel m;
  m.intrinsics = setup.intrinsics;
  m.intrinsics.fy *= p.alphaVScale;
  for (const auto& b : setup.pointsInGripper) m.pointsInGripper.push_back(p.pointsError * b);
  m.poseRotationError = p.poseRotationError;
  m.poseTranslationScale = p.poseTranslationScale;
  return m;
}

Expected<SimulatedServo> simulateServo(const ServoSetup& setup, const geometry::Rigid3& goal,
                                       const Perturbation& perturbation,
                                       const ServoOptions& options, ProgressSink& progress,
                                       const StopToken& stop) {
  SimulatedServo out;
  SimulatedArm arm(goal, perturbation.twistScale);
  SimulatedCamera camera(arm, setup.intrinsics, setup.pointsInGripper);
  auto taught = goalByTeaching(camera);  // the gripper at the goal once, to teach s*
  if (!taught) return taught.status();
  out.goalPx = *taught;
  arm.setCameraFromGripper(setup.startCameraFromGripper);
  auto servo = Servo::create(options, perturbedModel(setup, perturbation), out.goalPx, camera, arm);
  if (!servo) return servo.status();
  while (true) {
    if (stop.stopRequested()) return Status::cancelled("servo simulation: stopped by the user");
    out.trueCameraFromGripper.push_back(arm.cameraFromGripper());
    auto state = (*servo)->step();
    if (!state) {
      out.run.stopReason = state.status().toString();
      break;
    }
    if (state->converged) {
      out.run.stopReason = "converged";
      break;
    }
    if (state->iteration % 20 == 0)
      progress.report(0.0, "servo: iteration " + std::to_string(state->iteration) +
                               ", ‖s* − s‖ = " + std::to_string(state->errorNormPx) + " px");
  }
  out.run.history = (*servo)->history();
  out.trueCameraFromGripper.resize(out.run.history.size());
  out.run.converged = (*servo)->converged();
  out.run.iterations = (*servo)->iterations();
  out.run.finalErrorPx = out.run.history.empty() ? 0.0 : out.run.history.back().errorNormPx;
  return out;
}

}  // namespace hew::servo
