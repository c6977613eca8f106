// AprilTag grids (Kalibr AprilGrid layout) and single tags with the apriltag library.
// apriltag reports the corners of a tag as bottom-left, bottom-right, top-right, top-left of
// the upright tag, the order of TargetLayout's markers. AprilGrid corners are X-junctions
// with Kalibr's small black squares and are refined with cornerSubPix (as Kalibr does).
#include "targets/DetectorsDetail.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

extern "C" {
#include <apriltag.h>
}

namespace hew::targets::detail {

TargetDetection detectAprilTags(const cv::Mat& gray, const TargetLayout& layout,
                                const DetectOptions& o, apriltag_detector* detector) {
  const TargetSpec& spec = layout.spec;
  TargetDetection d;
  d.detector = spec.type == TargetType::AprilGrid ? "aprilgrid" : "apriltag";
  std::vector<int> ids;
  std::vector<cv::Point2f> pixels;
  std::vector<int> seen;
  // On a blurred AprilGrid the tag corners and Kalibr's small squares merge at the
  // X-junctions and apriltag's quads break up; a gamma of 0.5 lightens the junctions (grey
  // → white) and separates them again. Grids are detected on that image first, then on the
  // original for tags it missed; single tags the other way round. Corners of grids are then
  // refined on the original image.
  cv::Mat lightened;
  {
    cv::Mat lut(1, 256, CV_8U);
    for (int i = 0; i < 256; ++i)
      lut.at<unsigned char>(i) = cv::saturate_cast<unsigned char>(255.0 * std::sqrt(i / 255.0));
    cv::LUT(gray, lut, lightened);
  }
  const bool grid = spec.type == TargetType::AprilGrid;
  const cv::Mat passes[2] = {grid ? lightened : gray.clone(), grid ? gray.clone() : lightened};
  for (const cv::Mat& pass : passes) {
    if (!grid && d.markerCount > 0) break;
    if (grid && d.markerCount == spec.rows * spec.cols) break;
    cv::Mat img = pass.isContinuous() ? pass : pass.clone();
    image_u8_t im{img.cols, img.rows, static_cast<int32_t>(img.step[0]), img.data};
    zarray_t* detections = apriltag_detector_detect(detector, &im);
    for (int k = 0; k < zarray_size(detections); ++k) {
      apriltag_detection_t* det = nullptr;
      zarray_get(detections, k, &det);
      if (det->hamming > 1) continue;
      int base = -1;
      if (grid) {
        if (det->id < spec.firstId || det->id >= spec.firstId + spec.rows * spec.cols) continue;
        base = 4 * (det->id - spec.firstId);
      } else {
        if (spec.firstId >= 0 && det->id != spec.firstId) continue;
        base = 0;
      }
      if (std::find(seen.begin(), seen.end(), det->id) != seen.end())
        continue;  // duplicate id: keep first
      seen.push_back(det->id);
      ++d.markerCount;
      // apriltag puts the centre of the first pixel at (0.5, 0.5); OpenCV at (0, 0).
      for (int c = 0; c < 4; ++c) {
        ids.push_back(base + c);
        pixels.emplace_back(static_cast<float>(det->p[c][0] - 0.5),
                            static_cast<float>(det->p[c][1] - 0.5));
      }
    }
    apriltag_detections_destroy(detections);
  }
  if (spec.type == TargetType::AprilTag) {
    if (d.markerCount == 0) {
      d.reason = spec.firstId >= 0 ? "tag " + std::to_string(spec.firstId) + " of family " +
                                         spec.dictionary + " not found"
                                   : "no tag of family " + spec.dictionary + " found";
      return d;
    }
    if (spec.firstId < 0 && d.markerCount > 1) {
      d.reason = std::to_string(d.markerCount) +
                 " tags found; give the tag id (--tag-id) or use --target aprilgrid";
      return d;
    }
  } else if (static_cast<int>(pixels.size()) < std::max(4, o.minPoints)) {
    d.reason = "only " + std::to_string(d.markerCount) + " tags of the AprilGrid (" +
               spec.dictionary + ") decoded";
    return d;
  }
  if (spec.type == TargetType::AprilGrid && spec.spacing > 0 && !pixels.empty()) {
    // Window: a third of the gap between tags in pixels (from the tag side in pixels).
    double sidePx = 1e9;
    for (size_t k = 0; k + 3 < pixels.size(); k += 4)
      sidePx = std::min<double>(sidePx, cv::norm(pixels[k + 1] - pixels[k]));
    const int w = o.subPixHalfWindow > 0
                      ? o.subPixHalfWindow
                      : std::clamp(static_cast<int>(sidePx * spec.spacing / 3.0), 2, 8);
    std::vector<cv::Point2f> refined = pixels;
    cv::cornerSubPix(gray, refined, cv::Size(w, w), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
    for (size_t k = 0; k < refined.size(); ++k)
      if (cv::norm(refined[k] - pixels[k]) < 0.5 * w) pixels[k] = refined[k];
  }
  setPoints(d, layout, ids, pixels);
  d.found = true;
  return d;
}

}  // namespace hew::targets::detail
