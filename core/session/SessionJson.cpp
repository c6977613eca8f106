#include "session/SessionJson.h"

#include "base/JsonRead.h"
#include "base/NumberParse.h"
#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"
#include "handeye/HandEye.h"
#include "session/PoseCsv.h"
#include "session/ResultJson.h"
#include "targets/TargetLayout.h"

#include <cmath>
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
    t.rows = jsonInt(j, "rows", 0, 100000);
    t.cols = jsonInt(j, "cols", 0, 100000);
    t.squareSize = j.value("square_m", 0.0);
    t.markerSize = j.value("marker_m", 0.0);
    t.spacing = j.value("spacing", 0.0);
    t.dictionary = j.value("dictionary", std::string());
    t.firstId = jsonInt(j, "first_id", 0, 1000000, 0);
    t.legacyCharuco = j.value("legacy_charuco", false);
    auto det =
        targets::chessboardDetectorFromName(j.value("chessboard_detector", std::string("classic")));
    if (!det) return Status::invalidInput("chessboard_detector must be classic or sb");
    t.chessboardDetector = *det;
    std::string why;
    if (!t.check(&why)) return Status::invalidInput("target: " + why);
    return t;
  } catch (const json::exception& e) {
    return Status::invalidInput("target: " + jsonErrorText(e));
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
    for (const char* key : {"width", "height"})
      if (j.contains(key) && !(j[key].is_number_integer() && j[key].get<long long>() >= 0 &&
                               j[key].get<long long>() <= 1000000))
        return Status::invalidInput(std::string("camera: ") + key +
                                    " must be a whole number of pixels, 0 to 10^6");
    c.width = j.value("width", 0);  // whole numbers in range: checked just above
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
    return Status::invalidInput("camera: " + jsonErrorText(e));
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
  if (!m.allFinite()) return Status::invalidInput(what + ": the numbers must be finite");
  const Eigen::Vector3d translation = m.topRightCorner<3, 1>();
  if (!(translation.stableNorm() <= kMaxTranslationM)) {
    std::ostringstream s;
    s << what << ": translation " << translation.stableNorm()
      << " m is beyond 1 km: check the unit (metres)";
    return Status::invalidInput(s.str());
  }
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
  if (!j.is_object()) return Status::invalidInput("detection must be an object");
  targets::TargetDetection d;
  d.found = j.value("found", false);
  d.detector = j.value("detector", std::string());
  d.reason = j.value("reason", std::string());
  if (j.contains("image_size")) {
    const json& size = j["image_size"];
    if (!size.is_array() || size.size() != 2 || !size[0].is_number_integer() ||
        !size[1].is_number_integer() || size[0].get<long long>() < 0 ||
        size[1].get<long long>() < 0 || size[0].get<long long>() > 1000000 ||
        size[1].get<long long>() > 1000000)
      return Status::invalidInput(
          "detection: image_size must be [width, height], whole numbers of pixels up to 10^6");
    d.imageWidth = size[0].get<int>();
    d.imageHeight = size[1].get<int>();
  }
  d.markerCount = jsonInt(j, "marker_count", 0, 100000000, 0);
  d.rejectedCorners = jsonInt(j, "rejected_corners", 0, 100000000, 0);
  const std::vector<int> ids = jsonInts(j, "point_ids", 0, 100000000);
  const json& pts = j.contains("image_points_px") ? j["image_points_px"] : json::array();
  if (!pts.is_array() || ids.size() != pts.size())
    return Status::invalidInput("detection: point_ids and image_points_px differ in length");
  std::set<int> seen;
  for (size_t k = 0; k < ids.size(); ++k) {
    const Eigen::Vector3d* p = layout ? layout->point(ids[k]) : nullptr;
    if (!p)
      return Status::invalidInput("detection: point id " + std::to_string(ids[k]) +
                                  " is not on the target");
    // Each target point is seen once: this also bounds the list by the target's size.
    if (!seen.insert(ids[k]).second)
      return Status::invalidInput("detection: point id " + std::to_string(ids[k]) +
                                  " appears twice: run detect again to rebuild the detection");
    const double u = pts[k].at(0).get<double>(), v = pts[k].at(1).get<double>();
    if (!(std::abs(u) <= kMaxPixel && std::abs(v) <= kMaxPixel))
      return Status::invalidInput("detection: image point " + std::to_string(k) +
                                  " is beyond 10^6 px: run detect again");
    d.pointIds.push_back(ids[k]);
    d.imagePoints.emplace_back(u, v);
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
  // Fields of a newer version or another program first: the known ones below win.
  json j = s.extra.is_object() ? s.extra : json::object();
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
    json e = x.extra.is_object() ? x.extra : json::object();
    e["id"] = x.id;
    e["image"] = x.image;
    e["base_from_gripper"] = rigidToJson16(x.baseFromGripper);
    e["state"] = sampleStateName(x.state);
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

namespace {

std::string jsonMessage(const json::exception& e) { return jsonErrorText(e); }

Status translationInRange(const Eigen::Vector3d& t, const std::string& what) {
  const double n = t.stableNorm();  // no overflow for 1e300
  if (!(n <= kMaxTranslationM)) {
    std::ostringstream s;
    s << what << ": translation " << n << " m is beyond 1 km: check the unit (metres) of the file";
    return Status::invalidInput(s.str());
  }
  return Status::ok();
}

Status migrateSchema0(json& j) {
  if (j.contains("mode")) {
    j["setup"] = j["mode"];
    j.erase("mode");
  }
  if (!j.contains("samples") || !j["samples"].is_array()) return Status::ok();
  for (auto& s : j["samples"]) {
    if (!s.is_object() || !s.contains("robot_pose")) continue;
    const json& rp = s["robot_pose"];
    const std::string id = s.contains("id") ? s["id"].dump() : "?";
    bool numbers = rp.is_array() && rp.size() == 7;
    for (size_t k = 0; numbers && k < 7; ++k) numbers = rp[k].is_number();
    if (!numbers)
      return Status::invalidInput("sample " + id +
                                  ": schema 0 robot_pose needs 7 numbers tx ty tz qx qy qz qw");
    const auto v = rp.get<std::vector<double>>();
    const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
    if (!(std::abs(norm - 1.0) <= 1e-3)) {
      std::ostringstream m;
      m << "sample " << id << ": the schema 0 robot_pose quaternion (qx,qy,qz,qw) has norm " << norm
        << ", not 1: check the order tx ty tz qx qy qz qw";
      return Status::invalidInput(m.str());
    }
    if (Status st = translationInRange({v[0], v[1], v[2]}, "sample " + id + " robot_pose"); !st)
      return st;
    s["base_from_gripper"] = rigidToJson16(geometry::Rigid3::fromTranslationQuaternionXyzw(
        {v[0], v[1], v[2]}, v[3] / norm, v[4] / norm, v[5] / norm, v[6] / norm));
    s.erase("robot_pose");
  }
  return Status::ok();
}

// Schema 1 kept the workbench's settings in the free notes.
void migrateSchema1(json& j) {
  if (!j.contains("notes") || !j["notes"].is_object() || !j["notes"].contains("workbench")) return;
  const json w = j["notes"]["workbench"];
  j["notes"].erase("workbench");
  if (j["notes"].empty()) j.erase("notes");
  if (!w.is_object()) return;
  json settings = json::object();
  for (const char* key : {"max_rotation_residual_deg", "max_translation_residual_mm", "motion_set"})
    if (w.contains(key)) settings[key] = w[key];
  j["settings"] = settings;
}

// Schema 2's fixed thresholds were 0.5° / 2 mm by default; those defaults become "no
// tolerance" (the statistical flags decide), a value the user chose stays a tolerance.
void migrateSchema2(json& j) {
  if (!j.contains("settings") || !j["settings"].is_object()) return;
  json& st = j["settings"];
  auto is = [&](const char* key, double v) {
    return st.contains(key) && st[key].is_number() && st[key].get<double>() == v;
  };
  if (is("max_rotation_residual_deg", 0.5)) st["max_rotation_residual_deg"] = 0.0;
  if (is("max_translation_residual_mm", 2.0)) st["max_translation_residual_mm"] = 0.0;
}

}  // namespace

Status migrateSessionJson(json& j) {
  if (!j.is_object()) return Status::invalidInput("a session file is a JSON object");
  if (j.contains("format") && !j["format"].is_string())
    return Status::invalidInput("format must be the text \"handeye-workbench-session\", got " +
                                j["format"].dump());
  if (j.value("format", std::string("handeye-workbench-session")) != "handeye-workbench-session")
    return Status::invalidInput("not a HandEye Workbench session (format is '" +
                                j.value("format", std::string()) + "')");
  if (j.contains("schema_version") && !j["schema_version"].is_number_integer())
    return Status::invalidInput("schema_version must be a whole number, got " +
                                j["schema_version"].dump());
  const json& sv = j.contains("schema_version") ? j["schema_version"] : json(0);
  const long long v = sv.is_number_unsigned() && sv.get<unsigned long long>() > 1000000ULL
                          ? 1000000LL
                          : sv.get<long long>();
  if (v < 0)
    return Status::invalidInput("schema_version must be 0 or more, got " + std::to_string(v));
  if (v > kSessionSchemaVersion)
    return Status::invalidInput(
        "session schema version " + std::to_string(v) + " is newer than this program reads (" +
        std::to_string(kSessionSchemaVersion) + "): update HandEye Workbench");
  if (j.contains("samples") && !j["samples"].is_array())
    return Status::invalidInput("samples must be a list, got " +
                                std::string(j["samples"].type_name()));
  int version = static_cast<int>(v);
  if (version == 0) {
    if (Status st = migrateSchema0(j); !st) return st;
    version = 1;
  }
  if (version == 1) {
    migrateSchema1(j);
    version = 2;
  }
  if (version == 2) {
    migrateSchema2(j);
    version = 3;
  }
  j["schema_version"] = version;
  j["format"] = "handeye-workbench-session";
  return Status::ok();
}

namespace {

const std::set<std::string>& knownSampleKeys() {
  static const std::set<std::string> keys = {
      "id",   "image",     "base_from_gripper",  "state", "reason",
      "keep", "detection", "camera_from_target", "pose"};
  return keys;
}

const std::set<std::string>& knownSessionKeys() {
  static const std::set<std::string> keys = {"format",   "schema_version", "setup",
                                             "target",   "camera",         "samples",
                                             "settings", "result",         "notes"};
  return keys;
}

// Fields this version does not know, kept so that a save writes them back.
json unknownFields(const json& j, const std::set<std::string>& known) {
  json extra = json::object();
  for (auto it = j.begin(); it != j.end(); ++it)
    if (known.count(it.key()) == 0) extra[it.key()] = it.value();
  return extra;
}

Expected<SamplePose> samplePoseFromJson(const json& e, const std::string& id) {
  auto c = rigidFromJson16(e["camera_from_target"], "sample " + id + " camera_from_target");
  if (!c) return c.status();
  SamplePose p;
  p.cameraFromTarget = *c;
  const json pj = e.value("pose", json::object());
  if (!pj.is_object()) return Status::invalidInput("sample " + id + ": pose must be an object");
  p.source = pj.value("source", std::string("given"));
  p.reprojectionRmsPx = pj.value("reprojection_px_rms", 0.0);
  p.ambiguous = pj.value("ambiguous", false);
  p.method = pj.value("method", std::string());
  p.fallback = pj.value("fallback", std::string());
  p.secondSolutionRmsPx = pj.value("second_solution_px_rms", 0.0);
  for (const auto& r : pj.value("residuals_px", json::array()))
    p.residualsPx.emplace_back(r.at(0).get<double>(), r.at(1).get<double>());
  return p;
}

Expected<Sample> sampleFromJson(const json& e, size_t index, const targets::TargetLayout* layout) {
  const std::string where = "samples[" + std::to_string(index) + "]";
  if (!e.is_object()) return Status::invalidInput(where + " must be an object");
  if (!e.contains("id") || !(e["id"].is_string() || e["id"].is_number_integer()))
    return Status::invalidInput(where + ": needs an \"id\" (text or whole number)");
  Sample x;
  x.id = e["id"].is_string() ? e["id"].get<std::string>() : e["id"].dump();
  try {
    x.image = e.value("image", std::string());
    if (!e.contains("base_from_gripper"))
      return Status::invalidInput("sample " + x.id + " has no base_from_gripper (16 numbers)");
    auto b = rigidFromJson16(e["base_from_gripper"], "sample " + x.id + " base_from_gripper");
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
      auto d = detectionFromJson(e["detection"], layout);
      if (!d) return Status::invalidInput("sample " + x.id + ": " + d.status().message());
      x.detection = *d;
    }
    if (e.contains("camera_from_target")) {
      auto p = samplePoseFromJson(e, x.id);
      if (!p) return p.status();
      x.pose = *p;
    }
  } catch (const json::exception& ex) {
    return Status::invalidInput("sample " + x.id + ": " + jsonMessage(ex) +
                                ": fix that field or remove the sample");
  }
  x.extra = unknownFields(e, knownSampleKeys());
  return x;
}

Status readCamera(const json& j, Session& s) {
  if (!j.contains("camera")) return Status::ok();
  const json& cj = j["camera"];
  if (!cj.is_object()) return Status::invalidInput("camera must be an object");
  auto c = intrinsicsFromJson(cj);
  if (!c) return c.status();
  s.camera =
      CameraInfo{*c, cj.value("source", std::string("given")), cj.value("calibration_rms_px", 0.0)};
  return Status::ok();
}

}  // namespace

Expected<Session> sessionFromJson(const json& in) {
  json j = in;
  try {
    if (Status st = migrateSessionJson(j); !st) return st;
  } catch (const json::exception& e) {
    return Status::invalidInput("cannot migrate the session: " + jsonMessage(e));
  }
  try {
    Session s;
    s.schemaVersion = kSessionSchemaVersion;
    if (j.contains("setup") && !j["setup"].is_string())
      return Status::invalidInput("setup must be \"eye-in-hand\" or \"eye-to-hand\"");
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
    if (Status st = readCamera(j, s); !st) return st;
    std::set<std::string> ids;
    const json& samples = j.contains("samples") ? j["samples"] : json::array();
    for (size_t k = 0; k < samples.size(); ++k) {
      auto x = sampleFromJson(samples[k], k, layout ? &*layout : nullptr);
      if (!x) return x.status();
      if (!ids.insert(x->id).second)
        return Status::invalidInput("duplicate sample id '" + x->id + "'");
      s.samples.push_back(std::move(*x));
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
    s.extra = unknownFields(j, knownSessionKeys());
    return s;
  } catch (const json::exception& e) {
    return Status::invalidInput("malformed session: " + jsonMessage(e));
  }
}

Expected<Session> loadSession(const std::string& path) {
  auto j = readJsonFile(path, "session file '" + path + "'");
  if (!j) return j.status();
  auto s = sessionFromJson(*j);
  if (!s) return Status(s.status().code(), path + ": " + s.status().message());
  return s;
}

Status saveSession(const std::string& path, const Session& s) {
  const json j = sessionToJson(s);
  if (Status st = checkJsonFinite(j, "session '" + path + "'"); !st) return st;
  return writeFileAtomically(path, j.dump(1) + "\n");
}

}  // namespace hew::session
