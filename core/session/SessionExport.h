#pragma once
// Exporters of a calibrated transform `parentFromChild` (eye-in-hand: gripper_from_camera,
// parent the flange/tool link, child the camera optical frame; eye-to-hand:
// base_from_camera), and readers of the same files for round trips.
//   OpenCV YAML     FileStorage with <name> as a 4×4 matrix (and the intrinsics if given)
//   ROS 2           launch.py / `ros2 run` arguments of static_transform_publisher
//   ROS launch      <node pkg="tf2_ros" type="static_transform_publisher"
//                    args="x y z qx qy qz qw parent child"/> (child's pose in parent)
//   URDF joint      <joint type="fixed"><parent/><child/><origin xyz rpy/></joint>,
//                   rpy = REP-103 roll, pitch, yaw (fixed axes x, y, z)
//   MoveIt samples  the list read by importMoveItSamples

#include "base/Status.h"
#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "session/Session.h"

#include <optional>
#include <string>

namespace hew::session {

struct FramePair {
  std::string parent = "tool0";
  std::string child = "camera_optical_frame";
};

Status exportOpenCvYaml(const std::string& path, const std::string& name, const geometry::Rigid3& t,
                        const camera::CameraIntrinsics* intrinsics = nullptr);
// The same file's text (written by exportOpenCvYaml through writeFileAtomically).
Expected<std::string> openCvYamlText(const std::string& name, const geometry::Rigid3& t,
                                     const camera::CameraIntrinsics* intrinsics = nullptr);
Expected<geometry::Rigid3> readOpenCvYamlTransform(const std::string& path,
                                                   const std::string& name);

std::string rosStaticTransformLaunch(const geometry::Rigid3& parentFromChild,
                                     const FramePair& frames);
Expected<geometry::Rigid3> parseRosStaticTransformLaunch(const std::string& text,
                                                         FramePair* frames = nullptr);

// ROS 2 (Humble and later): tf2_ros static_transform_publisher with named arguments
// --x --y --z --qx --qy --qz --qw --frame-id PARENT --child-frame-id CHILD, as a launch.py and
// as the `ros2 run` command line; the parser reads either back.
std::string ros2StaticTransformLaunch(const geometry::Rigid3& parentFromChild,
                                      const FramePair& frames);
std::string ros2StaticTransformCommand(const geometry::Rigid3& parentFromChild,
                                       const FramePair& frames);
Expected<geometry::Rigid3> parseRos2StaticTransformArguments(const std::string& text,
                                                             FramePair* frames = nullptr);

std::string urdfJoint(const geometry::Rigid3& parentFromChild, const FramePair& frames,
                      const std::string& jointName = "camera_joint");
Expected<geometry::Rigid3> parseUrdfJoint(const std::string& text, FramePair* frames = nullptr);

Status exportMoveItSamples(const std::string& path, const Session& s);
Expected<std::string> moveItSamplesText(const Session& s);

}  // namespace hew::session
