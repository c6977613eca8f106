#include "servo/Twist.h"

#include "geometry/Rotation.h"

namespace hew::servo {

Matrix6d twistToCamera(const geometry::Rigid3& cameraFromGripper) {
  const Eigen::Matrix3d& r = cameraFromGripper.rotation();
  const Eigen::Vector3d& t = cameraFromGripper.translation();
  Matrix6d theta = Matrix6d::Zero();
  theta.topLeftCorner<3, 3>() = r;
  // −R S(−Rᵀt) of eq. 5.8, written as the thesis prints it.
  theta.topRightCorner<3, 3>() = -r * geometry::skew(-r.transpose() * t);
  theta.bottomRightCorner<3, 3>() = r;
  return theta;
}

geometry::Rigid3 moveByTwist(const geometry::Rigid3& cameraFromGripper, const Twist& twistInGripper,
                             double periodS) {
  const Eigen::Vector3d omega = twistInGripper.tail<3>();
  const Eigen::Matrix3d rd = geometry::rotationFromRotationVector(omega * periodS);
  const geometry::Rigid3 increment(rd, twistInGripper.head<3>() * periodS);
  return cameraFromGripper * increment;
}

}  // namespace hew::servo
