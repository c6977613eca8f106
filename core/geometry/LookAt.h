#pragma once
// The pose of a camera at `eye` whose optical axis (z) points at `target`, for synthetic
// scenes: world_from_camera, x ⟂ the world's y axis (x = y_world × z, or the world's x when
// the camera looks along y), then rolled by `roll` (rad) about the optical axis.

#include "geometry/Rigid3.h"
#include "geometry/Rotation.h"

#include <Eigen/Geometry>

namespace hew::geometry {

inline Rigid3 worldFromCameraLookingAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                       double roll) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z);
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r;
  r << x, y, z;
  return {r * rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), roll), eye};
}

}  // namespace hew::geometry
