#include "PoseTestData.h"

#include "geometry/Rotation.h"
#include "pose/detail/PoseStudyScenes.h"

#include <cmath>

namespace hew::pose::test {

PinholeIntrinsics testIntrinsics() {
  PinholeIntrinsics k;
  k.fx = 800.0;
  k.fy = 780.0;
  k.cx = 320.0;
  k.cy = 240.0;
  return k;
}

// The study's Euler draw (section 4.10.1), so that tests and study sample alike.
Eigen::Matrix3d randomEulerRotation(std::mt19937& rng) { return detail::study::eulerRotation(rng); }

Scene makeScene(const std::vector<Eigen::Vector3d>& model, const geometry::Rigid3& pose,
                const PinholeIntrinsics& k, double noise, std::mt19937* rng) {
  Scene s;
  s.model = model;
  s.cameraFromObject = pose;
  s.intrinsics = k;
  std::uniform_real_distribution<double> u(-noise, noise);
  for (const Eigen::Vector3d& p : model) {
    Eigen::Vector2d px = projectToPixel(k, pose * p);
    if (noise > 0.0 && rng) px += Eigen::Vector2d(u(*rng), u(*rng));
    s.pixels.push_back(px);
  }
  return s;
}

std::vector<Eigen::Vector3d> cubeModel(double a) {
  std::vector<Eigen::Vector3d> m;
  for (int i = 0; i < 8; ++i) m.emplace_back(a * (i & 1), a * ((i >> 1) & 1), a * ((i >> 2) & 1));
  return m;
}

std::vector<Eigen::Vector3d> tetrahedronModel(double a) {
  return {Eigen::Vector3d::Zero(), Eigen::Vector3d(a, 0, 0), Eigen::Vector3d(0, a, 0),
          Eigen::Vector3d(0, 0, a)};
}

std::vector<Eigen::Vector3d> planarModel(int n, double size, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.5 * size, 0.5 * size);
  std::vector<Eigen::Vector3d> m;
  for (int i = 0; i < n; ++i) m.emplace_back(u(rng), u(rng), 0.0);
  return m;
}

std::vector<Eigen::Vector3d> randomModel(int n, double size, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.5 * size, 0.5 * size);
  std::vector<Eigen::Vector3d> m;
  for (int i = 0; i < n; ++i) m.emplace_back(u(rng), u(rng), u(rng));
  return m;
}

double rotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return geometry::angleBetween(a, b) * 180.0 / M_PI;
}

}  // namespace hew::pose::test
