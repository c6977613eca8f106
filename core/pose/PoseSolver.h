#pragma once
// One entry point for every pose method by name, as the CLI and the study choose them.

#include "base/Status.h"
#include "pose/PinholeIntrinsics.h"
#include "pose/PoseTypes.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace hew::pose {

enum class PoseMethod {
  WeakPerspective,            // section 4.4.2
  Paraperspective,            // section 4.5.2
  ParaperspectiveOrthogonal,  // section 4.5.2 with section 4.7 at every iteration
  ParaperspectiveRefined,     // section 4.5.2, then Gauss–Newton on the reprojection error
  Nonlinear,                  // section 4.6
  OpenCvIterative,
  OpenCvEpnp,
  OpenCvSqpnp,
  OpenCvIppe,
};

const char* poseMethodName(PoseMethod method);  // "weak-perspective", "opencv-sqpnp", …
std::optional<PoseMethod> poseMethodFromName(const std::string& name);

Expected<PoseResult> estimatePose(PoseMethod method,
                                  const std::vector<Eigen::Vector3d>& pointsInObject,
                                  const std::vector<Eigen::Vector2d>& pixels,
                                  const PinholeIntrinsics& intrinsics,
                                  const PoseOptions& options = {});

}  // namespace hew::pose
