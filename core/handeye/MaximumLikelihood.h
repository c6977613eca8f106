#pragma once
// Maximum-likelihood hand-eye estimate over absolute poses, errors in variables, O(n).
//
// Both measured poses of a sample are noisy: the robot's base_from_gripper B_i and the
// camera's camera_from_target A_i. The closed forms (section 2.6) and the motion-based
// objective of eq. 2.43 combine pairs of samples, so one bad pose enters many motions and the
// motions' errors are correlated. Here every sample contributes once, through the chain that
// must be constant (eye-in-hand W = base_from_target = B_i · G · A_i with G =
// gripper_from_camera; eye-to-hand W = gripper_from_target = B_i⁻¹ · G · A_i with G =
// base_from_camera), and the unknown true poses of each sample are nuisance parameters
// eliminated at first order (the Schur complement of their 6×6 blocks): the per-sample
// residual e_i = (Log(R_Wᵀ R_chain), R_Wᵀ(t_chain − t_W)) is weighted by its own covariance
//   C_i = J_B,i Σ_B J_B,iᵀ + J_A,i Σ_A,i J_A,iᵀ,
// the robot noise Σ_B and the camera pose noise Σ_A,i (isotropic, or the PnP covariance of
// that image) carried through the chain's Jacobians. The estimate minimises Σ e_iᵀ C_i⁻¹ e_i
// over (G, W) by Gauss–Newton on SO(3) × ℝ³ (12 unknowns, a 12×12 system per iteration).
//
// Noise levels are estimated from the data by variance-component estimation: each group's
// weighted residual equals its redundancy (Förstner), solved by Helmert's equations with the
// Gauss–Newton steps (detail/VarianceComponents.h). Without images the robot's and the camera's
// share of a rotation (or a translation) error cannot be told apart, so the two are tied (Tied);
// with per-image covariances from the corners the camera part is known and the robot's levels are
// estimated (RobotOnly).
//
// Leave-one-out: the estimate without sample i follows from the full one by one exact
// Gauss–Newton downdate, Δ_i = (N − N_i)⁻¹ J_iᵀ C_i⁻¹ e_i, so all n predictions cost O(n).

#include "base/Progress.h"
#include "base/Status.h"
#include "handeye/HandEyeTypes.h"

#include <Eigen/Core>

#include <vector>

namespace hew::handeye {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;

// 1σ per axis of one pose's error: rotation in rad, translation in m.
struct PoseNoiseLevel {
  double rotationRad = 0.0;
  double translationM = 0.0;
};

// Frames of the noise: the robot's rotation error right-multiplies base_from_gripper's rotation
// (gripper frame), its translation error adds in the base frame; the camera's rotation error
// left-multiplies camera_from_target's rotation, its translation error adds, both in the camera
// frame (the frame of a PnP covariance).
struct PoseNoiseModel {
  PoseNoiseLevel robot{0.02 * M_PI / 180.0, 0.0003};  // a typical arm; estimated by default
  PoseNoiseLevel camera{0.05 * M_PI / 180.0, 0.0005};
  // Optional, one per sample: covariance of camera_from_target's (rotation, translation) error
  // at 1 px corner noise (from the PnP Jacobian); scaled by cornerSigmaPx². Replaces `camera`.
  std::vector<Matrix6d> cameraAtOnePx;
  double cornerSigmaPx = 0.0;
};

enum class NoiseEstimation {
  None,      // use the levels given
  Tied,      // robot and camera levels equal, rotation and translation estimated (no images)
  RobotOnly  // camera covariance known (corners), robot rotation and translation estimated
};

struct MaximumLikelihoodOptions {
  Setup setup = Setup::EyeInHand;
  PoseNoiseModel noise;  // initial levels (NoiseEstimation::None: the levels used)
  NoiseEstimation estimate = NoiseEstimation::Tied;
  int maxIterations = 30;
  bool leaveOneOut = true;
  const StopToken* stop = nullptr;  // checked at every iteration
};

// The prediction of sample i by the estimate from the other samples.
struct LeaveOneOutPrediction {
  geometry::Rigid3 handEye, world;  // estimated without sample i
  double rotationDeg = 0.0;         // angle between predicted and observed constant transform
  double translationM = 0.0;        // distance between them
  double mahalanobis2 = 0.0;  // e_(−i)ᵀ (C_i + J_i N_(−i)⁻¹ J_iᵀ)⁻¹ e_(−i), ~ χ²(6)
};

struct MaximumLikelihoodResult {
  geometry::Rigid3 handEye;  // gripper_from_camera (eye-in-hand) | base_from_camera
  geometry::Rigid3 world;    // base_from_target (eye-in-hand) | gripper_from_target
  // Covariance of (ω_G, δt_G, ω_W, δt_W) with R = Exp(ω) R̂ and t = t̂ + δt (rad, m).
  Matrix12d covariance = Matrix12d::Zero();
  PoseNoiseModel noise;              // the levels used, estimated unless NoiseEstimation::None
  std::vector<double> mahalanobis2;  // e_iᵀ C_i⁻¹ e_i per sample at the estimate
  std::vector<LeaveOneOutPrediction> leaveOneOut;  // per sample, when requested
  double chi2 = 0.0;                               // Σ e_iᵀ C_i⁻¹ e_i
  int redundancy = 0;                              // 6n − 12
  int iterations = 0;
};

// `samples` as measured (base_from_gripper, camera_from_target, whatever the setup), at least
// 3; `handEye0` a first estimate (a closed form's) of the setup's hand-eye transform.
Expected<MaximumLikelihoodResult> solveMaximumLikelihood(const std::vector<PoseSample>& samples,
                                                         const geometry::Rigid3& handEye0,
                                                         const MaximumLikelihoodOptions& options);

// The test of a sample that is not in `fit` (externally studentized): the mismatch of its
// constant transform against the fit's, as Mahalanobis² under the fit's noise levels plus the
// fit's own covariance; ~χ²(6) when the sample agrees with the others. `cameraAtOnePx`: that
// sample's PnP covariance when the fit used corners (else null).
double predictionMahalanobis2(const PoseSample& s, const MaximumLikelihoodResult& fit, Setup setup,
                              const Matrix6d* cameraAtOnePx);

// The upper quantile of χ² with 6 degrees of freedom: P(χ²₆ > x) = p.
double chiSquare6Quantile(double upperTailProbability);

}  // namespace hew::handeye
