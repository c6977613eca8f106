#pragma once
// OpenCV's solvePnP as the peer of the thesis' methods (same inputs, same result type).
// IPPE is for planar models and returns both planar solutions in `solutions`.

#include "base/Status.h"
#include "pose/PinholeIntrinsics.h"
#include "pose/PoseTypes.h"

#include <Eigen/Core>

#include <vector>

namespace hew::pose {

enum class OpenCvPnp { Iterative, Epnp, Sqpnp, Ippe };

const char* openCvPnpName(OpenCvPnp method);  // "opencv-iterative", …

// OpenCV's exceptions (too few points for its method, planar-only flags…) become a Status.
Expected<PoseResult> estimateOpenCvPose(OpenCvPnp method,
                                        const std::vector<Eigen::Vector3d>& pointsInObject,
                                        const std::vector<Eigen::Vector2d>& pixels,
                                        const PinholeIntrinsics& intrinsics,
                                        const PoseOptions& options = {});

}  // namespace hew::pose
