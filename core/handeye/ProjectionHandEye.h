#pragma once
// Hand-eye calibration from projection matrices alone, MY = M'YB (thesis sections 2.2.3,
// 2.4): no decomposition into intrinsics and extrinsics. With each M_i = [N_i | n_i]
// scaled so that ‖(m31, m32, m33)‖ = 1 and signed so that the target lies in front of the
// camera, T_i = [N_1⁻¹N_i | N_1⁻¹(n_i − n_1)] equals A_1⁻¹A_i (the intrinsics cancel), and
// N = N_1⁻¹N_2, t_N = N_1⁻¹(n_2 − n_1) are the motions of eq. (2.28)–(2.30). Using T_i in
// place of camera_from_target, AX = XB becomes the equations of Y = targetFromGripper at
// the first sample (X = A_1 Y, eq. 2.8), solved by the same three solvers.

#include "base/Status.h"
#include "handeye/HandEye.h"

#include <Eigen/Core>

namespace hew::handeye {

struct ProjectionSample {
  std::string id;
  Rigid3 baseFromGripper;                  // B_i
  Eigen::Matrix<double, 3, 4> projection;  // M_i, any scale and sign
};

struct ProjectionHandEyeReport {
  HandEyeReport handEye;      // results: cameraFromGripper holds Y⁻¹... see below
  std::string firstSampleId;  // the sample whose target frame Y refers to
  // Per result (same order as handEye.results): Y = targetFromGripper at the first sample.
  std::vector<Rigid3> targetFromGripper;
  // Largest deviation of N_1⁻¹N_i from a rotation (‖NᵀN − I‖): large when the intrinsics
  // changed between images or the matrices are inconsistent.
  double maxRotationDefect = 0.0;
};

// Normalises M: ‖(m31, m32, m33)‖ = 1 and m34 > 0 (the target origin in front).
Expected<Eigen::Matrix<double, 3, 4>> normalizeProjection(const Eigen::Matrix<double, 3, 4>& m);

// MY = M'YB for eye-in-hand (the camera rides on the gripper). The reported results have
// cameraFromGripper = Y (the "camera" being the target frame at the first sample), and
// baseFromTarget, spread and diagnostics as for AX = XB.
Expected<ProjectionHandEyeReport> solveProjectionHandEye(
    const std::vector<ProjectionSample>& samples, const HandEyeOptions& options);

// A line of sight: all points point + s·direction (direction unit).
struct Line3 {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

// The line of sight of image point (u, v) of the first image (eq. 2.14–2.15 define it in the
// calibration frame), expressed in the gripper frame with Y = targetFromGripper.
Line3 lineOfSightInGripper(const Eigen::Matrix<double, 3, 4>& firstProjection,
                           const Rigid3& targetFromGripper, double u, double v);

}  // namespace hew::handeye
