#pragma once
// Intrinsic calibration from target detections with OpenCV calibrateCamera (or
// cv::fisheye::calibrate), reporting the RMS reprojection error of each image and flagging
// images whose RMS stands out from the others. Views that do not constrain the intrinsics
// are refused (review D9): a plane seen at one orientation gives only two constraints on K
// (Zhang 2000, §3.1; parallel target planes add none), so copies of one image, or a target
// only ever translated, fit every point (a low RMS) with a wrong focal length. Two tests,
// both on what the views determine: the spread of the target normals, and calibrateCamera's
// own standard deviations of fx, fy, cx, cy relative to the values.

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
  // Refuse when the largest angle between the target normals of two used views is below this:
  // Zhang's method needs the target tilted in different directions.
  double minTiltSpreadDeg = 5.0;
  // Refuse when calibrateCamera's 1σ of fx or fy exceeds this fraction of the value, or that of
  // cx or cy this fraction of the image width (not for fisheye, which gives no deviations).
  double maxRelativeSigma = 0.05;

  bool check(std::string* why) const;
};

struct IntrinsicCalibrationResult {
  CameraIntrinsics intrinsics;
  double rmsPx = 0.0;                              // over all points of the images used
  std::vector<size_t> views;                       // indices (into the input) of the images used
  std::vector<double> viewRmsPx;                   // per used image
  std::vector<bool> viewOutlier;                   // per used image
  std::vector<geometry::Rigid3> cameraFromTarget;  // per used image
  double tiltSpreadDeg = 0.0;  // the largest angle between the target normals of two views
  // calibrateCamera's 1σ of fx, fy, cx, cy (px); empty for fisheye.
  std::vector<double> sigmaPx;
};

// The most common image size among the found detections (0×0 when none) and how many
// different sizes they have: a calibration uses the images of one size.
struct ImageSizeVote {
  int width = 0, height = 0;
  size_t distinctSizes = 0;
};
ImageSizeVote mostCommonImageSize(const std::vector<targets::TargetDetection>& detections);

// `detections` with found = false or too few points are skipped (not an error).
Expected<IntrinsicCalibrationResult> calibrateIntrinsics(
    const std::vector<targets::TargetDetection>& detections, int imageWidth, int imageHeight,
    const IntrinsicCalibrationOptions& options);

}  // namespace hew::camera
