#include "acquisition/RobotReply.h"

#include "base/JsonRead.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace hew::acquisition {

namespace {

// No robot reaches farther: a larger translation is a unit or protocol mistake.
constexpr double kMaxRobotTranslationM = 100.0;

std::string excerpt(const std::string& line) {
  std::string s = line.substr(0, 80);
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32) c = ' ';
  return "'" + s + (line.size() > 80 ? "...'" : "'");
}

Status malformed(const std::string& why, const std::string& line) {
  return Status::invalidInput("robot server sent a malformed line (" + why + "): " + excerpt(line));
}

}  // namespace

std::string poseRequestLine(uint64_t id) {
  return nlohmann::json{{"get", "pose"}, {"id", id}}.dump() + "\n";
}

Expected<RobotReply> parseRobotReply(const std::string& line,
                                     const session::RobotPoseFormat& format) {
  JsonLimits limits;
  limits.maxDepth = 16;  // a reply is 3 levels deep
  auto parsed = parseJsonText(line, "robot reply", limits);
  if (!parsed) return malformed("not JSON or nested too deep", line);
  nlohmann::json j = std::move(*parsed);
  if (!j.is_object()) return malformed("not a JSON object", line);
  RobotReply r;
  if (j.contains("id")) {
    if (!j["id"].is_number_unsigned() &&
        !(j["id"].is_number_integer() && j["id"].get<int64_t>() >= 0))
      return malformed("\"id\" must be a non-negative integer", line);
    r.id = j["id"].get<uint64_t>();
  }
  if (j.contains("error")) {
    r.isError = true;
    r.error = j["error"].is_string() ? j["error"].get<std::string>() : j["error"].dump();
    return r;
  }
  if (j.contains("status")) {
    if (!j["status"].is_string()) return malformed("\"status\" must be a string", line);
    r.pose.status = j["status"].get<std::string>();
  }
  if (j.contains("stamp")) {
    if (!j["stamp"].is_number() || !std::isfinite(j["stamp"].get<double>()))
      return malformed("\"stamp\" must be a number", line);
    r.pose.robotStampS = j["stamp"].get<double>();
  }
  // The convention: the client's flags, then a preset and flags sent in the reply.
  session::RobotPoseFormat f = format;
  if (j.contains("preset")) {
    if (!j["preset"].is_string()) return malformed("\"preset\" must be a string", line);
    auto p = session::RobotPoseFormat::preset(j["preset"].get<std::string>());
    if (!p) return malformed(p.status().message(), line);
    f = *p;
  }
  auto flag = [&](const char* key, auto parse, auto* out, const char* allowed) -> Status {
    if (!j.contains(key)) return Status::ok();
    if (!j[key].is_string() || !parse(j[key].get<std::string>(), out))
      return malformed(std::string("\"") + key + "\" must be " + allowed, line);
    return Status::ok();
  };
  if (Status st = flag("units", &session::RobotPoseFormat::parseUnits, &f.units, "\"m\" or \"mm\"");
      !st)
    return st;
  if (Status st = flag("direction", &session::RobotPoseFormat::parseDirection, &f.direction,
                       "\"base_from_gripper\" or \"gripper_from_base\"");
      !st)
    return st;
  if (Status st = flag("rotation", &session::RobotPoseFormat::parseRotation, &f.rotation,
                       "a rotation format (quaternion-xyzw, rotvec, euler-zyx-deg, ...)");
      !st)
    return st;
  const char* key = j.contains("base_from_gripper") ? "base_from_gripper"
                    : j.contains("pose")            ? "pose"
                                                    : nullptr;
  if (!key) return malformed("no \"base_from_gripper\", \"pose\" or \"error\"", line);
  if (!j[key].is_array())
    return malformed(std::string("\"") + key + "\" must be an array of numbers", line);
  std::vector<double> v;
  for (const auto& x : j[key]) {
    if (!x.is_number()) return malformed(std::string("\"") + key + "\" holds a non-number", line);
    v.push_back(x.get<double>());
    if (!std::isfinite(v.back()))
      return malformed(std::string("\"") + key + "\" holds a non-finite number", line);
  }
  if (std::string(key) == "base_from_gripper") {
    // A 4×4 row-major base_from_gripper: only the units apply.
    if (v.size() != 16)
      return malformed(
          "\"base_from_gripper\" needs 16 numbers (4x4 row-major), got " + std::to_string(v.size()),
          line);
    f.direction = session::PoseDirection::BaseFromGripper;
    f.rotation = session::RotationFormat::Matrix4RowMajor;
  }
  auto pose = session::robotPoseFromNumbers(v, f);
  if (!pose) return malformed(std::string("\"") + key + "\": " + pose.status().message(), line);
  // A finite but absurd reply (translation 1e308 m, review 2.4) was recorded like any pose.
  const double t = pose->translation().norm();
  if (!(t <= kMaxRobotTranslationM)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", t);
    return malformed("translation " + std::string(buf) + " m is beyond " +
                         std::to_string(static_cast<int>(kMaxRobotTranslationM)) +
                         " m from the base: check the reply's units",
                     line);
  }
  r.pose.baseFromGripper = *pose;
  return r;
}

}  // namespace hew::acquisition
