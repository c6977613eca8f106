#pragma once
// A rigid transform that maps coordinates of one frame into another. Name every instance
// `<to>From<from>` (baseFromGripper, cameraFromTarget) so that composition reads right to
// left: baseFromTarget = baseFromGripper * gripperFromCamera * cameraFromTarget.
// Thesis convention (section 2.2.1): T maps coordinates in frame b to frame a.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>

namespace hew::geometry {

class Rigid3 {
 public:
  Rigid3() = default;
  Rigid3(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
      : rotation_(rotation), translation_(translation) {}

  static Rigid3 identity() { return {}; }
  // From a homogeneous 4×4 (the last row is ignored; validate with isValidRigid first).
  static Rigid3 fromMatrix(const Eigen::Matrix4d& m);
  // From 16 numbers, row-major, as in the JSON format (`gripper_from_camera`: [16]).
  static Rigid3 fromRowMajor(const std::array<double, 16>& values);
  // From translation and a Hamilton quaternion given x, y, z, w (CSV format).
  static Rigid3 fromTranslationQuaternionXyzw(const Eigen::Vector3d& t, double qx, double qy,
                                              double qz, double qw);

  const Eigen::Matrix3d& rotation() const { return rotation_; }
  const Eigen::Vector3d& translation() const { return translation_; }
  Eigen::Matrix3d& rotation() { return rotation_; }
  Eigen::Vector3d& translation() { return translation_; }

  Eigen::Matrix4d matrix() const;
  std::array<double, 16> toRowMajor() const;
  // (x, y, z, w)
  Eigen::Vector4d quaternionXyzw() const;

  Rigid3 inverse() const;
  Rigid3 operator*(const Rigid3& rhs) const;
  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const {
    return rotation_ * point + translation_;
  }
  bool allFinite() const { return rotation_.allFinite() && translation_.allFinite(); }

 private:
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
};

// A 4×4 is a rigid transform when finite, its last row is (0 0 0 1) and its 3×3 block is a
// rotation to `tolerance`. On failure `why` says which condition failed.
bool isValidRigid(const Eigen::Matrix4d& m, double tolerance, std::string* why);
// The same check of a Rigid3 (its last row is (0 0 0 1) by construction).
bool isValidRigid(const Rigid3& x, double tolerance, std::string* why);

}  // namespace hew::geometry
