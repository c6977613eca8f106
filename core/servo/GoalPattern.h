#pragma once
// The goal pattern s* of §5.5: by teaching (put the gripper at the goal, measure), from a
// model (project the gripper points at a desired pose; model errors become positioning
// errors), or by the robot/object alignment of §5.6 with an uncalibrated camera: a
// projective basis of 5 object points (P, eq. 5.35), the projection M estimated online from
// ≥ 6 object image points (eq. 5.36), and b_j = M P D B_j (eq. 5.37).

#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "pose/PinholeIntrinsics.h"
#include "servo/ServoRobot.h"

#include <Eigen/Core>

#include <vector>

namespace hew::servo {

// Teaching: what the sensor sees now, the gripper being at the goal.
Expected<std::vector<Eigen::Vector2d>> goalByTeaching(FeatureSensor& sensor);

// From a model: the pixels of pointsInGripper at goalCameraFromGripper.
Expected<std::vector<Eigen::Vector2d>> goalFromModel(
    const pose::PinholeIntrinsics& intrinsics, const geometry::Rigid3& goalCameraFromGripper,
    const std::vector<Eigen::Vector3d>& pointsInGripper);

// Eq. 5.35: P (4×4) with P A_i ∝ (0,0,0,1), (1,0,0,1), (0,1,0,1), (0,0,1,1), (1,1,1,1) for
// the first 5 object points (no 4 coplanar), normalised so that Σ p_ij = 1 (unit Frobenius
// norm when that sum is near 0).
Expected<Eigen::Matrix4d> projectiveBasis(const std::vector<Eigen::Vector3d>& pointsInObject);

// Eq. 5.36: M (3×4), a_i ∝ M A_i^p, by the DLT on ≥ 6 correspondences (pixels normalised
// for conditioning), unit Frobenius norm.
Expected<Eigen::Matrix<double, 3, 4>> projectionFromProjectiveBasis(
    const std::vector<Eigen::Vector4d>& projectivePoints,
    const std::vector<Eigen::Vector2d>& pixels);

struct AlignmentInput {
  std::vector<Eigen::Vector3d> pointsInObject;  // ≥ 6; the first 5 form the basis
  std::vector<Eigen::Vector2d> objectPixels;    // their images a_i, same order
  // D of §5.6, the "virtual link": where the gripper must be relative to the object
  // (object_from_gripper at the goal, e.g. a grasp). B_j^p = P D B_j.
  geometry::Rigid3 objectFromGripperAtGoal;
  std::vector<Eigen::Vector3d> pointsInGripper;  // B_j
};

struct AlignmentResult {
  std::vector<Eigen::Vector2d> goalPx;     // s* = (b_j), eq. 5.37
  Eigen::Matrix4d basisFromObject;         // P
  Eigen::Matrix<double, 3, 4> projection;  // M
  double objectResidualMaxPx = 0.0;        // max ‖a_i − M A_i^p‖ over the object points
};

// §5.6 offline and online steps together.
Expected<AlignmentResult> goalByAlignment(const AlignmentInput& input);

}  // namespace hew::servo
