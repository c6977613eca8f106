#pragma once
// easy_handeye's files, so that a cell calibrated with it can move to the workbench and back.
//   calibration (.calib, easy_handeye2; .yaml, easy_handeye for ROS 1)
//       parameters: calibration_type eye_in_hand | eye_on_base (ROS 1: eye_on_hand true/false),
//                   robot_base_frame, robot_effector_frame, tracking_base_frame,
//                   tracking_marker_frame
//       transform: {translation {x y z}, rotation {x y z w}} (ROS 1: transformation
//                   {x y z qx qy qz qw}): the tracking_base_frame's (camera's) pose in the
//                   robot_effector_frame (eye-in-hand: gripper_from_camera) or in the
//                   robot_base_frame (eye-on-base: base_from_camera)
//   samples (.samples, easy_handeye2)
//       parameters as above, samples: a list of {robot, tracking}, each
//       {translation {x y z}, rotation {x y z w}}: robot is base_from_effector eye-in-hand and
//       effector_from_base eye-on-base (easy_handeye2's sampler inverts it there), tracking is
//       camera_from_marker (tracking_base_frame ← tracking_marker_frame).

#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "session/Session.h"

#include <optional>
#include <string>

namespace hew::session {

struct EasyHandEyeFrames {
  std::string robotBase = "base_link";
  std::string robotEffector = "tool0";
  std::string trackingBase = "camera_optical_frame";
  std::string trackingMarker = "target";
};

struct EasyHandEyeCalibration {
  handeye::Setup setup = handeye::Setup::EyeInHand;
  EasyHandEyeFrames frames;
  std::string name;
  // gripper_from_camera (eye-in-hand) or base_from_camera (eye-on-base).
  geometry::Rigid3 handEye;
};

// easy_handeye2's calibration file (its keys, in its order).
std::string easyHandEyeCalibrationText(const EasyHandEyeCalibration& c);
// The samples of `s` that have a camera pose, in easy_handeye2's samples file.
Expected<std::string> easyHandEyeSamplesText(const Session& s, const EasyHandEyeFrames& frames);

// Either file format (ROS 2 or ROS 1); messages name the file and, for YAML errors, the line.
Expected<EasyHandEyeCalibration> readEasyHandEyeCalibration(const std::string& path);
// A session of given poses (no images); ids 1..n. The setup is the file's calibration_type, or
// `setup` when the file leaves it empty (easy_handeye2 writes '' before a calibration); the two
// must agree when both are given. The file's frame names are kept in the session's notes
// (kRosFramesNote), where the exporters take their default frame names from.
Expected<Session> importEasyHandEyeSamples(const std::string& path,
                                           std::optional<handeye::Setup> setup = std::nullopt);

// An easy_handeye result kept beside the session's own (import easy-handeye --calibration), so
// that a solve says how far it is from the result the cell used before: its frames become the
// session's; the setups must agree.
inline constexpr const char* kImportedResultNote = "imported_result";
Status attachCalibration(Session& s, const EasyHandEyeCalibration& c, const std::string& source);
std::optional<EasyHandEyeCalibration> attachedCalibration(const Session& s,
                                                          std::string* source = nullptr);

// "easy_handeye's result (FILE) is 0.21° / 1.4 mm from the recommended maximum-likelihood",
// or "" when `s` has no attached calibration or `r` no selected result.
std::string compareWithAttached(const Session& s, const CalibrationResult& r);

inline constexpr const char* kRosFramesNote = "ros_frames";
// The frame names kept in `s`'s notes, or the defaults.
EasyHandEyeFrames rosFramesOf(const Session& s);
void setRosFrames(Session& s, const EasyHandEyeFrames& frames);

}  // namespace hew::session
