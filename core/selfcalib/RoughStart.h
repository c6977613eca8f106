#pragma once
// A rough start for X = camera_from_gripper when none is given (the approximate M̃ = C̃ X̃
// that the linear step of eq. 3.6 needs, thesis §3.4.2), and the whole start of the planar
// case, where a projective reconstruction does not exist (coplanar points determine only
// homographies): with rough intrinsics C̃,
// - camera motions A_1i = camera_i_from_camera_1 from the essential matrix (recoverPose) or,
//   for a plane, the homography decomposition whose rotation angle matches the robot's
//   (the screw invariant of thesis eq. 2.22);
// - the rotation of X from the rotation vectors, a_i = R_X b_i (A X = X B), by Procrustes;
// - its translation from (R_A − I) t_X + s_i t̂_A = R_X t_B, linear in t_X and the scales.

#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "selfcalib/SelfCalibTypes.h"

#include <vector>

namespace hew::selfcalib {

struct RoughStart {
  geometry::Rigid3 cameraFromGripper;
  std::vector<geometry::Rigid3> cameraMotions;  // A_1i (translation scaled)
  // Planar case: the plane nᵀ x = d in the camera-1 frame, and the points on it.
  Eigen::Vector3d planeNormalInCamera1 = Eigen::Vector3d::UnitZ();
  double planeDistanceM = 0.0;
  std::vector<Eigen::Vector3d> pointsInGripper;  // planar case only
};

// Largest RMS (px) of a homography fitted to the tracks shared by image 1 and image i.
double planarityRmsPx(const TrackSet& tracks);

Expected<RoughStart> roughStart(const TrackSet& tracks,
                                const std::vector<geometry::Rigid3>& gripperMotions,
                                const Intrinsics5& approximate, bool planar);

}  // namespace hew::selfcalib
