#pragma once
// Per-type detectors behind TargetDetector (implementation detail).

#include "targets/DetectOptions.h"
#include "targets/TargetDetection.h"
#include "targets/TargetLayout.h"

#include <opencv2/core.hpp>

struct apriltag_detector;

namespace hew::targets::detail {

TargetDetection detectChessboard(const cv::Mat& gray, const TargetLayout& layout,
                                 const DetectOptions& o);
TargetDetection detectCharuco(const cv::Mat& gray, const TargetLayout& layout,
                              const DetectOptions& o);
TargetDetection detectArucoGrid(const cv::Mat& gray, const TargetLayout& layout,
                                const DetectOptions& o);
TargetDetection detectAprilTags(const cv::Mat& gray, const TargetLayout& layout,
                                const DetectOptions& o, apriltag_detector* detector);
TargetDetection detectCircles(const cv::Mat& gray, const TargetLayout& layout,
                              const DetectOptions& o);

// Shared helpers.
int autoHalfWindow(double spacingPx, int requested);
void setPoints(TargetDetection& d, const TargetLayout& layout, const std::vector<int>& ids,
               const std::vector<cv::Point2f>& pixels);

}  // namespace hew::targets::detail
