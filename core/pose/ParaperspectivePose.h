#pragma once
// Paraperspective iteration (thesis section 4.5.2): I_p, J_p from (4.26)–(4.27) with the
// pseudo-inverse of P computed once, t_z from (4.28), k from the always-invertible 3×3
// system (4.33), i and j from (4.31)–(4.32); P_0 is the point whose image is nearest the
// image centroid (section 4.9). Coplanar models (section 4.5.3): I₀, J₀ in the plane, λ and
// μ from the biquadratic (4.36), both branches of fig. 4.8 returned in `solutions`.
// options.orthogonalizeEachIteration applies section 4.7 at every iteration;
// options.orthogonalizeAtConvergence = false returns the raw rows (fig. 4.12a's plain curve).

#include "base/Status.h"
#include "pose/PinholeIntrinsics.h"
#include "pose/PoseTypes.h"

#include <Eigen/Core>

#include <vector>

namespace hew::pose {

Expected<PoseResult> estimateParaperspectivePose(const std::vector<Eigen::Vector3d>& pointsInObject,
                                                 const std::vector<Eigen::Vector2d>& pixels,
                                                 const PinholeIntrinsics& intrinsics,
                                                 const PoseOptions& options = {});

// The paraperspective pose (each coplanar solution) refined by a few Gauss–Newton steps on
// the reprojection error (GaussNewtonRefinement.h): the maximum-likelihood pose at the speed
// of the linear iteration. method = "paraperspective-refined".
Expected<PoseResult> estimateRefinedParaperspectivePose(
    const std::vector<Eigen::Vector3d>& pointsInObject, const std::vector<Eigen::Vector2d>& pixels,
    const PinholeIntrinsics& intrinsics, const PoseOptions& options = {});

}  // namespace hew::pose
