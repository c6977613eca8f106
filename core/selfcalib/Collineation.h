#pragma once
// The collineation Y₁ = projective_from_gripper_1 of eq. 3.6, N₁ Y₁ B_1i = λ_i N_i Y₁
// (i = 2..n), in the two steps of thesis §3.4.2:
// - linear: from an approximate M̃ = C̃ X̃, M̃ B_1i = μ_i N_i Y₁ (i = 1..n) is linear and
//   homogeneous in (Y₁, μ₁..μ_n); SVD, ‖Y₁‖_F = 1;
// - nonlinear: Levenberg–Marquardt (Ceres) on the scale-free residual
//   V/‖V‖ − sgn(⟨V, T⟩) T/‖T‖ with V = N₁ Y₁ B_1i, T = N_i Y₁, Y₁ on the unit sphere of ℝ¹⁶
//   [assumption of the notes: the 2×2 minors v_kl t_34 − v_34 t_kl vanish badly when t_34 ≈ 0].

#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "selfcalib/SelfCalibTypes.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hew::selfcalib {

struct CollineationOptions {
  int maxIterations = 200;
  double functionTolerance = 1e-15;
  // Applied to every N_i and to M̃ before solving (pixels → normalised coordinates); eq. 3.6
  // is unchanged by a common left factor, and it evens the rows' weights.
  Eigen::Matrix3d pixelNormalisation = Eigen::Matrix3d::Identity();

  bool check(std::string* why) const;
};

struct CollineationResult {
  Eigen::Matrix4d projectiveFromGripper1 = Eigen::Matrix4d::Identity();  // Y₁, ‖Y₁‖_F = 1
  Eigen::Matrix4d linearEstimate = Eigen::Matrix4d::Identity();          // the linear step's Y₁
  double linearResidual = 0.0;  // RMS of the scale-free residual at the linear estimate
  double finalResidual = 0.0;   // RMS after the nonlinear step
  int iterations = 0;
};

// `cameras` N_1..N_n, `gripperMotions` B_11..B_1n (B_11 = I), `approximateProjection` M̃ = C̃ X̃.
Expected<Eigen::Matrix4d> linearCollineation(const std::vector<Matrix34>& cameras,
                                             const std::vector<geometry::Rigid3>& gripperMotions,
                                             const Matrix34& approximateProjection,
                                             const CollineationOptions& options);

Expected<CollineationResult> solveCollineation(const std::vector<Matrix34>& cameras,
                                               const std::vector<geometry::Rigid3>& gripperMotions,
                                               const Matrix34& approximateProjection,
                                               const CollineationOptions& options);

// RMS over i = 2..n of V/‖V‖ − sgn T/‖T‖ (0 for the exact Y₁).
double collineationResidual(const std::vector<Matrix34>& cameras,
                            const std::vector<geometry::Rigid3>& gripperMotions,
                            const Eigen::Matrix4d& projectiveFromGripper1,
                            const Eigen::Matrix3d& pixelNormalisation);

}  // namespace hew::selfcalib
