#include "pose/WeakPerspectivePose.h"

#include "pose/detail/PointPoseCommon.h"

namespace hew::pose {

Expected<PoseResult> estimateWeakPerspectivePose(const std::vector<Eigen::Vector3d>& pointsInObject,
                                                 const std::vector<Eigen::Vector2d>& pixels,
                                                 const PinholeIntrinsics& intrinsics,
                                                 const PoseOptions& options) {
  return detail::linearPointPose(
      detail::Projection::WeakPerspective, pointsInObject, pixels, intrinsics, options,
      options.orthogonalizeEachIteration || options.orthogonalizeAtConvergence
          ? "weak-perspective"
          : "weak-perspective-raw-rows");
}

}  // namespace hew::pose
