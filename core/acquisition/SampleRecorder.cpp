#include "acquisition/SampleRecorder.h"

#include "geometry/Rotation.h"
#include "session/PoseCsv.h"
#include "session/SessionJson.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace hew::acquisition {

namespace fs = std::filesystem;

bool RecorderOptions::check(std::string* why) const {
  if (!(maxMotionDeg >= 0 && maxMotionMm >= 0 && std::isfinite(maxMotionDeg) &&
        std::isfinite(maxMotionMm))) {
    if (why) *why = "motion tolerances must be >= 0";
    return false;
  }
  if (!(duplicateDeg > 0 && duplicateMm > 0 && std::isfinite(duplicateDeg) &&
        std::isfinite(duplicateMm))) {
    if (why) *why = "duplicate-pose tolerances must be > 0";
    return false;
  }
  if (!(frameTimeoutS > 0 && frameTimeoutS < 600)) {
    if (why) *why = "frame timeout must be in (0, 600) s";
    return false;
  }
  return true;
}

std::string nextSampleId(const session::Session& s) {
  long largest = 0;
  for (const auto& x : s.samples) {
    char* end = nullptr;
    const long v = std::strtol(x.id.c_str(), &end, 10);
    if (!x.id.empty() && end && *end == 0 && v > largest) largest = v;
  }
  for (long k = largest + 1;; ++k) {
    char id[32];
    std::snprintf(id, sizeof id, "%03ld", k);
    if (!s.find(id)) return id;
  }
}

std::string duplicatePoseWarning(const session::Session& s, const geometry::Rigid3& baseFromGripper,
                                 double maxDeg, double maxMm) {
  const session::Sample* nearest = nullptr;
  double nearestDeg = 0.0, nearestMm = 0.0;
  for (const auto& x : s.samples) {
    const double deg =
        geometry::angleBetween(x.baseFromGripper.rotation(), baseFromGripper.rotation()) * 180.0 /
        M_PI;
    const double mm =
        (x.baseFromGripper.translation() - baseFromGripper.translation()).norm() * 1e3;
    if (deg > maxDeg || mm > maxMm) continue;
    if (nearest == nullptr || deg / maxDeg + mm / maxMm < nearestDeg / maxDeg + nearestMm / maxMm) {
      nearest = &x;
      nearestDeg = deg;
      nearestMm = mm;
    }
  }
  if (nearest == nullptr) return "";
  char b[320];
  std::snprintf(b, sizeof b,
                "the robot pose is within %.2f deg / %.1f mm of sample %s (closer than %.1f deg "
                "/ %.1f mm): it adds almost nothing to the calibration; move the robot to a "
                "different pose (rotate it by 20 deg or more)",
                nearestDeg, nearestMm, nearest->id.c_str(), maxDeg, maxMm);
  return b;
}

Expected<RecordedSample> takeSample(session::Session& s, const std::string& sessionPath,
                                    CameraSource& camera, RobotPoseSource& robot,
                                    const RecorderOptions& o) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  auto first = robot.currentPose();
  if (!first) return Status(first.status().code(), "sample not taken: " + first.status().message());
  auto frame = camera.grabAfter(first->stampS, o.frameTimeoutS);
  if (!frame) return Status(frame.status().code(), "sample not taken: " + frame.status().message());
  auto second = robot.currentPose();
  if (!second)
    return Status(second.status().code(), "sample not taken: " + second.status().message());
  RecordedSample r;
  r.poseStampS = first->stampS;
  r.frameStampS = frame->stampS;
  r.frameIndex = frame->index;
  r.motionDeg = geometry::angleBetween(first->baseFromGripper.rotation(),
                                       second->baseFromGripper.rotation()) *
                180.0 / M_PI;
  r.motionMm =
      (first->baseFromGripper.translation() - second->baseFromGripper.translation()).norm() * 1e3;
  if (r.motionDeg > o.maxMotionDeg || r.motionMm > o.maxMotionMm) {
    char b[256];
    std::snprintf(b, sizeof b,
                  "sample not taken: the robot moved by %.3f deg / %.2f mm while the frame was "
                  "taken (tolerance %.3f deg / %.2f mm): "
                  "wait until it stands still and take the sample again",
                  r.motionDeg, r.motionMm, o.maxMotionDeg, o.maxMotionMm);
    return Status::degenerate(b);
  }
  if (frame->image.empty() || frame->image.depth() != CV_8U)
    return Status::ioError("sample not taken: the camera gave an empty frame");

  // Image first (temporary file + rename), then the session; undo the image if the session fails.
  const fs::path dir = fs::absolute(fs::path(sessionPath)).parent_path();
  session::Sample x;
  x.id = nextSampleId(s);
  x.image = "images/" + x.id + ".png";
  x.baseFromGripper = first->baseFromGripper;
  x.state = session::SampleState::Pending;
  r.warning = duplicatePoseWarning(s, x.baseFromGripper, o.duplicateDeg, o.duplicateMm);
  std::error_code ec;
  fs::create_directories(dir / "images", ec);
  if (ec)
    return Status::ioError("sample not taken: cannot create " + (dir / "images").string() + ": " +
                           ec.message());
  std::vector<uchar> png;
  try {
    if (!cv::imencode(".png", frame->image, png, {cv::IMWRITE_PNG_COMPRESSION, 3}))
      return Status::ioError("sample not taken: PNG encoding failed");
  } catch (const cv::Exception& e) {
    return Status::ioError(std::string("sample not taken: PNG encoding failed: ") + e.what());
  }
  const fs::path imagePath = dir / x.image;
  if (Status st =
          session::writeFileAtomically(imagePath.string(), std::string(png.begin(), png.end()));
      !st)
    return Status(st.code(), "sample not taken: " + st.message());
  session::Session next = s;
  next.samples.push_back(x);
  if (Status st = session::saveSession(sessionPath, next); !st) {
    fs::remove(imagePath, ec);
    return Status(st.code(), "sample not taken: " + st.message());
  }
  s = std::move(next);
  r.sample = x;
  r.imagePath = imagePath.string();
  r.image = frame->image;
  return r;
}

}  // namespace hew::acquisition
