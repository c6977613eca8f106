#include "session/SessionExporter.h"

#include "base/JsonRead.h"
#include "camera/ProjectionMatrix.h"
#include "session/PoseCsv.h"
#include "session/ResultJson.h"

#include <filesystem>
#include <iomanip>
#include <regex>
#include <sstream>

namespace hew::session {

namespace {

using F = ExportFormat;

// A frame name every format can carry as it is: no quote, space or markup character, and not an
// option of the command line.
Status checkFrameName(const std::string& name, const char* role) {
  static const std::regex ok(R"([A-Za-z0-9_./][A-Za-z0-9_./-]*)");
  if (std::regex_match(name, ok)) return Status::ok();
  return Status::invalidInput(std::string("the ") + role + " frame name '" + name +
                              "' is not a ROS frame name: use letters, digits, '_', '/', '.' "
                              "and '-' (not first)");
}

// The "_robot" twin of a CSV path: OUT.csv → OUT_robot.csv beside it.
std::string robotTwin(const std::string& output) {
  const std::filesystem::path out(output);
  return (out.parent_path() / (out.stem().string() + "_robot" + out.extension().string())).string();
}

Expected<ExportOutcome> renderCsv(const Session& s, const ExportRequest& r) {
  std::vector<IdentifiedPose> robot, camera;
  std::vector<IdentifiedProjection> projections;
  if (r.format == F::ProjectionCsv && !s.camera)
    return Status::invalidInput(
        "the session has no intrinsics for M = K[R|t]: load or calibrate the intrinsics first");
  for (const auto& x : s.samples) {
    if (x.state != SampleState::Detected || !x.pose) continue;
    robot.push_back({x.id, x.baseFromGripper});
    camera.push_back({x.id, x.pose->cameraFromTarget});
    if (s.camera)
      projections.push_back(
          {x.id, camera::projectionFromPose(s.camera->intrinsics.K(), x.pose->cameraFromTarget)});
  }
  if (robot.empty())
    return Status::invalidInput("no sample with a target pose: detect the target first");
  ExportOutcome o;
  o.files.push_back(
      {r.output, r.format == F::PoseCsv ? poseCsvText(camera) : projectionCsvText(projections)});
  o.files.push_back({robotTwin(r.output), poseCsvText(robot)});
  return o;
}

// Why `s` has no result to export (a saved result that could not be read, a failed solve, or
// none yet), in words that say what to do; ok when it has one.
Status resultPresent(const Session& s) {
  if (s.result && s.result->report) return Status::ok();
  if (!s.result && s.notes.is_object() && s.notes.contains("unreadable_result") &&
      s.notes.at("unreadable_result").is_object())
    return Status::invalidInput(
        "the saved result cannot be read (" +
        s.notes.at("unreadable_result").value("error", std::string("?")) +
        "): solve it again (GUI) or run `handeye-workbench calibrate` again");
  if (s.result && !s.result->solveError.empty())
    return Status::invalidInput("the session's last solve failed (" + s.result->solveError +
                                "): solve again");
  return Status::invalidInput(
      "the session has no result yet: solve it (GUI) or run `handeye-workbench calibrate` first");
}

// The hand-eye transform the request asks for, with the method it came from.
Expected<geometry::Rigid3> requestedTransform(const Session& s, const ExportRequest& r,
                                              std::string* method, std::string* uncertainty) {
  if (Status st = resultPresent(s); !st) return st;
  const handeye::HandEyeReport& report = *s.result->report;
  if (r.method == "refinement") {
    if (!s.result->refinement)
      return Status::invalidInput(
          "the session's result has no image refinement: solve with "
          "the refinement on, or export another method");
    *method = "refinement";
    return s.result->refinement->handEye;
  }
  const handeye::MethodResult* chosen = nullptr;
  if (r.method.empty()) {
    if (report.selected < 0 || report.selected >= static_cast<int>(report.results.size()))
      return Status::invalidInput("no method passed in the session's result: choose one");
    chosen = &report.results[static_cast<size_t>(report.selected)];
  } else {
    for (const auto& m : report.results)
      if (r.method == handeye::methodName(m.method)) chosen = &m;
    if (!chosen)
      return Status::invalidInput("the session's result has no method '" + r.method +
                                  "': choose one it solved, or 'refinement'");
  }
  if (!chosen->ok)
    return Status::invalidInput("method '" + std::string(handeye::methodName(chosen->method)) +
                                "' failed in the session's result (" + chosen->error +
                                "): export another method");
  *method = handeye::methodName(chosen->method);
  if (chosen->uncertainty.available) {
    std::ostringstream u;
    u << std::fixed << std::setprecision(3) << "1σ " << chosen->uncertainty.rotationDeg << "° / "
      << std::setprecision(2) << chosen->uncertainty.translationM * 1000.0 << " mm";
    *uncertainty = u.str();
  }
  return chosen->handEye;
}

Expected<std::string> renderTransform(const Session& s, const ExportRequest& r,
                                      const geometry::Rigid3& t, const std::string& key) {
  const FramePair f = exportFrames(s, r);
  switch (r.format) {
    case F::OpenCvYaml:
      return openCvYamlText(key, t, s.camera ? &s.camera->intrinsics : nullptr);
    case F::Ros2Launch:
      return ros2StaticTransformLaunch(t, f);
    case F::Ros2Command:
      return ros2StaticTransformCommand(t, f);
    case F::Ros1Launch:
      return rosStaticTransformLaunch(t, f);
    case F::Urdf:
      return urdfJoint(t, f);
    case F::EasyHandEye: {
      EasyHandEyeCalibration c;
      c.setup = s.setup;
      c.frames = rosFramesOf(s);
      (s.setup == handeye::Setup::EyeInHand ? c.frames.robotEffector : c.frames.robotBase) =
          f.parent;
      c.frames.trackingBase = f.child;
      c.handEye = t;
      return easyHandEyeCalibrationText(c);
    }
    default:
      return Status::internal("not a transform format");
  }
}

}  // namespace

const std::vector<ExportFormatInfo>& exportFormats() {
  static const std::vector<ExportFormatInfo> all = {
      {F::Json, "json", "Result JSON", ".json", true},
      {F::OpenCvYaml, "opencv-yaml", "OpenCV YAML (matrix and intrinsics)", ".yaml", true},
      {F::Ros2Launch, "ros2-launch", "ROS 2 launch file (static_transform_publisher)", ".launch.py",
       true},
      {F::Ros2Command, "ros2-args", "ROS 2 static_transform_publisher command line", ".txt", true},
      {F::Ros1Launch, "ros1-launch", "ROS 1 launch file", ".launch", true},
      {F::Urdf, "urdf", "URDF fixed joint", ".urdf", true},
      {F::MoveItSamples, "moveit", "MoveIt Calibration samples", ".json", false},
      {F::EasyHandEye, "easy-handeye", "easy_handeye2 calibration", ".calib", true},
      {F::EasyHandEyeSamples, "easy-handeye-samples", "easy_handeye2 samples", ".samples", false},
      {F::PoseCsv, "pose-csv", "Pose CSV (camera and robot poses)", ".csv", false},
      {F::ProjectionCsv, "projection-csv", "Projection matrix CSV (M = K[R|t] and robot poses)",
       ".csv", false}};
  return all;
}

const ExportFormatInfo& exportFormatInfo(ExportFormat f) {
  for (const auto& i : exportFormats())
    if (i.format == f) return i;
  return exportFormats().front();
}

std::optional<ExportFormat> exportFormatFromName(const std::string& name) {
  if (name == "ros-launch") return F::Ros1Launch;
  for (const auto& i : exportFormats())
    if (name == i.name) return i.format;
  return std::nullopt;
}

std::string exportFormatNames() {
  std::string s;
  for (const auto& i : exportFormats()) {
    if (!s.empty()) s += ", ";
    s += i.name;
  }
  return s;
}

FramePair exportFrames(const Session& s, const ExportRequest& r) {
  const EasyHandEyeFrames names = rosFramesOf(s);
  FramePair f;
  f.parent = !r.parent.empty()                      ? r.parent
             : s.setup == handeye::Setup::EyeInHand ? names.robotEffector
                                                    : names.robotBase;
  f.child = !r.child.empty() ? r.child : names.trackingBase;
  return f;
}

Status checkExportRequest(const Session& s, const ExportRequest& r) {
  if (r.output.empty()) return Status::invalidInput("no output file: choose where to write");
  const FramePair f = exportFrames(s, r);
  if (Status st = checkFrameName(f.parent, "parent"); !st) return st;
  return checkFrameName(f.child, "child");
}

Expected<ExportOutcome> renderExport(const Session& s, const ExportRequest& r) {
  if (Status st = checkExportRequest(s, r); !st) return st;
  if (r.format == F::PoseCsv || r.format == F::ProjectionCsv) return renderCsv(s, r);
  ExportOutcome o;
  if (r.format == F::MoveItSamples || r.format == F::EasyHandEyeSamples) {
    auto text = r.format == F::MoveItSamples ? moveItSamplesText(s)
                                             : easyHandEyeSamplesText(s, rosFramesOf(s));
    if (!text) return text.status();
    o.files.push_back({r.output, *text});
    return o;
  }
  if (r.format == F::Json) {
    if (Status st = resultPresent(s); !st) return st;
    const nlohmann::json j = calibrationResultToJson(*s.result, s);
    if (Status st = checkJsonFinite(j, "the result"); !st) return st;
    o.files.push_back({r.output, j.dump(2) + "\n"});
    return o;
  }
  auto t = requestedTransform(s, r, &o.method, &o.uncertainty);
  if (!t) return t.status();
  o.transformKey = handeye::frameNames(s.setup).handEye;
  auto text = renderTransform(s, r, *t, o.transformKey);
  if (!text) return text.status();
  o.files.push_back({r.output, *text});
  return o;
}

Expected<ExportOutcome> exportSession(const Session& s, const ExportRequest& r) {
  auto o = renderExport(s, r);
  if (!o) return o;
  for (const auto& file : o->files)
    if (Status st = writeFileAtomically(file.path, file.content); !st) return st;
  return o;
}

}  // namespace hew::session
