#pragma once
// Dual quaternions, thesis section 1.5: q̂ = q + ε s, q the rotation quaternion and
// s = ½ W(q) t (t as the pure quaternion (0, t)); conversely t = 2 W(q)ᵀ s (eq. 1.22).

#include "geometry/Quaternion.h"
#include "geometry/Rigid3.h"
#include "geometry/Screw.h"

namespace hew::geometry {

struct DualQuaternion {
  Quat real{1.0, 0.0, 0.0, 0.0};  // q: unit
  Quat dual{0.0, 0.0, 0.0, 0.0};  // s: q·s = 0

  DualQuaternion operator*(const DualQuaternion& rhs) const;  // q1 q2 + ε(q1 s2 + s1 q2)
};

DualQuaternion dualQuaternionFromRigid(const Rigid3& motion);
Rigid3 rigidFromDualQuaternion(const DualQuaternion& dq);
// Eq. (1.21): q = (cos φ/2, sin φ/2 r), s = (−d/2 sin φ/2, d/2 cos φ/2 r + sin φ/2 c × r),
// with the s0 of thesis erratum E1 (docs/thesis-errata.md).
DualQuaternion dualQuaternionFromScrew(const Screw& screw);

}  // namespace hew::geometry
