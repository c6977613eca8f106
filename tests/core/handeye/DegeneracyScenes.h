#pragma once
// Noisy eye-in-hand scenes whose motions do not determine X well (review D3): rotations all
// about one axis (SCARA, turntable), about two axes a few degrees apart, chains of small
// steps; and good two-axis scenes as a control. The generator follows
// ../shared/reviews/repro/rigid.py: X and the target at random, robot translations in a
// 0.4 × 0.6 × 0.4 m box, each measured pose rotated by a Gaussian rotation vector (σ per
// axis) and translated by Gaussian noise.
#include "geometry/Rotation.h"
#include "handeye/HandEyeTypes.h"

#include <cmath>
#include <random>
#include <vector>

namespace hew::degeneracy {

using geometry::Rigid3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

enum class SceneClass { OneAxis, NearlyParallel, SmallAngles, GoodTwoAxes };

inline Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> a(0.0, kPi);
  return geometry::rotationFromAxisAngle(randomUnit(rng), a(rng));
}

// A unit vector at `angle` from `axis`, in a random direction around it.
inline Eigen::Vector3d tilted(std::mt19937& rng, const Eigen::Vector3d& axis, double angle) {
  const Eigen::Vector3d perp = axis.cross(randomUnit(rng)).normalized();
  return (std::cos(angle) * axis + std::sin(angle) * perp).normalized();
}

inline Rigid3 perturbed(const Rigid3& t, std::mt19937& rng, double rotSigmaRad, double trSigmaM) {
  std::normal_distribution<double> g;
  const Eigen::Vector3d w(g(rng) * rotSigmaRad, g(rng) * rotSigmaRad, g(rng) * rotSigmaRad);
  const Eigen::Matrix3d d = w.norm() > 0.0
                                ? geometry::rotationFromAxisAngle(w.normalized(), w.norm())
                                : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d n(g(rng) * trSigmaM, g(rng) * trSigmaM, g(rng) * trSigmaM);
  return Rigid3(d * t.rotation(), t.translation() + n);
}

// The robot rotations (base_from_gripper) of one scene of class c.
// smallSteps (one axis): every odd pose 0.5–2° from the one before it.
inline std::vector<Eigen::Matrix3d> robotRotations(std::mt19937& rng, SceneClass c, int n,
                                                   bool smallSteps = false) {
  std::uniform_real_distribution<double> full(-kPi, kPi), u(0.0, 1.0);
  std::vector<Eigen::Matrix3d> out;
  const Eigen::Vector3d a = randomUnit(rng);
  const Eigen::Vector3d b =
      c == SceneClass::NearlyParallel ? tilted(rng, a, (3.0 + 3.0 * u(rng)) * kDeg)
      : c == SceneClass::GoodTwoAxes  ? tilted(rng, a, (30.0 + 60.0 * u(rng)) * kDeg)
                                      : a;
  const Eigen::Matrix3d start = randomRotation(rng);
  Eigen::Matrix3d chain = start;
  double previous = 0.0;
  for (int i = 0; i < n; ++i) {
    switch (c) {
      case SceneClass::OneAxis:
        previous = smallSteps && i % 2 == 1 ? previous + (0.5 + 1.5 * u(rng)) * kDeg : full(rng);
        out.push_back(geometry::rotationFromAxisAngle(a, previous) * start);
        break;
      case SceneClass::NearlyParallel:
      case SceneClass::GoodTwoAxes:
        out.push_back(geometry::rotationFromAxisAngle(i % 2 == 0 ? a : b, full(rng)) * start);
        break;
      case SceneClass::SmallAngles:
        if (i > 0)
          chain =
              chain * geometry::rotationFromAxisAngle(randomUnit(rng), (0.1 + 0.9 * u(rng)) * kDeg);
        out.push_back(chain);
        break;
    }
  }
  return out;
}

struct Scene {
  Rigid3 gripperFromCamera;  // X⁻¹, the truth
  std::vector<handeye::PoseSample> samples;
};

inline Scene makeScene(std::mt19937& rng, SceneClass c, int n, double rotSigmaDeg, double trSigmaM,
                       bool smallSteps = false) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene s;
  s.gripperFromCamera =
      Rigid3(randomRotation(rng),
             Eigen::Vector3d(0.2 * u(rng) - 0.1, 0.2 * u(rng) - 0.1, 0.02 + 0.13 * u(rng)));
  const Rigid3 baseFromTarget(
      randomRotation(rng),
      Eigen::Vector3d(0.3 + 0.4 * u(rng), 0.6 * u(rng) - 0.3, 0.2 * u(rng) - 0.1));
  const auto rotations = robotRotations(rng, c, n, smallSteps);
  for (int i = 0; i < n; ++i) {
    const Rigid3 baseFromGripper(
        rotations[static_cast<size_t>(i)],
        Eigen::Vector3d(0.2 + 0.4 * u(rng), 0.6 * u(rng) - 0.3, 0.2 + 0.4 * u(rng)));
    const Rigid3 cameraFromTarget =
        (baseFromGripper * s.gripperFromCamera).inverse() * baseFromTarget;
    s.samples.push_back({"s" + std::to_string(i),
                         perturbed(baseFromGripper, rng, rotSigmaDeg * kDeg, trSigmaM),
                         perturbed(cameraFromTarget, rng, rotSigmaDeg * kDeg, trSigmaM)});
  }
  return s;
}

inline double rotationErrorDeg(const Rigid3& a, const Rigid3& b) {
  return geometry::angleBetween(a.rotation(), b.rotation()) / kDeg;
}

}  // namespace hew::degeneracy
