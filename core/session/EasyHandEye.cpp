#include "session/EasyHandEye.h"

#include "geometry/Rotation.h"
#include "geometry/Units.h"
#include "session/SessionJson.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace hew::session {

namespace {

namespace fs = std::filesystem;

const char* calibrationTypeName(handeye::Setup s) {
  return s == handeye::Setup::EyeInHand ? "eye_in_hand" : "eye_on_base";
}

void writeParameters(std::ostream& o, const std::string& name, handeye::Setup setup,
                     const EasyHandEyeFrames& f) {
  o << "parameters:\n"
    << "  name: " << (name.empty() ? "handeye_workbench" : name) << "\n"
    << "  calibration_type: " << calibrationTypeName(setup) << "\n"
    << "  robot_base_frame: " << f.robotBase << "\n"
    << "  robot_effector_frame: " << f.robotEffector << "\n"
    << "  tracking_base_frame: " << f.trackingBase << "\n"
    << "  tracking_marker_frame: " << f.trackingMarker << "\n"
    << "  freehand_robot_movement: false\n"
    << "  move_group_namespace: /\n"
    << "  move_group: manipulator\n";
}

void writeTransform(std::ostream& o, const geometry::Rigid3& t, const std::string& indent) {
  const Eigen::Vector4d q = t.quaternionXyzw();
  const Eigen::Vector3d& p = t.translation();
  o << indent << "translation:\n"
    << indent << "  x: " << p.x() << "\n"
    << indent << "  y: " << p.y() << "\n"
    << indent << "  z: " << p.z() << "\n"
    << indent << "rotation:\n"
    << indent << "  x: " << q(0) << "\n"
    << indent << "  y: " << q(1) << "\n"
    << indent << "  z: " << q(2) << "\n"
    << indent << "  w: " << q(3) << "\n";
}

std::string where(const std::string& path, const YAML::Node& n) {
  if (!n) return path;
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? path + ":" + std::to_string(m.line + 1) : path;
}

// A finite number under `key` of the map `n`.
double number(const YAML::Node& n, const char* key, const std::string& path,
              const std::string& what) {
  const YAML::Node v = n && n.IsMap() ? n[key] : YAML::Node();
  if (!v || !v.IsScalar())
    throw std::runtime_error(where(path, n) + ": " + what + " lacks the number '" + key + "'");
  const double x = v.as<double>();
  if (!std::isfinite(x))
    throw std::runtime_error(where(path, v) + ": " + what + " '" + key + "' is not finite");
  return x;
}

geometry::Rigid3 rigidFrom(const Eigen::Vector3d& t, const Eigen::Vector4d& q,
                           const std::string& at, const std::string& what) {
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-3)
    throw std::runtime_error(at + ": " + what + " rotation is not a unit quaternion (norm " +
                             std::to_string(norm) + ")");
  return geometry::Rigid3::fromTranslationQuaternionXyzw(t, q(0) / norm, q(1) / norm, q(2) / norm,
                                                         q(3) / norm);
}

// {translation {x y z}, rotation {x y z w}} (geometry_msgs/Transform).
geometry::Rigid3 transformFrom(const YAML::Node& n, const std::string& path,
                               const std::string& what) {
  if (!n || !n.IsMap() || !n["translation"] || !n["rotation"])
    throw std::runtime_error(where(path, n) + ": " + what + " needs translation and rotation");
  const YAML::Node t = n["translation"], r = n["rotation"];
  return rigidFrom(
      {number(t, "x", path, what), number(t, "y", path, what), number(t, "z", path, what)},
      {number(r, "x", path, what), number(r, "y", path, what), number(r, "z", path, what),
       number(r, "w", path, what)},
      where(path, r), what);
}

std::string text(const YAML::Node& n, const char* key, const std::string& fallback) {
  const YAML::Node v = n && n.IsMap() ? n[key] : YAML::Node();
  return v && v.IsScalar() && !v.Scalar().empty() ? v.Scalar() : fallback;
}

// calibration_type (ROS 2) or eye_on_hand (ROS 1); empty when the file does not say.
std::optional<handeye::Setup> setupFrom(const YAML::Node& p, const std::string& path) {
  if (!p || !p.IsMap()) return std::nullopt;
  const std::string type = text(p, "calibration_type", "");
  if (type == "eye_in_hand") return handeye::Setup::EyeInHand;
  if (type == "eye_on_base") return handeye::Setup::EyeToHand;
  if (!type.empty())
    throw std::runtime_error(where(path, p["calibration_type"]) + ": calibration_type '" + type +
                             "' is neither eye_in_hand nor eye_on_base");
  if (p["eye_on_hand"] && p["eye_on_hand"].IsScalar())
    return p["eye_on_hand"].as<bool>() ? handeye::Setup::EyeInHand : handeye::Setup::EyeToHand;
  return std::nullopt;
}

EasyHandEyeFrames framesFrom(const YAML::Node& p) {
  EasyHandEyeFrames f;
  if (!p || !p.IsMap()) return f;
  f.robotBase = text(p, "robot_base_frame", f.robotBase);
  f.robotEffector = text(p, "robot_effector_frame", f.robotEffector);
  f.trackingBase = text(p, "tracking_base_frame", f.trackingBase);
  f.trackingMarker = text(p, "tracking_marker_frame", f.trackingMarker);
  return f;
}

YAML::Node loadYaml(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw std::runtime_error(what + " not found: " + path + " (choose an existing file)");
  return YAML::LoadFile(path);
}

}  // namespace

std::string easyHandEyeCalibrationText(const EasyHandEyeCalibration& c) {
  std::ostringstream o;
  o << std::setprecision(17);
  writeParameters(o, c.name, c.setup, c.frames);
  o << "transform:\n";
  writeTransform(o, c.handEye, "  ");
  return o.str();
}

Expected<std::string> easyHandEyeSamplesText(const Session& s, const EasyHandEyeFrames& frames) {
  std::ostringstream o;
  o << std::setprecision(17);
  writeParameters(o, "", s.setup, frames);
  o << "samples:\n";
  size_t n = 0;
  for (const auto& x : s.samples) {
    if (x.state != SampleState::Detected || !x.pose) continue;
    const geometry::Rigid3 robot =
        s.setup == handeye::Setup::EyeInHand ? x.baseFromGripper : x.baseFromGripper.inverse();
    o << "- robot:\n";
    writeTransform(o, robot, "    ");
    o << "  tracking:\n";
    writeTransform(o, x.pose->cameraFromTarget, "    ");
    ++n;
  }
  if (n == 0)
    return Status::invalidInput(
        "no detected sample with a camera pose to export: run detect or calibrate first");
  return o.str();
}

Expected<EasyHandEyeCalibration> readEasyHandEyeCalibration(const std::string& path) {
  try {
    const YAML::Node y = loadYaml(path, "easy_handeye calibration file");
    if (!y.IsMap() || !y["parameters"])
      return Status::invalidInput(path + ": not an easy_handeye calibration (no 'parameters')");
    const YAML::Node p = y["parameters"];
    EasyHandEyeCalibration c;
    const auto setup = setupFrom(p, path);
    if (!setup)
      return Status::invalidInput(where(path, p) +
                                  ": the parameters give neither calibration_type nor eye_on_hand");
    c.setup = *setup;
    c.frames = framesFrom(p);
    c.name = text(p, "name", text(p, "namespace", ""));
    if (y["transform"]) {
      c.handEye = transformFrom(y["transform"], path, "transform");
    } else if (y["transformation"]) {  // ROS 1: {x y z qx qy qz qw}
      const YAML::Node t = y["transformation"];
      const std::string what = "transformation";
      c.handEye = rigidFrom(
          {number(t, "x", path, what), number(t, "y", path, what), number(t, "z", path, what)},
          {number(t, "qx", path, what), number(t, "qy", path, what), number(t, "qz", path, what),
           number(t, "qw", path, what)},
          where(path, t), what);
    } else {
      return Status::invalidInput(path +
                                  ": no 'transform' (easy_handeye2) or 'transformation' "
                                  "(easy_handeye) in the calibration");
    }
    return c;
  } catch (const std::exception& e) {  // YAML::Exception (with its line), our messages, bad_alloc
    return Status::invalidInput("cannot read the easy_handeye calibration " + path + ": " +
                                e.what());
  }
}

Expected<Session> importEasyHandEyeSamples(const std::string& path,
                                           std::optional<handeye::Setup> setup) {
  Session s;
  try {
    const YAML::Node y = loadYaml(path, "easy_handeye samples file");
    if (!y.IsMap() || !y["samples"] || !y["samples"].IsSequence())
      return Status::invalidInput(path + ": not an easy_handeye2 samples file (no 'samples' list)");
    const YAML::Node p = y["parameters"];
    const auto fileSetup = setupFrom(p, path);
    if (fileSetup && setup && *fileSetup != *setup)
      return Status::invalidInput(path + ": the file is a " + calibrationTypeName(*fileSetup) +
                                  " calibration, not " + calibrationTypeName(*setup) +
                                  ": drop the setup option or choose the other file");
    s.setup = fileSetup ? *fileSetup : setup.value_or(handeye::Setup::EyeInHand);
    setRosFrames(s, framesFrom(p));
    int k = 0;
    for (const auto& e : y["samples"]) {
      const std::string what = "sample " + std::to_string(++k);
      if (!e.IsMap() || !e["robot"] || !e["tracking"])
        throw std::runtime_error(where(path, e) + ": " + what + " lacks robot or tracking");
      const geometry::Rigid3 robot = transformFrom(e["robot"], path, what + " robot");
      Sample x;
      x.id = std::to_string(k);
      x.baseFromGripper = s.setup == handeye::Setup::EyeInHand ? robot : robot.inverse();
      SamplePose pose;
      pose.cameraFromTarget = transformFrom(e["tracking"], path, what + " tracking");
      pose.source = "given";
      x.pose = pose;
      x.state = SampleState::Detected;
      s.samples.push_back(std::move(x));
    }
  } catch (const std::exception& e) {
    return Status::invalidInput("cannot read the easy_handeye samples " + path + ": " + e.what());
  }
  if (s.samples.empty()) return Status::invalidInput(path + ": no samples");
  return s;
}

Status attachCalibration(Session& s, const EasyHandEyeCalibration& c, const std::string& source) {
  if (c.setup != s.setup)
    return Status::invalidInput(source + " is a " + calibrationTypeName(c.setup) +
                                " calibration and the session " + calibrationTypeName(s.setup) +
                                ": choose the matching file or setup");
  setRosFrames(s, c.frames);
  const auto m = c.handEye.toRowMajor();
  s.notes[kImportedResultNote] = {
      {"source", source},
      {"format", "easy_handeye"},
      {"name", c.name},
      {handeye::frameNames(c.setup).handEye, std::vector<double>(m.begin(), m.end())}};
  return Status::ok();
}

std::optional<EasyHandEyeCalibration> attachedCalibration(const Session& s, std::string* source) {
  if (!s.notes.is_object() || !s.notes.contains(kImportedResultNote)) return std::nullopt;
  const nlohmann::json& j = s.notes.at(kImportedResultNote);
  const char* key = handeye::frameNames(s.setup).handEye;
  if (!j.is_object() || !j.contains(key)) return std::nullopt;
  auto t = rigidFromJson16(j.at(key), key);
  if (!t) return std::nullopt;
  EasyHandEyeCalibration c;
  c.setup = s.setup;
  c.frames = rosFramesOf(s);
  c.name = j.value("name", std::string());
  c.handEye = *t;
  if (source) *source = j.value("source", std::string());
  return c;
}

std::string compareWithAttached(const Session& s, const CalibrationResult& result) {
  std::string source;
  const auto c = attachedCalibration(s, &source);
  if (!c || !result.report) return "";
  const handeye::HandEyeReport& r = *result.report;
  if (r.selected < 0 || r.selected >= static_cast<int>(r.results.size())) return "";
  const handeye::MethodResult& m = r.results[static_cast<size_t>(r.selected)];
  const double deg =
      geometry::angleBetween(m.handEye.rotation(), c->handEye.rotation()) * geometry::kDegPerRad;
  const double mm = (m.handEye.translation() - c->handEye.translation()).norm() * 1000.0;
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << "easy_handeye's result (" << source << ") is " << deg
    << "° / " << std::setprecision(2) << mm << " mm from the recommended "
    << handeye::methodName(m.method);
  return o.str();
}

EasyHandEyeFrames rosFramesOf(const Session& s) {
  EasyHandEyeFrames f;
  if (!s.notes.is_object() || !s.notes.contains(kRosFramesNote)) return f;
  const nlohmann::json& j = s.notes.at(kRosFramesNote);
  if (!j.is_object()) return f;
  auto pick = [&j](const char* key, std::string& into) {
    if (j.contains(key) && j.at(key).is_string() && !j.at(key).get<std::string>().empty())
      into = j.at(key).get<std::string>();
  };
  pick("robot_base_frame", f.robotBase);
  pick("robot_effector_frame", f.robotEffector);
  pick("tracking_base_frame", f.trackingBase);
  pick("tracking_marker_frame", f.trackingMarker);
  return f;
}

void setRosFrames(Session& s, const EasyHandEyeFrames& f) {
  if (!s.notes.is_object()) s.notes = nlohmann::json::object();
  s.notes[kRosFramesNote] = {{"robot_base_frame", f.robotBase},
                             {"robot_effector_frame", f.robotEffector},
                             {"tracking_base_frame", f.trackingBase},
                             {"tracking_marker_frame", f.trackingMarker}};
}

}  // namespace hew::session
