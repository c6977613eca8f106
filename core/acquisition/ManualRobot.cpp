#include "acquisition/ManualRobot.h"

#include "acquisition/Clock.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace hew::acquisition {

Expected<std::vector<double>> numbersFromText(const std::string& text) {
  std::string s = text;
  for (char& c : s)
    if (c == ',' || c == ';' || c == '[' || c == ']' || c == '(' || c == ')' || c == '{' ||
        c == '}' || c == '\t' || c == '\n' || c == '\r')
      c = ' ';
  std::vector<double> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    if (i >= s.size()) break;
    size_t j = i;
    while (j < s.size() && s[j] != ' ') ++j;
    const std::string token = s.substr(i, j - i);
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != 0 || !std::isfinite(v))
      return Status::invalidInput("'" + token + "' is not a number");
    out.push_back(v);
    i = j;
  }
  return out;
}

ManualRobot::ManualRobot(const session::RobotPoseFormat& format) : format_(format) {}

Status ManualRobot::setPoseText(const std::string& text) { return setPoseText(text, format_); }

Status ManualRobot::setPoseText(const std::string& text, const session::RobotPoseFormat& format) {
  auto v = numbersFromText(text);
  if (!v) return Status::invalidInput("robot pose: " + v.status().message());
  session::RobotPoseFormat f = format;
  if (static_cast<int>(v->size()) + 1 != f.columns() && v->size() == 16) {
    f.rotation = session::RotationFormat::Matrix4RowMajor;  // a 4×4 pasted whatever the flags say
  }
  if (static_cast<int>(v->size()) + 1 != f.columns())
    return Status::invalidInput("robot pose: " + std::to_string(v->size()) + " numbers; expected " +
                                std::to_string(format.columns() - 1) + " (" +
                                format.expectedColumns() + ") or 16 (a row-major 4x4)");
  auto pose = session::robotPoseFromNumbers(*v, f);
  if (!pose) return Status::invalidInput("robot pose: " + pose.status().message());
  std::lock_guard<std::mutex> g(mutex_);
  pose_ = *pose;
  enteredS_ = steadyNowS();
  return Status::ok();
}

void ManualRobot::setPose(const geometry::Rigid3& baseFromGripper) {
  std::lock_guard<std::mutex> g(mutex_);
  pose_ = baseFromGripper;
  enteredS_ = steadyNowS();
}

void ManualRobot::clear() {
  std::lock_guard<std::mutex> g(mutex_);
  pose_.reset();
}

Expected<RobotPose> ManualRobot::currentPose() {
  std::lock_guard<std::mutex> g(mutex_);
  if (!pose_)
    return Status::invalidInput(
        "no robot pose entered yet: type or paste the pose shown by the robot controller");
  RobotPose p;
  p.baseFromGripper = *pose_;
  p.stampS = steadyNowS();
  p.status = "manual";
  return p;
}

std::string ManualRobot::status() const {
  std::lock_guard<std::mutex> g(mutex_);
  if (!pose_) return "manual: no pose entered";
  char b[96];
  std::snprintf(b, sizeof b, "manual: pose entered %.0f s ago", steadyNowS() - enteredS_);
  return b;
}

}  // namespace hew::acquisition
