#pragma once
// The Euclidean bundle adjustment that follows the self-calibration (issue 13): the five
// intrinsics (eq. 3.2), X = camera_from_gripper and the points in the gripper-1 frame, from
// the start given by eq. 3.6, minimising the reprojection error
// Σ_ij ‖p_ij − π(C X Δ_i⁻¹ B_1i P_j)‖² / σ_px². With robot-pose noise (σ_rot, σ_trans > 0),
// each recorded base_from_gripper_i (i ≥ 2) gets a correction Δ_i (base_from_gripper_i Δ_i,
// Δ_1 = I: it is absorbed by the points) with the prior ‖ω_i‖²/σ_rot² + ‖τ_i‖²/σ_trans²;
// otherwise the motions B_1i are held as recorded. Ceres, X's rotation on the quaternion
// manifold. Covariance of (intrinsics, X) from the Jacobian at the
// optimum, scaled by the residual variance.

#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "selfcalib/SelfCalibTypes.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hew::selfcalib {

struct BundleOptions {
  int maxIterations = 200;
  bool refineSkew = true;
  bool computeCovariance = true;
  double huberPx = 0.0;                // > 0: Huber loss of this scale (real data with mismatches)
  double pixelSigma = 0.5;             // px, weights the image residuals against the robot prior
  double robotRotationSigmaDeg = 0.0;  // 0: robot poses exact
  double robotTranslationSigmaM = 0.0;

  bool check(std::string* why) const;
};

struct BundleResult {
  Intrinsics5 intrinsics;
  geometry::Rigid3 cameraFromGripper;
  std::vector<Eigen::Vector3d> pointsInGripper;
  // Order: α_u, α_v, skew, u_c, v_c (px), rotation of X (rad, left perturbation in the camera
  // frame), translation of X (m).
  Eigen::Matrix<double, 11, 11> covariance = Eigen::Matrix<double, 11, 11>::Zero();
  bool covarianceOk = false;
  double rmsBeforePx = 0.0, rmsAfterPx = 0.0;
  std::vector<double> perImageRmsPx;
  std::vector<geometry::Rigid3> robotCorrections;  // Δ_i (identity when the robot is exact)
  int iterations = 0;
};

// Pixel reprojection of one gripper-1 point in image i (B_1i = gripperMotions[i]).
Eigen::Vector2d projectGripperPoint(const Intrinsics5& c, const geometry::Rigid3& cameraFromGripper,
                                    const geometry::Rigid3& gripperMotion,
                                    const Eigen::Vector3d& pointInGripper1);

// Per-image RMS (px) of the tracks under (C, X, points).
std::vector<double> perImageRms(const TrackSet& tracks,
                                const std::vector<geometry::Rigid3>& gripperMotions,
                                const Intrinsics5& c, const geometry::Rigid3& cameraFromGripper,
                                const std::vector<Eigen::Vector3d>& pointsInGripper,
                                double* overallRms = nullptr);

Expected<BundleResult> euclideanBundle(const TrackSet& tracks,
                                       const std::vector<geometry::Rigid3>& gripperMotions,
                                       const Intrinsics5& intrinsics,
                                       const geometry::Rigid3& cameraFromGripper,
                                       const std::vector<Eigen::Vector3d>& pointsInGripper,
                                       const BundleOptions& options);

}  // namespace hew::selfcalib
