#include "acquisition/V4l2Camera.h"

#include "acquisition/Clock.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace hew::acquisition {

namespace fs = std::filesystem;

Expected<std::unique_ptr<V4l2Camera>> V4l2Camera::open(const std::string& device) {
  std::unique_ptr<V4l2Camera> c(new V4l2Camera());
  c->device_ = device;
  if (Status st = c->openDevice(); !st) return st;
  return c;
}

Status V4l2Camera::openDevice() {
  std::error_code ec;
  if (device_.empty())
    return Status::invalidInput("v4l2: needs a device path, e.g. v4l2:/dev/video0");
  if (!fs::exists(device_, ec))
    return Status::ioError(
        "no V4L2 device " + device_ +
        ": plug the camera in, or list the devices with `v4l2-ctl --list-devices`");
  if (!fs::is_character_file(device_, ec))
    return Status::invalidInput(device_ + " is not a V4L2 device (not a character device)");
  bool opened = false;
  try {
    opened = capture_.open(device_, cv::CAP_V4L2);
  } catch (const cv::Exception& e) {
    return Status::ioError("cannot open " + device_ + ": " + e.what());
  }
  if (!opened || !capture_.isOpened())
    return Status::ioError(
        "cannot open " + device_ +
        " as a V4L2 capture device (in use by another program? permission: add the user "
        "to the 'video' group)");
  capture_.set(cv::CAP_PROP_BUFFERSIZE, 2);  // fewer stale frames
  lost_ = false;
  return Status::ok();
}

std::vector<CameraDevice> V4l2Camera::list() {
  std::vector<CameraDevice> out;
  std::error_code ec;
  if (!fs::exists("/dev", ec)) return out;
  std::vector<std::string> paths;
  for (const auto& e : fs::directory_iterator("/dev", ec))
    if (e.path().filename().string().rfind("video", 0) == 0) paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    std::string name = "V4L2 device";
    const fs::path sys = fs::path("/sys/class/video4linux") / fs::path(p).filename() / "name";
    if (FILE* f = std::fopen(sys.c_str(), "r")) {
      char b[128] = {0};
      if (std::fgets(b, sizeof b, f)) {
        name = b;
        while (!name.empty() && (name.back() == '\n' || name.back() == '\r')) name.pop_back();
      }
      std::fclose(f);
    }
    out.push_back({"v4l2:" + p, name});
  }
  return out;
}

std::string V4l2Camera::description() const {
  std::lock_guard<std::mutex> g(mutex_);
  return "V4L2 " + device_ + " (" + capture_.getBackendName() + ")";
}

Status V4l2Camera::configure(const CameraSettings& s) {
  std::lock_guard<std::mutex> g(mutex_);
  return configureLocked(s);
}

Status V4l2Camera::configureLocked(const CameraSettings& s) {
  std::string why;
  if (!s.check(&why)) return Status::invalidInput(why);
  if (!capture_.isOpened()) return Status::ioError(device_ + " is not open: reconnect");
  if (s.region && (s.region->x != 0 || s.region->y != 0))
    return Status::invalidInput(
        "V4L2 cameras take a capture size, not a sensor offset: give the region at (0, 0)");
  if (!s.pixelFormat.empty() && s.pixelFormat.size() != 4)
    return Status::invalidInput("a V4L2 pixel format is a FOURCC such as MJPG or YUYV, not '" +
                                s.pixelFormat + "'");
  auto refused = [&](const char* what) {
    return Status::invalidInput("the driver of " + device_ + " refused the " + what + " setting");
  };
  if (!s.pixelFormat.empty()) {
    const auto& f = s.pixelFormat;
    if (!capture_.set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3])))
      return refused("pixel format");
  }
  if (s.region) {
    if (!capture_.set(cv::CAP_PROP_FRAME_WIDTH, s.region->width) ||
        !capture_.set(cv::CAP_PROP_FRAME_HEIGHT, s.region->height))
      return refused("capture size");
  }
  if (s.exposureUs) {
    capture_.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);  // V4L2_EXPOSURE_MANUAL
    if (!capture_.set(cv::CAP_PROP_EXPOSURE, *s.exposureUs / 100.0)) return refused("exposure");
  }
  if (s.gain && !capture_.set(cv::CAP_PROP_GAIN, *s.gain)) return refused("gain");
  if (s.exposureUs) applied_.exposureUs = s.exposureUs;
  if (s.gain) applied_.gain = s.gain;
  if (!s.pixelFormat.empty()) applied_.pixelFormat = s.pixelFormat;
  if (s.region) applied_.region = s.region;
  return Status::ok();
}

CameraSettings V4l2Camera::settings() const {
  std::lock_guard<std::mutex> g(mutex_);
  CameraSettings s;
  if (!capture_.isOpened()) return s;
  s.exposureUs = capture_.get(cv::CAP_PROP_EXPOSURE) * 100.0;
  s.gain = capture_.get(cv::CAP_PROP_GAIN);
  const int fourcc = static_cast<int>(capture_.get(cv::CAP_PROP_FOURCC));
  for (int i = 0; i < 4; ++i) s.pixelFormat += static_cast<char>((fourcc >> (8 * i)) & 0xff);
  s.region = cv::Rect(0, 0, static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
                      static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT)));
  return s;
}

Expected<Frame> V4l2Camera::grab(double timeoutS) {
  std::lock_guard<std::mutex> g(mutex_);
  (void)timeoutS;  // the V4L2 back end waits up to its own timeout (10 s by default)
  if (!capture_.isOpened() || lost_)
    return Status::ioError(device_ + " is disconnected: reconnect");
  cv::Mat image;
  bool ok = false;
  try {
    ok = capture_.read(image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  const double nowS = steadyNowS();
  if (!ok || image.empty()) {
    std::error_code ec;
    if (!fs::exists(device_, ec)) lost_ = true;
    return Status::ioError(
        lost_ ? device_ + " was unplugged: plug it in and reconnect"
              : device_ + " gave no frame (camera busy or the format is not supported)");
  }
  Frame f;
  if (image.type() == CV_8UC4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
  if (image.depth() != CV_8U) image.convertTo(image, CV_8U, 1.0 / 256);
  f.image = image;
  f.index = frames_++;
  // The V4L2 buffer timestamp (ms, CLOCK_MONOTONIC) when the driver gives one.
  const double driverS = capture_.get(cv::CAP_PROP_POS_MSEC) * 1e-3;
  double fps = capture_.get(cv::CAP_PROP_FPS);
  if (!(fps > 0)) fps = 30;
  if (driverS > 0 && std::abs(nowS - driverS) < 5.0)
    f.stampS = driverS - (applied_.exposureUs ? *applied_.exposureUs * 1e-6 : 0.0);
  else
    f.stampS = nowS - 1.0 / fps;
  return f;
}

bool V4l2Camera::connected() const {
  std::lock_guard<std::mutex> g(mutex_);
  return capture_.isOpened() && !lost_;
}

Status V4l2Camera::reconnect() {
  std::lock_guard<std::mutex> g(mutex_);
  capture_.release();
  if (Status st = openDevice(); !st) return st;
  const CameraSettings s = applied_;
  return configureLocked(s);
}

}  // namespace hew::acquisition
