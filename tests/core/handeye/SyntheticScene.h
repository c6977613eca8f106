#pragma once
// Synthetic eye-in-hand scenes with known truth for the hand-eye tests.
#include "geometry/Rotation.h"
#include "handeye/HandEyeTypes.h"

#include <random>
#include <vector>

namespace hew::synth {

inline geometry::Rigid3 randomRigid(std::mt19937& rng, double maxAngle, double translationScale) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, maxAngle);
  const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  return {geometry::rotationFromAxisAngle(axis, u(rng)),
          translationScale * Eigen::Vector3d(g(rng), g(rng), g(rng))};
}

struct Scene {
  geometry::Rigid3 gripperFromCamera;  // X⁻¹
  geometry::Rigid3 baseFromTarget;     // Z (fixed target)
  std::vector<handeye::PoseSample> samples;
};

// n samples; camera poses with rotations up to maxAngle about random axes.
inline Scene makeScene(std::mt19937& rng, int n, const geometry::Rigid3& gripperFromCamera,
                       double maxAngle = 3.14159265358979) {
  Scene s;
  s.gripperFromCamera = gripperFromCamera;
  s.baseFromTarget = randomRigid(rng, 3.14159, 0.5);
  for (int i = 0; i < n; ++i) {
    geometry::Rigid3 cameraFromTarget = randomRigid(rng, maxAngle, 0.2);
    cameraFromTarget.translation().z() += 0.6;
    // baseFromGripper = baseFromTarget · targetFromCamera · cameraFromGripper
    const geometry::Rigid3 baseFromGripper =
        s.baseFromTarget * cameraFromTarget.inverse() * gripperFromCamera.inverse();
    s.samples.push_back({"s" + std::to_string(i + 1), baseFromGripper, cameraFromTarget});
  }
  return s;
}

inline double rotationErrorDeg(const geometry::Rigid3& a, const geometry::Rigid3& b) {
  return geometry::angleBetween(a.rotation(), b.rotation()) * 180.0 / 3.14159265358979323846;
}
inline double translationError(const geometry::Rigid3& a, const geometry::Rigid3& b) {
  return (a.translation() - b.translation()).norm();
}

}  // namespace hew::synth
