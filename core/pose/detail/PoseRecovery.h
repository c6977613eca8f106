#pragma once
// Pose from the two vectors of a linear iteration (internal to core/pose).
//   weak perspective (section 4.4.2 step 3): t_z = (1/‖I‖ + 1/‖J‖)/2, i = I/‖I‖, j = J/‖J‖, k = i ×
//   j paraperspective (section 4.5.2): t_z from eq. (4.28), k from the 3×3 system of eq. (4.33), i
//   and j from eq. (4.31)–(4.32).

#include "pose/OrthogonalRotation.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace hew::pose::detail {

enum class Projection { WeakPerspective, Paraperspective };

// rows = (iᵀ; jᵀ; kᵀ); returns false when the vectors give no finite pose.
inline bool recoverPose(Projection projection, const Eigen::Vector3d& vi, const Eigen::Vector3d& vj,
                        double x0, double y0, bool orthogonalize, Eigen::Matrix3d& rows,
                        double& tz) {
  const double ni = vi.norm(), nj = vj.norm();
  if (!(ni > 0.0) || !(nj > 0.0)) return false;
  Eigen::Vector3d i, j, k;
  if (projection == Projection::WeakPerspective) {
    tz = 0.5 * (1.0 / ni + 1.0 / nj);
    i = vi / ni;
    j = vj / nj;
    k = i.cross(j);
  } else {
    tz = 0.5 * (std::sqrt(1.0 + x0 * x0) / ni + std::sqrt(1.0 + y0 * y0) / nj);  // (4.28)
    // (4.33): (I + Ω(w)) k = b with w = −t_z y0 I_p + t_z x0 J_p; A = I + Ω(w) is inverted in
    // closed form, (I + Ω(w))⁻¹ = (I − Ω(w) + w wᵀ)/(1 + ‖w‖²): det A = 1 + ‖w‖² > 0.
    const Eigen::Vector3d w = tz * (x0 * vj - y0 * vi);
    const Eigen::Vector3d b = (tz * tz) * vi.cross(vj);
    k = (b - w.cross(b) + w * w.dot(b)) / (1.0 + w.squaredNorm());
    i = tz * vi + x0 * k;  // (4.31)
    j = tz * vj + y0 * k;  // (4.32)
  }
  rows.row(0) = i.transpose();
  rows.row(1) = j.transpose();
  rows.row(2) = k.transpose();
  if (orthogonalize) rows = orthogonalRotationFromRows(rows);  // section 4.7
  return std::isfinite(tz) && tz > 0.0 && rows.allFinite();
}

}  // namespace hew::pose::detail
