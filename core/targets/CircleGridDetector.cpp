// Symmetric and asymmetric circle grids with cv::findCirclesGrid (dark circles on white).
// A symmetric grid has no printed orientation mark: the order is made right-handed (z into
// the board) and the origin is the end of the grid nearer the image's top-left corner.
#include "targets/DetectorsDetail.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>

namespace hew::targets::detail {

TargetDetection detectCircles(const cv::Mat& gray, const TargetLayout& layout,
                              const DetectOptions&) {
  const TargetSpec& spec = layout.spec;
  const bool asym = spec.type == TargetType::AsymmetricCircleGrid;
  TargetDetection d;
  d.detector = asym ? "acircles" : "circles";
  cv::SimpleBlobDetector::Params params;
  params.minArea = 8;
  params.maxArea = static_cast<float>(gray.total()) / 8.0f;
  auto blobs = cv::SimpleBlobDetector::create(params);
  std::vector<cv::Point2f> centres;
  bool found = false;
  try {
    found = cv::findCirclesGrid(gray, cv::Size(spec.cols, spec.rows), centres,
                                asym ? cv::CALIB_CB_ASYMMETRIC_GRID : cv::CALIB_CB_SYMMETRIC_GRID,
                                blobs);
  } catch (const cv::Exception& e) {
    d.reason = std::string("OpenCV circle grid detector failed: ") + e.what();
    return d;
  }
  if (!found || centres.size() != static_cast<size_t>(spec.rows) * static_cast<size_t>(spec.cols)) {
    d.reason = "no " + std::to_string(spec.cols) + " x " + std::to_string(spec.rows) +
               " circle grid found";
    return d;
  }
  if (!asym) {
    auto at = [&](int r, int c) -> cv::Point2f& { return centres[r * spec.cols + c]; };
    const cv::Point2f x = at(0, spec.cols - 1) - at(0, 0), y = at(spec.rows - 1, 0) - at(0, 0);
    if (x.x * y.y - x.y * y.x < 0) {
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols / 2; ++c) std::swap(at(r, c), at(r, spec.cols - 1 - c));
      d.reordered = true;
    }
    if (centres.back().x + centres.back().y < centres.front().x + centres.front().y) {
      std::reverse(centres.begin(), centres.end());
      d.reordered = true;
    }
  }
  std::vector<int> ids(centres.size());
  for (size_t k = 0; k < ids.size(); ++k) ids[k] = static_cast<int>(k);
  setPoints(d, layout, ids, centres);
  d.found = true;
  return d;
}

}  // namespace hew::targets::detail
