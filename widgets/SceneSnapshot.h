#pragma once
// A plain, Qt-free and VTK-free copy of what the 3D view, the plots and the report show.
// The GUI builds one from the session and the last solve (SnapshotFactory), hands it to the
// views by value, and the headless report builds the same one, so both draw one scene.
// All transforms are frame-explicit (<to>From<from>); lengths in metres, angles in degrees.

#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "geometry/Screw.h"
#include "session/CalibrationResult.h"

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace hew::widgets {

using geometry::Rigid3;

// The one sample vocabulary of core/session (Good, OverThreshold, Inconsistent, Excluded,
// Rejected, Pending): the views colour what the assessment decided, they decide nothing.
using SampleState = session::SampleVerdict;
const char* sampleStateName(SampleState s);  // display words ("over threshold"), Palette.cpp

struct SampleView {
  std::string id;
  SampleState state = SampleState::Good;
  std::string reason;      // why it is not Good, in words
  Rigid3 baseFromGripper;  // robot pose (B_i)
  bool hasCameraPose = true;
  Rigid3 cameraFromTarget;  // camera's view of the target (A_i)
  // Residual of this sample under the selected method: the spread of the transform that
  // must be constant (eye-in-hand: baseFromTarget), against its mean. NaN when unsolved.
  double rotationResidualDeg = std::numeric_limits<double>::quiet_NaN();
  double translationResidualMm = std::numeric_limits<double>::quiet_NaN();
  // The prediction of this sample by the other samples (°, mm, px) and its statistical test
  // against the estimated noise (σ); NaN when not computed.
  double predictedRotationDeg = std::numeric_limits<double>::quiet_NaN();
  double predictedTranslationMm = std::numeric_limits<double>::quiet_NaN();
  double predictedPx = std::numeric_limits<double>::quiet_NaN();
  double testSigmas = std::numeric_limits<double>::quiet_NaN();
  // Image evidence (pixels), when the session has it: detected corners and the corners
  // reprojected through the solved chain. Either may be empty.
  std::string imagePath;
  std::vector<Eigen::Vector2d> detectedCorners;
  std::vector<Eigen::Vector2d> reprojectedCorners;
  // True when the session has no detections and detectedCorners are the board projected
  // through this sample's own camera pose (cameraFromTarget) instead.
  bool cornersFromPose = false;
};

// The session's camera model (pinhole + distortion), the one core type.
using CameraIntrinsics = camera::CameraIntrinsics;

struct TargetLayoutView {
  std::string type = "chessboard";
  int cols = 9, rows = 6;  // inner corners (chessboard)
  double squareM = 0.025;
  // Board points in the target frame (metres), e.g. the chessboard's inner corners.
  std::vector<Eigen::Vector3d> points;
};

// One motion between two samples drawn as two screw axes in the base frame: the one the
// robot reports (from baseFromGripper) and the one the camera sees (from cameraFromTarget
// mapped through the calibrated chain). The invariants (angle θ and pitch d of thesis
// eq. 2.22–2.23) agree for a consistent pair; the colour shows by how much they differ.
struct MotionView {
  size_t from = 0, to = 0;
  geometry::Screw robotScrewInBase;
  std::optional<geometry::Screw> visionScrewInBase;  // needs a solution
  double angleRobotDeg = 0, angleCameraDeg = 0;
  double pitchRobotMm = 0, pitchCameraMm = 0;
  double angleMismatchDeg = 0;
  double pitchMismatchMm = 0;
  bool inconsistent = false;
};

// One solver's outcome, for the residual and comparison plots.
struct MethodView {
  std::string name;
  bool ok = false;
  std::string error;
  std::vector<double> rotationResidualDeg;  // per sample (sample order; NaN if unused)
  std::vector<double> translationResidualMm;
  double rotationRmsDeg = 0, translationRmsMm = 0;
  double rotationSigmaDeg = 0, translationSigmaMm = 0;  // 1σ of the estimate, 0 if unknown
  double timeUs = 0;
};

struct SceneSnapshot {
  bool eyeInHand = true;
  std::string title;
  std::vector<SampleView> samples;
  CameraIntrinsics camera;
  bool cameraKnown = false;  // false: the session has no intrinsics (a nominal camera is drawn)
  TargetLayoutView target;
  // The calibrated transforms of the selected method, when solved: eye-in-hand fills
  // gripperFromCamera (X⁻¹, thesis eq. 2.1) and baseFromTarget; eye-to-hand fills
  // baseFromCamera and gripperFromTarget.
  std::optional<Rigid3> gripperFromCamera;
  std::optional<Rigid3> baseFromTarget;
  std::optional<Rigid3> baseFromCamera;     // eye-to-hand
  std::optional<Rigid3> gripperFromTarget;  // eye-to-hand
  std::vector<MotionView> motions;
  // The next pose the guided mode suggests (base_from_gripper), with the camera mount it assumes
  // (the solved X, or the guided policy's estimate): drawn as a ghost gripper and camera whose
  // frustum reaches the board, so that the technician sees where the robot is to go.
  std::optional<Rigid3> suggestedBaseFromGripper;
  std::optional<Rigid3> suggestedGripperFromCamera;
  // Scene points without a target (self-calibration's metric reconstruction, thesis
  // chapter 3), in the base frame; drawn as dots.
  std::vector<Eigen::Vector3d> pointsInBase;
  // A second cloud in another colour (violet), e.g. the projective reconstruction beside the
  // metric one of self-calibration.
  std::vector<Eigen::Vector3d> secondaryPointsInBase;
  // Legend lines replacing the hand-eye one (sample states, screw axes) when not empty.
  std::vector<std::string> legend;
  std::vector<MethodView> methods;
  int selectedMethod = -1;
  int selectedSample = -1;
  double maxRotationResidualDeg = 0.5;  // thresholds the user set (for colours and plots)
  double maxTranslationResidualMm = 2.0;
  double maxAngleMismatchDeg = 0.5;  // invariant agreement thresholds
  double maxPitchMismatchMm = 2.0;
};

}  // namespace hew::widgets
