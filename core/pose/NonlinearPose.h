#pragma once
// Nonlinear pose (thesis section 4.6) with Ceres Levenberg–Marquardt, the rotation a unit
// quaternion on ceres::EigenQuaternionManifold (which replaces the penalty λ(1 − ‖q‖²)² of
// eq. 4.42: the quaternion stays unit by construction). Points: reprojection residuals, or
// the algebraic residuals of eq. (4.40)–(4.41) with options.nonlinearAlgebraicCost. Lines:
// N_i·(R V_i) and N_i·(R W_i + t) of section 4.6.2, plus the reference point's reprojection.
// As in the thesis (table 4.1), the start is the pose of the first paraperspective
// iteration; for a coplanar model both first-iteration poses are refined (two solutions).

#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "pose/LinePose.h"
#include "pose/PinholeIntrinsics.h"
#include "pose/PoseTypes.h"

#include <Eigen/Core>

#include <vector>

namespace hew::pose {

Expected<PoseResult> estimateNonlinearPose(const std::vector<Eigen::Vector3d>& pointsInObject,
                                           const std::vector<Eigen::Vector2d>& pixels,
                                           const PinholeIntrinsics& intrinsics,
                                           const PoseOptions& options = {});

// Refine a given pose (iterations = LM iterations).
Expected<PoseResult> refinePose(const std::vector<Eigen::Vector3d>& pointsInObject,
                                const std::vector<Eigen::Vector2d>& pixels,
                                const PinholeIntrinsics& intrinsics,
                                const geometry::Rigid3& initialCameraFromObject,
                                const PoseOptions& options = {});

Expected<PoseResult> estimateNonlinearLinePose(const LinePoseInput& input,
                                               const PinholeIntrinsics& intrinsics,
                                               const PoseOptions& options = {});

}  // namespace hew::pose
