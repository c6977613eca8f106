#include "geometry/DualQuaternion.h"

#include <cmath>

namespace hew::geometry {

DualQuaternion DualQuaternion::operator*(const DualQuaternion& rhs) const {
  return {quaternionProduct(real, rhs.real),
          quaternionProduct(real, rhs.dual) + quaternionProduct(dual, rhs.real)};
}

DualQuaternion dualQuaternionFromRigid(const Rigid3& motion) {
  DualQuaternion dq;
  dq.real = quaternionFromRotation(motion.rotation());
  dq.dual = 0.5 * quaternionRightMatrix(dq.real) * pureQuaternion(motion.translation());
  return dq;
}

Rigid3 rigidFromDualQuaternion(const DualQuaternion& dq) {
  const Eigen::Vector4d t = 2.0 * quaternionRightMatrix(dq.real).transpose() * dq.dual;
  return {rotationFromQuaternion(dq.real), t.tail<3>()};
}

DualQuaternion dualQuaternionFromScrew(const Screw& s) {
  const double ch = std::cos(0.5 * s.phi), sh = std::sin(0.5 * s.phi);
  DualQuaternion dq;
  dq.real << ch, sh * s.r;
  // Thesis erratum E1 (docs/thesis-errata.md): eq. 1.21 prints −d sin(φ/2); q·s = 0 needs d/2.
  dq.dual(0) = -0.5 * s.d * sh;
  dq.dual.tail<3>() = 0.5 * s.d * ch * s.r + sh * s.c.cross(s.r);
  return dq;
}

}  // namespace hew::geometry
