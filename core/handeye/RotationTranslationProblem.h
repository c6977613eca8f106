#pragma once
// The common form of both hand-eye formulations (thesis section 2.5): for each motion i,
//   v'_i = R v_i                        (eq. 2.31)
//   (K_i − I) t = R p_i − p'_i          (eq. 2.32)
// AX = XB:    v = n_B, v' = n_A, K = R_A, p = t_B, p' = t_A, (R, t) = X   (eq. 2.4–2.6)
// MY = M'YB:  v = n_B, v' = n_N, K = N,   p = t_B, p' = t_N, (R, t) = Y   (eq. 2.29–2.30)

#include <Eigen/Core>

#include <vector>

namespace hew::handeye {

struct RotationTranslationProblem {
  std::vector<Eigen::Vector3d> v, vPrime;  // unit rotation axes, oriented consistently
  std::vector<Eigen::Matrix3d> k;          // K_i
  std::vector<Eigen::Vector3d> p, pPrime;  // translations
  std::vector<double> angle;               // max of the two motions' rotation angles, rad
  std::vector<double> angleK,
      angleV;  // rotation angle of the K (camera) and v (gripper) motion, rad
  // Whether the axis of motion i carries information (angle well above 0); axes of
  // motions below the minimum angle are not used for the rotation.
  std::vector<bool> useAxis;
  // Inverse standard deviation of motion i's axes, up to a common factor: the axis of a
  // rotation by θ perturbed by a rotation error ε moves by |ε⊥| / (2 sin(θ/2)), so small
  // rotations have noisy axes; the weighted closed forms scale motion i's rows by
  // weight[i] = sin(θ_i / 2). Empty: every motion weighs 1 (eq. 2.40–2.41 unweighted).
  std::vector<double> weight;

  size_t size() const { return k.size(); }
  // Appends motion i of `other` (angleK/angleV only when `other` has them).
  void appendFrom(const RotationTranslationProblem& other, size_t i);
  void reserve(size_t n);
};

// Orients the axes of motions whose angle is near π (where the sign of an axis extracted
// from a rotation matrix is decided by noise): by the screw convention (translation along
// the axis ≥ 0, the thesis' eq. 1.15 convention, valid because d_A = d_B, eq. 2.23) when
// that translation is well above zero, then, once a first rotation estimate exists, by
// that estimate. Returns the number of axes flipped.
struct AxisOrientationReport {
  int nearPiCount = 0;
  int flipped = 0;
  bool resolved = true;  // false when near-π axes could not be oriented reliably
};

}  // namespace hew::handeye
