#include "study/OpenCvPeer.h"

#include "geometry/Rotation.h"

namespace hew::peer {

namespace {

bool toRigid(const cv::Mat& r, const cv::Mat& t, Rigid3* out) {
  if (r.rows != 3 || r.cols != 3 || t.total() != 3) return false;
  cv::Mat r64, t64;
  r.convertTo(r64, CV_64F);
  t.convertTo(t64, CV_64F);
  Eigen::Matrix3d re;
  Eigen::Vector3d te;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) re(i, j) = r64.at<double>(i, j);
    te(i) = t64.at<double>(i);
  }
  if (!re.allFinite() || !te.allFinite()) return false;
  *out = Rigid3(geometry::projectToRotation(re), te);
  return true;
}

}  // namespace

const std::vector<Named<cv::HandEyeCalibrationMethod>>& openCvHandEyeMethods() {
  static const std::vector<Named<cv::HandEyeCalibrationMethod>> methods = {
      {"opencv-tsai", cv::CALIB_HAND_EYE_TSAI},
      {"opencv-park", cv::CALIB_HAND_EYE_PARK},
      {"opencv-horaud", cv::CALIB_HAND_EYE_HORAUD},
      {"opencv-andreff", cv::CALIB_HAND_EYE_ANDREFF},
      {"opencv-daniilidis", cv::CALIB_HAND_EYE_DANIILIDIS}};
  return methods;
}

const std::vector<Named<cv::RobotWorldHandEyeCalibrationMethod>>& openCvRobotWorldMethods() {
  static const std::vector<Named<cv::RobotWorldHandEyeCalibrationMethod>> methods = {
      {"opencv-shah", cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH},
      {"opencv-li", cv::CALIB_ROBOT_WORLD_HAND_EYE_LI}};
  return methods;
}

cv::Mat toCvRotation(const Eigen::Matrix3d& r) {
  cv::Mat m(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.at<double>(i, j) = r(i, j);
  return m;
}

cv::Mat toCvVector(const Eigen::Vector3d& t) {
  cv::Mat m(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) m.at<double>(i) = t(i);
  return m;
}

HandEyeInput handEyeInput(const std::vector<handeye::PoseSample>& samples) {
  HandEyeInput in;
  for (const auto& s : samples) {
    in.rotationGripperToBase.push_back(toCvRotation(s.baseFromGripper.rotation()));
    in.translationGripperToBase.push_back(toCvVector(s.baseFromGripper.translation()));
    in.rotationTargetToCamera.push_back(toCvRotation(s.cameraFromTarget.rotation()));
    in.translationTargetToCamera.push_back(toCvVector(s.cameraFromTarget.translation()));
  }
  return in;
}

std::optional<Rigid3> solveHandEye(const HandEyeInput& in, cv::HandEyeCalibrationMethod method) {
  cv::Mat r, t;
  try {
    cv::calibrateHandEye(in.rotationGripperToBase, in.translationGripperToBase,
                         in.rotationTargetToCamera, in.translationTargetToCamera, r, t, method);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  Rigid3 gripperFromCamera;
  if (!toRigid(r, t, &gripperFromCamera)) return std::nullopt;
  return gripperFromCamera;
}

std::optional<Rigid3> solveHandEye(const std::vector<handeye::PoseSample>& samples,
                                   cv::HandEyeCalibrationMethod method) {
  return solveHandEye(handEyeInput(samples), method);
}

RobotWorldInput robotWorldInput(const std::vector<handeye::PoseSample>& samples) {
  RobotWorldInput in;
  for (const auto& s : samples) {
    const Rigid3 gripperFromBase = s.baseFromGripper.inverse();
    in.rotationWorldToCamera.push_back(toCvRotation(s.cameraFromTarget.rotation()));
    in.translationWorldToCamera.push_back(toCvVector(s.cameraFromTarget.translation()));
    in.rotationBaseToGripper.push_back(toCvRotation(gripperFromBase.rotation()));
    in.translationBaseToGripper.push_back(toCvVector(gripperFromBase.translation()));
  }
  return in;
}

std::optional<RobotWorldAnswer> solveRobotWorld(const RobotWorldInput& in,
                                                cv::RobotWorldHandEyeCalibrationMethod method) {
  cv::Mat rZ, tZ, rX, tX;
  try {
    cv::calibrateRobotWorldHandEye(in.rotationWorldToCamera, in.translationWorldToCamera,
                                   in.rotationBaseToGripper, in.translationBaseToGripper, rZ, tZ,
                                   rX, tX, method);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  RobotWorldAnswer answer;
  if (!toRigid(rX, tX, &answer.cameraFromGripper) || !toRigid(rZ, tZ, &answer.targetFromBase))
    return std::nullopt;
  return answer;
}

std::optional<RobotWorldAnswer> solveRobotWorld(const std::vector<handeye::PoseSample>& samples,
                                                cv::RobotWorldHandEyeCalibrationMethod method) {
  return solveRobotWorld(robotWorldInput(samples), method);
}

}  // namespace hew::peer
