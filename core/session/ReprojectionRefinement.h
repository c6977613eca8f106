#pragma once
// Refinement of a hand-eye result in image space: minimise the reprojection error of every
// detected target point in every image jointly over the hand-eye transform, the constant
// transform of the other side and, optionally, the intrinsics (Ceres, quaternion manifold).
//   eye-in-hand: camera_from_target_i = (gripper_from_camera)⁻¹ · (base_from_gripper_i)⁻¹ ·
//   base_from_target eye-to-hand: camera_from_target_i = (base_from_camera)⁻¹ · base_from_gripper_i
//   · gripper_from_target
// The pose-based solvers minimise errors of the per-image PnP poses; this minimises what the
// camera measured, the pixels, so the target's depth error no longer dominates.
// The robot poses are not exact: with robotNoise (the maximum likelihood's estimate), each
// sample's true base_from_gripper is a nuisance parameter (rotation error right-multiplied,
// translation error added, as handeye::PoseNoiseModel) with its prior, weighed against the
// corners at their estimated noise, and eliminated per sample (Schur complement). Without
// them, robot error is pushed into the hand-eye transform (degrees on real data).

#include "base/Progress.h"
#include "base/Status.h"
#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "handeye/HandEyeTypes.h"
#include "session/CalibrationResult.h"
#include "session/Session.h"

namespace hew::session {

struct RefinementOptions {
  bool refineIntrinsics = false;
  double huberPx = 2.0;  // robust loss scale (0: plain least squares)
  int maxIterations = 100;
  const StopToken* stop = nullptr;  // cancel, checked at every iteration
  // Robot pose noise and corner noise (1σ per axis); unavailable: robot poses taken as exact.
  handeye::NoiseEstimate robotNoise;
  std::vector<std::string> excluded;  // sample ids left out (the automatic outliers)
  bool check(std::string* why) const;
};

// Uses the session's detected samples with detections and its intrinsics.
Expected<RefinementResult> refineReprojection(const Session& s, const geometry::Rigid3& handEye,
                                              const geometry::Rigid3& world,
                                              const RefinementOptions& options);

}  // namespace hew::session
