#pragma once
#include "geometry/Rigid3.h"

#include <vector>

namespace hew::geometry {

// Chordal L2 mean: the SVD projection of the summed rotation matrices onto SO(3).
Eigen::Matrix3d chordalMean(const std::vector<Eigen::Matrix3d>& rotations);
// Chordal mean rotation and arithmetic mean translation.
Rigid3 meanTransform(const std::vector<Rigid3>& transforms);

}  // namespace hew::geometry
