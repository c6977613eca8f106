#include "session/SessionJson.h"

#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"
#include "handeye/HandEye.h"
#include "session/PoseCsv.h"
#include "session/ResultJson.h"
#include "targets/TargetLayout.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace hew::session {

using nlohmann::json;

nlohmann::json targetToJson(const targets::TargetSpec& t) {
  return {{"type", targets::targetTypeName(t.type)},
          {"rows", t.rows},
          {"cols", t.cols},
          {"square_m", t.squareSize},
          {"marker_m", t.markerSize},
          {"spacing", t.spacing},
          {"dictionary", t.dictionary},
          {"first_id", t.firstId},
          {"legacy_charuco", t.legacyCharuco},
          {"chessboard_detector", targets::chessboardDetectorName(t.chessboardDetector)}};
}

Expected<targets::TargetSpec> targetFromJson(const json& j) {
  try {
    targets::TargetSpec t;
    auto type = targets::targetTypeFromName(j.at("type").get<std::string>());
    if (!type)
      return Status::invalidInput("unknown target type '" + j.at("type").get<std::string>() + "'");
    t.type = *type;
    t.rows = j.at("rows").get<int>();
    t.cols = j.at("cols").get<int>();
    t.squareSize = j.value("square_m", 0.0);
    t.markerSize = j.value("marker_m", 0.0);
    t.spacing = j.value("spacing", 0.0);
    t.dictionary = j.value("dictionary", std::string());
    t.firstId = j.value("first_id", 0);
    t.legacyCharuco = j.value("legacy_charuco", false);
    auto det =
        targets::chessboardDetectorFromName(j.value("chessboard_detector", std::string("classic")));
    if (!det) return Status::invalidInput("chessboard_detector must be classic or sb");
    t.chessboardDetector = *det;
    std::string why;
    if (!t.check(&why)) return Status::invalidInput("target: " + why);
    return t;
  } catch (const json::exception& e) {
    return Status::invalidInput(std::string("target: ") + e.what());
  }
}

nlohmann::json intrinsicsToJson(const camera::CameraIntrinsics& c) {
  return {{"width", c.width},
          {"height", c.height},
          {"fx", c.fx},
          {"fy", c.fy},
          {"cx", c.cx},
          {"cy", c.cy},
          {"skew", c.skew},
          {"distortion_model", camera::distortionModelName(c.model)},
          {"distortion", c.distortion}};
}

Expected<camera::CameraIntrinsics> intrinsicsFromJson(const json& j) {
  try {
    camera::CameraIntrinsics c;
    c.width = j.value("width", 0);
    c.height = j.value("height", 0);
    c.fx = j.at("fx").get<double>();
    c.fy = j.at("fy").get<double>();
    c.cx = j.at("cx").get<double>();
    c.cy = j.at("cy").get<double>();
    c.skew = j.value("skew", 0.0);
    auto m = camera::distortionModelFromName(j.value("distortion_model", std::string("none")));
    if (!m) return Status::invalidInput("unknown distortion_model");
    c.model = *m;
    c.distortion = j.value("distortion", std::vector<double>{});
    std::string why;
    if (!c.check(&why)) return Status::invalidInput("camera: " + why);
    return c;
  } catch (const json::exception& e) {
    return Status::invalidInput(std::string("camera: ") + e.what());
  }
}

nlohmann::json rigidToJson16(const geometry::Rigid3& t) {
  const auto a = t.toRowMajor();
  return json(std::vector<double>(a.begin(), a.end()));
}

Expected<geometry::Rigid3> rigidFromJson16(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 16)
    return Status::invalidInput(what + ": expected 16 numbers (row-major 4x4)");
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) {
    if (!j[k].is_number())
      return Status::invalidInput(what + ": entry " + std::to_string(k) + " is not a number");
    m(k / 4, k % 4) = j[k].get<double>();
  }
  std::string why;
  if (!geometry::isValidRigid(m, 1e-5, &why)) return Status::invalidInput(what + ": " + why);
  geometry::Rigid3 t = geometry::Rigid3::fromMatrix(m);
  // Keep the numbers as written when they are a rotation to rounding (files re-save
  // byte-identical); re-orthonormalise hand-edited ones.
  if (!geometry::isRotation(t.rotation(), 1e-12))
    t.rotation() = geometry::projectToRotation(t.rotation());
  return t;
}

namespace {

json detectionToJson(const targets::TargetDetection& d) {
  json pts = json::array();
  for (const auto& p : d.imagePoints) pts.push_back({p.x(), p.y()});
  json j = {{"found", d.found},
            {"detector", d.detector},
            {"image_size", {d.imageWidth, d.imageHeight}},
            {"point_ids", d.pointIds},
            {"image_points_px", pts},
            {"marker_count", d.markerCount},
            {"rejected_corners", d.rejectedCorners}};
  if (!d.reason.empty()) j["reason"] = d.reason;
  return j;
}

Expected<targets::TargetDetection> detectionFromJson(const json& j,
                                                     const targets::TargetLayout* layout) {
  targets::TargetDetection d;
  d.found = j.value("found", false);
  d.detector = j.value("detector", std::string());
  d.reason = j.value("reason", std::string());
  if (j.contains("image_size")) {
    d.imageWidth = j["image_size"].at(0).get<int>();
    d.imageHeight = j["image_size"].at(1).get<int>();
  }
  d.markerCount = j.value("marker_count", 0);
  d.rejectedCorners = j.value("rejected_corners", 0);
  const auto ids = j.value("point_ids", std::vector<int>{});
  const json& pts = j.contains("image_points_px") ? j["image_points_px"] : json::array();
  if (ids.size() != pts.size())
    return Status::invalidInput("detection: point_ids and image_points_px differ in length");
  for (size_t k = 0; k < ids.size(); ++k) {
    const Eigen::Vector3d* p = layout ? layout->point(ids[k]) : nullptr;
    if (!p)
      return Status::invalidInput("detection: point id " + std::to_string(ids[k]) +
                                  " is not on the target");
    d.pointIds.push_back(ids[k]);
    d.imagePoints.emplace_back(pts[k].at(0).get<double>(), pts[k].at(1).get<double>());
    d.objectPoints.push_back(*p);
  }
  return d;
}

}  // namespace

nlohmann::json settingsToJson(const CalibrationSettings& c) {
  json methods = json::array();
  for (auto m : c.methods) methods.push_back(handeye::methodName(m));
  return {{"motion_set", handeye::motionSetName(c.motions)},
          {"methods", methods},
          {"max_rotation_residual_deg", c.maxRotationResidualDeg},
          {"max_translation_residual_mm", c.maxTranslationResidualMm},
          {"invariant_angle_tolerance_deg", c.invariantAngleToleranceDeg},
          {"invariant_pitch_tolerance_mm", c.invariantPitchToleranceMm},
          {"reject_outliers", c.rejectOutliers},
          {"refine", c.refine},
          {"refine_intrinsics", c.refineIntrinsics}};
}

Expected<CalibrationSettings> settingsFromJson(const json& j) {
  if (!j.is_object()) return Status::invalidInput("settings: expected an object");
  CalibrationSettings c;
  auto number = [&](const char* key, double* out) -> Status {
    if (!j.contains(key)) return Status::ok();
    if (!j[key].is_number())
      return Status::invalidInput(std::string("settings: ") + key + " must be a number");
    *out = j[key].get<double>();
    return Status::ok();
  };
  auto flag = [&](const char* key, bool* out) -> Status {
    if (!j.contains(key)) return Status::ok();
    if (!j[key].is_boolean())
      return Status::invalidInput(std::string("settings: ") + key + " must be true or false");
    *out = j[key].get<bool>();
    return Status::ok();
  };
  if (j.contains("motion_set")) {
    if (!j["motion_set"].is_string() ||
        !handeye::parseMotionSet(j["motion_set"].get<std::string>(), &c.motions))
      return Status::invalidInput(
          "settings: motion_set must be auto, first, consecutive or all-pairs");
  }
  if (j.contains("methods")) {
    if (!j["methods"].is_array())
      return Status::invalidInput("settings: methods must be a list of method names");
    c.methods.clear();
    for (const auto& m : j["methods"]) {
      handeye::Method method;
      if (!m.is_string() || !handeye::parseMethod(m.get<std::string>(), &method))
        return Status::invalidInput("settings: unknown method " + m.dump() +
                                    " (tsai-lenz, tsai-lenz-weighted, quaternion, "
                                    "quaternion-weighted, nonlinear, nonlinear-reduced, "
                                    "maximum-likelihood)");
      c.methods.push_back(method);
    }
  }
  for (Status st : {number("max_rotation_residual_deg", &c.maxRotationResidualDeg),
                    number("max_translation_residual_mm", &c.maxTranslationResidualMm),
                    number("invariant_angle_tolerance_deg", &c.invariantAngleToleranceDeg),
                    number("invariant_pitch_tolerance_mm", &c.invariantPitchToleranceMm),
                    flag("reject_outliers", &c.rejectOutliers), flag("refine", &c.refine),
                    flag("refine_intrinsics", &c.refineIntrinsics)})
    if (!st) return st;
  std::string why;
  if (!c.check(&why)) return Status::invalidInput(why);
  return c;
}

nlohmann::json sessionToJson(const Session& s) {
  json j;
  j["format"] = "handeye-workbench-session";
  j["schema_version"] = kSessionSchemaVersion;
  j["setup"] = handeye::setupName(s.setup);
  if (s.target) j["target"] = targetToJson(*s.target);
  if (s.camera) {
    json c = intrinsicsToJson(s.camera->intrinsics);
    c["source"] = s.camera->source;
    if (s.camera->calibrationRmsPx > 0) c["calibration_rms_px"] = s.camera->calibrationRmsPx;
    j["camera"] = c;
  }
  json samples = json::array();
  for (const auto& x : s.samples) {
    json e = {{"id", x.id},
              {"image", x.image},
              {"base_from_gripper", rigidToJson16(x.baseFromGripper)},
              {"state", sampleStateName(x.state)}};
    if (!x.reason.empty()) e["reason"] = x.reason;
    if (x.keep) e["keep"] = true;
    if (x.detection) e["detection"] = detectionToJson(*x.detection);
    if (x.pose) {
      json res = json::array();
      for (const auto& r : x.pose->residualsPx) res.push_back({r.x(), r.y()});
      e["camera_from_target"] = rigidToJson16(x.pose->cameraFromTarget);
      e["pose"] = {{"source", x.pose->source},
                   {"reprojection_px_rms", x.pose->reprojectionRmsPx},
                   {"ambiguous", x.pose->ambiguous},
                   {"second_solution_px_rms", x.pose->secondSolutionRmsPx},
                   {"residuals_px", res}};
      if (!x.pose->method.empty()) e["pose"]["method"] = x.pose->method;
      if (!x.pose->fallback.empty()) e["pose"]["fallback"] = x.pose->fallback;
    }
    samples.push_back(e);
  }
  j["samples"] = samples;
  j["settings"] = settingsToJson(s.settings);
  if (s.result) j["result"] = calibrationResultToJson(*s.result, s);
  if (!s.notes.is_null()) j["notes"] = s.notes;
  return j;
}

Status migrateSessionJson(json& j) {
  if (!j.is_object()) return Status::invalidInput("a session file is a JSON object");
  if (j.value("format", std::string("handeye-workbench-session")) != "handeye-workbench-session")
    return Status::invalidInput("not a HandEye Workbench session (format is '" +
                                j.value("format", std::string()) + "')");
  if (j.contains("schema_version") && !j["schema_version"].is_number_integer())
    return Status::invalidInput("schema_version must be a whole number, got " +
                                j["schema_version"].dump());
  int version = j.contains("schema_version") ? j["schema_version"].get<int>() : 0;
  if (version < 0)
    return Status::invalidInput("schema_version must be 0 or more, got " + std::to_string(version));
  if (version > kSessionSchemaVersion)
    return Status::invalidInput("session schema version " + std::to_string(version) +
                                " is newer than this program reads (" +
                                std::to_string(kSessionSchemaVersion) +
                                "): update HandEye Workbench");
  if (version == 0) {
    if (j.contains("mode")) {
      j["setup"] = j["mode"];
      j.erase("mode");
    }
    if (j.contains("samples"))
      for (auto& s : j["samples"]) {
        if (!s.contains("robot_pose")) continue;
        const auto v = s["robot_pose"].get<std::vector<double>>();
        if (v.size() != 7)
          return Status::invalidInput("schema 0 robot_pose needs 7 numbers tx ty tz qx qy qz qw");
        s["base_from_gripper"] = rigidToJson16(geometry::Rigid3::fromTranslationQuaternionXyzw(
            {v[0], v[1], v[2]}, v[3], v[4], v[5], v[6]));
        s.erase("robot_pose");
      }
    version = 1;
  }
  if (version == 1) {
    // Schema 1 kept the workbench's settings in the free notes.
    if (j.contains("notes") && j["notes"].is_object() && j["notes"].contains("workbench")) {
      const json w = j["notes"]["workbench"];
      j["notes"].erase("workbench");
      if (j["notes"].empty()) j.erase("notes");
      if (w.is_object()) {
        json settings = json::object();
        for (const char* key :
             {"max_rotation_residual_deg", "max_translation_residual_mm", "motion_set"})
          if (w.contains(key)) settings[key] = w[key];
        j["settings"] = settings;
      }
    }
    version = 2;
  }
  if (version == 2) {
    // Schema 2's fixed thresholds were 0.5° / 2 mm by default; those defaults become "no
    // tolerance" (the statistical flags decide), a value the user chose stays a tolerance.
    if (j.contains("settings") && j["settings"].is_object()) {
      json& st = j["settings"];
      if (st.value("max_rotation_residual_deg", -1.0) == 0.5) st["max_rotation_residual_deg"] = 0.0;
      if (st.value("max_translation_residual_mm", -1.0) == 2.0)
        st["max_translation_residual_mm"] = 0.0;
    }
    version = 3;
  }
  j["schema_version"] = version;
  j["format"] = "handeye-workbench-session";
  return Status::ok();
}

Expected<Session> sessionFromJson(const json& in) {
  json j = in;
  if (Status st = migrateSessionJson(j); !st) return st;
  try {
    Session s;
    s.schemaVersion = kSessionSchemaVersion;
    const std::string setup = j.value("setup", std::string("eye-in-hand"));
    if (!handeye::parseSetup(setup, &s.setup))
      return Status::invalidInput("setup must be eye-in-hand or eye-to-hand");
    std::optional<targets::TargetLayout> layout;
    if (j.contains("target")) {
      auto t = targetFromJson(j["target"]);
      if (!t) return t.status();
      s.target = *t;
      auto l = targets::makeLayout(*t);
      if (!l) return l.status();
      layout = std::move(*l);
    }
    if (j.contains("camera")) {
      auto c = intrinsicsFromJson(j["camera"]);
      if (!c) return c.status();
      s.camera = CameraInfo{*c, j["camera"].value("source", std::string("given")),
                            j["camera"].value("calibration_rms_px", 0.0)};
    }
    std::set<std::string> ids;
    for (const auto& e : j.value("samples", json::array())) {
      Sample x;
      x.id = e.at("id").is_string() ? e["id"].get<std::string>() : e["id"].dump();
      if (!ids.insert(x.id).second)
        return Status::invalidInput("duplicate sample id '" + x.id + "'");
      x.image = e.value("image", std::string());
      auto b = rigidFromJson16(e.at("base_from_gripper"), "sample " + x.id + " base_from_gripper");
      if (!b) return b.status();
      x.baseFromGripper = *b;
      auto st = sampleStateFromName(e.value("state", std::string("pending")));
      if (!st) return Status::invalidInput("sample " + x.id + ": unknown state");
      x.state = *st;
      x.reason = e.value("reason", std::string());
      if (e.contains("keep") && !e["keep"].is_boolean())
        return Status::invalidInput("sample " + x.id + ": keep must be true or false");
      x.keep = e.value("keep", false);
      if (e.contains("detection")) {
        auto d = detectionFromJson(e["detection"], layout ? &*layout : nullptr);
        if (!d) return Status::invalidInput("sample " + x.id + ": " + d.status().message());
        x.detection = *d;
      }
      if (e.contains("camera_from_target")) {
        auto c = rigidFromJson16(e["camera_from_target"], "sample " + x.id + " camera_from_target");
        if (!c) return c.status();
        SamplePose p;
        p.cameraFromTarget = *c;
        const json pj = e.value("pose", json::object());
        p.source = pj.value("source", std::string("given"));
        p.reprojectionRmsPx = pj.value("reprojection_px_rms", 0.0);
        p.ambiguous = pj.value("ambiguous", false);
        p.method = pj.value("method", std::string());
        p.fallback = pj.value("fallback", std::string());
        p.secondSolutionRmsPx = pj.value("second_solution_px_rms", 0.0);
        for (const auto& r : pj.value("residuals_px", json::array()))
          p.residualsPx.emplace_back(r.at(0).get<double>(), r.at(1).get<double>());
        x.pose = p;
      }
      s.samples.push_back(std::move(x));
    }
    if (j.contains("notes")) s.notes = j["notes"];
    if (j.contains("settings")) {
      auto c = settingsFromJson(j["settings"]);
      if (!c) return c.status();
      s.settings = *c;
    }
    if (j.contains("result") && !j["result"].is_null()) {
      auto r = calibrationResultFromJson(j["result"], s.setup);
      if (r) {
        s.result = std::move(*r);
      } else {
        // Not lost: kept for the record until the next calibration replaces it.
        if (!s.notes.is_object()) s.notes = json::object();
        s.notes["unreadable_result"] = {{"error", r.status().message()}, {"result", j["result"]}};
      }
    }
    return s;
  } catch (const json::exception& e) {
    return Status::invalidInput(std::string("malformed session: ") + e.what());
  }
}

Expected<Session> loadSession(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::ioError("cannot open session file '" + path + "'");
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    return Status::invalidInput("session file '" + path + "' is not valid JSON: " + e.what());
  }
  auto s = sessionFromJson(j);
  if (!s) return Status(s.status().code(), path + ": " + s.status().message());
  return s;
}

Status saveSession(const std::string& path, const Session& s) {
  return writeFileAtomically(path, sessionToJson(s).dump(1) + "\n");
}

}  // namespace hew::session
