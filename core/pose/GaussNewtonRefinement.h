#pragma once
// A few Gauss–Newton steps on the reprojection error (section 4.6's criterion) with
// fixed-size 6×6 normal equations, for the servo-rate path: the paraperspective pose
// refined to the maximum-likelihood pose in about a microsecond. Ceres (NonlinearPose.h)
// does the same minimisation but its per-problem setup costs ~60 µs; this is the reason for
// a hand-written solver here (CONVENTIONS: "follow the reason and say so").

#include "geometry/Rigid3.h"

#include <Eigen/Core>

namespace hew::pose {

struct GaussNewtonOutcome {
  geometry::Rigid3 cameraFromObject;
  int iterations = 0;
  bool converged = false;  // last step below the tolerance
};

// normalised: undistorted normalised image points; fx, fy weight the residuals in pixels.
// Rotation updated on the left by exp([δθ]×), translation additively.
GaussNewtonOutcome refineGaussNewton(const Eigen::Vector3d* pointsInObject,
                                     const Eigen::Vector2d* normalised, int n, double fx, double fy,
                                     const geometry::Rigid3& start, int maxIterations = 4,
                                     double stepTolerance = 1e-9);

}  // namespace hew::pose
