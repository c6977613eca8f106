#pragma once
// From Y₁ to metric quantities (thesis §3.4.2 steps 5–6): points P_j = Y₁⁻¹ S_j in the
// gripper-1 frame, M = N₁ Y₁ and its RQ decomposition (eq. 3.16) M ≅ C [R | t] into the
// intrinsics C and X = camera_from_gripper. The sign of M is fixed by the points' depths;
// a negative det of M's 3×3 block then means α_u < 0 (a left-handed image frame, as in
// thesis Tab. 3.1), decomposed as F M with F = diag(−1, 1, 1) and C = F C_F.

#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "selfcalib/SelfCalibTypes.h"

#include <vector>

namespace hew::selfcalib {

struct CameraDecomposition {
  Intrinsics5 intrinsics;
  geometry::Rigid3 cameraFromGripper;  // X (thesis eq. 3.4)
  bool leftHandedImage = false;        // α_u < 0
};

// M ≅ C X with the sign of M chosen so that `pointsInGripper` lie in front of the camera.
Expected<CameraDecomposition> decomposeGripperProjection(
    const Matrix34& m, const std::vector<Eigen::Vector3d>& pointsInGripper);

struct MetricUpgrade {
  Matrix34 projection = Matrix34::Zero();  // M = N₁ Y₁ (eq. 3.5 for i = 1)
  CameraDecomposition camera;
  std::vector<Eigen::Vector3d> pointsInGripper;  // P_j = Y₁⁻¹ S_j, gripper-1 frame, metres
};

Expected<MetricUpgrade> upgradeToMetric(const ProjectiveReconstruction& reconstruction,
                                        const Eigen::Matrix4d& projectiveFromGripper1);

}  // namespace hew::selfcalib
