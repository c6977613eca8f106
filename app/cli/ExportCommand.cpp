// `handeye-workbench export SESSION --format opencv-yaml|ros-launch|urdf|moveit|json -o OUT`:
// the calibrated transform of a session (the selected method of its last `calibrate`).
#include "camera/ProjectionMatrix.h"
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "session/PoseCsv.h"
#include "session/SessionExport.h"
#include "session/SessionJson.h"

#include <filesystem>
#include <iostream>
#include <set>

namespace hew::cli {

namespace {

struct ExportArgs {
  std::string session, format, output, parent, child, method;
};

int runExport(const ExportArgs& a) {
  static const std::set<std::string> formats = {"json",   "opencv-yaml", "ros-launch",    "urdf",
                                                "moveit", "pose-csv",    "projection-csv"};
  if (formats.count(a.format) == 0) {
    std::cerr << "error: --format '" << a.format
              << "' is unknown: use json, opencv-yaml, ros-launch, urdf, moveit, pose-csv or "
                 "projection-csv\n";
    return 2;
  }
  auto s = session::loadSession(a.session);
  if (!s) {
    std::cerr << "error: " << s.status().message() << "\n";
    return 2;
  }
  if (a.format == "moveit") {
    if (Status st = session::exportMoveItSamples(a.output, *s); !st) {
      std::cerr << "error: " << st.message() << "\n";
      return 2;
    }
    std::cout << "wrote " << a.output << "\n";
    return 0;
  }
  if (a.format == "pose-csv" || a.format == "projection-csv") {
    // Per-sample inputs of `solve`: robot poses next to OUT (OUT with _robot before the
    // extension) and camera_from_target (pose-csv) or M = K[R|t] (projection-csv).
    std::vector<session::IdentifiedPose> robot, camera;
    std::vector<session::IdentifiedProjection> projections;
    for (const auto& x : s->samples) {
      if (x.state != session::SampleState::Detected || !x.pose) continue;
      robot.push_back({x.id, x.baseFromGripper});
      camera.push_back({x.id, x.pose->cameraFromTarget});
      if (s->camera)
        projections.push_back({x.id, camera::projectionFromPose(s->camera->intrinsics.K(),
                                                                x.pose->cameraFromTarget)});
    }
    if (robot.empty()) {
      std::cerr << "error: no sample with a target pose: run detect/calibrate first\n";
      return 1;
    }
    if (a.format == "projection-csv" && !s->camera) {
      std::cerr << "error: the session has no intrinsics for M = K[R|t]\n";
      return 1;
    }
    const std::filesystem::path out(a.output);
    const std::string robotPath =
        (out.parent_path() / (out.stem().string() + "_robot" + out.extension().string())).string();
    Status st = session::writePoseCsv(robotPath, robot);
    if (st)
      st = a.format == "pose-csv" ? session::writePoseCsv(a.output, camera)
                                  : session::writeProjectionCsv(a.output, projections);
    if (!st) {
      std::cerr << "error: " << st.message() << "\n";
      return 2;
    }
    std::cout << "wrote " << a.output << " and " << robotPath << " (" << robot.size()
              << " samples)\n";
    return 0;
  }
  if (!s->result && s->notes.is_object() && s->notes.contains("unreadable_result") &&
      s->notes["unreadable_result"].is_object()) {
    std::cerr << "error: the result in " << a.session << " cannot be read ("
              << s->notes["unreadable_result"].value("error", std::string("?"))
              << "): run `handeye-workbench calibrate " << a.session << "` again\n";
    return 1;
  }
  if (!s->result || !s->result->report) {
    std::cerr << "error: " << a.session << " has no result yet: run `handeye-workbench calibrate "
              << a.session << "` first\n";
    return 1;
  }
  const nlohmann::json r = session::calibrationResultToJson(*s->result, *s);
  if (a.format == "json") {
    std::string why;
    if (!writeJsonFile(a.output, r, &why)) {
      std::cerr << "error: " << why << "\n";
      return 2;
    }
    std::cout << "wrote " << a.output << "\n";
    return 0;
  }
  const std::string method =
      a.method.empty() ? (r.contains("selected_method") && r.at("selected_method").is_string()
                              ? r.at("selected_method").get<std::string>()
                              : "")
                       : a.method;
  const bool inHand = s->setup == handeye::Setup::EyeInHand;
  const std::string key = inHand ? "gripper_from_camera" : "base_from_camera";
  // A hand-edited result block may lack any of these: look each key up (no const operator[]).
  auto transformOf = [&key](const nlohmann::json& e) -> const nlohmann::json* {
    if (!e.is_object() || !e.value("ok", false) || !e.contains("transforms")) return nullptr;
    const nlohmann::json& t = e.at("transforms");
    return t.is_object() && t.contains(key) ? &t.at(key) : nullptr;
  };
  const nlohmann::json* transform = nullptr;
  if (method == "refinement" && r.contains("refinement"))
    transform = transformOf(r.at("refinement"));
  if (r.contains("results") && r.at("results").is_array())
    for (const auto& e : r.at("results"))
      if (!transform && e.is_object() && e.value("method", "") == method)
        transform = transformOf(e);
  if (!transform) {
    std::cerr << "error: no successful result for method '" << method << "' in " << a.session
              << ": run `handeye-workbench calibrate` or choose --method\n";
    return 1;
  }
  auto t = session::rigidFromJson16(*transform, key);
  if (!t) {
    std::cerr << "error: " << t.status().message() << "\n";
    return 2;
  }
  session::FramePair f;
  f.parent = a.parent.empty() ? (inHand ? "tool0" : "base_link") : a.parent;
  f.child = a.child.empty() ? "camera_optical_frame" : a.child;
  Status st;
  if (a.format == "opencv-yaml") {
    st = session::exportOpenCvYaml(a.output, key, *t, s->camera ? &s->camera->intrinsics : nullptr);
  } else if (a.format == "ros-launch") {
    st = session::writeFileAtomically(a.output, session::rosStaticTransformLaunch(*t, f));
  } else if (a.format == "urdf") {
    st = session::writeFileAtomically(a.output, session::urdfJoint(*t, f));
  } else {
    std::cerr << "error: --format must be json, opencv-yaml, ros-launch, urdf, moveit, pose-csv or "
                 "projection-csv\n";
    return 2;
  }
  if (!st) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  std::cout << "wrote " << a.output << " (" << key << ", " << method << ")\n";
  return 0;
}

}  // namespace

void registerExportCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Export a calibrated session: json, opencv-yaml, ros-launch, urdf, moveit samples");
  cmd->add_option("session", a->session, "session file")->required();
  cmd->add_option("--format", a->format,
                  "json, opencv-yaml, ros-launch, urdf, moveit, pose-csv, projection-csv")
      ->required();
  cmd->add_option("-o,--output", a->output, "file to write")->required();
  cmd->add_option(
      "--method", a->method,
      "result to export (default: the selected method; 'refinement' for the image refinement)");
  cmd->add_option("--parent", a->parent,
                  "parent frame (default tool0 for eye-in-hand, base_link for eye-to-hand)");
  cmd->add_option("--child", a->child, "child frame (default camera_optical_frame)");
  cmd->callback([a, &context] { context.exitCode = runExport(*a); });
}

}  // namespace hew::cli
