// `handeye-workbench solve`: AX = XB from CSV pose files, or MY = M'YB from projection
// matrices, with every solver side by side (README "Headless solve").
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "handeye/HandEye.h"
#include "handeye/ProjectionHandEye.h"
#include "handeye/RobotWorld.h"
#include "session/Assessment.h"
#include "session/ConventionCheck.h"
#include "session/PoseCsv.h"
#include "session/RobotPoseFormat.h"
#include "study/ResidualTables.h"

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace hew::cli {

namespace {

struct SolveArgs {
  std::string robotPoses, cameraPoses, projectionMatrices, imagePoints, json, thesisTable;
  std::string setup = "eye-in-hand", method = "all", motions = "auto", problem = "hand-eye";
  std::string robotDirection, units, rotation, preset;
};

// The thesis' table of residual metrics (study/ResidualTables.h), when asked for.
bool writeThesisTable(const std::string& path, const std::string& markdown) {
  if (path.empty()) return true;
  const Status st = session::writeFileAtomically(path, markdown);
  if (!st.isOk()) std::cerr << "error: " << st.message() << "\n";
  return st.isOk();
}

// Rows id,u,v (pixels) after a header.
Expected<std::vector<std::pair<std::string, Eigen::Vector2d>>> readImagePoints(
    const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::ioError("cannot open image points file '" + path + "'");
  std::vector<std::pair<std::string, Eigen::Vector2d>> out;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    if (++lineNo == 1 || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream s(line);
    std::string id, u, v;
    if (!std::getline(s, id, ',') || !std::getline(s, u, ',') || !std::getline(s, v, ','))
      return Status::invalidInput("image points file '" + path + "' line " +
                                  std::to_string(lineNo) + ": expected id,u,v");
    try {
      out.emplace_back(id, Eigen::Vector2d(std::stod(u), std::stod(v)));
    } catch (const std::exception&) {
      return Status::invalidInput("image points file '" + path + "' line " +
                                  std::to_string(lineNo) + ": u and v must be numbers");
    }
  }
  if (out.empty()) return Status::invalidInput("image points file '" + path + "' has no rows");
  return out;
}

// The convention check's options for robot poses read with `format`.
session::ConventionCheckOptions conventionOptions(const session::RobotPoseFormat& format) {
  session::ConventionCheckOptions o;
  using session::RotationFormat;
  if (format.rotation == RotationFormat::EulerXyzDeg)
    o.robotEuler = session::EulerConvention::ExtrinsicXyz;
  else if (format.rotation == RotationFormat::EulerZyxDeg)
    o.robotEuler = session::EulerConvention::IntrinsicZyx;
  else if (format.rotation == RotationFormat::EulerIntrinsicXyzDeg)
    o.robotEuler = session::EulerConvention::IntrinsicXyz;
  return o;
}

int runSolve(const SolveArgs& a) {
  using namespace handeye;
  HandEyeOptions options;
  if (!parseSetup(a.setup, &options.setup)) {
    std::cerr << "error: --setup must be eye-in-hand or eye-to-hand, not '" << a.setup << "'\n";
    return 2;
  }
  if (!parseMotionSet(a.motions, &options.motions)) {
    std::cerr << "error: --motions must be auto, first, consecutive or all-pairs, not '"
              << a.motions << "'\n";
    return 2;
  }
  if (a.method != "all" && a.problem == "hand-eye") {
    // One method or a comma-separated list ("tsai-lenz,quaternion,nonlinear": the thesis').
    options.methods.clear();
    std::istringstream list(a.method);
    for (std::string name; std::getline(list, name, ',');) {
      Method m;
      if (!parseMethod(name, &m)) {
        std::cerr << "error: --method must be a method name (tsai-lenz, quaternion, nonlinear, "
                     "tsai-lenz-weighted, quaternion-weighted, nonlinear-reduced, "
                     "maximum-likelihood), a comma-separated list of them, or all; not '"
                  << name << "'\n";
        return 2;
      }
      options.methods.push_back(m);
    }
    if (options.methods.empty()) {
      std::cerr << "error: --method is empty\n";
      return 2;
    }
  }
  if (a.cameraPoses.empty() == a.projectionMatrices.empty()) {
    std::cerr << "error: give exactly one of --camera-poses (camera_from_target) and "
                 "--projection-matrices\n";
    return 2;
  }
  // Robot pose conventions: a preset, then explicit flags on top of it.
  session::RobotPoseFormat format;
  if (!a.preset.empty()) {
    auto p = session::RobotPoseFormat::preset(a.preset);
    if (!p) {
      std::cerr << "error: " << p.status().message() << "\n";
      return 2;
    }
    format = *p;
  }
  if (!a.robotDirection.empty() &&
      !session::RobotPoseFormat::parseDirection(a.robotDirection, &format.direction)) {
    std::cerr << "error: --robot-direction must be base_from_gripper or gripper_from_base\n";
    return 2;
  }
  if (!a.units.empty() && !session::RobotPoseFormat::parseUnits(a.units, &format.units)) {
    std::cerr << "error: --units must be m or mm\n";
    return 2;
  }
  if (!a.rotation.empty() &&
      !session::RobotPoseFormat::parseRotation(a.rotation, &format.rotation)) {
    std::cerr
        << "error: --rotation must be quaternion-xyzw, quaternion-wxyz, rotvec, euler-xyz-deg, "
           "euler-zyx-deg, "
           "euler-intrinsic-xyz-deg, matrix-row-major, matrix4-row-major or matrix4-column-major\n";
    return 2;
  }
  if (a.problem != "hand-eye" && a.problem != "robot-world") {
    std::cerr << "error: --problem must be hand-eye or robot-world\n";
    return 2;
  }
  auto robot = session::readRobotPoses(a.robotPoses, format);
  if (!robot) {
    std::cerr << "error: " << robot.status().message() << "\n";
    return 2;
  }

  std::map<std::string, size_t> robotIndex;
  for (size_t i = 0; i < robot->size(); ++i) robotIndex[(*robot)[i].id] = i;
  std::vector<std::string> unmatched;

  Expected<HandEyeReport> report = Status::internal("not solved");
  nlohmann::json extra, linesOfSight;
  std::vector<PoseSample> poseSamples;  // for the convention check
  if (!a.cameraPoses.empty()) {
    auto camera = session::readPoseCsv(a.cameraPoses, "camera poses (camera_from_target)");
    if (!camera) {
      std::cerr << "error: " << camera.status().message() << "\n";
      return 2;
    }
    std::map<std::string, const geometry::Rigid3*> cameraById;
    for (const auto& c : *camera) cameraById[c.id] = &c.pose;
    std::vector<PoseSample> samples;
    for (const auto& r : *robot) {
      auto it = cameraById.find(r.id);
      if (it == cameraById.end()) {
        unmatched.push_back(r.id);
        continue;
      }
      samples.push_back({r.id, r.pose, *it->second});
    }
    for (const auto& c : *camera)
      if (!robotIndex.count(c.id)) unmatched.push_back(c.id);
    if (a.problem == "robot-world") {
      RobotWorldOptions rw;
      rw.setup = options.setup;
      rw.handEye = options;
      if (a.method != "all") {
        RobotWorldMethod m;
        if (!parseRobotWorldMethod(a.method, &m)) {
          std::cerr << "error: with --problem robot-world, --method must be zhuang-linear, "
                       "nonlinear or all\n";
          return 2;
        }
        rw.methods = {m};
      }
      auto rwReport = solveRobotWorld(samples, rw);
      if (!rwReport) {
        std::cerr << "error: " << rwReport.status().message() << "\n";
        return rwReport.status().code() == StatusCode::Degenerate ? 1 : 2;
      }
      std::cout << robotWorldReportToText(*rwReport);
      if (!writeJsonOutput(a.json, robotWorldReportToJson(*rwReport, rw))) return 2;
      if (!writeThesisTable(a.thesisTable, study::robotWorldResidualTable(*rwReport))) return 2;
      return rwReport->selected >= 0 ? 0 : 1;
    }
    report = solveHandEye(samples, options);
    poseSamples = std::move(samples);
  } else {
    if (a.problem == "robot-world") {
      std::cerr << "error: --problem robot-world needs --camera-poses\n";
      return 2;
    }
    auto projections = session::readProjectionCsv(a.projectionMatrices);
    if (!projections) {
      std::cerr << "error: " << projections.status().message() << "\n";
      return 2;
    }
    std::vector<ProjectionSample> samples;
    std::map<std::string, bool> seen;
    for (const auto& p : *projections) {
      auto it = robotIndex.find(p.id);
      if (it == robotIndex.end()) {
        unmatched.push_back(p.id);
        continue;
      }
      seen[p.id] = true;
      samples.push_back({p.id, (*robot)[it->second].pose, p.projection});
    }
    for (const auto& r : *robot)
      if (!seen.count(r.id)) unmatched.push_back(r.id);
    auto projectionReport = solveProjectionHandEye(samples, options);
    if (projectionReport && !a.imagePoints.empty()) {
      // Lines of sight of points of the first image, in the gripper frame (section 2.2.3).
      auto points = readImagePoints(a.imagePoints);
      if (!points) {
        std::cerr << "error: " << points.status().message() << "\n";
        return 2;
      }
      const auto& sel = projectionReport->handEye.selected;
      if (sel >= 0 && !samples.empty()) {
        nlohmann::json lines = nlohmann::json::array();
        for (const auto& [id, uv] : *points) {
          const Line3 l = lineOfSightInGripper(
              samples.front().projection,
              projectionReport->targetFromGripper[static_cast<size_t>(sel)], uv.x(), uv.y());
          lines.push_back({{"id", id},
                           {"u_px", uv.x()},
                           {"v_px", uv.y()},
                           {"point_m", {l.point.x(), l.point.y(), l.point.z()}},
                           {"direction", {l.direction.x(), l.direction.y(), l.direction.z()}}});
        }
        linesOfSight = lines;
      }
    }
    if (projectionReport) {
      nlohmann::json ys = nlohmann::json::array();
      for (size_t i = 0; i < projectionReport->targetFromGripper.size(); ++i)
        ys.push_back(rigidToJson(projectionReport->targetFromGripper[i]));
      extra = {{"first_sample_id", projectionReport->firstSampleId},
               {"target_from_gripper", ys},
               {"max_rotation_defect", projectionReport->maxRotationDefect}};
      report = std::move(projectionReport->handEye);
    } else {
      report = projectionReport.status();
    }
  }
  if (!unmatched.empty()) {
    std::cerr << "warning: " << unmatched.size() << " id(s) present in only one file, ignored:";
    for (size_t i = 0; i < unmatched.size() && i < 10; ++i) std::cerr << " " << unmatched[i];
    std::cerr << (unmatched.size() > 10 ? " ..." : "") << "\n";
  }
  if (!report) {
    std::cerr << "error: " << report.status().message() << "\n";
    return report.status().code() == StatusCode::Degenerate ? 1 : 2;
  }
  nlohmann::json j = handEyeReportToJson(*report, options);
  if (!extra.is_null()) {
    j["problem"] = "projection-matrices";
    j["first_sample_id"] = extra["first_sample_id"];
    j["max_rotation_defect"] = extra["max_rotation_defect"];
    if (!linesOfSight.is_null()) j["lines_of_sight_in_gripper"] = linesOfSight;
    for (size_t i = 0; i < j["results"].size() && i < extra["target_from_gripper"].size(); ++i) {
      if (!j["results"][i]["ok"].get<bool>()) continue;
      // Y = targetFromGripper at the first sample; gripper_from_camera is not observable
      // without decomposing M, so the "camera" entries are those of the first target frame.
      j["results"][i]["transforms"].erase("gripper_from_camera");
      j["results"][i]["transforms"].erase("camera_from_gripper");
      j["results"][i]["details"].erase("gripper_from_camera");
      j["results"][i]["transforms"]["target_from_gripper"] = extra["target_from_gripper"][i];
      j["results"][i]["transforms"]["first_sample_id"] = extra["first_sample_id"];
    }
  } else {
    j["problem"] = "hand-eye";
  }
  std::cout << handEyeReportToText(*report);
  bool conventionMistake = false;
  if (!poseSamples.empty()) {
    const auto check =
        session::checkConventions(poseSamples, options.setup, conventionOptions(format));
    j["convention_check"] = session::conventionCheckToJson(check);
    if (!check.message.empty()) {
      std::cerr << "warning: convention check: " << check.message << "\n";
      conventionMistake = true;
    }
  }
  if (!writeJsonOutput(a.json, j)) return 2;
  if (!writeThesisTable(a.thesisTable, study::handEyeResidualTable(
                                           *report, extra.is_null() ? "AX = XB" : "MY = M'YB")))
    return 2;
  // The verdict `calibrate` gives (session/Assessment.h): a misfit or flagged samples exit 1,
  // and so does a convention mistake the check names.
  const session::Verdict verdict = session::verdictOfReport(*report);
  for (const auto& f : verdict.flagged) std::cout << "  flagged " << f << "\n";
  if (!verdict.passed) std::cerr << "FAIL: " << verdict.text << "\n";
  return verdict.exitCode != 0 ? verdict.exitCode : (conventionMistake ? 1 : 0);
}

}  // namespace

void registerSolveCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "Hand-eye calibration from pose files (AX = XB) or projection matrices (MY = M'YB)");
  cmd->add_option("--robot-poses", args->robotPoses,
                  "CSV id,tx,ty,tz,qx,qy,qz,qw of base_from_gripper (m)")
      ->required();
  cmd->add_option("--camera-poses", args->cameraPoses,
                  "CSV id,tx,ty,tz,qx,qy,qz,qw of camera_from_target (m)");
  cmd->add_option("--projection-matrices", args->projectionMatrices,
                  "CSV id,m11..m34 (replaces --camera-poses)");
  cmd->add_option("--setup", args->setup,
                  "eye-in-hand (camera on the flange) or eye-to-hand (camera fixed)")
      ->capture_default_str();
  cmd->add_option("--method", args->method,
                  "a method, a comma-separated list of methods, or all (robot-world: "
                  "zhuang-linear, nonlinear, all)")
      ->capture_default_str();
  cmd->add_option(
         "--motions", args->motions,
         "auto (all pairs up to 40 samples, consecutive beyond), first, consecutive, all-pairs")
      ->capture_default_str();
  cmd->add_option("--image-points", args->imagePoints,
                  "with --projection-matrices: CSV id,u,v of points of the first image; their "
                  "lines of sight in the gripper frame go into the JSON");
  cmd->add_option(
         "--problem", args->problem,
         "hand-eye (AX = XB) or robot-world (AX = ZB: hand-eye and base-to-target at once)")
      ->capture_default_str();
  cmd->add_option("--preset", args->preset,
                  "robot pose convention preset: ur, kuka, fanuc, abb, franka (README)");
  cmd->add_option("--robot-direction", args->robotDirection,
                  "base_from_gripper (default) or gripper_from_base");
  cmd->add_option("--units", args->units, "robot translation unit: m (default) or mm");
  cmd->add_option("--rotation", args->rotation,
                  "robot rotation format: quaternion-xyzw (default), quaternion-wxyz, rotvec, "
                  "euler-xyz-deg (extrinsic), "
                  "euler-zyx-deg (intrinsic), euler-intrinsic-xyz-deg, matrix-row-major, "
                  "matrix4-row-major, matrix4-column-major");
  cmd->add_option("--json", args->json, "write the result JSON here");
  cmd->add_option(
      "--thesis-table", args->thesisTable,
      "write the thesis' Tab. 2.1–2.5 residual metrics of every method here (markdown)");
  cmd->callback([args, &context] { context.exitCode = runSolve(*args); });
}

}  // namespace hew::cli
