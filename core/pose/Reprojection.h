#pragma once
// Reprojection error of a pose in pixels (distortion applied), for reporting and for the
// coplanar ambiguity test of section 4.10.2.

#include "geometry/Rigid3.h"
#include "pose/PinholeIntrinsics.h"

#include <Eigen/Core>

#include <vector>

namespace hew::pose {

struct ReprojectionError {
  double rmsPx = 0.0;
  double maxPx = 0.0;
  bool allInFront = true;  // every model point has z > 0 in the camera frame
};

ReprojectionError reprojectionError(const geometry::Rigid3& cameraFromObject,
                                    const std::vector<Eigen::Vector3d>& pointsInObject,
                                    const std::vector<Eigen::Vector2d>& pixels,
                                    const PinholeIntrinsics& intrinsics);

}  // namespace hew::pose
