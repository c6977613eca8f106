#pragma once
// Weak-perspective iteration (thesis section 4.4.2, DeMenthon & Davis' POSIT): I and J from
// the pseudo-inverse of P computed once, ε_i = k·P_i / t_z updated until stable. Coplanar
// models follow section 4.5.3 with the constraints ‖I‖ = ‖J‖, I·J = 0 ([ODD93]). The rows are
// orthogonalised once at convergence unless PoseOptions says otherwise (PoseTypes.h).

#include "base/Status.h"
#include "pose/PinholeIntrinsics.h"
#include "pose/PoseTypes.h"

#include <Eigen/Core>

#include <vector>

namespace hew::pose {

// pixels[i] is the image of pointsInObject[i]. Errors: InvalidInput (sizes, < 4 points),
// Degenerate (collinear model, pose behind the camera), NotConverged (divergence).
Expected<PoseResult> estimateWeakPerspectivePose(const std::vector<Eigen::Vector3d>& pointsInObject,
                                                 const std::vector<Eigen::Vector2d>& pixels,
                                                 const PinholeIntrinsics& intrinsics,
                                                 const PoseOptions& options = {});

}  // namespace hew::pose
