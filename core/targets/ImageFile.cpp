#include "targets/ImageFile.h"

#include <opencv2/imgcodecs.hpp>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace hew::targets {

bool ImageLimits::check(std::string* why) const {
  if (maxPixels < 1 || maxFileBytes < 1) {
    if (why) *why = "image limits must be positive";
    return false;
  }
  return true;
}

namespace {

// strerror_r (GNU: returns the text): strerror is not thread-safe (detection runs threads).
std::string errnoText(int e) {
  char buffer[256];
  return ::strerror_r(e, buffer, sizeof buffer);
}

uint32_t be(const std::string& b, size_t at, int n) {
  uint32_t v = 0;
  for (int k = 0; k < n; ++k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
  return v;
}

uint32_t le(const std::string& b, size_t at, int n) {
  uint32_t v = 0;
  for (int k = n - 1; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
  return v;
}

std::optional<ImageSize> pngSize(const std::string& b) {
  if (b.size() < 24 || b.compare(12, 4, "IHDR") != 0) return std::nullopt;
  return ImageSize{be(b, 16, 4), be(b, 20, 4), "PNG"};
}

std::optional<ImageSize> jpegSize(const std::string& b) {
  size_t i = 2;
  while (i + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[i]) != 0xFF) return std::nullopt;
    const unsigned m = static_cast<unsigned char>(b[i + 1]);
    if (m == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (m == 0xD8 || m == 0x01 || (m >= 0xD0 && m <= 0xD7)) {  // no length
      i += 2;
      continue;
    }
    const uint32_t len = be(b, i + 2, 2);
    const bool sof = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
    if (sof) {
      if (i + 9 > b.size()) return std::nullopt;
      return ImageSize{be(b, i + 7, 2), be(b, i + 5, 2), "JPEG"};
    }
    if (m == 0xDA || len < 2) return std::nullopt;  // scan data before any frame header
    i += 2 + len;
  }
  return std::nullopt;
}

std::optional<ImageSize> bmpSize(const std::string& b) {
  if (b.size() < 26) return std::nullopt;
  const uint32_t header = le(b, 14, 4);
  if (header == 12) return ImageSize{le(b, 18, 2), le(b, 20, 2), "BMP"};
  const auto h = static_cast<int32_t>(le(b, 22, 4));
  const int64_t height = h < 0 ? -static_cast<int64_t>(h) : h;
  return ImageSize{static_cast<int32_t>(le(b, 18, 4)), height, "BMP"};
}

std::optional<ImageSize> tiffSize(const std::string& b) {
  const bool little = b[0] == 'I';
  auto rd = [&](size_t at, int n) { return little ? le(b, at, n) : be(b, at, n); };
  if (b.size() < 8) return std::nullopt;
  const uint32_t ifd = rd(4, 4);
  if (ifd > b.size() || b.size() - ifd < 2) return std::nullopt;
  const uint32_t count = rd(ifd, 2);
  int64_t w = -1, h = -1;
  for (uint32_t k = 0; k < count; ++k) {
    const size_t e = ifd + 2 + size_t{12} * k;
    if (e + 12 > b.size()) break;
    const uint32_t tag = rd(e, 2), type = rd(e + 2, 2);
    const uint32_t v = type == 3 ? rd(e + 8, 2) : rd(e + 8, 4);
    if (tag == 256) w = v;
    if (tag == 257) h = v;
  }
  if (w < 0 || h < 0) return std::nullopt;
  return ImageSize{w, h, "TIFF"};
}

std::optional<ImageSize> pnmSize(const std::string& b) {
  // P1..P6: magic, width, height as decimal numbers separated by blanks and # comments.
  size_t i = 2;
  int64_t v[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    for (;;) {
      while (i < b.size() && std::isspace(static_cast<unsigned char>(b[i]))) ++i;
      if (i < b.size() && b[i] == '#') {
        while (i < b.size() && b[i] != '\n') ++i;
        continue;
      }
      break;
    }
    if (i >= b.size() || !std::isdigit(static_cast<unsigned char>(b[i]))) return std::nullopt;
    while (i < b.size() && std::isdigit(static_cast<unsigned char>(b[i]))) {
      v[k] = v[k] * 10 + (b[i] - '0');
      if (v[k] > (int64_t{1} << 40)) return std::nullopt;
      ++i;
    }
  }
  return ImageSize{v[0], v[1], "PNM"};
}

std::string fileTypeName(mode_t m) {
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISDIR(m)) return "a folder";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

Expected<std::string> readRegularFile(const std::string& path, const ImageLimits& limits) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the type is checked on the
  // opened descriptor, so the file cannot be swapped between the check and the read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Status::ioError("cannot open image '" + path + "': " + errnoText(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return Status::invalidInput("image '" + path + "' is " + fileTypeName(st.st_mode) +
                                ", not an image file: give the path of a PNG/JPEG/BMP/TIFF file");
  }
  if (st.st_size > limits.maxFileBytes) {
    ::close(fd);
    return Status::invalidInput("image '" + path + "' is " + std::to_string(st.st_size >> 20) +
                                " MB, beyond the limit of " +
                                std::to_string(limits.maxFileBytes >> 20) + " MB");
  }
  std::string bytes(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  bytes.resize(got);
  return bytes;
}

}  // namespace

std::optional<ImageSize> imageHeaderSize(const std::string& b) {
  if (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return pngSize(b);
  if (b.size() >= 3 && b.compare(0, 3, "\xFF\xD8\xFF") == 0) return jpegSize(b);
  if (b.size() >= 2 && b.compare(0, 2, "BM") == 0) return bmpSize(b);
  if (b.size() >= 4 && (b.compare(0, 4, "II*\0", 4) == 0 || b.compare(0, 4, "MM\0*", 4) == 0))
    return tiffSize(b);
  if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6' &&
      std::isspace(static_cast<unsigned char>(b[2])))
    return pnmSize(b);
  return std::nullopt;
}

Expected<cv::Mat> readImageFile(const std::string& path, int flags, const ImageLimits& limits) {
  auto bytes = readRegularFile(path, limits);
  if (!bytes) return bytes.status();
  if (bytes->empty()) return Status::invalidInput("image '" + path + "' is an empty file");
  if (const auto size = imageHeaderSize(*bytes)) {
    if (size->width <= 0 || size->height <= 0)
      return Status::invalidInput("image '" + path + "': its " + size->format +
                                  " header declares " + std::to_string(size->width) + " x " +
                                  std::to_string(size->height) + " pixels (corrupt file)");
    const double mpix = static_cast<double>(size->width) * static_cast<double>(size->height);
    if (mpix > static_cast<double>(limits.maxPixels))
      return Status::invalidInput(
          "image '" + path + "': its " + size->format + " header declares " +
          std::to_string(size->width) + " x " + std::to_string(size->height) + " pixels (" +
          std::to_string(static_cast<int64_t>(mpix / 1e6)) + " Mpixel), beyond the limit of " +
          std::to_string(limits.maxPixels / 1'000'000) +
          " Mpixel (raise it with --max-image-mpixels if the camera really is that large)");
  }
  cv::Mat img;
  try {
    if (bytes->size() > static_cast<size_t>(std::numeric_limits<int>::max()))
      return Status::invalidInput("image '" + path + "' is too large to decode");
    const cv::Mat buf(1, static_cast<int>(bytes->size()), CV_8U, bytes->data());
    img = cv::imdecode(buf, flags);
  } catch (const std::exception& e) {  // cv::Exception, or std::bad_alloc in a decoder
    return Status::invalidInput("cannot decode image '" + path + "': " + e.what());
  }
  if (img.empty())
    return Status::invalidInput("cannot decode image '" + path +
                                "' (corrupt, truncated or not an image)");
  if (static_cast<int64_t>(img.cols) * img.rows > limits.maxPixels)
    return Status::invalidInput("image '" + path + "' has more than " +
                                std::to_string(limits.maxPixels / 1'000'000) + " Mpixel");
  return img;
}

}  // namespace hew::targets
