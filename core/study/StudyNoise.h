#pragma once
// Noise and random rotations shared by the thesis' simulation studies (section 2.8's
// "ratio": uniform in [−D/2, D/2] or Gaussian with 2σ = D, fig. 2.7).

#include "geometry/Rigid3.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <random>

namespace hew::study {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;

struct Noise {
  bool gaussian = false;
  double level = 0.0;  // D (or 2σ), as a fraction of the nominal amplitude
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

// The generator of one study case: every case has its own stream, so that a case gives the
// same numbers whether it runs alone (a claim test), in any order or on any thread.
inline std::mt19937 caseGenerator(std::uint32_t seed, std::uint32_t caseIndex) {
  std::seed_seq seq{seed, caseIndex, 0x5eedu};
  return std::mt19937(seq);
}

}  // namespace hew::study
