#include "geometry/Screw.h"

#include "geometry/Rotation.h"

#include <cmath>
#include <numbers>

namespace hew::geometry {

Screw screwFromRigid(const Rigid3& motion) {
  const Eigen::Vector3d& t = motion.translation();
  const AxisAngle aa = axisAngleFromRotation(motion.rotation());
  Screw s;
  if (aa.angle == 0.0) {
    const double norm = t.norm();
    s.d = norm;
    s.phi = 0.0;
    s.r = norm > 0.0 ? Eigen::Vector3d(t / norm) : Eigen::Vector3d::UnitX();
    s.c.setZero();
    return s;
  }
  const Eigen::Vector3d& n = aa.axis;
  const double along = t.dot(n);  // eq. (1.11)
  const Eigen::Vector3d tPerp = t - along * n;
  const double cotHalf = std::cos(0.5 * aa.angle) / std::sin(0.5 * aa.angle);
  s.c = 0.5 * (tPerp + n.cross(tPerp) * cotHalf);  // eq. (1.15)
  if (along >= 0.0) {
    s.d = along;
    s.phi = aa.angle;
    s.r = n;
  } else {
    s.d = -along;
    s.phi = 2.0 * std::numbers::pi - aa.angle;
    s.r = -n;
  }
  return s;
}

Rigid3 rigidFromScrew(const Screw& s) {
  const Eigen::Matrix3d k = skew(s.r.normalized());
  const double sinPhi = std::sin(s.phi);
  const double h = std::sin(0.5 * s.phi);
  const Eigen::Matrix3d rMinusI = sinPhi * k + (2.0 * h * h) * (k * k);
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity() + rMinusI;
  return {r, s.d * s.r.normalized() - rMinusI * s.c};
}

ScrewInvariants screwInvariants(const Rigid3& motion) {
  const AxisAngle aa = axisAngleFromRotation(motion.rotation());
  return {aa.angle,
          aa.angle == 0.0 ? motion.translation().norm() : motion.translation().dot(aa.axis)};
}

}  // namespace hew::geometry
