#include "geometry/Quaternion.h"

#include <cmath>

namespace hew::geometry {

Eigen::Matrix4d quaternionLeftMatrix(const Quat& r) {
  Eigen::Matrix4d m;
  m << r(0), -r(1), -r(2), -r(3),  //
      r(1), r(0), -r(3), r(2),     //
      r(2), r(3), r(0), -r(1),     //
      r(3), -r(2), r(1), r(0);
  return m;
}

Eigen::Matrix4d quaternionRightMatrix(const Quat& r) {
  Eigen::Matrix4d m;
  m << r(0), -r(1), -r(2), -r(3),  //
      r(1), r(0), r(3), -r(2),     //
      r(2), -r(3), r(0), r(1),     //
      r(3), r(2), -r(1), r(0);
  return m;
}

Quat pureQuaternion(const Eigen::Vector3d& v) { return {0.0, v.x(), v.y(), v.z()}; }

Quat quaternionProduct(const Quat& a, const Quat& b) {
  const Eigen::Vector3d av = a.tail<3>(), bv = b.tail<3>();
  Quat out;
  out(0) = a(0) * b(0) - av.dot(bv);
  out.tail<3>() = a(0) * bv + b(0) * av + av.cross(bv);
  return out;
}

Quat quaternionConjugate(const Quat& q) { return {q(0), -q(1), -q(2), -q(3)}; }

Eigen::Matrix3d rotationFromQuaternion(const Quat& qIn) {
  const Quat q = qIn.normalized();
  const double q0 = q(0), x = q(1), y = q(2), z = q(3);
  Eigen::Matrix3d r;
  r << q0 * q0 + x * x - y * y - z * z, 2 * (x * y - q0 * z), 2 * (x * z + q0 * y),  //
      2 * (x * y + q0 * z), q0 * q0 - x * x + y * y - z * z, 2 * (y * z - q0 * x),   //
      2 * (x * z - q0 * y), 2 * (y * z + q0 * x), q0 * q0 - x * x - y * y + z * z;
  return r;
}

Quat quaternionFromRotation(const Eigen::Matrix3d& r) {
  // 4 q_k² for k = 0, x, y, z.
  const double d0 = 1.0 + r(0, 0) + r(1, 1) + r(2, 2);
  const double dx = 1.0 + r(0, 0) - r(1, 1) - r(2, 2);
  const double dy = 1.0 - r(0, 0) + r(1, 1) - r(2, 2);
  const double dz = 1.0 - r(0, 0) - r(1, 1) + r(2, 2);
  Quat q;
  if (d0 >= dx && d0 >= dy && d0 >= dz) {
    const double q0 = 0.5 * std::sqrt(d0);
    q << q0, (r(2, 1) - r(1, 2)) / (4 * q0), (r(0, 2) - r(2, 0)) / (4 * q0),
        (r(1, 0) - r(0, 1)) / (4 * q0);
  } else if (dx >= dy && dx >= dz) {
    const double qx = 0.5 * std::sqrt(dx);
    q << (r(2, 1) - r(1, 2)) / (4 * qx), qx, (r(1, 0) + r(0, 1)) / (4 * qx),
        (r(0, 2) + r(2, 0)) / (4 * qx);
  } else if (dy >= dz) {
    const double qy = 0.5 * std::sqrt(dy);
    q << (r(0, 2) - r(2, 0)) / (4 * qy), (r(1, 0) + r(0, 1)) / (4 * qy), qy,
        (r(2, 1) + r(1, 2)) / (4 * qy);
  } else {
    const double qz = 0.5 * std::sqrt(dz);
    q << (r(1, 0) - r(0, 1)) / (4 * qz), (r(0, 2) + r(2, 0)) / (4 * qz),
        (r(2, 1) + r(1, 2)) / (4 * qz), qz;
  }
  return q.normalized();
}

Quat quaternionFromAxisAngle(const Eigen::Vector3d& axis, double angle) {
  const double norm = axis.norm();
  if (norm == 0.0) return {1.0, 0.0, 0.0, 0.0};
  Quat q;
  q(0) = std::cos(0.5 * angle);
  q.tail<3>() = std::sin(0.5 * angle) * axis / norm;
  return q;
}

Quat quaternionFromXyzw(double x, double y, double z, double w) { return {w, x, y, z}; }

Eigen::Vector4d xyzwFromQuaternion(const Quat& q) { return {q(1), q(2), q(3), q(0)}; }

}  // namespace hew::geometry
