#pragma once
// What the collected samples already constrain, and which pose to take next (guided mode).
// Qt-free (moved from app/gui, which keeps a thin adapter). Works in the camera's frame so that it
// needs no solution yet: the rotation axes of the camera motions A and of the gripper motions B
// differ by the fixed rotation of X (thesis eq. 2.22, k_A = R_X k_B), so their coverage and the
// singular values of the stacked axes are the same.
//
// The suggested move is an orbit of the camera about an axis through the board centre
// (the board stays in view), chosen among many candidate axes and angles as the one that
// most raises the smallest singular value of the stacked unit axes — the quantity the
// rotation error of X scales with (1/σ_min) — subject to: the whole board inside the
// image with a margin, the viewing tilt under a limit, the distance inside the range where
// the board is neither too small nor too large for the intrinsics, and (once X is known)
// the gripper position inside the reachable box the user sets.

#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "handeye/HandEyeTypes.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace hew::acquisition {

struct AdvisorLimits {
  double maxTiltDeg = 50.0;  // angle between the optical axis and the board normal
  double minTiltDeg = 0.0;   // views closer to fronto-parallel determine the board's tilt poorly
  // 0 = off: refuse views whose orientation is within this angle of a sample already taken.
  double minViewSeparationDeg = 0.0;
  // Orbit from any of the last 8 samples' views, not only the last one (the robot goes
  // back there first; B_new is computed from that sample's pose).
  bool orbitFromAnySample = false;
  double maxMoveDeg = 40.0;           // largest rotation per move the user accepts
  double imageMarginFraction = 0.05;  // board corners this far inside the image border
  // Reachable gripper positions (base frame), used once gripperFromCamera is known.
  double minRadiusM = 0.15, maxRadiusM = 0.90;  // distance from the base z axis
  double minHeightM = 0.0, maxHeightM = 1.2;    // z
};

struct AdvisorInput {
  std::vector<handeye::PoseSample> samples;  // used samples, in order
  camera::CameraIntrinsics camera;           // the image check projects with its distortion
  std::vector<Eigen::Vector3d> boardPoints;  // target frame, metres (e.g. the layout's points)
  std::optional<geometry::Rigid3> gripperFromCamera;  // eye-in-hand solution, if any
  double currentRotationSigmaDeg = 0.0;               // 1σ of X's rotation now (0 = unknown)
  AdvisorLimits limits;
};

struct PoseSuggestion {
  bool found = false;
  std::string message;  // what to do, or why nothing fits
  Eigen::Vector3d axisInCamera = Eigen::Vector3d::UnitX();
  double angleDeg = 0.0;
  double predictedSigmaMin = 0.0;  // smallest singular value after the move
  double predictedRotationSigmaDeg = 0.0;
  double tiltDeg = 0.0, distanceM = 0.0;
  std::optional<geometry::Rigid3> baseFromGripper;  // where to send the robot (needs X)
  std::string baseSampleId;                         // the sample whose view the orbit starts from
};

struct CoverageReport {
  std::vector<Eigen::Vector3d> axes;  // unit rotation axes of consecutive camera motions
  std::vector<double> anglesDeg;
  Eigen::Vector3d singularValues = Eigen::Vector3d::Zero();  // of the stacked axes / sqrt(n)
  double minDistanceM = 0, maxDistanceM = 0;                 // usable camera-to-board distances
  PoseSuggestion next;
};

CoverageReport adviseNextPose(const AdvisorInput& input);

}  // namespace hew::acquisition
