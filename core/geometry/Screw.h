#pragma once
// Screw motion (Chasles), thesis section 1.4: a displacement is a translation d along a
// line of direction r through the point c, and a rotation φ about that line.

#include "geometry/Rigid3.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hew::geometry {

struct Screw {
  double d = 0.0;                                // translation along r (thesis: ≥ 0)
  double phi = 0.0;                              // rotation about r, radians, in [0, 2π)
  Eigen::Vector3d r = Eigen::Vector3d::UnitX();  // unit direction of the screw axis
  Eigen::Vector3d c = Eigen::Vector3d::Zero();  // point of the axis closest to the origin (c·r = 0)
};

// Eq. (1.11)–(1.15) with the thesis' sign convention: with n, θ ∈ [0, π] from R and
// d = t·n, if d ≥ 0 the screw is (d, θ, n); otherwise (−d, 2π − θ, −n), so r always points
// along the translation. c = [t⊥ + (n × t⊥) cot(θ/2)] / 2 (eq. 1.15). A pure translation
// has φ = 0, r = t/|t|, c = 0; the identity has d = 0, φ = 0, r = +x, c = 0.
Screw screwFromRigid(const Rigid3& motion);
// t = d r + (I − R) c, R from (r, φ) by Rodrigues. (I − R) is formed without cancellation,
// so axes far from the origin (c large, φ small) keep their precision.
Rigid3 rigidFromScrew(const Screw& screw);

// The invariants that AX = XB preserves (thesis eq. 2.22–2.23): a camera motion and its
// gripper motion have equal rotation angle and equal translation along their axes.
struct ScrewInvariants {
  double angle = 0.0;  // θ ∈ [0, π]
  double pitch = 0.0;  // signed translation along the axis (t·n with n the θ ∈ [0, π] axis)
};
ScrewInvariants screwInvariants(const Rigid3& motion);

}  // namespace hew::geometry
