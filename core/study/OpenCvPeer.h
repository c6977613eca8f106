#pragma once
// The peer, once: OpenCV's calibrateHandEye and calibrateRobotWorldHandEye on our samples,
// their answers in our frames. Used by the studies, the claim tests and the benchmarks so
// that every comparison feeds OpenCV the same way.
//
// OpenCV's names against ours (eye-in-hand):
//   calibrateHandEye         R_gripper2base, t_gripper2base = baseFromGripper
//                            R_target2cam,  t_target2cam    = cameraFromTarget
//                            → R_cam2gripper, t_cam2gripper = gripperFromCamera
//   calibrateRobotWorldHandEye  R_world2cam = cameraFromTarget, R_base2gripper = gripperFromBase
//                            → R_base2world = targetFromBase (Z), R_gripper2cam = cameraFromGripper
//                            (X)

#include "geometry/Rigid3.h"
#include "handeye/HandEyeTypes.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hew::peer {

using geometry::Rigid3;

template <typename Enum>
struct Named {
  std::string name;  // "opencv-tsai", …
  Enum method;
};

// Tsai, Park, Horaud, Andreff, Daniilidis; Shah, Li.
const std::vector<Named<cv::HandEyeCalibrationMethod>>& openCvHandEyeMethods();
const std::vector<Named<cv::RobotWorldHandEyeCalibrationMethod>>& openCvRobotWorldMethods();

cv::Mat toCvRotation(const Eigen::Matrix3d& r);
cv::Mat toCvVector(const Eigen::Vector3d& t);

// The inputs of calibrateHandEye, converted once (the benchmarks time the solve only).
struct HandEyeInput {
  std::vector<cv::Mat> rotationGripperToBase, translationGripperToBase;
  std::vector<cv::Mat> rotationTargetToCamera, translationTargetToCamera;
};
HandEyeInput handEyeInput(const std::vector<handeye::PoseSample>& samples);

// gripperFromCamera; nothing when OpenCV throws or returns non-finite values.
std::optional<Rigid3> solveHandEye(const HandEyeInput& input, cv::HandEyeCalibrationMethod method);
std::optional<Rigid3> solveHandEye(const std::vector<handeye::PoseSample>& samples,
                                   cv::HandEyeCalibrationMethod method);

struct RobotWorldInput {
  std::vector<cv::Mat> rotationWorldToCamera, translationWorldToCamera;
  std::vector<cv::Mat> rotationBaseToGripper, translationBaseToGripper;
};
RobotWorldInput robotWorldInput(const std::vector<handeye::PoseSample>& samples);

struct RobotWorldAnswer {
  Rigid3 cameraFromGripper;  // X
  Rigid3 targetFromBase;     // Z (OpenCV's base2world, the target being the world)
};
std::optional<RobotWorldAnswer> solveRobotWorld(const RobotWorldInput& input,
                                                cv::RobotWorldHandEyeCalibrationMethod method);
std::optional<RobotWorldAnswer> solveRobotWorld(const std::vector<handeye::PoseSample>& samples,
                                                cv::RobotWorldHandEyeCalibrationMethod method);

}  // namespace hew::peer
