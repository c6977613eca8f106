#include "targets/TargetDetector.h"

#include "targets/AprilTagFamily.h"
#include "targets/DetectorsDetail.h"
#include "targets/ImageFile.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

extern "C" {
#include <apriltag.h>
}

#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

namespace hew::targets {

bool DetectOptions::check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (subPixHalfWindow < 0 || subPixHalfWindow > 50)
    return fail("sub-pixel half window must be in 0..50 px");
  if (charucoMinMarkers < 1 || charucoMinMarkers > 2)
    return fail("ChArUco minimum markers per corner is 1 or 2");
  if (!(charucoMaxDisagreement > 0.0) || charucoMaxDisagreement > 2.0)
    return fail("ChArUco disagreement must be in (0, 2]");
  if (!(aprilQuadDecimate >= 1.0) || aprilQuadDecimate > 8.0)
    return fail("AprilTag quad decimate must be in [1, 8]");
  if (!(aprilQuadSigma >= 0.0) || aprilQuadSigma > 5.0)
    return fail("AprilTag quad sigma must be in [0, 5]");
  if (minPoints < 4) return fail("minimum points per detection must be >= 4");
  if (maxImagePixels < 1) return fail("the image size limit must be at least 1 pixel");
  return true;
}

struct TargetDetector::AprilState {
  std::unique_ptr<AprilTagFamily> family;
  apriltag_detector_t* detector = nullptr;
  ~AprilState() {
    if (detector) apriltag_detector_destroy(detector);
  }
};

TargetDetector::~TargetDetector() = default;

Expected<std::unique_ptr<TargetDetector>> TargetDetector::create(const TargetSpec& spec,
                                                                 const DetectOptions& options) {
  std::string why;
  if (!options.check(&why)) return Status::invalidInput(why);
  auto layout = makeLayout(spec);
  if (!layout) return layout.status();
  std::unique_ptr<TargetDetector> d(new TargetDetector());
  d->layout_ = std::move(*layout);
  d->options_ = options;
  if (spec.type == TargetType::AprilGrid || spec.type == TargetType::AprilTag) {
    d->april_ = std::make_unique<AprilState>();
    d->april_->family = std::make_unique<AprilTagFamily>(spec.dictionary);
    if (!d->april_->family->valid())
      return Status::invalidInput("unknown AprilTag family " + spec.dictionary);
    const int last = spec.type == TargetType::AprilGrid ? spec.firstId + spec.rows * spec.cols - 1
                                                        : spec.firstId;
    if (last >= d->april_->family->tagCount())
      return Status::invalidInput("family " + spec.dictionary + " has " +
                                  std::to_string(d->april_->family->tagCount()) +
                                  " tags; the target needs ids up to " + std::to_string(last));
    d->april_->detector = apriltag_detector_create();
    apriltag_detector_add_family_bits(d->april_->detector, d->april_->family->get(), 2);
    d->april_->detector->nthreads = 1;
    d->april_->detector->quad_decimate = static_cast<float>(options.aprilQuadDecimate);
    d->april_->detector->quad_sigma = static_cast<float>(options.aprilQuadSigma);
    d->april_->detector->refine_edges = true;
  }
  return d;
}

TargetDetection TargetDetector::detect(const cv::Mat& image) const {
  TargetDetection d;
  if (image.empty()) {
    d.reason = "empty image";
    return d;
  }
  cv::Mat gray;
  if (image.depth() != CV_8U) {
    d.reason = "image is not 8-bit";
    return d;
  }
  if (image.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  else
    gray = image;
  switch (layout_.spec.type) {
    case TargetType::Chessboard:
      d = detail::detectChessboard(gray, layout_, options_);
      break;
    case TargetType::Charuco:
      d = detail::detectCharuco(gray, layout_, options_);
      break;
    case TargetType::ArucoGrid:
      d = detail::detectArucoGrid(gray, layout_, options_);
      break;
    case TargetType::AprilGrid:
    case TargetType::AprilTag:
      d = detail::detectAprilTags(gray, layout_, options_, april_->detector);
      break;
    case TargetType::CircleGrid:
    case TargetType::AsymmetricCircleGrid:
      d = detail::detectCircles(gray, layout_, options_);
      break;
  }
  d.imageWidth = gray.cols;
  d.imageHeight = gray.rows;
  return d;
}

TargetDetection TargetDetector::detectFile(const std::string& path) const {
  TargetDetection d;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    d.reason = "image file not found: " + path;
    return d;
  }
  ImageLimits limits;
  limits.maxPixels = options_.maxImagePixels;
  auto img = readImageFile(path, cv::IMREAD_GRAYSCALE, limits);
  if (!img) {
    d.reason = img.status().message();
    return d;
  }
  return detect(*img);
}

Expected<std::vector<TargetDetection>> detectBatch(const std::vector<std::string>& paths,
                                                   const TargetSpec& spec,
                                                   const DetectOptions& options,
                                                   ProgressSink& progress, const StopToken& stop,
                                                   int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min<int>(threads, std::max<size_t>(1, paths.size()));
  std::vector<std::unique_ptr<TargetDetector>> detectors;
  for (int t = 0; t < threads; ++t) {
    auto d = TargetDetector::create(spec, options);
    if (!d) return d.status();
    detectors.push_back(std::move(*d));
  }
  std::vector<TargetDetection> out(paths.size());
  std::atomic<size_t> next{0};
  size_t done = 0;
  std::mutex reportMutex;
  auto work = [&](int t) {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= paths.size()) return;
      if (stop.stopRequested()) {
        out[i].reason = "cancelled";
        continue;
      }
      try {
        out[i] = detectors[t]->detectFile(paths[i]);
      } catch (const std::exception& e) {
        // Nothing may escape a pool thread (std::terminate): std::bad_alloc on a huge image,
        // or a library's own exception, becomes this image's reason.
        out[i] = TargetDetection{};
        out[i].reason = paths[i] + ": detection failed (" + e.what() +
                        "); check the image, or free memory and detect again";
      }
      // Counted and reported under one lock: the reports arrive in order, one at a time.
      const std::lock_guard<std::mutex> lock(reportMutex);
      const size_t n = ++done;
      progress.report(static_cast<double>(n) / paths.size(),
                      "detecting " + std::to_string(n) + "/" + std::to_string(paths.size()));
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  if (stop.stopRequested()) return Status::cancelled("detection cancelled");
  return out;
}

}  // namespace hew::targets
