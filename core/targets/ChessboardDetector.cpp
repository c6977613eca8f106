// Chessboard corners with OpenCV, reordered into the layout's board frame. The detector's
// order depends on the detector and the image (findChessboardCornersSB returns the ViSP
// images' corners in the opposite order from findChessboardCorners), so the order is fixed
// from the image itself: (1) the frame must be right-handed with z into the board, i.e. the
// image of x × y turns clockwise on screen; (2) the inner squares whose (i + j) is even, with
// i, j counted from the outer square beyond the origin, are black (TargetLayout.h).
#include "targets/DetectorsDetail.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace hew::targets::detail {

int autoHalfWindow(double spacingPx, int requested) {
  if (requested > 0) return requested;
  // About a third of the corner spacing keeps the window inside the two squares that meet
  // at the corner, capped at OpenCV's customary 11.
  return std::clamp(static_cast<int>(spacingPx / 3.0), 2, 11);
}

void setPoints(TargetDetection& d, const TargetLayout& layout, const std::vector<int>& ids,
               const std::vector<cv::Point2f>& pixels) {
  d.pointIds.clear();
  d.imagePoints.clear();
  d.objectPoints.clear();
  for (size_t k = 0; k < ids.size(); ++k) {
    const Eigen::Vector3d* p = layout.point(ids[k]);
    if (!p) continue;
    d.pointIds.push_back(ids[k]);
    d.imagePoints.emplace_back(pixels[k].x, pixels[k].y);
    d.objectPoints.push_back(*p);
  }
}

namespace {

double meanInQuad(const cv::Mat& gray, const cv::Point2f& a, const cv::Point2f& b,
                  const cv::Point2f& c, const cv::Point2f& e) {
  // Mean intensity of the central half of the quad a b c e (samples on a 5 × 5 grid).
  const cv::Point2f centre = (a + b + c + e) * 0.25f;
  double sum = 0;
  int n = 0;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) {
      const cv::Point2f p = centre + ((b - a) * (i / 10.0f)) + ((e - a) * (j / 10.0f));
      const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
      if (x < 0 || y < 0 || x >= gray.cols || y >= gray.rows) continue;
      sum += gray.at<unsigned char>(y, x);
      ++n;
    }
  return n ? sum / n : 128.0;
}

}  // namespace

TargetDetection detectChessboard(const cv::Mat& gray, const TargetLayout& layout,
                                 const DetectOptions& o) {
  const TargetSpec& spec = layout.spec;
  TargetDetection d;
  const cv::Size pattern(spec.cols, spec.rows);
  std::vector<cv::Point2f> corners;
  bool found = false;
  const auto start = std::chrono::steady_clock::now();
  try {
    // A quick test for a chessboard-like pattern (OpenCV's CALIB_CB_FAST_CHECK test) before
    // either search: on an image without a board (noise, texture) the classic quad search
    // takes minutes (review D5: > 240 s on 1920 x 1080 noise, 0.25 s for this test) and the
    // sector-based one seconds. Called directly because the flag first tries a binarised
    // variant that passes on noise and then runs the full search anyway. It accepts every
    // image of the sample sessions and of ../shared/datasets (41 images).
    if (!cv::checkChessboard(gray, pattern)) {
      d.detector = spec.chessboardDetector == ChessboardDetector::SectorBased
                       ? "chessboard-sb"
                       : "chessboard-classic";
    } else if (spec.chessboardDetector == ChessboardDetector::SectorBased) {
      d.detector = "chessboard-sb";
      found = cv::findChessboardCornersSB(gray, pattern, corners,
                                          cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_ACCURACY);
    } else {
      d.detector = "chessboard-classic";
      found = cv::findChessboardCorners(
          gray, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
    }
  } catch (const cv::Exception& e) {
    d.reason = std::string("OpenCV chessboard detector failed: ") + e.what();
    return d;
  }
  if (!found || corners.size() != static_cast<size_t>(spec.rows) * static_cast<size_t>(spec.cols)) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char took[32];
    std::snprintf(took, sizeof took, "%.1f", s);
    d.reason = "no " + std::to_string(spec.cols) + " x " + std::to_string(spec.rows) +
               " chessboard found in " + took +
               " s (the whole board must be visible; check --cols/--rows count inner corners)";
    return d;
  }
  auto at = [&](int r, int c) -> cv::Point2f& { return corners[r * spec.cols + c]; };
  // Spacing for the sub-pixel window.
  double minSpacing = 1e9;
  for (int r = 0; r < spec.rows; ++r)
    for (int c = 0; c + 1 < spec.cols; ++c)
      minSpacing = std::min<double>(minSpacing, cv::norm(at(r, c + 1) - at(r, c)));
  for (int r = 0; r + 1 < spec.rows; ++r)
    for (int c = 0; c < spec.cols; ++c)
      minSpacing = std::min<double>(minSpacing, cv::norm(at(r + 1, c) - at(r, c)));
  if (spec.chessboardDetector == ChessboardDetector::Classic) {
    const int w = autoHalfWindow(minSpacing, o.subPixHalfWindow);
    cv::cornerSubPix(gray, corners, cv::Size(w, w), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
  }
  // (1) handedness: mean cross product of the row and column directions.
  double cross = 0;
  for (int r = 0; r + 1 < spec.rows; ++r)
    for (int c = 0; c + 1 < spec.cols; ++c) {
      const cv::Point2f x = at(r, c + 1) - at(r, c), y = at(r + 1, c) - at(r, c);
      cross += x.x * y.y - x.y * y.x;
    }
  if (cross < 0) {
    for (int r = 0; r < spec.rows; ++r)
      for (int c = 0; c < spec.cols / 2; ++c) std::swap(at(r, c), at(r, spec.cols - 1 - c));
    d.reordered = true;
  }
  // (2) colour: inner square between corners (r, c) and (r+1, c+1) is square (c+1, r+1),
  // black when (r + c) is even.
  double even = 0, odd = 0;
  int nEven = 0, nOdd = 0;
  for (int r = 0; r + 1 < spec.rows; ++r)
    for (int c = 0; c + 1 < spec.cols; ++c) {
      const double m = meanInQuad(gray, at(r, c), at(r, c + 1), at(r + 1, c + 1), at(r + 1, c));
      if ((r + c) % 2 == 0) {
        even += m;
        ++nEven;
      } else {
        odd += m;
        ++nOdd;
      }
    }
  bool reverse = false;
  if ((spec.rows + spec.cols) % 2 == 1) {
    reverse = nEven && nOdd && even / nEven > odd / nOdd;
  } else {
    // A board with rows + cols even looks the same turned by 180°: take the origin nearer the
    // image's top-left corner (documented; such boards cannot fix their frame).
    const cv::Point2f a = corners.front(), b = corners.back();
    reverse = (b.x + b.y) < (a.x + a.y);
  }
  if (reverse) {
    std::reverse(corners.begin(), corners.end());
    d.reordered = !d.reordered;
  }
  std::vector<int> ids(corners.size());
  for (size_t k = 0; k < ids.size(); ++k) ids[k] = static_cast<int>(k);
  setPoints(d, layout, ids, corners);
  d.found = true;
  return d;
}

}  // namespace hew::targets::detail
