#pragma once
// Section 4.7: the rotation R⊥ nearest to the rows (i, j, k) estimated by a linear
// iteration, min Σ ‖R⊥ v − e‖² over v ∈ {i, j, k}, as the unit quaternion q minimising
// qᵀ B q (B = c I − N, Horn/Faugeras). The largest eigenvalue of the 4×4 N is found by
// Newton steps on its characteristic polynomial from an upper bound and the eigenvector
// from the adjugate of N − λI (no iterative eigensolver, no allocation); a general
// symmetric eigensolver is the fallback when the eigenvalue is (nearly) double.

#include <Eigen/Core>

namespace hew::pose {

// rows: the estimated i, j, k (rows of the rotation, need not be orthonormal).
Eigen::Matrix3d orthogonalRotationFromRows(const Eigen::Matrix3d& rows);

}  // namespace hew::pose
