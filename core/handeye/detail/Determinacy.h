#pragma once
// What the motions of AX = XB determine of X's rotation (review D3). Thesis eq. 2.16: each
// motion gives r_A = R_X r_B, which fixes X's rotation about the directions perpendicular to
// r_B and says nothing about X's rotation about r_B itself. A motion rotating by θ whose
// rotation is off by ε has an axis off by |ε⊥| / (2 sin(θ/2)) (RotationTranslationProblem.h),
// so motion i informs X's rotation about a unit direction u with weight
//   (2 sin(θ_i/2))² |u × r_B,i|² / σ²,
// σ the 1σ per axis of a motion's rotation, camera against robot. Summed: the information is
// J = tr(S) I − S with S = Σ w_i w_iᵀ, w_i = 2 sin(θ_i/2) r_B,i (the weighted axes). With
// S's eigenvalues λ1 ≥ λ2 ≥ λ3, J's smallest eigenvalue is λ2 + λ3, about S's principal axis:
// X's rotation about the common axis of the motions is known to σ / sqrt(λ2 + λ3) (1σ).
// A 0.5–2° motion has an axis that is mostly noise, but its weight is θ² ≈ 1e-4 of a 90°
// one's, so it cannot make one axis look like two (the unweighted largest angle between axes
// could). Motions built from all pairs of N samples are not independent: their information
// is scaled by (N − 1) / M, the share of the N − 1 independent motions among the M used.
//
// σ is estimated from the data: the rotation angles of A and B differ by the noise alone
// (eq. 2.22, whatever X), |θ_A − θ_B| ~ |N(0, σ²)| for the component along the axis;
// σ = 1.4826 · median |θ_A − θ_B| (robust to a few bad samples), never below a floor.

#include "handeye/RotationTranslationProblem.h"

#include <Eigen/Core>

#include <cstddef>

namespace hew::handeye::detail {

struct RotationDeterminacy {
  // sqrt of the eigenvalues of S / M, descending (the singular values of the weighted stack).
  Eigen::Vector3d weightedAxisSingularValues = Eigen::Vector3d::Zero();
  // 2 atan sqrt(λ2 / λ1): two equally weighted motions → the angle between their axes.
  double weightedAxisSpreadRad = 0.0;
  double rotationNoiseRad = 0.0;  // σ: estimated (or the floor), per axis of a motion
  bool noiseAtFloor = false;      // the estimate was below the floor
  // Predicted 1σ of X's rotation about commonAxisGripper (the least determined direction).
  double leastDeterminedSigmaRad = 0.0;
  // sqrt((λ1 + λ2) / (λ2 + λ3)): X's rotation about the least determined direction is known
  // this many times worse than about the best one. Near 1–2 for axes in all directions, ≫ 3
  // when the axes (not the noise level) limit it.
  double axisConditioning = 0.0;
  // sqrt((λ2 + λ3) / (2 M σ²)): the weighted spread off the common axis against what noise
  // alone gives (≈ 1 or less for rotations all about one axis).
  double spreadOverNoise = 0.0;
  Eigen::Vector3d commonAxisGripper = Eigen::Vector3d::UnitZ();  // S's principal axis (B frame)
  Eigen::Vector3d commonAxisCamera = Eigen::Vector3d::UnitZ();   // the same for the A axes
};

RotationDeterminacy rotationDeterminacy(const RotationTranslationProblem& pr, size_t sampleCount,
                                        double noiseFloorRad);

}  // namespace hew::handeye::detail
