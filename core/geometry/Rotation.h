#pragma once
// Rotation parametrisations of thesis chapter 1 (section 1.2): axis-angle (Rodrigues),
// rotation vector, roll-pitch-yaw. All angles in radians; callers convert at the edge.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hew::geometry {

// K(n) of section 1.2.1: K(n) v = n × v.
// Inline: the iterative solvers build it per sample and iteration.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& n) {
  Eigen::Matrix3d k;
  k << 0.0, -n.z(), n.y(),  //
      n.z(), 0.0, -n.x(),   //
      -n.y(), n.x(), 0.0;
  return k;
}

struct AxisAngle {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit vector
  double angle = 0.0;                               // radians, in [0, π] when extracted
};

// Rodrigues, eq. (1.3): R = I + sinθ K(n) + (1 − cosθ) K(n)². `axis` need not be unit.
Eigen::Matrix3d rotationFromAxisAngle(const Eigen::Vector3d& axis, double angle);
Eigen::Matrix3d rotationFromAxisAngle(const AxisAngle& aa);

// Section 1.2.2. θ = atan2(|sinθ|, cosθ) ∈ [0, π]. For θ ≤ π/2 the axis comes from the
// antisymmetric part divided by 2 sinθ (exact to rounding down to θ ~ 1e-300, where the
// antisymmetric part is itself θ n); for θ > π/2 the thesis' second method, which divides
// by 1 − cosθ, with sgn(0) taken as +1 so that θ = π yields a definite axis. At θ = 0 the
// axis is undefined and returned as +x.
AxisAngle axisAngleFromRotation(const Eigen::Matrix3d& rotation);

// Rotation vector θ n (the exponential coordinates; OpenCV's Rodrigues vector, UR's rotvec).
Eigen::Matrix3d rotationFromRotationVector(const Eigen::Vector3d& rotationVector);
Eigen::Vector3d rotationVectorFromRotation(const Eigen::Matrix3d& rotation);

// Angle of a rotation in [0, π], accurate near 0 and near π (atan2 of sine and cosine).
double rotationAngle(const Eigen::Matrix3d& rotation);
// Angle of R_a⁻¹ R_b: the angle that aligns two rotations.
double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

// Roll-pitch-yaw as ROS REP-103 names them: roll about x, pitch about y, yaw about z,
// R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes x, y, z; equivalently intrinsic z-y'-x'').
// The thesis (section 1.2.3) writes the same product R = Rz Ry Rx but calls the z angle
// "roulis" and the x angle "lacet"; we always print REP-103 names.
struct RollPitchYaw {
  double roll = 0.0;   // about x, radians
  double pitch = 0.0;  // about y, radians, in [−π/2, π/2]
  double yaw = 0.0;    // about z, radians
};
Eigen::Matrix3d rotationFromRollPitchYaw(const RollPitchYaw& rpy);
// At gimbal lock (|pitch| = π/2) roll is set to 0 and yaw carries the whole rotation.
RollPitchYaw rollPitchYawFromRotation(const Eigen::Matrix3d& rotation);

// Nearest rotation in the Frobenius sense (SVD with the determinant fixed to +1).
Eigen::Matrix3d projectToRotation(const Eigen::Matrix3d& m);
// True when m is a rotation to within `tolerance` (‖mᵀm − I‖ and |det − 1|).
bool isRotation(const Eigen::Matrix3d& m, double tolerance = 1e-6);

}  // namespace hew::geometry
