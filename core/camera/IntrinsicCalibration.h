#pragma once
// Intrinsic calibration from target detections with OpenCV calibrateCamera (or
// cv::fisheye::calibrate), reporting the RMS reprojection error of each image and flagging
// images whose RMS stands out from the others.

#include "base/Status.h"
#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "targets/TargetDetection.h"

#include <vector>

namespace hew::camera {

struct IntrinsicCalibrationOptions {
  DistortionModel model = DistortionModel::RadialTangential;
  bool fixAspectRatio = false;     // fx / fy fixed (to 1 unless an initial guess is given)
  bool zeroTangential = false;     // p1 = p2 = 0
  bool fixK3 = false;              // plumb-bob with k1 k2 p1 p2 only
  bool fixPrincipalPoint = false;  // at the image centre
  // An image is an outlier when its RMS exceeds max(outlierFactor · median RMS, outlierMinPx).
  double outlierFactor = 3.0;
  double outlierMinPx = 0.5;
  int minPointsPerImage = 6;

  bool check(std::string* why) const;
};

struct IntrinsicCalibrationResult {
  CameraIntrinsics intrinsics;
  double rmsPx = 0.0;                              // over all points of the images used
  std::vector<size_t> views;                       // indices (into the input) of the images used
  std::vector<double> viewRmsPx;                   // per used image
  std::vector<bool> viewOutlier;                   // per used image
  std::vector<geometry::Rigid3> cameraFromTarget;  // per used image
};

// `detections` with found = false or too few points are skipped (not an error).
Expected<IntrinsicCalibrationResult> calibrateIntrinsics(
    const std::vector<targets::TargetDetection>& detections, int imageWidth, int imageHeight,
    const IntrinsicCalibrationOptions& options);

}  // namespace hew::camera
