#pragma once
// Pose from line correspondences (thesis sections 4.4.3 and 4.5.4). Each object line D_i is
// W_i + λ V_i (W_i relative to the reference point P_0, the object-frame origin of the
// thesis), its image δ_i is a x + b y + c = 0, and the image of P_0 is known. The 2n×6
// systems G [I; J] = z (4.17) and G [I_p; J_p] = z_p (4.39) are solved with G† computed
// once and η_i = k·W_i/t_z, ξ_i = k·V_i/t_z updated until stable. Coplanar lines (all W_i,
// V_i in one plane through P_0) are solved as coplanar points (section 4.5.3).
// Lens distortion bends lines: give undistorted image lines (no distortion in intrinsics).

#include "base/Status.h"
#include "pose/PinholeIntrinsics.h"
#include "pose/PoseTypes.h"

#include <Eigen/Core>

#include <vector>

namespace hew::pose {

struct LineCorrespondence {
  // Give the first end of the segment and (second end − first end): image errors are then
  // measured at the segment's ends.
  Eigen::Vector3d pointInObject = Eigen::Vector3d::Zero();
  Eigen::Vector3d directionInObject = Eigen::Vector3d::UnitX();
  Eigen::Vector3d imageLine = Eigen::Vector3d::UnitX();  // (a, b, c): a u + b v + c = 0, pixels
};

struct LinePoseInput {
  std::vector<LineCorrespondence> lines;                        // at least 3
  Eigen::Vector3d referenceInObject = Eigen::Vector3d::Zero();  // P_0
  Eigen::Vector2d referencePixel = Eigen::Vector2d::Zero();     // its image p_0
};

enum class LineProjection { WeakPerspective, Paraperspective };

// reprojectionRmsPx: distances of the projected segment ends to their image lines and of the
// projected P_0 to p_0.
Expected<PoseResult> estimateLinePose(LineProjection projection, const LinePoseInput& input,
                                      const PinholeIntrinsics& intrinsics,
                                      const PoseOptions& options = {});

// Errors of a pose for line input, in pixels (rms, max) as above.
void lineReprojectionError(const geometry::Rigid3& cameraFromObject, const LinePoseInput& input,
                           const PinholeIntrinsics& intrinsics, double* rmsPx, double* maxPx);

namespace detail {
// Normalised image lines (a² + b² = 1) and the checks shared with the nonlinear method.
Status normaliseLineInput(const LinePoseInput& input, const PinholeIntrinsics& intrinsics,
                          const PoseOptions& options, std::vector<Eigen::Vector3d>* lines,
                          Eigen::Vector2d* reference);
// The pose after `stopAfter` iterations (0: to convergence).
Expected<PoseResult> lineIteration(LineProjection projection, const LinePoseInput& input,
                                   const PinholeIntrinsics& intrinsics, const PoseOptions& options,
                                   int stopAfter);
}  // namespace detail

}  // namespace hew::pose
