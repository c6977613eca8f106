#pragma once
// 3×4 projection matrices M (image ~ M · point) for the MY = M'YB solver.
// - Faugeras–Toscani (thesis section 2.9, [FT86]): linear least squares on the 2n equations
//   of m1·P − u m3·P = 0, m2·P − v m3·P = 0 under the constraint ‖m3‖ = 1 (m3 the first three
//   entries of the third row), which makes the solution invariant to rigid motions of the
//   calibration frame.
// - Normalised DLT (Hartley): the same equations on Hartley-normalised data, ‖m‖ = 1.
// Both need points that are not coplanar (a linear 3×4 estimate is degenerate on one plane):
// a multi-plane rig or a board moved along its normal. For a planar target use
// projectionFromPose(K, camera_from_target) = K [R | t].
// decomposeProjection: RQ decomposition of the left 3×3 block, M = [C R | C t] (eq. 3.16).

#include "base/Status.h"
#include "geometry/Rigid3.h"

#include <Eigen/Core>

#include <vector>

namespace hew::camera {

using ProjectionMatrix = Eigen::Matrix<double, 3, 4>;

Expected<ProjectionMatrix> projectionFaugerasToscani(const std::vector<Eigen::Vector3d>& points,
                                                     const std::vector<Eigen::Vector2d>& pixels);
Expected<ProjectionMatrix> projectionNormalisedDlt(const std::vector<Eigen::Vector3d>& points,
                                                   const std::vector<Eigen::Vector2d>& pixels);
ProjectionMatrix projectionFromPose(const Eigen::Matrix3d& K,
                                    const geometry::Rigid3& cameraFromTarget);

struct ProjectionDecomposition {
  Eigen::Matrix3d K =
      Eigen::Matrix3d::Identity();   // upper triangular, K(2,2) = 1, positive diagonal
  geometry::Rigid3 cameraFromWorld;  // [R | t]
  double scale = 1.0;                // M = scale · K [R | t]
};
Expected<ProjectionDecomposition> decomposeProjection(const ProjectionMatrix& m);

// RMS of the reprojection of `points` by M against `pixels`.
double projectionRmsPx(const ProjectionMatrix& m, const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Eigen::Vector2d>& pixels);

// Relative spread of the points off their best-fit plane (smallest over largest singular
// value of the centred points); below ~1e-3 the points are coplanar for these methods.
double nonCoplanarity(const std::vector<Eigen::Vector3d>& points);

}  // namespace hew::camera
