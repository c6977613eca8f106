#pragma once
// Replays the images of a folder (png, jpg, jpeg, bmp, tif, tiff, pgm, ppm) in name order,
// one per grab, stamped with the host time of the grab: a stand-in camera for demos, for
// re-running an acquisition from saved images and for tests. The last image ends the replay
// (grab returns a Status); reconnect() starts it again.

#include "acquisition/CameraSource.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace hew::acquisition {

class FolderCamera final : public CameraSource {
 public:
  static Expected<std::unique_ptr<FolderCamera>> open(const std::string& dir);

  std::string uri() const override { return "folder:" + dir_; }
  std::string description() const override;
  Status configure(const CameraSettings& s) override;  // only an empty setting is accepted
  CameraSettings settings() const override { return {}; }
  Expected<Frame> grab(double timeoutS) override;
  bool connected() const override { return true; }
  Status reconnect() override;

  size_t size() const { return files_.size(); }
  // The file the last grab returned ("" before the first).
  std::string lastFile() const;

 private:
  FolderCamera() = default;
  std::string dir_;
  std::vector<std::string> files_;
  size_t next_ = 0;
  mutable std::mutex mutex_;
};

}  // namespace hew::acquisition
