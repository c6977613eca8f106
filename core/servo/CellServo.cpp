#include "servo/CellServo.h"

#include "session/SessionJson.h"

#include <algorithm>

namespace hew::servo {

Status CellArm::applyTwist(const Twist& twistInGripper, double periodS) {
  if (!twistInGripper.allFinite() || !(periodS > 0))
    return Status::invalidInput("cell arm: the twist is not finite or the period is not > 0");
  auto now = cell_.robot().currentPose();  // the reported (commanded) pose, as encoders give it
  if (!now) return now.status();
  // §5.7's incremental move, on the base side: B_{k+1} = B_k [R_d, V t_e].
  return cell_.moveTo(moveByTwist(now->baseFromGripper, twistInGripper, periodS));
}

Expected<std::vector<Eigen::Vector2d>> CellPointCamera::measure() {
  auto cameraFromTarget = session::rigidFromJson16(cell_.truthSample("servo")["camera_from_target"],
                                                   "camera_from_target");
  if (!cameraFromTarget) return cameraFromTarget.status();
  const pose::PinholeIntrinsics k = cellIntrinsics(cell_);
  std::vector<Eigen::Vector2d> px;
  for (const auto& p : pointsInTarget_) {
    const Eigen::Vector3d q = *cameraFromTarget * p;
    if (!(q.z() > 0)) return Status::degenerate("cell camera: a target point is behind the camera");
    px.push_back(pose::projectToPixel(k, q));
  }
  return px;
}

pose::PinholeIntrinsics cellIntrinsics(const acquisition::SimulatedCell& cell) {
  const auto& c = cell.intrinsics();
  pose::PinholeIntrinsics k;
  k.fx = c.fx, k.fy = c.fy, k.cx = c.cx, k.cy = c.cy;
  return k;
}

std::vector<Eigen::Vector3d> cellPointsInGripper(
    const acquisition::SimulatedCell& cell, const std::vector<Eigen::Vector3d>& pointsInTarget) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : pointsInTarget)
    out.push_back(cell.options().world * p);  // gripper_from_target
  return out;
}

std::vector<Eigen::Vector3d> cellOuterCorners(const acquisition::SimulatedCell& cell) {
  const auto& pts = cell.layout().points;
  if (pts.empty()) return {};
  // Extremes of x + y and x − y: the four corners of a rectangular grid.
  auto by = [&](auto key) {
    return *std::max_element(pts.begin(), pts.end(),
                             [&](const auto& a, const auto& b) { return key(a) < key(b); });
  };
  return {by([](const Eigen::Vector3d& p) { return -p.x() - p.y(); }),
          by([](const Eigen::Vector3d& p) { return p.x() - p.y(); }),
          by([](const Eigen::Vector3d& p) { return p.x() + p.y(); }),
          by([](const Eigen::Vector3d& p) { return -p.x() + p.y(); })};
}

}  // namespace hew::servo
