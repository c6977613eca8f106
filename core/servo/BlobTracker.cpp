#include "servo/BlobTracker.h"

#include <algorithm>
#include <cmath>

namespace hew::servo {

const char* windowModeName(WindowMode mode) {
  return mode == WindowMode::Fixed ? "fixed" : "depth-adapted";
}

bool BlobTrackerOptions::check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (fixedHalfSizePx < 2) return fail("blob tracker: the fixed half size must be >= 2 px");
  if (!(blobRadiusM > 0)) return fail("blob tracker: the blob radius must be > 0 m");
  if (!(depthSizeFactor >= 1)) return fail("blob tracker: the depth size factor must be >= 1");
  if (marginPx < 0 || minHalfSizePx < 2)
    return fail("blob tracker: margin >= 0, minimum half size >= 2");
  if (!(thresholdFraction > 0 && thresholdFraction < 1))
    return fail("blob tracker: threshold fraction in (0, 1)");
  if (!(minContrast > 0)) return fail("blob tracker: the minimum contrast must be > 0");
  return true;
}

BlobTracker::BlobTracker(const BlobTrackerOptions& options,
                         const pose::PinholeIntrinsics& intrinsics,
                         std::vector<Eigen::Vector2d> initialCentresPx)
    : options_(options), intrinsics_(intrinsics), centroids_(std::move(initialCentresPx)) {
  for (const auto& c : centroids_) windows_.push_back({c, options_.fixedHalfSizePx});
}

Expected<Eigen::Vector2d> windowCentroid(const cv::Mat& image, const TrackWindow& w,
                                         const BlobTrackerOptions& o, bool* touchesEdge) {
  const int i0 = std::max(0, static_cast<int>(std::lround(w.centrePx.x())) - w.halfSizePx);
  const int i1 =
      std::min(image.cols - 1, static_cast<int>(std::lround(w.centrePx.x())) + w.halfSizePx);
  const int j0 = std::max(0, static_cast<int>(std::lround(w.centrePx.y())) - w.halfSizePx);
  const int j1 =
      std::min(image.rows - 1, static_cast<int>(std::lround(w.centrePx.y())) + w.halfSizePx);
  if (i0 > i1 || j0 > j1) return Status::degenerate("the window left the image");
  int lo = 255, hi = 0;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const int g = image.at<uint8_t>(j, i);
      lo = std::min(lo, g), hi = std::max(hi, g);
    }
  if (hi - lo < o.minContrast) return Status::degenerate("no blob in the window");
  const double threshold = lo + o.thresholdFraction * (hi - lo);
  double m00 = 0, m10 = 0, m01 = 0;  // moments of order 0 and 1
  bool edge = false;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double g = image.at<uint8_t>(j, i) - threshold;
      if (g <= 0) continue;
      m00 += g, m10 += g * i, m01 += g * j;
      if (i == i0 || i == i1 || j == j0 || j == j1) edge = true;
    }
  if (touchesEdge) *touchesEdge = edge;
  return Eigen::Vector2d(m10 / m00, m01 / m00);
}

Expected<std::vector<Eigen::Vector2d>> BlobTracker::track(const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC1)
    return Status::invalidInput("blob tracker: an 8-bit grey image is needed");
  std::vector<Eigen::Vector2d> found(windows_.size());
  for (size_t b = 0; b < windows_.size(); ++b) {
    TrackWindow w = windows_[b];
    // The first image, and a blob cut by its window, are searched again around the centroid.
    const int passes = first_ ? 3 : 2;
    bool edge = true;
    for (int pass = 0; pass < passes && edge; ++pass) {
      auto c = windowCentroid(image, w, options_, &edge);
      if (!c)
        return Status::degenerate("blob tracker: blob " + std::to_string(b + 1) +
                                  " lost: " + c.status().message());
      found[b] = *c;
      w.centrePx = *c;
    }
    if (edge)
      return Status::degenerate("blob tracker: blob " + std::to_string(b + 1) +
                                " lost: it does not fit in its window");
  }
  first_ = false;
  centroids_ = found;
  for (size_t b = 0; b < windows_.size(); ++b) windows_[b].centrePx = centroids_[b];
  return found;
}

void BlobTracker::predict(const std::vector<Eigen::Vector2d>& displacementPx, double depthM) {
  if (options_.mode == WindowMode::Fixed) return;
  const double alpha = std::max(std::abs(intrinsics_.fx), std::abs(intrinsics_.fy));
  int half = options_.fixedHalfSizePx;
  if (depthM > 0)
    half = std::max(options_.minHalfSizePx,
                    static_cast<int>(std::ceil(options_.depthSizeFactor * alpha *
                                               options_.blobRadiusM / depthM)) +
                        options_.marginPx);
  for (size_t b = 0; b < windows_.size(); ++b) {
    windows_[b].halfSizePx = half;
    if (b < displacementPx.size()) windows_[b].centrePx = centroids_[b] + displacementPx[b];
  }
}

}  // namespace hew::servo
