#pragma once
// The linear iterations of sections 4.4.2 (weak perspective, POSIT) and 4.5.2
// (paraperspective) for point correspondences in normalised image coordinates, including
// the coplanar two-branch strategy of section 4.5.3 / fig. 4.8. Internal to core/pose: the
// public entry points are WeakPerspectivePose.h and ParaperspectivePose.h.

#include "pose/PoseTypes.h"
#include "pose/detail/PoseRecovery.h"

#include <Eigen/Core>

#include <string>

namespace hew::pose::detail {

struct PointIterationResult {
  enum class State { Converged, NotConverged, Diverged, Degenerate };
  State state = State::Degenerate;
  std::string message;  // why, when not converged
  bool coplanar = false;
  int reference = -1;
  // Non-coplanar: iterations. Coplanar: of the branches that converged, N_a + N_b − 1 when
  // both do (section 4.5.3); iterationsRun adds the abandoned branches.
  int iterations = 0;
  int iterationsRun = 0;
  int count = 0;  // poses returned (coplanar: up to 2, best first by image error)
  // cameraFromObject; orthonormal unless options.orthogonalizeAtConvergence is off (raw rows)
  Eigen::Matrix3d rotation[2];
  Eigen::Vector3d translation[2];
  int branchIterations[2] = {0, 0};
  double meanImageError[2] = {0.0, 0.0};  // normalised units
};

// maxIterations overrides options.maxIterations when > 0; with stopAfter = 1 the pose of
// the first iteration is returned (state NotConverged), as used to start the nonlinear method.
PointIterationResult iteratePoints(Projection projection, const Eigen::Vector3d* model,
                                   const Eigen::Vector2d* image, int n, const PoseOptions& options,
                                   int stopAfter = 0);

}  // namespace hew::pose::detail
