#include "geometry/Rotation.h"

#include <Eigen/SVD>

#include <cmath>
#include <numbers>

namespace hew::geometry {

Eigen::Matrix3d rotationFromAxisAngle(const Eigen::Vector3d& axis, double angle) {
  const double norm = axis.norm();
  if (norm == 0.0 || angle == 0.0) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d k = skew(axis / norm);
  // 1 − cosθ written as 2 sin²(θ/2) keeps full relative precision for tiny θ.
  const double s = std::sin(angle);
  const double h = std::sin(0.5 * angle);
  return Eigen::Matrix3d::Identity() + s * k + (2.0 * h * h) * (k * k);
}

Eigen::Matrix3d rotationFromAxisAngle(const AxisAngle& aa) {
  return rotationFromAxisAngle(aa.axis, aa.angle);
}

namespace {

// (R32 − R23, R13 − R31, R21 − R12) = 2 sinθ n (section 1.2.2).
Eigen::Vector3d antisymmetricPart(const Eigen::Matrix3d& r) {
  return {r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1)};
}

double signPlus(double x) { return x < 0.0 ? -1.0 : 1.0; }  // sgn(0) = +1

}  // namespace

AxisAngle axisAngleFromRotation(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d w = antisymmetricPart(r);
  const double sinTheta = 0.5 * w.norm();
  const double cosTheta = 0.5 * (r.trace() - 1.0);
  AxisAngle out;
  out.angle = std::atan2(sinTheta, cosTheta);
  if (out.angle <= 0.5 * std::numbers::pi) {
    if (sinTheta == 0.0) {
      out.axis = Eigen::Vector3d::UnitX();
      out.angle = 0.0;
      return out;
    }
    out.axis = w / (2.0 * sinTheta);
    out.axis.normalize();
    return out;
  }
  // Second method (θ > π/2): pick the most positive diagonal element.
  const double oneMinusCos = 1.0 - cosTheta;
  Eigen::Index k = 0;
  r.diagonal().maxCoeff(&k);
  const Eigen::Index i = (k + 1) % 3;
  const Eigen::Index j = (k + 2) % 3;
  Eigen::Vector3d n;
  const double nk = signPlus(w(k)) * std::sqrt(std::max(0.0, (r(k, k) - cosTheta) / oneMinusCos));
  n(k) = nk;
  n(i) = (r(i, k) + r(k, i)) / (2.0 * nk * oneMinusCos);
  n(j) = (r(j, k) + r(k, j)) / (2.0 * nk * oneMinusCos);
  out.axis = n.normalized();
  return out;
}

Eigen::Matrix3d rotationFromRotationVector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return rotationFromAxisAngle(v / angle, angle);
}

// Near the identity (θ < 2.9°: residuals, spreads) θ / sin θ = asin(s) / s by its series in
// s² = sin²θ, whose first omitted term (63/2816 s¹⁰) is below 3e-15 there: no atan2. False
// when r is farther from the identity.
namespace {

bool thetaOverSinNearIdentity(const Eigen::Matrix3d& r, double s2, double* f) {
  if (!(s2 < 2.5e-3 && r.trace() > 1.0)) return false;
  *f = 1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0 + s2 * (35.0 / 1152.0))));
  return true;
}

}  // namespace

Eigen::Vector3d rotationVectorFromRotation(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d w = antisymmetricPart(r);  // 2 sin θ n
  if (double f = 0.0; thetaOverSinNearIdentity(r, 0.25 * w.squaredNorm(), &f)) return 0.5 * f * w;
  const AxisAngle aa = axisAngleFromRotation(r);
  return aa.angle * aa.axis;
}

double rotationAngle(const Eigen::Matrix3d& r) {
  const double sinTheta = 0.5 * antisymmetricPart(r).norm();
  if (double f = 0.0; thetaOverSinNearIdentity(r, sinTheta * sinTheta, &f)) return f * sinTheta;
  const double cosTheta = 0.5 * (r.trace() - 1.0);
  return std::atan2(sinTheta, cosTheta);
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return rotationAngle(a.transpose() * b);
}

Eigen::Matrix3d rotationFromRollPitchYaw(const RollPitchYaw& rpy) {
  const double cr = std::cos(rpy.roll), sr = std::sin(rpy.roll);
  const double cp = std::cos(rpy.pitch), sp = std::sin(rpy.pitch);
  const double cy = std::cos(rpy.yaw), sy = std::sin(rpy.yaw);
  Eigen::Matrix3d r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

RollPitchYaw rollPitchYawFromRotation(const Eigen::Matrix3d& r) {
  RollPitchYaw rpy;
  const double cp = std::hypot(r(0, 0), r(1, 0));
  rpy.pitch = std::atan2(-r(2, 0), cp);
  if (cp > 1e-12) {
    rpy.roll = std::atan2(r(2, 1), r(2, 2));
    rpy.yaw = std::atan2(r(1, 0), r(0, 0));
  } else {
    // Gimbal lock: only yaw ∓ roll is determined; put it all in yaw.
    rpy.roll = 0.0;
    rpy.yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return rpy;
}

Eigen::Matrix3d projectToRotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

bool isRotation(const Eigen::Matrix3d& m, double tolerance) {
  if (!m.allFinite()) return false;
  return (m.transpose() * m - Eigen::Matrix3d::Identity()).norm() < tolerance &&
         std::abs(m.determinant() - 1.0) < tolerance;
}

}  // namespace hew::geometry
