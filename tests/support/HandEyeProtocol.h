#pragma once
// The synthetic protocol of issue 12, in the style of OpenCV's own hand-eye test generator:
// a random hand-eye transform and target, robot poses rotating 10–50° about random axes, and
// noise on both measured poses of every sample (rotation vector N(0, σ_r²) per axis,
// translation N(0, σ_t²) per axis; robot rotation error in the gripper frame, camera rotation
// error in the camera frame); OpenCV on the same data through core/study/OpenCvPeer.h.
#include "geometry/Rotation.h"
#include "handeye/HandEyeTypes.h"
#include "study/OpenCvPeer.h"

#include <opencv2/calib3d.hpp>

#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace hew::protocol {

using geometry::Rigid3;

struct Scene {
  Rigid3 gripperFromCamera, baseFromTarget;
  std::vector<handeye::PoseSample> samples;  // measured (noisy)
};

inline Rigid3 randomPose(std::mt19937& rng, double minAngle, double maxAngle, double minT,
                         double maxT) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> angle(minAngle, maxAngle), t(minT, maxT);
  std::bernoulli_distribution sign;
  const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  Eigen::Vector3d tr;
  for (int k = 0; k < 3; ++k) tr(k) = (sign(rng) ? 1.0 : -1.0) * t(rng);
  return {geometry::rotationFromAxisAngle(axis, angle(rng)), tr};
}

// Eye-in-hand; sigmaRotation in rad, sigmaTranslation in m.
inline Scene makeScene(unsigned seed, int n, double sigmaRotation, double sigmaTranslation) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  Scene s;
  s.gripperFromCamera = randomPose(rng, 10 * kDeg, 50 * kDeg, 0.05, 0.2);
  s.baseFromTarget = randomPose(rng, 10 * kDeg, 170 * kDeg, 0.2, 0.8);
  auto noise = [&](double sigma) {
    return Eigen::Vector3d(sigma * g(rng), sigma * g(rng), sigma * g(rng));
  };
  for (int i = 0; i < n; ++i) {
    const Rigid3 baseFromGripper = randomPose(rng, 10 * kDeg, 50 * kDeg, 0.1, 0.5);
    const Rigid3 cameraFromTarget =
        (baseFromGripper * s.gripperFromCamera).inverse() * s.baseFromTarget;
    const Rigid3 robot(
        baseFromGripper.rotation() * geometry::rotationFromRotationVector(noise(sigmaRotation)),
        baseFromGripper.translation() + noise(sigmaTranslation));
    const Rigid3 camera(
        geometry::rotationFromRotationVector(noise(sigmaRotation)) * cameraFromTarget.rotation(),
        cameraFromTarget.translation() + noise(sigmaTranslation));
    s.samples.push_back({"s" + std::to_string(i + 1), robot, camera});
  }
  return s;
}

// The peer, through the one adapter (core/study/OpenCvPeer.h).
inline const std::vector<peer::Named<cv::HandEyeCalibrationMethod>>& openCvMethods() {
  return peer::openCvHandEyeMethods();
}

// OpenCV's gripper_from_camera for eye-in-hand samples; nothing when it fails.
inline std::optional<Rigid3> openCvHandEye(const std::vector<handeye::PoseSample>& samples,
                                           cv::HandEyeCalibrationMethod method) {
  return peer::solveHandEye(samples, method);
}

}  // namespace hew::protocol
