#pragma once
// Data types of the hand-eye solvers (thesis chapter 2). Frames, once and for all:
//
//   thesis            frame-explicit name                      OpenCV calibrateHandEye
//   A_i (eq. 2.2)     cameraFromTarget of sample i             R_target2cam, t_target2cam
//   A = A2 A1⁻¹       camera2FromCamera1                       (built inside)
//   B_i (eq. 2.3)     baseFromGripper of sample i              R_gripper2base, t_gripper2base
//   B = B2⁻¹ B1       gripper2FromGripper1                     (built inside)
//   X in AX = XB      cameraFromGripper (we report gripperFromCamera = X⁻¹)   R_cam2gripper
//   Y in MY = M'YB    targetFromGripper at the first sample (X = A1 Y, eq. 2.8)

#include "geometry/Rigid3.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace hew::handeye {

using geometry::Rigid3;

enum class Setup { EyeInHand, EyeToHand };
const char* setupName(Setup s);  // "eye-in-hand", "eye-to-hand"

// Which pairs of samples make the motions (A, B).
enum class MotionSet {
  Auto,         // all pairs up to 40 samples (780 motions), consecutive pairs beyond
  First,        // every sample against the first (thesis eq. 2.9)
  Consecutive,  // (1,2), (2,3), ...
  AllPairs      // every i < j, N(N−1)/2 motions (what OpenCV builds)
};
const char* motionSetName(MotionSet m);  // "auto", "first", "consecutive", "all-pairs"

enum class Method {
  TsaiLenz,            // m = tan(θ/2) n, eq. 2.40 unweighted (sign: erratum E2), then §2.6.2
  Quaternion,          // eigenvector of the 4×4 matrix of eq. 2.41, unweighted, then §2.6.2
  Nonlinear,           // simultaneous rotation+translation, eq. 2.43, Ceres + quaternion manifold
  NonlinearReduced,    // the same objective summed exactly into 12 residuals (cf. eq. 2.44)
  TsaiLenzWeighted,    // eq. 2.40, each motion's rows weighted by its axis' inverse σ
  QuaternionWeighted,  // eq. 2.41, weighted likewise (OpenCV's Horaud weights implicitly)
  MaximumLikelihood    // errors in variables over the absolute poses (MaximumLikelihood.h)
};
// "tsai-lenz", "quaternion", "nonlinear", "nonlinear-reduced", "tsai-lenz-weighted",
// "quaternion-weighted", "maximum-likelihood"
const char* methodName(Method m);

// One robot pose with the camera's view of the target at that pose.
struct PoseSample {
  std::string id;
  Rigid3 baseFromGripper;   // B_i
  Rigid3 cameraFromTarget;  // A_i
};

// A motion between samples `from` and `to` (indices into the samples).
struct Motion {
  size_t from = 0, to = 0;
  Rigid3 camera2FromCamera1;    // A = A_to A_from⁻¹
  Rigid3 gripper2FromGripper1;  // B = B_to⁻¹ B_from
};

// 1σ uncertainty of an estimated transform, in its own frame's tangent space
// (rotation as a rotation vector right-multiplied, translation in metres).
struct Uncertainty {
  bool available = false;
  double rotationDeg = 0.0;   // 1σ of the rotation angle error (sqrt of the trace of the
                              // 3×3 rotation covariance), degrees
  double translationM = 0.0;  // 1σ of the translation error norm (sqrt of the trace), m
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();  // [rot rad; t m]
  std::string note;  // how it was computed, or why it is unavailable
};

// Spread of the transform that should be constant over the samples (eye-in-hand:
// baseFromTarget = baseFromGripper · gripperFromCamera · cameraFromTarget), each sample
// against their chordal mean.
struct SpreadResiduals {
  std::vector<double> rotationDeg;   // per sample
  std::vector<double> translationM;  // per sample
  double rotationDegMean = 0.0, rotationDegMax = 0.0, rotationDegRms = 0.0;
  double translationMMean = 0.0, translationMMax = 0.0, translationMRms = 0.0;
};

// The residual metrics of the thesis' real-data tables, so that a result can be set beside
// them. AX = XB (Tab. 2.1–2.3), over the motions the solver used, X = camera_from_gripper
// (camera_from_base eye-to-hand):
//   rotation      Σ‖R_A R_X − R_X R_B‖²_F
//   translation   Σ‖(R_A − I) t_X − R_X t_B + t_A‖² / Σ‖R_X t_B − t_A‖²
// AX = ZB (Tab. 2.4–2.5), over the samples:
//   rotation      Σ‖R_A R_X − R_Z R_B‖²_F
//   translation   (Σ‖R_A t_X + t_A − R_Z t_B − t_Z‖² / Σ‖R_A t_X + t_A‖²)^½
struct ThesisResiduals {
  bool available = false;
  double rotationSumSq = 0.0, translationRelative = 0.0;
};

// Per-motion residuals of AX = XB: angle of (A X)⁻¹(X B) and norm of its translation.
struct MotionResiduals {
  std::vector<double> rotationDeg;
  std::vector<double> translationM;
  double rotationDegMean = 0.0, translationMMean = 0.0;
  ThesisResiduals thesis;  // Tab. 2.1–2.3
};

// Screw invariants of one motion (thesis eq. 2.22–2.23): a consistent sample pair has
// θ_A = θ_B and d_A = d_B.
struct MotionInvariants {
  size_t from = 0, to = 0;
  double angleCameraDeg = 0.0, angleGripperDeg = 0.0;
  double pitchCameraM = 0.0, pitchGripperM = 0.0;  // translation along the axis
  double angleMismatchDeg = 0.0;                   // |θ_A − θ_B|
  double pitchMismatchM = 0.0;  // ||d_A| − |d_B|| near π, |d_A − d_B| otherwise
  bool inconsistent = false;    // beyond the thresholds of the options
};

struct Diagnostics {
  size_t sampleCount = 0;
  size_t motionCount = 0;
  std::string motionSet;  // the set actually used
  double minMotionAngleDeg = 0.0, maxMotionAngleDeg = 0.0, medianMotionAngleDeg = 0.0;
  // Singular values of the stacked unit rotation axes (n × 3) of the gripper motions,
  // divided by sqrt(n): the smallest is 0 when all axes are parallel.
  Eigen::Vector3d axisSingularValues = Eigen::Vector3d::Zero();
  double largestAxisSpreadDeg = 0.0;  // the largest angle between two motion axes
  // What the motions determine of X's rotation (handeye/detail/Determinacy.h): the spread of
  // the gripper axes weighted by 2 sin(θ/2), the rotation noise (1σ per axis of a motion,
  // camera against robot) estimated from |θ_A − θ_B| (or its floor), and the predicted 1σ of
  // X's rotation about the least determined direction, the motions' common axis.
  double weightedAxisSpreadDeg = 0.0;
  double rotationNoiseDeg = 0.0;
  double leastDeterminedRotationDeg = 0.0;
  // The common axis in the gripper frame (eye-to-hand: the base frame) and in the camera
  // frame. When the rotations are all about one axis (singleAxis), X maps the one onto the
  // other (thesis eq. 2.16): that part of X is determined, its rotation about the axis and
  // its translation along it are not (eq. 2.19).
  Eigen::Vector3d commonAxisGripper = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d commonAxisCamera = Eigen::Vector3d::UnitZ();
  bool singleAxis = false;
  std::vector<MotionInvariants> invariants;
  std::vector<std::string> inconsistentSamples;  // ids flagged by the invariants
  std::vector<std::string> warnings;             // worth reading, not blocking
  bool nearPiMotions = false;                    // motions within 10° of π (axis signs fixed)
  bool degenerate = false;
  std::string degenerateReason;  // actionable message when degenerate
};

// The names of the two transforms a hand-eye setup determines (README "Frames"):
//   eye-in-hand: handEye = gripper_from_camera (X⁻¹ of AX = XB, eq. 2.1), world = base_from_target
//   eye-to-hand: handEye = base_from_camera,                           world = gripper_from_target
struct FrameNames {
  const char* handEye;         // "gripper_from_camera" | "base_from_camera"
  const char* handEyeInverse;  // "camera_from_gripper" | "camera_from_base"
  const char* world;           // "base_from_target" | "gripper_from_target"
  const char* spreadOf;        // the transform whose per-sample spread is reported
};
FrameNames frameNames(Setup s);

// The prediction of one sample by the estimate from the other samples (validation): the
// constant transform (base_from_target eye-in-hand, gripper_from_target eye-to-hand) the
// others predict against the one this sample observes.
struct SamplePrediction {
  double rotationDeg = 0.0;
  double translationM = 0.0;
  double mahalanobis2 = -1.0;  // against the noise model (maximum likelihood only), else −1
  Rigid3 handEye, world;       // estimated without the sample
};

// Summary of a method's leave-one-out predictions.
struct PredictionSummary {
  bool available = false;
  std::string scheme;  // "leave-one-out", "10-fold", or why not computed
  double rotationDegMean = 0.0, rotationDegRms = 0.0;
  double translationMMean = 0.0, translationMRms = 0.0;
};

// Noise levels of the poses as the maximum-likelihood method estimated them (1σ per axis).
struct NoiseEstimate {
  bool available = false;
  bool tied = false;  // robot and camera levels not separable (no images): reported together
  double robotRotationDeg = 0.0, robotTranslationM = 0.0;
  double cameraRotationDeg = 0.0, cameraTranslationM = 0.0;  // when no corners
  double cornerSigmaPx = 0.0;                                // when corners gave the camera part
  std::string text;  // "robot ≈ 0.30 mm / 0.020°, corners ≈ 0.25 px"
};

struct MethodResult {
  Method method = Method::TsaiLenz;
  Setup setup = Setup::EyeInHand;
  bool ok = false;
  std::string error;  // when !ok: why
  // The outputs, by the frames of `setup` (frameNames(setup)): only what is true is filled.
  Rigid3 handEye;          // gripper_from_camera (eye-in-hand) | base_from_camera (eye-to-hand)
  Rigid3 world;            // base_from_target (eye-in-hand) | gripper_from_target (eye-to-hand)
  SpreadResiduals spread;  // of frameNames(setup).spreadOf over the samples
  MotionResiduals motionResiduals;
  Uncertainty uncertainty;  // of handEye
  int iterations = 0;       // nonlinear methods
  double timeUs = 0.0;      // solve time (this method alone)
  // Validation: each sample predicted from the others (empty when not computed).
  std::vector<SamplePrediction> predictions;
  PredictionSummary prediction;
};

}  // namespace hew::handeye
