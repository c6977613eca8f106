#pragma once
// The synthetic objects, views and image noise of the pose study (internal to PoseStudy.cpp):
// thesis sections 4.10.1 (tetrahedron, cube, Euler rotations, noise models) and 4.10.2
// (planes seen from an elevation and an azimuth, fig. 4.17).

#include "geometry/Rigid3.h"
#include "pose/PinholeIntrinsics.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace hew::pose::detail::study {

constexpr double kSize = 0.1;  // 10 cm, the characteristic size of every object

struct ObjectModel {
  const char* name;
  std::vector<Eigen::Vector3d> points;
};

// Three orthogonal 10 cm edges; the corner, point 0, is the thesis' reference point.
inline ObjectModel tetrahedron() {
  return {"tetrahedron", {Eigen::Vector3d::Zero(), {kSize, 0, 0}, {0, kSize, 0}, {0, 0, kSize}}};
}

inline ObjectModel cube() {
  ObjectModel m{"cube", {}};
  for (int i = 0; i < 8; ++i)
    m.points.emplace_back(kSize * (i & 1), kSize * ((i >> 1) & 1), kSize * ((i >> 2) & 1));
  return m;
}

// Tab. 4.1 analogue: 11 vertices of a 10 cm cube with a gabled roof and a chimney; the first
// 4 are the tetrahedron, so that every prefix of n ≥ 4 points is non-coplanar.
inline std::vector<Eigen::Vector3d> houseModel() {
  const double s = kSize;
  return {{0, 0, 0},
          {s, 0, 0},
          {0, s, 0},
          {0, 0, s},
          {s, s, 0},
          {s, 0, s},
          {0, s, s},
          {s, s, s},
          {s / 2, 0, 1.5 * s},
          {s / 2, s, 1.5 * s},
          {0.8 * s, 0.7 * s, 1.8 * s}};
}

// Fig. 4.18: 8 coplanar points in a 10 cm square; point 0, the origin, is P_0.
inline std::vector<Eigen::Vector3d> planeOfEight() {
  return {{0, 0, 0},        {-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0.05, 0.05, 0},
          {-0.05, 0.05, 0}, {0.05, 0.0, 0},    {0.0, 0.05, 0},   {-0.05, 0.0, 0}};
}

// Fig. 4.19, Tab. 4.2–4.3: the 4 corners of a 10 cm square; point 0 is the origin.
inline std::vector<Eigen::Vector3d> squareOfFour() {
  return {{0, 0, 0}, {kSize, 0, 0}, {kSize, kSize, 0}, {0, kSize, 0}};
}

// Section 4.10.1: three Euler angles uniform in [0, 2π].
inline Eigen::Matrix3d eulerRotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  const double a = angle(rng), b = angle(rng), c = angle(rng);
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// A camera `distance` from `target` at elevation/azimuth as in fig. 4.17, looking at it.
inline geometry::Rigid3 viewOfPlane(double distance, double elevation, double azimuth,
                                    const Eigen::Vector3d& target = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d centre =
      target + distance * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                          std::cos(elevation) * std::sin(azimuth),
                                          std::sin(elevation));
  const Eigen::Vector3d zc = (target - centre).normalized();
  const Eigen::Vector3d xc(-std::sin(azimuth), std::cos(azimuth), 0.0);  // horizontal
  const Eigen::Vector3d yc = zc.cross(xc);
  Eigen::Matrix3d objectFromCameraRotation;
  objectFromCameraRotation << xc, yc, zc;
  return geometry::Rigid3(objectFromCameraRotation, centre).inverse();
}

struct NoiseModel {
  const char* name;
  double gaussianPx, uniformPx, centreFraction, focalFraction;
};

inline constexpr NoiseModel kNoiseModels[] = {
    {"gauss-1px", 1.0, 0.0, 0.0, 0.0},                     // fig. 4.12, 4.13
    {"uniform-0.5px", 0.0, 0.5, 0.0, 0.0},                 // baseline of fig. 4.14c
    {"centre-15pct", 0.0, 0.0, 0.15, 0.0},                 // fig. 4.14a
    {"focal-10pct", 0.0, 0.0, 0.0, 0.10},                  // fig. 4.14b
    {"uniform-0.5px+centre-15pct", 0.0, 0.5, 0.15, 0.0},   // fig. 4.14c
    {"uniform-1px+all-intrinsics", 0.0, 1.0, 0.15, 0.10},  // fig. 4.14d
};

inline PinholeIntrinsics nominalIntrinsics() {
  PinholeIntrinsics k;
  k.fx = k.fy = 800.0;
  k.cx = k.cy = 256.0;
  return k;
}

struct Scene {
  std::vector<Eigen::Vector3d> model;
  std::vector<Eigen::Vector2d> pixels;  // seen with the nominal intrinsics, plus noise
  PinholeIntrinsics intrinsics;         // as the pose methods are told them (perturbed)
};

// The model's image at `truth` with the image noise, and the intrinsics perturbed by the
// calibration noise of `noise` (section 4.10.1, fig. 4.14).
inline Scene noisyScene(const std::vector<Eigen::Vector3d>& model, const geometry::Rigid3& truth,
                        const NoiseModel& noise, std::mt19937& rng) {
  Scene s{model, {}, nominalIntrinsics()};
  std::normal_distribution<double> g(0.0, noise.gaussianPx > 0 ? noise.gaussianPx : 1.0);
  std::uniform_real_distribution<double> u(-noise.uniformPx, noise.uniformPx);
  for (const Eigen::Vector3d& p : model) {
    Eigen::Vector2d q = projectToPixel(s.intrinsics, truth * p);
    if (noise.gaussianPx > 0) q += Eigen::Vector2d(g(rng), g(rng));
    if (noise.uniformPx > 0) q += Eigen::Vector2d(u(rng), u(rng));
    s.pixels.push_back(q);
  }
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  if (noise.centreFraction > 0) {
    s.intrinsics.cx *= 1.0 + noise.centreFraction * unit(rng);
    s.intrinsics.cy *= 1.0 + noise.centreFraction * unit(rng);
  }
  if (noise.focalFraction > 0) {
    s.intrinsics.fx *= 1.0 + noise.focalFraction * unit(rng);
    s.intrinsics.fy *= 1.0 + noise.focalFraction * unit(rng);
  }
  return s;
}

}  // namespace hew::pose::detail::study
