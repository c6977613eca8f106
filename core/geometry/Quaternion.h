#pragma once
// Unit quaternions as the thesis writes them (section 1.3): q = (q0, qx, qy, qz), scalar
// first, stored in an Eigen::Vector4d. File formats use Hamilton x y z w; convert at the
// edge with quaternionFromXyzw / xyzwFromQuaternion.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hew::geometry {

using Quat = Eigen::Vector4d;  // (q0, qx, qy, qz)

// Q(r) of eq. (1.4): r * q = Q(r) q.
Eigen::Matrix4d quaternionLeftMatrix(const Quat& r);
// W(r) of eq. (1.5): q * r = W(r) q.
Eigen::Matrix4d quaternionRightMatrix(const Quat& r);
// Pure quaternion (0, v).
Quat pureQuaternion(const Eigen::Vector3d& v);

Quat quaternionProduct(const Quat& a, const Quat& b);  // a * b, eq. (1.6)
Quat quaternionConjugate(const Quat& q);

// Eq. (1.9).
Eigen::Matrix3d rotationFromQuaternion(const Quat& q);
// Section 1.3.2: the largest-magnitude component is taken from the diagonal, the other
// three from the off-diagonal sums/differences; the largest component is made positive.
Quat quaternionFromRotation(const Eigen::Matrix3d& r);

// Eq. (1.10): q = (cos θ/2, sin θ/2 n).
Quat quaternionFromAxisAngle(const Eigen::Vector3d& axis, double angle);

Quat quaternionFromXyzw(double x, double y, double z, double w);
Eigen::Vector4d xyzwFromQuaternion(const Quat& q);  // (x, y, z, w)

}  // namespace hew::geometry
