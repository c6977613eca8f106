#include "session/RobotPoseTarget.h"

#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"
#include "geometry/Units.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace hew::session {

namespace {

using geometry::kDegPerRad;

// R = Rz(z)·Ry(y)·Rx(x): the angles (x, y, z) in degrees.
Eigen::Vector3d anglesZyx(const Eigen::Matrix3d& r) {
  const double y = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  double x = std::atan2(r(2, 1), r(2, 2)), z = std::atan2(r(1, 0), r(0, 0));
  if (std::abs(r(2, 0)) > 1.0 - 1e-12) {  // gimbal lock: x and z share the rotation
    x = 0.0;
    z = std::atan2(-r(0, 1), r(1, 1));
  }
  return Eigen::Vector3d(x, y, z) * kDegPerRad;
}

// R = Rx(x)·Ry(y)·Rz(z): the angles (x, y, z) in degrees.
Eigen::Vector3d anglesIntrinsicXyz(const Eigen::Matrix3d& r) {
  const double y = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  double x = std::atan2(-r(1, 2), r(2, 2)), z = std::atan2(-r(0, 1), r(0, 0));
  if (std::abs(r(0, 2)) > 1.0 - 1e-12) {
    x = 0.0;
    z = std::atan2(r(1, 0), r(1, 1));
  }
  return Eigen::Vector3d(x, y, z) * kDegPerRad;
}

std::string signedNumber(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << std::showpos << (std::abs(v) < 1e-12 ? 0.0 : v);
  return s.str();
}

}  // namespace

std::vector<double> robotPoseToNumbers(const geometry::Rigid3& baseFromGripper,
                                       const RobotPoseFormat& f) {
  const geometry::Rigid3 pose =
      f.direction == PoseDirection::GripperFromBase ? baseFromGripper.inverse() : baseFromGripper;
  const Eigen::Matrix3d& r = pose.rotation();
  const Eigen::Vector3d t = pose.translation() * (f.units == LengthUnit::Millimetre ? 1e3 : 1.0);
  std::vector<double> v = {t.x(), t.y(), t.z()};
  switch (f.rotation) {
    case RotationFormat::QuaternionXyzw:
    case RotationFormat::QuaternionWxyz: {
      const Eigen::Vector4d q = pose.quaternionXyzw();
      if (f.rotation == RotationFormat::QuaternionXyzw)
        v.insert(v.end(), {q(0), q(1), q(2), q(3)});
      else
        v.insert(v.end(), {q(3), q(0), q(1), q(2)});
      break;
    }
    case RotationFormat::RotationVector: {
      const Eigen::Vector3d w = geometry::rotationVectorFromRotation(r);
      v.insert(v.end(), {w.x(), w.y(), w.z()});
      break;
    }
    case RotationFormat::EulerXyzDeg: {  // R = Rz(c)·Ry(b)·Rx(a): a b c = x y z
      const Eigen::Vector3d a = anglesZyx(r);
      v.insert(v.end(), {a.x(), a.y(), a.z()});
      break;
    }
    case RotationFormat::EulerZyxDeg: {  // R = Rz(a)·Ry(b)·Rx(c): a b c = z y x
      const Eigen::Vector3d a = anglesZyx(r);
      v.insert(v.end(), {a.z(), a.y(), a.x()});
      break;
    }
    case RotationFormat::EulerIntrinsicXyzDeg: {
      const Eigen::Vector3d a = anglesIntrinsicXyz(r);
      v.insert(v.end(), {a.x(), a.y(), a.z()});
      break;
    }
    case RotationFormat::MatrixRowMajor:
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) v.push_back(r(i, j));
      break;
    case RotationFormat::Matrix4RowMajor:
    case RotationFormat::Matrix4ColumnMajor: {
      Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
      m.topLeftCorner<3, 3>() = r;
      m.topRightCorner<3, 1>() = t;
      v.clear();
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          v.push_back(f.rotation == RotationFormat::Matrix4RowMajor ? m(i, j) : m(j, i));
      break;
    }
  }
  return v;
}

std::string describeRobotPose(const geometry::Rigid3& baseFromGripper, const std::string& preset) {
  std::ostringstream s;
  s << std::fixed;
  auto format = RobotPoseFormat::preset(preset);
  if (!format) {
    const auto rpy = geometry::rollPitchYawFromRotation(baseFromGripper.rotation());
    const Eigen::Vector3d t = baseFromGripper.translation() * 1e3;
    s << std::setprecision(1) << "base_from_gripper: x " << t.x() << " y " << t.y() << " z "
      << t.z() << " mm, roll " << std::setprecision(2) << rpy.roll * kDegPerRad << " pitch "
      << rpy.pitch * kDegPerRad << " yaw " << rpy.yaw * kDegPerRad << "°";
    return s.str();
  }
  const std::vector<double> v = robotPoseToNumbers(baseFromGripper, *format);
  if (preset == "ur") {
    s << std::setprecision(1) << "UR (x y z rx ry rz): x " << v[0] * 1e3 << " y " << v[1] * 1e3
      << " z " << v[2] * 1e3 << " mm, " << std::setprecision(4) << "rx " << v[3] << " ry " << v[4]
      << " rz " << v[5] << " rad";
  } else if (preset == "kuka" || preset == "fanuc") {
    const char* names = preset == "kuka" ? "ABC" : "WPR";
    s << std::setprecision(1)
      << (preset == "kuka" ? "KUKA (X Y Z A B C): " : "FANUC (X Y Z W P R): ") << "X " << v[0]
      << " Y " << v[1] << " Z " << v[2] << " mm, " << std::setprecision(2) << names[0] << ' '
      << v[3] << ' ' << names[1] << ' ' << v[4] << ' ' << names[2] << ' ' << v[5] << "°";
  } else if (preset == "abb") {
    s << "ABB robtarget: trans [" << std::setprecision(1) << v[0] << ", " << v[1] << ", " << v[2]
      << "] mm, rot [" << std::setprecision(6) << v[3] << ", " << v[4] << ", " << v[5] << ", "
      << v[6] << "]";
  } else {  // franka: O_T_EE, column-major
    s << "Franka O_T_EE (column-major): [" << std::setprecision(6);
    for (size_t k = 0; k < v.size(); ++k) s << (k ? ", " : "") << v[k];
    s << "]";
  }
  return s.str();
}

std::string describeToolMove(const geometry::Rigid3& baseFromCurrent,
                             const geometry::Rigid3& baseFromTarget) {
  const geometry::Rigid3 currentFromTarget = baseFromCurrent.inverse() * baseFromTarget;
  const auto aa = geometry::axisAngleFromRotation(currentFromTarget.rotation());
  const double deg = aa.angle * kDegPerRad;
  const Eigen::Vector3d mm = currentFromTarget.translation() * 1e3;
  if (deg < 0.05 && mm.norm() < 0.05) return "already there";
  std::ostringstream s;
  s << "in tool coordinates: move x " << signedNumber(mm.x(), 1) << " y " << signedNumber(mm.y(), 1)
    << " z " << signedNumber(mm.z(), 1) << " mm";
  if (deg >= 0.05) {
    const Eigen::Vector3d& a = aa.axis;
    int k = 0;
    a.cwiseAbs().maxCoeff(&k);
    s << ", then rotate " << std::fixed << std::setprecision(1) << deg << "° about tool ("
      << signedNumber(a.x(), 2) << ", " << signedNumber(a.y(), 2) << ", " << signedNumber(a.z(), 2)
      << ")";
    if (std::abs(a(k)) > 0.9) s << " (≈ " << (a(k) > 0 ? '+' : '-') << "XYZ"[k] << ")";
  }
  return s.str();
}

}  // namespace hew::session
