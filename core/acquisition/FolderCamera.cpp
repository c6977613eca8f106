#include "acquisition/FolderCamera.h"

#include "acquisition/Clock.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>

namespace hew::acquisition {

namespace fs = std::filesystem;

Expected<std::unique_ptr<FolderCamera>> FolderCamera::open(const std::string& dir) {
  std::error_code ec;
  if (dir.empty()) return Status::invalidInput("folder: needs a folder, e.g. folder:/data/images");
  if (!fs::is_directory(dir, ec))
    return Status::ioError("folder camera: '" + dir + "' is not a folder");
  std::unique_ptr<FolderCamera> c(new FolderCamera());
  c->dir_ = dir;
  static const std::vector<std::string> exts = {".png", ".jpg",  ".jpeg", ".bmp",
                                                ".tif", ".tiff", ".pgm",  ".ppm"};
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (std::find(exts.begin(), exts.end(), ext) != exts.end())
      c->files_.push_back(e.path().string());
  }
  std::sort(c->files_.begin(), c->files_.end());
  if (c->files_.empty())
    return Status::invalidInput("folder camera: no images (png, jpg, bmp, tif, pgm, ppm) in '" +
                                dir + "'");
  return c;
}

std::string FolderCamera::description() const {
  std::lock_guard<std::mutex> g(mutex_);
  return "image folder " + dir_ + " (" + std::to_string(files_.size()) + " images)";
}

Status FolderCamera::configure(const CameraSettings& s) {
  if (s.exposureUs || s.gain || !s.pixelFormat.empty() || s.region)
    return Status::invalidInput(
        "a folder camera replays saved images: exposure, gain, pixel format and region cannot be "
        "set");
  return Status::ok();
}

Expected<Frame> FolderCamera::grab(double) {
  std::lock_guard<std::mutex> g(mutex_);
  if (next_ >= files_.size())
    return Status::ioError("folder camera: all " + std::to_string(files_.size()) + " images of " +
                           dir_ + " were replayed (reconnect restarts)");
  const std::string& path = files_[next_];
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return Status::ioError("cannot read " + path + ": " + e.what());
  }
  if (image.empty()) return Status::ioError("cannot read " + path + " (not an image?)");
  if (image.depth() != CV_8U) image.convertTo(image, CV_8U, 1.0 / 256);
  if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
  Frame f;
  f.image = image;
  f.stampS = steadyNowS();
  f.index = next_++;
  return f;
}

Status FolderCamera::reconnect() {
  std::lock_guard<std::mutex> g(mutex_);
  next_ = 0;
  return Status::ok();
}

std::string FolderCamera::lastFile() const {
  std::lock_guard<std::mutex> g(mutex_);
  return next_ == 0 ? std::string() : files_[next_ - 1];
}

}  // namespace hew::acquisition
