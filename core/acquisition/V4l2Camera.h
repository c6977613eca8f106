#pragma once
// V4L2/UVC cameras (webcams, industrial UVC cameras) through OpenCV's VideoCapture with the
// V4L2 back end. Settings go through the driver's controls: exposure (V4L2 counts it in
// 100 µs units, set with auto exposure off), gain, pixel format as a FOURCC ("MJPG",
// "YUYV"), region as the capture size only (UVC has no sensor offset). Frame stamps: the
// driver's buffer timestamp (CLOCK_MONOTONIC, the steady clock) when it reports one,
// else the host time when the frame was read minus one frame period.

#include "acquisition/CameraSource.h"

#include <opencv2/videoio.hpp>

#include <memory>
#include <mutex>
#include <string>

namespace hew::acquisition {

class V4l2Camera final : public CameraSource {
 public:
  // `device` is a path such as /dev/video0.
  static Expected<std::unique_ptr<V4l2Camera>> open(const std::string& device);
  static std::vector<CameraDevice> list();

  std::string uri() const override { return "v4l2:" + device_; }
  std::string description() const override;
  Status configure(const CameraSettings& s) override;
  CameraSettings settings() const override;
  Expected<Frame> grab(double timeoutS) override;
  bool connected() const override;
  Status reconnect() override;

 private:
  V4l2Camera() = default;
  Status openDevice();
  Status configureLocked(const CameraSettings& s);
  std::string device_;
  cv::VideoCapture capture_;
  CameraSettings applied_;
  uint64_t frames_ = 0;
  bool lost_ = false;
  mutable std::mutex mutex_;
};

}  // namespace hew::acquisition
