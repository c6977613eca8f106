#include "session/RobotPoseFormat.h"

#include "base/NumberParse.h"
#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"
#include "geometry/Units.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace hew::session {

namespace {

using geometry::kRadPerDeg;

Eigen::Matrix3d axisRotation(int axis, double angleRad) {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  a(axis) = 1.0;
  return geometry::rotationFromAxisAngle(a, angleRad);
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream s(line);
  while (std::getline(s, f, ',')) {
    const auto b = f.find_first_not_of(" \t\r"), e = f.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : f.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace

Expected<RobotPoseFormat> RobotPoseFormat::preset(const std::string& name) {
  RobotPoseFormat f;
  if (name == "ur") {
    f.units = LengthUnit::Metre;
    f.rotation = RotationFormat::RotationVector;  // getActualTCPPose: x y z rx ry rz
  } else if (name == "kuka") {
    f.units = LengthUnit::Millimetre;
    f.rotation = RotationFormat::EulerZyxDeg;  // $POS_ACT: X Y Z A B C
  } else if (name == "fanuc") {
    f.units = LengthUnit::Millimetre;
    f.rotation = RotationFormat::EulerXyzDeg;  // X Y Z W P R
  } else if (name == "abb") {
    f.units = LengthUnit::Millimetre;
    f.rotation = RotationFormat::QuaternionWxyz;  // robtarget trans + rot [q1 q2 q3 q4], q1 = w
  } else if (name == "franka") {
    f.units = LengthUnit::Metre;
    f.rotation = RotationFormat::Matrix4ColumnMajor;  // O_T_EE, 16 numbers column-major
  } else {
    return Status::invalidInput("unknown robot preset '" + name +
                                "' (ur, kuka, fanuc, abb, franka)");
  }
  return f;
}

bool RobotPoseFormat::parseDirection(const std::string& s, PoseDirection* out) {
  if (s == "base_from_gripper")
    *out = PoseDirection::BaseFromGripper;
  else if (s == "gripper_from_base")
    *out = PoseDirection::GripperFromBase;
  else
    return false;
  return true;
}

bool RobotPoseFormat::parseUnits(const std::string& s, LengthUnit* out) {
  if (s == "m")
    *out = LengthUnit::Metre;
  else if (s == "mm")
    *out = LengthUnit::Millimetre;
  else
    return false;
  return true;
}

bool RobotPoseFormat::parseRotation(const std::string& s, RotationFormat* out) {
  static const std::pair<const char*, RotationFormat> names[] = {
      {"quaternion-xyzw", RotationFormat::QuaternionXyzw},
      {"quaternion-wxyz", RotationFormat::QuaternionWxyz},
      {"rotvec", RotationFormat::RotationVector},
      {"euler-xyz-deg", RotationFormat::EulerXyzDeg},
      {"euler-zyx-deg", RotationFormat::EulerZyxDeg},
      {"euler-intrinsic-xyz-deg", RotationFormat::EulerIntrinsicXyzDeg},
      {"matrix-row-major", RotationFormat::MatrixRowMajor},
      {"matrix4-row-major", RotationFormat::Matrix4RowMajor},
      {"matrix4-column-major", RotationFormat::Matrix4ColumnMajor}};
  for (const auto& [n, f] : names)
    if (s == n) {
      *out = f;
      return true;
    }
  return false;
}

int RobotPoseFormat::columns() const {
  switch (rotation) {
    case RotationFormat::QuaternionXyzw:
    case RotationFormat::QuaternionWxyz:
      return 8;
    case RotationFormat::RotationVector:
    case RotationFormat::EulerXyzDeg:
    case RotationFormat::EulerZyxDeg:
    case RotationFormat::EulerIntrinsicXyzDeg:
      return 7;
    case RotationFormat::MatrixRowMajor:
      return 13;
    case RotationFormat::Matrix4RowMajor:
    case RotationFormat::Matrix4ColumnMajor:
      return 17;
  }
  return 0;
}

std::string RobotPoseFormat::expectedColumns() const {
  switch (rotation) {
    case RotationFormat::QuaternionXyzw:
      return "id,tx,ty,tz,qx,qy,qz,qw";
    case RotationFormat::QuaternionWxyz:
      return "id,tx,ty,tz,qw,qx,qy,qz";
    case RotationFormat::RotationVector:
      return "id,tx,ty,tz,rx,ry,rz (radians)";
    case RotationFormat::EulerXyzDeg:
    case RotationFormat::EulerZyxDeg:
    case RotationFormat::EulerIntrinsicXyzDeg:
      return "id,tx,ty,tz,a,b,c (degrees)";
    case RotationFormat::MatrixRowMajor:
      return "id,tx,ty,tz,r11,r12,r13,r21,r22,r23,r31,r32,r33";
    case RotationFormat::Matrix4RowMajor:
      return "id,m11,m12,m13,m14,...,m44";
    case RotationFormat::Matrix4ColumnMajor:
      return "id,m11,m21,m31,m41,m12,...,m44";
  }
  return "";
}

Expected<geometry::Rigid3> robotPoseFromNumbers(const std::vector<double>& v,
                                                const RobotPoseFormat& f) {
  if (static_cast<int>(v.size()) + 1 != f.columns())
    return Status::invalidInput(std::to_string(v.size() + 1) + " columns, expected " +
                                f.expectedColumns());
  Eigen::Matrix3d r;
  Eigen::Vector3d t(v[0], v[1], v[2]);
  switch (f.rotation) {
    case RotationFormat::QuaternionXyzw:
    case RotationFormat::QuaternionWxyz: {
      const geometry::Quat q = f.rotation == RotationFormat::QuaternionXyzw
                                   ? geometry::quaternionFromXyzw(v[3], v[4], v[5], v[6])
                                   : geometry::Quat(v[3], v[4], v[5], v[6]);
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        std::ostringstream s;
        s << "the quaternion has norm " << q.norm() << ", not 1: check the order ("
          << f.expectedColumns() << ")";
        return Status::invalidInput(s.str());
      }
      r = geometry::rotationFromQuaternion(q.normalized());
      break;
    }
    case RotationFormat::RotationVector:
      r = geometry::rotationFromRotationVector(Eigen::Vector3d(v[3], v[4], v[5]));
      break;
    case RotationFormat::EulerXyzDeg:
      r = axisRotation(2, v[5] * kRadPerDeg) * axisRotation(1, v[4] * kRadPerDeg) *
          axisRotation(0, v[3] * kRadPerDeg);
      break;
    case RotationFormat::EulerZyxDeg:
      r = axisRotation(2, v[3] * kRadPerDeg) * axisRotation(1, v[4] * kRadPerDeg) *
          axisRotation(0, v[5] * kRadPerDeg);
      break;
    case RotationFormat::EulerIntrinsicXyzDeg:
      r = axisRotation(0, v[3] * kRadPerDeg) * axisRotation(1, v[4] * kRadPerDeg) *
          axisRotation(2, v[5] * kRadPerDeg);
      break;
    case RotationFormat::MatrixRowMajor:
      r << v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11];
      break;
    case RotationFormat::Matrix4RowMajor:
    case RotationFormat::Matrix4ColumnMajor: {
      Eigen::Matrix4d m;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          m(i, j) = f.rotation == RotationFormat::Matrix4RowMajor
                        ? v[static_cast<size_t>(i) * 4 + static_cast<size_t>(j)]
                        : v[static_cast<size_t>(j) * 4 + static_cast<size_t>(i)];
      std::string why;
      if (!geometry::isValidRigid(m, 1e-4, &why))
        return Status::invalidInput(
            "the 4x4 matrix is not a rigid transform: " + why + " (is it " +
            (f.rotation == RotationFormat::Matrix4RowMajor ? "column" : "row") + "-major?)");
      r = m.topLeftCorner<3, 3>();
      t = m.topRightCorner<3, 1>();
      break;
    }
  }
  if (!geometry::isRotation(r, 1e-4))
    return Status::invalidInput("the rotation is not a rotation matrix (orthonormal, det +1)");
  r = geometry::projectToRotation(r);
  if (f.units == LengthUnit::Millimetre) t *= 1e-3;
  if (!(t.stableNorm() <= kMaxTranslationM)) {
    std::ostringstream s;
    s << "translation " << t.stableNorm() << " m is beyond 1 km: check --units (m or mm)";
    return Status::invalidInput(s.str());
  }
  geometry::Rigid3 pose(r, t);
  if (f.direction == PoseDirection::GripperFromBase) pose = pose.inverse();
  return pose;
}

Expected<std::vector<IdentifiedPose>> readRobotPoses(const std::string& path,
                                                     const RobotPoseFormat& format) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Status::invalidInput("robot poses: '" + path + "' is a folder: give the CSV file in it");
  std::ifstream in(path);
  if (!in) return Status::ioError("cannot open robot poses file '" + path + "'");
  std::vector<IdentifiedPose> out;
  std::set<std::string> ids;
  std::string line;
  int lineNo = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos ||
        line[line.find_first_not_of(" \t")] == '#')
      continue;
    const auto f = fields(line);
    if (!header) {
      header = true;
      double number = 0.0;
      if (f.size() > 1 && parseFiniteNumber(f[1], &number))
        return Status::invalidInput("robot poses file '" + path + "' line " +
                                    std::to_string(lineNo) + ": expected a header line (" +
                                    format.expectedColumns() + ")");
      continue;
    }
    const std::string where = "robot poses file '" + path + "' line " + std::to_string(lineNo);
    if (static_cast<int>(f.size()) != format.columns())
      return Status::invalidInput(where + ": " + std::to_string(f.size()) + " fields, expected " +
                                  format.expectedColumns());
    if (f[0].empty() || !ids.insert(f[0]).second)
      return Status::invalidInput(where + ": empty or repeated id '" + f[0] + "'");
    std::vector<double> v;
    for (size_t c = 1; c < f.size(); ++c) {
      double x = 0.0;
      if (!parseFiniteNumber(f[c], &x))
        return Status::invalidInput(where + " column " + std::to_string(c + 1) + ": '" + f[c] +
                                    "' is not a finite number");
      v.push_back(x);
    }
    auto pose = robotPoseFromNumbers(v, format);
    if (!pose)
      return Status::invalidInput(where + " (id " + f[0] + "): " + pose.status().message());
    out.push_back({f[0], *pose});
  }
  if (out.empty()) return Status::invalidInput("robot poses file '" + path + "' has no data rows");
  return out;
}

}  // namespace hew::session
