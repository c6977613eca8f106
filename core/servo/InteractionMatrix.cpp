#include "servo/InteractionMatrix.h"

#include <cmath>

namespace hew::servo {
namespace {

// The rows of eq. 5.12 for unit scale factors (normalised coordinates), camera frame.
Matrix26d normalisedRowsInCamera(const Eigen::Vector3d& p) {
  const double x = p.x(), y = p.y(), z = p.z();
  Matrix26d l;
  l << 1.0 / z, 0.0, -x / (z * z), -x * y / (z * z), 1.0 + x * x / (z * z), -y / z,  //
      0.0, 1.0 / z, -y / (z * z), -(1.0 + y * y / (z * z)), x * y / (z * z), x / z;
  return l;
}

}  // namespace

Matrix26d pointRowsInCamera(const Eigen::Vector3d& pointInCamera, double alphaU, double alphaV) {
  Matrix26d l = normalisedRowsInCamera(pointInCamera);
  l.row(0) *= alphaU;
  l.row(1) *= alphaV;
  return l;
}

Matrix26d pointJacobianPixel(const geometry::Rigid3& cameraFromGripper,
                             const Eigen::Vector3d& pointInGripper,
                             const pose::PinholeIntrinsics& intrinsics) {
  return pointRowsInCamera(cameraFromGripper * pointInGripper, intrinsics.fx, intrinsics.fy) *
         twistToCamera(cameraFromGripper);
}

Matrix26d pointJacobianNormalised(const geometry::Rigid3& cameraFromGripper,
                                  const Eigen::Vector3d& pointInGripper) {
  return normalisedRowsInCamera(cameraFromGripper * pointInGripper) *
         twistToCamera(cameraFromGripper);
}

Eigen::MatrixXd pointsJacobianPixel(const geometry::Rigid3& cameraFromGripper,
                                    const std::vector<Eigen::Vector3d>& pointsInGripper,
                                    const pose::PinholeIntrinsics& intrinsics) {
  const Matrix6d theta = twistToCamera(cameraFromGripper);
  Eigen::MatrixXd j(2 * pointsInGripper.size(), 6);
  for (size_t i = 0; i < pointsInGripper.size(); ++i)
    j.middleRows<2>(2 * i) =
        pointRowsInCamera(cameraFromGripper * pointsInGripper[i], intrinsics.fx, intrinsics.fy) *
        theta;
  return j;
}

Eigen::MatrixXd pointsJacobianNormalised(const geometry::Rigid3& cameraFromGripper,
                                         const std::vector<Eigen::Vector3d>& pointsInGripper) {
  const Matrix6d theta = twistToCamera(cameraFromGripper);
  Eigen::MatrixXd j(2 * pointsInGripper.size(), 6);
  for (size_t i = 0; i < pointsInGripper.size(); ++i)
    j.middleRows<2>(2 * i) = normalisedRowsInCamera(cameraFromGripper * pointsInGripper[i]) * theta;
  return j;
}

Eigen::Vector4d segmentFeatures(const Eigen::Vector2d& b1Px, const Eigen::Vector2d& b2Px) {
  const Eigen::Vector2d mid = 0.5 * (b1Px + b2Px);
  const Eigen::Vector2d d = b1Px - b2Px;
  return {mid.x(), mid.y(), d.norm(), std::atan2(d.x(), d.y())};  // α: thesis erratum E7
}

Matrix46d segmentEndpointJacobian(const geometry::Rigid3& cameraFromGripper,
                                  const Eigen::Vector3d& b1InGripper,
                                  const Eigen::Vector3d& b2InGripper,
                                  const pose::PinholeIntrinsics& intrinsics) {
  Matrix46d j;
  j.topRows<2>() = pointJacobianPixel(cameraFromGripper, b1InGripper, intrinsics);
  j.bottomRows<2>() = pointJacobianPixel(cameraFromGripper, b2InGripper, intrinsics);
  return j;
}

Matrix46d segmentJacobian(const geometry::Rigid3& cameraFromGripper,
                          const Eigen::Vector3d& b1InGripper, const Eigen::Vector3d& b2InGripper,
                          const pose::PinholeIntrinsics& intrinsics) {
  const Eigen::Vector2d b1 = pose::projectToPixel(intrinsics, cameraFromGripper * b1InGripper);
  const Eigen::Vector2d b2 = pose::projectToPixel(intrinsics, cameraFromGripper * b2InGripper);
  const double du = b1.x() - b2.x(), dv = b1.y() - b2.y();
  const double l = std::hypot(du, dv), l2 = l * l;
  // §5.4.2: the chain rule from (u_1, v_1, u_2, v_2) to (u_g, v_g, l, α).
  Eigen::Matrix4d chain;
  chain << 0.5, 0.0, 0.5, 0.0,           //
      0.0, 0.5, 0.0, 0.5,                //
      du / l, dv / l, -du / l, -dv / l,  //
      dv / l2, -du / l2, -dv / l2, du / l2;
  return chain * segmentEndpointJacobian(cameraFromGripper, b1InGripper, b2InGripper, intrinsics);
}

namespace {

struct LineInCamera {
  Eigen::Vector3d point, direction, normal;  // normal of the interpretation plane
};

LineInCamera lineInCamera(const geometry::Rigid3& cameraFromGripper, const GripperLine& line) {
  LineInCamera l;
  l.point = cameraFromGripper * line.pointInGripper;
  l.direction = cameraFromGripper.rotation() * line.directionInGripper.normalized();
  l.normal = l.point.cross(l.direction);  // (A, B, C) of eq. 5.20
  return l;
}

}  // namespace

Eigen::Vector2d lineFeatures(const geometry::Rigid3& cameraFromGripper, const GripperLine& line) {
  const Eigen::Vector3d n = lineInCamera(cameraFromGripper, line).normal;
  const double ab = std::hypot(n.x(), n.y());
  // atan2, not the printed arctan(B/A): thesis erratum E8 (docs/thesis-errata.md).
  return {std::atan2(n.y(), n.x()), -n.z() / ab};
}

Matrix26d lineJacobian(const geometry::Rigid3& cameraFromGripper, const GripperLine& line) {
  const LineInCamera l = lineInCamera(cameraFromGripper, line);
  const Eigen::Vector2d f = lineFeatures(cameraFromGripper, line);
  const double theta = f(0), rho = f(1), c = std::cos(theta), s = std::sin(theta);
  // A plane of eq. 5.19 through the line, orthogonal to the interpretation plane: its
  // offset d_i = −m·p is nonzero whenever the line misses the camera centre.
  const Eigen::Vector3d m = l.direction.cross(l.normal);
  const double a = m.x(), b = m.y(), cc = m.z(), d = -m.dot(l.point);
  const double lambdaTheta = (a * s - b * c) / d;
  const double lambdaRho = (a * rho * c + b * rho * s + cc) / d;
  Matrix26d rows;  // eq. 5.26–5.27 before Θ
  rows << -lambdaTheta * c, -lambdaTheta * s, lambdaTheta * rho, rho * c, rho * s, 1.0,  //
      -lambdaRho * c, -lambdaRho * s, lambdaRho * rho, -(1.0 + rho * rho) * s,
      (1.0 + rho * rho) * c, 0.0;
  return rows * twistToCamera(cameraFromGripper);
}

}  // namespace hew::servo
