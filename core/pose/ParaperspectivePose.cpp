#include "pose/ParaperspectivePose.h"

#include "pose/GaussNewtonRefinement.h"
#include "pose/detail/PointPoseCommon.h"

#include <algorithm>

namespace hew::pose {

Expected<PoseResult> estimateParaperspectivePose(const std::vector<Eigen::Vector3d>& pointsInObject,
                                                 const std::vector<Eigen::Vector2d>& pixels,
                                                 const PinholeIntrinsics& intrinsics,
                                                 const PoseOptions& options) {
  const char* method = options.orthogonalizeEachIteration   ? "paraperspective-orthogonal"
                       : options.orthogonalizeAtConvergence ? "paraperspective"
                                                            : "paraperspective-raw-rows";
  return detail::linearPointPose(detail::Projection::Paraperspective, pointsInObject, pixels,
                                 intrinsics, options, method);
}

Expected<PoseResult> estimateRefinedParaperspectivePose(
    const std::vector<Eigen::Vector3d>& pointsInObject, const std::vector<Eigen::Vector2d>& pixels,
    const PinholeIntrinsics& intrinsics, const PoseOptions& options) {
  if (Status s = detail::checkPointInput(pointsInObject, pixels, intrinsics, options); !s) return s;
  const std::vector<Eigen::Vector2d> normalised = normalisePixels(intrinsics, pixels);
  const int n = static_cast<int>(pointsInObject.size());
  // Gauss–Newton converges quadratically from the linear pose: the iteration can stop at a
  // looser ε tolerance (1e-4).
  PoseOptions linear = options;
  linear.epsilonTolerance = std::max(options.epsilonTolerance, 1e-4);
  linear.orthogonalizeAtConvergence = true;  // Gauss–Newton starts from a rotation
  detail::PointIterationResult it = detail::iteratePoints(
      detail::Projection::Paraperspective, pointsInObject.data(), normalised.data(), n, linear);
  if (it.state == detail::PointIterationResult::State::Converged)
    for (int s = 0; s < it.count; ++s) {
      const GaussNewtonOutcome g =
          refineGaussNewton(pointsInObject.data(), normalised.data(), n, intrinsics.fx,
                            intrinsics.fy, geometry::Rigid3(it.rotation[s], it.translation[s]));
      if (!g.cameraFromObject.allFinite()) continue;
      it.rotation[s] = g.cameraFromObject.rotation();
      it.translation[s] = g.cameraFromObject.translation();
      it.branchIterations[s] += g.iterations;
      if (!it.coplanar) {
        it.iterations += g.iterations;
        it.iterationsRun += g.iterations;
      }
    }
  // Refined, the mirror branch of a coplanar model may reach the same minimum.
  if (it.count == 2 && (it.rotation[0] - it.rotation[1]).norm() < 1e-7 &&
      (it.translation[0] - it.translation[1]).norm() < 1e-7 * it.translation[0].norm())
    it.count = 1;
  return detail::pointResult(it, pointsInObject, pixels, intrinsics, options,
                             "paraperspective-refined");
}

}  // namespace hew::pose
