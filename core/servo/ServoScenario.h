#pragma once
// The simulation protocol of thesis §5.7: 4 points on a 10 cm square fixed on the gripper,
// start [0, 0, 0]° / [0, 0, 150] cm in the camera frame, t_e = 100 ms, g = 0.5,
// α_u = 1500, α_v = 1000, u_c = v_c = 256; experiments 1–3 and the error cases a–f. The
// errors enter the controller's model only; the plant and the image stay exact, and s* is
// taught (the true image at the goal: "s* est correctement calculé"). In case b the arm
// executes the distorted twist.

#include "base/Progress.h"
#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "pose/PinholeIntrinsics.h"
#include "servo/Servo.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hew::servo {

// "[a, b, c]° / [x, y, z] cm" of §5.7 as camera_from_gripper. [assumption, stated in
// docs/servo.md] roll-pitch-yaw of §1.2.3: R = Rz(c) Ry(b) Rx(a).
geometry::Rigid3 poseFromDegCm(const Eigen::Vector3d& anglesDeg, const Eigen::Vector3d& positionCm);

struct ServoSetup {
  pose::PinholeIntrinsics intrinsics = thesisIntrinsics();
  // [assumption] (0,0,0), (10,0,0), (10,10,0), (0,10,0) cm: experiment 3 needs a point at
  // the gripper origin.
  std::vector<Eigen::Vector3d> pointsInGripper = thesisPoints();
  geometry::Rigid3 startCameraFromGripper = poseFromDegCm({0, 0, 0}, {0, 0, 150});

  static pose::PinholeIntrinsics thesisIntrinsics();
  static std::vector<Eigen::Vector3d> thesisPoints();
};

struct Experiment {
  int id = 1;
  std::string name;  // "small offset", …
  geometry::Rigid3 goalCameraFromGripper;
};
// Exp 1: [15,15,15]° [10,10,115] cm; exp 2: [30,30,30]° [10,10,80] cm; exp 3: [20,20,20]°
// [0,0,100] cm (the point at the gripper origin is on the optical axis at start and goal).
std::vector<Experiment> thesisExperiments();

enum class ErrorCase { A, B, C, D, E, F };
const std::vector<ErrorCase>& allErrorCases();
char errorCaseLetter(ErrorCase c);
const char* errorCaseDescription(ErrorCase c);

struct Perturbation {
  Twist twistScale = Twist::Ones();  // b: the robot executes Diag(·) T_O
  geometry::Rigid3 pointsError;      // c: B̂_j = R_c B_j + t_c
  double alphaVScale = 1.0;          // d: α̂_v = scale · α_v
  Eigen::Matrix3d poseRotationError = Eigen::Matrix3d::Identity();  // e: R̂ = R_err R
  double poseTranslationScale = 1.0;                                // e: t̂ = scale · t
};
// b: Diag[0.9, 1.2, 0.8, 1.1, 1.2, 0.7]; c: +2 cm on x, y, z and rpy [5, 5, 5]°; d: α_v +20 %;
// e: 8° about (1, 1, 1)/√3 [assumption: the axis] and +10 % translation; f: all four.
Perturbation perturbationFor(ErrorCase c);
// The controller's model: the setup's points, intrinsics and pose with the errors applied.
ServoModel perturbedModel(const ServoSetup& setup, const Perturbation& p);

struct SimulatedServo {
  ServoRun run;
  std::vector<geometry::Rigid3> trueCameraFromGripper;  // the arm at each image of run.history
  std::vector<Eigen::Vector2d> goalPx;
};

// One §5.7 run: SimulatedArm + SimulatedCamera, s* taught at the goal, the given errors.
Expected<SimulatedServo> simulateServo(const ServoSetup& setup,
                                       const geometry::Rigid3& goalCameraFromGripper,
                                       const Perturbation& perturbation,
                                       const ServoOptions& options, ProgressSink& progress,
                                       const StopToken& stop);

}  // namespace hew::servo
