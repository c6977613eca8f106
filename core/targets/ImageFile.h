#pragma once
// Reading an image file without trusting it (review D5): the file is opened without
// blocking (a FIFO named like an image used to block open() forever) and must be a regular
// file; its header's width × height is read (PNG, JPEG, BMP, TIFF, PNM) and checked against
// a pixel limit before anything is decoded (a 0.4 MB PNG declaring 20000 × 20000 used to
// take 2.2 GB); then the bytes already read are decoded (cv::imdecode), so the file that
// was checked is the file that is decoded.

#include "base/Status.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace hew::targets {

struct ImageLimits {
  // Default 50 Mpixel: a 8192 × 6144 camera passes, a decompression bomb does not.
  int64_t maxPixels = 50'000'000;
  // Files beyond this are refused before being read (a 50 Mpixel 16-bit RGB TIFF is 300 MB).
  int64_t maxFileBytes = int64_t{1} << 30;
  bool check(std::string* why) const;
};

struct ImageSize {
  int64_t width = 0;
  int64_t height = 0;
  std::string format;  // "PNG", "JPEG", "BMP", "TIFF", "PNM"
};

// The dimensions a header declares, or nullopt when the format is not one of those above
// (or the header is too short to say).
std::optional<ImageSize> imageHeaderSize(const std::string& bytes);

// Reads and decodes `path` (cv::imread flags). Errors name the file and the fix.
Expected<cv::Mat> readImageFile(const std::string& path, int flags, const ImageLimits& limits = {});

}  // namespace hew::targets
