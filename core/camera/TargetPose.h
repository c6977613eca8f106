#pragma once
// The pose of a detected target in the camera frame (camera_from_target), by OpenCV PnP.
// Planar targets: both IPPE solutions are kept with their reprojection errors; an image is
// flagged ambiguous when the second solution reprojects almost as well as the first (the
// pose flip of symmetric boards and single tags seen face-on or from afar).

#include "base/Status.h"
#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "targets/TargetDetection.h"

#include <vector>

namespace hew::camera {

struct TargetPoseOptions {
  // Ambiguous when rms(second) < ambiguityRatio · rms(best) + ambiguityMarginPx.
  double ambiguityRatio = 1.5;
  double ambiguityMarginPx = 0.2;
  bool refine = true;  // Levenberg–Marquardt refinement of the best solution

  bool check(std::string* why) const;
};

struct PoseSolution {
  geometry::Rigid3 cameraFromTarget;
  double rmsPx = 0.0;
};

struct TargetPoseResult {
  geometry::Rigid3 cameraFromTarget;  // the best solution (refined)
  double rmsPx = 0.0;
  std::vector<PoseSolution> solutions;  // IPPE's two (planar), best first
  bool ambiguous = false;
  std::vector<Eigen::Vector2d> residualsPx;  // projected − detected, per point of the detection
};

Expected<TargetPoseResult> estimateTargetPose(const targets::TargetDetection& detection,
                                              const CameraIntrinsics& intrinsics,
                                              const TargetPoseOptions& options = {});

// Projected − detected residuals of a pose.
std::vector<Eigen::Vector2d> reprojectionResiduals(const targets::TargetDetection& detection,
                                                   const CameraIntrinsics& intrinsics,
                                                   const geometry::Rigid3& cameraFromTarget);
double rmsOf(const std::vector<Eigen::Vector2d>& residuals);

}  // namespace hew::camera
