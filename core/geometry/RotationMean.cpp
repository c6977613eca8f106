#include "geometry/RotationMean.h"

#include "geometry/Rotation.h"

namespace hew::geometry {

Eigen::Matrix3d chordalMean(const std::vector<Eigen::Matrix3d>& rotations) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const auto& r : rotations) sum += r;
  if (rotations.empty()) return Eigen::Matrix3d::Identity();
  return projectToRotation(sum);
}

Rigid3 meanTransform(const std::vector<Rigid3>& transforms) {
  std::vector<Eigen::Matrix3d> rs;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const auto& x : transforms) {
    rs.push_back(x.rotation());
    t += x.translation();
  }
  if (!transforms.empty()) t /= static_cast<double>(transforms.size());
  return {chordalMean(rs), t};
}

}  // namespace hew::geometry
