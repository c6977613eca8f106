#pragma once
// Noise and random rotations shared by the thesis' simulation studies (section 2.8's
// "ratio": uniform in [−D/2, D/2] or Gaussian with 2σ = D).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <random>

namespace hew::cli::study {

inline constexpr double kPi = 3.14159265358979323846;

struct Noise {
  bool gaussian = false;
  double level = 0.0;  // D
  double draw(std::mt19937& rng) const {
    if (level == 0.0) return 0.0;
    if (gaussian) return std::normal_distribution<double>(0.0, 0.5 * level)(rng);
    return std::uniform_real_distribution<double>(-0.5 * level, 0.5 * level)(rng);
  }
  Eigen::Vector3d vec(std::mt19937& rng) const { return {draw(rng), draw(rng), draw(rng)}; }
};

// A rotation uniformly distributed on SO(3) (normalised Gaussian quaternion).
inline Eigen::Matrix3d haarRotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::Vector4d q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).toRotationMatrix();
}

inline Eigen::Vector3d randomDirection(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

}  // namespace hew::cli::study
