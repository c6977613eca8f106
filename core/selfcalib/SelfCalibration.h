#pragma once
// Hand-eye self-calibration without a target (thesis chapter 3, algorithm of §3.4.2), as a
// controller: tracks of anonymous scene points and the robot's base_from_gripper in, the
// intrinsics C, X = camera_from_gripper and the points in the gripper frame out.
//   1. uniqueness of eq. 3.6 (§3.4.1), refused with the motion to add;
//   2. projective reconstruction (§3.2.2) — or, when every track fits one homography, the
//      planar start of RoughStart.h (a plane has no projective reconstruction);
//   3. eq. 3.6 linear then nonlinear (§3.4.2), P_j = Y₁⁻¹ S_j, RQ of M = N₁ Y₁ (eq. 3.16);
//   4. optional Euclidean bundle (EuclideanBundle.h) with covariance and per-image RMS.

#include "base/Progress.h"
#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "selfcalib/Collineation.h"
#include "selfcalib/EuclideanBundle.h"
#include "selfcalib/MetricUpgrade.h"
#include "selfcalib/ProjectiveBundle.h"
#include "selfcalib/SelfCalibTypes.h"
#include "selfcalib/Uniqueness.h"

#include <optional>
#include <string>
#include <vector>

namespace hew::selfcalib {

struct SelfCalibOptions {
  UniquenessOptions uniqueness;
  ProjectiveOptions projective;
  CollineationOptions collineation;  // pixelNormalisation is set from the tracks
  BundleOptions bundle;
  bool euclideanBundle = true;
  // Approximate C̃ and X̃ for the linear step (§3.4.2). Without C̃: α_u = α_v = the larger
  // image side, centre of the image (imageWidth/Height needed). Without X̃: RoughStart.
  std::optional<Intrinsics5> initialIntrinsics;
  std::optional<geometry::Rigid3> initialCameraFromGripper;
  int imageWidth = 0, imageHeight = 0;
  double planarityPx = 1.0;  // every image pair fits one homography better than this: planar scene

  bool check(std::string* why) const;
};

struct SelfCalibResult {
  std::string path;  // "projective" (eq. 3.6) or "planar" (homography start + bundle)
  UniquenessReport uniqueness;
  double planarityRmsPx = 0.0;
  ProjectiveReconstruction projective;
  CollineationResult collineation;
  MetricUpgrade upgrade;  // straight from eq. 3.6 (projective path)
  Intrinsics5 startIntrinsics;
  geometry::Rigid3 startCameraFromGripper;
  std::optional<BundleResult> bundle;
  // Final values: the bundle's when it ran, otherwise eq. 3.6's.
  Intrinsics5 intrinsics;
  geometry::Rigid3 cameraFromGripper;
  std::vector<Eigen::Vector3d> pointsInGripper;
  std::vector<double> perImageRmsPx;
  double rmsPx = 0.0;
};

// `baseFromGripper[i]` is the robot pose of image i; `tracks.imageCount` must match.
Expected<SelfCalibResult> runSelfCalibration(const SelfCalibOptions& options,
                                             const TrackSet& tracks,
                                             const std::vector<geometry::Rigid3>& baseFromGripper,
                                             ProgressSink& progress, const StopToken& stop);

// The same from a given projective reconstruction (the study's case a, isolating eq. 3.6).
Expected<SelfCalibResult> runSelfCalibrationFromProjective(
    const SelfCalibOptions& options, const TrackSet& tracks,
    const ProjectiveReconstruction& projective,
    const std::vector<geometry::Rigid3>& baseFromGripper, ProgressSink& progress,
    const StopToken& stop);

}  // namespace hew::selfcalib
