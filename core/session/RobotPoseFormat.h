#pragma once
// Robot pose files in the conventions users hold, read without the technician inverting or
// converting anything by hand. A file has a header line and rows `id,<translation>,<rotation>`
// (or `id,<16 numbers>` for 4×4 matrices). The flags say what the numbers mean.

#include "base/Status.h"
#include "session/PoseCsv.h"

#include <string>
#include <vector>

namespace hew::session {

enum class PoseDirection { BaseFromGripper, GripperFromBase };
enum class LengthUnit { Metre, Millimetre };
enum class RotationFormat {
  QuaternionXyzw,  // qx qy qz qw (Hamilton)
  QuaternionWxyz,  // qw qx qy qz (ABB, Eigen's constructor order)
  RotationVector,  // rx ry rz = θ·n in radians (UR)
  EulerXyzDeg,     // a b c: extrinsic x, y, z (fixed axes): R = Rz(c)·Ry(b)·Rx(a) (FANUC W P R;
                   // REP-103 roll pitch yaw)
  EulerZyxDeg,     // a b c: intrinsic z, y', x'': R = Rz(a)·Ry(b)·Rx(c) (KUKA A B C)
  EulerIntrinsicXyzDeg,  // a b c: intrinsic x, y', z'': R = Rx(a)·Ry(b)·Rz(c)
  MatrixRowMajor,        // r11 r12 r13 r21 ... r33 after the translation
  Matrix4RowMajor,       // 16 numbers, row-major homogeneous matrix (translation inside)
  Matrix4ColumnMajor     // 16 numbers, column-major (Franka O_T_EE)
};

struct RobotPoseFormat {
  PoseDirection direction = PoseDirection::BaseFromGripper;
  LengthUnit units = LengthUnit::Metre;
  RotationFormat rotation = RotationFormat::QuaternionXyzw;

  // Vendor presets: "ur", "kuka", "fanuc", "abb", "franka" (README "Robot pose conventions").
  static Expected<RobotPoseFormat> preset(const std::string& name);
  // Names as on the command line.
  static bool parseDirection(const std::string& s, PoseDirection* out);
  static bool parseUnits(const std::string& s, LengthUnit* out);
  static bool parseRotation(const std::string& s, RotationFormat* out);
  int columns() const;  // including the id
  std::string expectedColumns() const;
};

// Reads a robot pose file and returns base_from_gripper in metres whatever the format.
Expected<std::vector<IdentifiedPose>> readRobotPoses(const std::string& path,
                                                     const RobotPoseFormat& format);

// Converts one row's numbers (without the id) to base_from_gripper.
Expected<geometry::Rigid3> robotPoseFromNumbers(const std::vector<double>& values,
                                                const RobotPoseFormat& format);

}  // namespace hew::session
