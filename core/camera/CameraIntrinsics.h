#pragma once
// Pinhole intrinsics with OpenCV's distortion models. K = [fx s cx; 0 fy cy; 0 0 1]
// (thesis eq. 3.16 writes it C); pixel coordinates follow OpenCV (centre of the first pixel
// at (0, 0)).

#include "base/Status.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hew::camera {

enum class DistortionModel {
  None,
  RadialTangential,  // OpenCV plumb bob: k1 k2 p1 p2 k3
  Rational,          // k1 k2 p1 p2 k3 k4 k5 k6
  Fisheye            // OpenCV fisheye (equidistant): k1 k2 k3 k4
};
const char* distortionModelName(DistortionModel m);  // "none", "plumb-bob", "rational", "fisheye"
std::optional<DistortionModel> distortionModelFromName(const std::string& name);
size_t distortionCount(DistortionModel m);
// The coefficients' names in OpenCV order: "k1" "k2" "p1" "p2" "k3" … (fisheye: "k1" … "k4").
std::vector<std::string> distortionCoefficientNames(DistortionModel m);

struct CameraIntrinsics {
  int width = 0, height = 0;  // pixels (0: unknown)
  double fx = 0, fy = 0, cx = 0, cy = 0, skew = 0;
  DistortionModel model = DistortionModel::None;
  std::vector<double> distortion;  // distortionCount(model) values, OpenCV order

  bool check(std::string* why) const;
  Eigen::Matrix3d K() const;
  cv::Mat cameraMatrix() const;  // CV_64F 3×3
  cv::Mat distCoeffs() const;    // CV_64F 1×n (n = 0 allowed for None)
  // Project camera-frame points (z > 0) to pixels with distortion.
  std::vector<cv::Point2d> project(const std::vector<Eigen::Vector3d>& pointsInCamera) const;
  // Undistort pixels to normalised image coordinates (x/z, y/z).
  std::vector<cv::Point2d> normalise(const std::vector<cv::Point2d>& pixels) const;
  // "fx=607.59 fy=607.57 cx=323.46 cy=243.26 plumb-bob[...]".
  std::string describe() const;
};

// From the command-line form "fx,fy,cx,cy[,k1,k2,p1,p2[,k3[,k4,k5,k6]]]".
Expected<CameraIntrinsics> intrinsicsFromList(const std::string& list);

// What is assumed while a session has no intrinsics (the drawings, the guided policy):
// 640×480, f = 600 px, centred, no distortion.
CameraIntrinsics nominalIntrinsics();

}  // namespace hew::camera
