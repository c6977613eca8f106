#pragma once
// One exporter for every front end: the `export` command and the GUI's Export dialog render
// the same files from a session (SessionExport.h and EasyHandEye.h hold the formats) and write
// them atomically. The exported transform is the selected method's hand-eye transform
// (gripper_from_camera eye-in-hand, base_from_camera eye-to-hand), or the one asked for.

#include "base/Status.h"
#include "session/EasyHandEye.h"
#include "session/SessionExport.h"

#include <optional>
#include <string>
#include <vector>

namespace hew::session {

enum class ExportFormat {
  Json,                // the result JSON of `calibrate --json`
  OpenCvYaml,          // FileStorage: the 4×4 matrix and the intrinsics
  Ros2Launch,          // launch.py starting tf2_ros static_transform_publisher (Humble and later)
  Ros2Command,         // the `ros2 run tf2_ros static_transform_publisher --x …` command line
  Ros1Launch,          // ROS 1 launch XML
  Urdf,                // a fixed <joint>
  MoveItSamples,       // MoveIt Calibration's pose samples
  EasyHandEye,         // easy_handeye2's calibration file (.calib)
  EasyHandEyeSamples,  // easy_handeye2's samples file (.samples)
  PoseCsv,             // camera_from_target CSV + OUT_robot CSV (the solve command's inputs)
  ProjectionCsv        // M = K[R|t] CSV + OUT_robot CSV
};

struct ExportFormatInfo {
  ExportFormat format;
  const char* name;       // the CLI's --format value
  const char* label;      // for menus and dialogs
  const char* extension;  // suggested, with the dot
  bool needsResult;       // the transform of a solve, not the samples
};
const std::vector<ExportFormatInfo>& exportFormats();
const ExportFormatInfo& exportFormatInfo(ExportFormat f);
// Also accepts "ros-launch" (the ROS 1 launch file's name before ROS 2 was added).
std::optional<ExportFormat> exportFormatFromName(const std::string& name);
std::string exportFormatNames();  // "json, opencv-yaml, …" for messages

struct ExportRequest {
  ExportFormat format = ExportFormat::Json;
  std::string output;
  std::string method;         // "" the selected method; a method name; "refinement"
  std::string parent, child;  // "" the session's frame names (EasyHandEye.h) or the defaults
};

struct ExportFile {
  std::string path, content;
};

struct ExportOutcome {
  std::vector<ExportFile> files;  // in the order written (the main file first)
  std::string transformKey;       // "gripper_from_camera" / "base_from_camera" ("" when none)
  std::string method;             // the method whose transform it is ("" when none)
  std::string uncertainty;        // its 1σ in words ("1σ 0.052° / 0.31 mm"), "" when unknown
};

// The files a request would write, without writing them (the dialog's preview). Refuses a
// request the session cannot satisfy with a message saying what to do: no result, no such
// method, no intrinsics for M, no camera pose, a frame name ROS would not accept.
Expected<ExportOutcome> renderExport(const Session& s, const ExportRequest& request);
// The request's own mistakes, before the session is looked at: no output file, or a frame name
// ROS would not accept (renderExport checks them too).
Status checkExportRequest(const Session& s, const ExportRequest& request);
// renderExport, then each file written atomically; nothing is written when rendering fails.
Expected<ExportOutcome> exportSession(const Session& s, const ExportRequest& request);

// The frames a request's transform goes between: parent (tool flange eye-in-hand, robot base
// eye-to-hand) and child (the camera's optical frame), from the request or the session.
FramePair exportFrames(const Session& s, const ExportRequest& request);

}  // namespace hew::session
