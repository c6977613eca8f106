#pragma once
// A live camera: list devices, open by URI, configure (exposure, gain, pixel format,
// region), grab frames with host-monotonic timestamps (acquisition/Clock.h), report
// disconnects and reconnect. Implementations: GenICam through Aravis (AravisCamera),
// V4L2/UVC through OpenCV (V4l2Camera), an image folder (FolderCamera) and the simulated
// cell (SimulatedCell::camera()).

#include "base/Status.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hew::acquisition {

struct CameraSettings {
  std::optional<double> exposureUs;  // exposure time, microseconds
  std::optional<double> gain;        // in the camera's unit (GenICam: dB)
  std::string pixelFormat;  // GenICam name ("Mono8", "BayerRG8", "RGB8") or V4L2 FOURCC; "" = keep
  std::optional<cv::Rect> region;  // sensor region of interest (pixels)

  bool check(std::string* why) const;
};

struct Frame {
  cv::Mat image;  // CV_8UC1 or CV_8UC3 (BGR)
  double stampS =
      0;  // start of the exposure, steady clock seconds (estimated where the camera cannot say)
  uint64_t index = 0;  // frame counter of the source
};

struct CameraDevice {
  std::string uri;          // what openCamera takes ("aravis:Basler-21234567", "v4l2:/dev/video0")
  std::string description;  // vendor, model, serial / driver name
};

class CameraSource {
 public:
  virtual ~CameraSource();
  virtual std::string uri() const = 0;
  virtual std::string description() const = 0;
  // An unsupported or out-of-range field returns a Status naming it; nothing is changed then.
  virtual Status configure(const CameraSettings& s) = 0;
  virtual CameraSettings settings() const = 0;
  // The next frame.
  virtual Expected<Frame> grab(double timeoutS) = 0;
  // The first frame whose exposure started after `stampS` (drops buffered older frames).
  virtual Expected<Frame> grabAfter(double stampS, double timeoutS);
  virtual bool connected() const = 0;  // false after a disconnect
  virtual Status reconnect() = 0;
};

// Aravis (GenICam) and V4L2 devices found now. The Aravis fake camera is listed only with
// includeFakeAravis (it is for tests and demos).
std::vector<CameraDevice> listCameras(bool includeFakeAravis = false);

// "aravis:ID" (ID as Aravis names it, see `arv-tool-0.8`; "aravis:" = the first device;
// "aravis:Fake_1" = Aravis' built-in fake camera), "v4l2:/dev/videoN", "folder:DIR" (replays
// the images of DIR in name order). "sim" is refused here: use SimulatedCell::camera().
Expected<std::unique_ptr<CameraSource>> openCamera(const std::string& uri);

}  // namespace hew::acquisition
