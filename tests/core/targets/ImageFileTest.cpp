// Untrusted image files (review D5): FIFOs and other non-regular files refused without
// blocking, header dimensions checked before decoding, and detection on an image without a
// board ending quickly with a clear reason.
#include "targets/ImageFile.h"
#include "targets/TargetDetector.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace hew::targets;

namespace {

fs::path freshDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() /
               ("hew_image_file_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void spit(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

uint32_t crc32(const std::string& s) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string be32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// A PNG whose IHDR declares w × h grey pixels, with an IDAT that does not hold them.
std::string pngDeclaring(uint32_t w, uint32_t h) {
  std::string ihdr = be32(w) + be32(h) + std::string("\x08\x00\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) +
         chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) + chunk("IEND", "");
}

std::string encoded(const cv::Mat& m, const std::string& ext) {
  std::vector<unsigned char> buf;
  EXPECT_TRUE(cv::imencode(ext, m, buf));
  return {buf.begin(), buf.end()};
}

TargetSpec chessboard96() {
  TargetSpec s;
  s.type = TargetType::Chessboard;
  s.cols = 9;
  s.rows = 6;
  s.squareSize = 0.025;
  return s;
}

}  // namespace

TEST(ImageFile, ReadsTheHeaderSizeOfEachFormat) {
  const cv::Mat m(37, 53, CV_8UC1, cv::Scalar(7));
  for (const std::string ext : {".png", ".jpg", ".bmp", ".tiff", ".pgm"}) {
    const auto size = imageHeaderSize(encoded(m, ext));
    ASSERT_TRUE(size) << ext;
    EXPECT_EQ(size->width, 53) << ext;
    EXPECT_EQ(size->height, 37) << ext;
  }
  EXPECT_FALSE(imageHeaderSize("not an image"));
  EXPECT_FALSE(imageHeaderSize(""));
  EXPECT_FALSE(imageHeaderSize(std::string("\xFF\xD8\xFF", 3)));
}

// Before: cv::imread decoded whatever the header declared (20000 × 20000: 2.2 GB, 233 s).
TEST(ImageFile, RefusesAHeaderBeyondThePixelLimitBeforeDecoding) {
  const fs::path d = freshDir("bomb");
  spit(d / "bomb.png", pngDeclaring(20000, 20000));
  auto img = readImageFile((d / "bomb.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(img);
  EXPECT_NE(img.status().message().find("20000 x 20000"), std::string::npos)
      << img.status().message();
  EXPECT_NE(img.status().message().find("--max-image-mpixels"), std::string::npos);
  ImageLimits small;
  small.maxPixels = 100;
  spit(d / "ok.png", encoded(cv::Mat(20, 20, CV_8UC1, cv::Scalar(0)), ".png"));
  EXPECT_FALSE(readImageFile((d / "ok.png").string(), cv::IMREAD_GRAYSCALE, small));
  EXPECT_TRUE(readImageFile((d / "ok.png").string(), cv::IMREAD_GRAYSCALE));
}

// Before: open() of a FIFO blocked forever (detect, calibrate, --headless).
TEST(ImageFile, RefusesAFifoWithoutBlocking) {
  const fs::path d = freshDir("fifo");
  ASSERT_EQ(::mkfifo((d / "fifo.png").c_str(), 0600), 0);
  auto img = readImageFile((d / "fifo.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(img);
  EXPECT_NE(img.status().message().find("FIFO"), std::string::npos) << img.status().message();
  auto det = TargetDetector::create(chessboard96());
  ASSERT_TRUE(det);
  const TargetDetection r = (*det)->detectFile((d / "fifo.png").string());
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.reason.find("FIFO"), std::string::npos) << r.reason;
}

TEST(ImageFile, RefusesAFolderAndADevice) {
  const fs::path d = freshDir("dir");
  fs::create_directory(d / "dir.png");
  auto a = readImageFile((d / "dir.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(a);
  EXPECT_NE(a.status().message().find("folder"), std::string::npos) << a.status().message();
  auto b = readImageFile("/dev/zero", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(b);
  EXPECT_NE(b.status().message().find("character device"), std::string::npos);
}

TEST(ImageFile, ATruncatedOrEmptyFileSaysSo) {
  const fs::path d = freshDir("trunc");
  spit(d / "empty.png", "");
  const std::string png = encoded(cv::Mat(40, 40, CV_8UC1, cv::Scalar(3)), ".png");
  spit(d / "trunc.png", png.substr(0, 30));
  EXPECT_FALSE(readImageFile((d / "empty.png").string(), cv::IMREAD_GRAYSCALE));
  auto t = readImageFile((d / "trunc.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(t);
  EXPECT_NE(t.status().message().find("trunc.png"), std::string::npos);
}

// Before: > 240 s in findChessboardCorners on 1920 × 1080 noise (no time is asserted here:
// the test would time out before the fix, and the reason now says how long it took).
TEST(ChessboardNoBoard, RandomNoiseEndsWithAClearReason) {
  cv::Mat noise(1080, 1920, CV_8UC1);
  cv::RNG rng(17);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  auto det = TargetDetector::create(chessboard96());
  ASSERT_TRUE(det);
  const TargetDetection r = (*det)->detect(noise);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.reason.find("chessboard found in"), std::string::npos) << r.reason;
}

TEST(ChessboardNoBoard, TheSampleImagesAreStillFound) {
  auto det = TargetDetector::create(chessboard96());
  ASSERT_TRUE(det);
  int found = 0, total = 0;
  for (const auto& e :
       fs::directory_iterator(fs::path(HEW_SOURCE_DIR) / "projects/synthetic-eye-in-hand/images")) {
    ++total;
    found += (*det)->detectFile(e.path().string()).found ? 1 : 0;
  }
  EXPECT_GT(total, 0);
  EXPECT_EQ(found, total);
}
