#include "geometry/Rigid3.h"

#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"

#include <cmath>
#include <sstream>

namespace hew::geometry {

Rigid3 Rigid3::fromMatrix(const Eigen::Matrix4d& m) {
  return {m.topLeftCorner<3, 3>(), m.topRightCorner<3, 1>()};
}

Rigid3 Rigid3::fromRowMajor(const std::array<double, 16>& v) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[static_cast<size_t>(r) * 4 + static_cast<size_t>(c)];
  return fromMatrix(m);
}

Rigid3 Rigid3::fromTranslationQuaternionXyzw(const Eigen::Vector3d& t, double qx, double qy,
                                             double qz, double qw) {
  return {rotationFromQuaternion(quaternionFromXyzw(qx, qy, qz, qw)), t};
}

Eigen::Matrix4d Rigid3::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation_;
  m.topRightCorner<3, 1>() = translation_;
  return m;
}

std::array<double, 16> Rigid3::toRowMajor() const {
  const Eigen::Matrix4d m = matrix();
  std::array<double, 16> out{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[static_cast<size_t>(r) * 4 + static_cast<size_t>(c)] = m(r, c);
  return out;
}

Eigen::Vector4d Rigid3::quaternionXyzw() const {
  return xyzwFromQuaternion(quaternionFromRotation(rotation_));
}

Rigid3 Rigid3::inverse() const {
  const Eigen::Matrix3d rt = rotation_.transpose();
  return {rt, -(rt * translation_)};
}

Rigid3 Rigid3::operator*(const Rigid3& rhs) const {
  return {rotation_ * rhs.rotation_, rotation_ * rhs.translation_ + translation_};
}

bool isValidRigid(const Eigen::Matrix4d& m, double tolerance, std::string* why) {
  // The common case (valid) builds no message: this runs once per sample per solve.
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if (m.allFinite() && (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() <= tolerance &&
      isRotation(r, tolerance))
    return true;
  if (!why) return false;
  std::ostringstream s;
  if (!m.allFinite()) {
    s << "the transform contains NaN or infinite values";
  } else if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > tolerance) {
    s << "the last row is not (0 0 0 1)";
  } else {
    s << "the 3x3 block is not a rotation (|RᵀR − I| = "
      << (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() << ", det = " << r.determinant()
      << ")";
  }
  *why = s.str();
  return false;
}

bool isValidRigid(const Rigid3& x, double tolerance, std::string* why) {
  if (x.translation().allFinite() && isRotation(x.rotation(), tolerance)) return true;
  return isValidRigid(x.matrix(), tolerance, why);  // the message
}

}  // namespace hew::geometry
