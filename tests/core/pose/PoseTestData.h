#pragma once
// Synthetic scenes for the pose tests: a model, a known cameraFromObject, exact pixels.

#include "geometry/Rigid3.h"
#include "pose/PinholeIntrinsics.h"

#include <Eigen/Core>

#include <random>
#include <vector>

namespace hew::pose::test {

struct Scene {
  std::vector<Eigen::Vector3d> model;
  std::vector<Eigen::Vector2d> pixels;
  geometry::Rigid3 cameraFromObject;
  PinholeIntrinsics intrinsics;
};

PinholeIntrinsics testIntrinsics();
// Random rotation from three Euler angles in [0, 2π] (thesis section 4.10.1).
Eigen::Matrix3d randomEulerRotation(std::mt19937& rng);
// The model seen at `cameraFromObject`, pixels exact (noise 0) or with uniform noise.
Scene makeScene(const std::vector<Eigen::Vector3d>& model, const geometry::Rigid3& cameraFromObject,
                const PinholeIntrinsics& intrinsics, double uniformNoisePx = 0.0,
                std::mt19937* rng = nullptr);
std::vector<Eigen::Vector3d> cubeModel(double size);
std::vector<Eigen::Vector3d> tetrahedronModel(double size);
std::vector<Eigen::Vector3d> planarModel(int n, double size, std::mt19937& rng);
std::vector<Eigen::Vector3d> randomModel(int n, double size, std::mt19937& rng);
double rotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace hew::pose::test
