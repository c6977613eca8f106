#include "selfcalib/SyntheticScene.h"

#include "geometry/LookAt.h"
#include "geometry/Rotation.h"

#include <cmath>

namespace hew::selfcalib {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The grid in the base frame: table plane z = 0, centre (0.6, 0, 0); depths raise it along z.
std::vector<Eigen::Vector3d> gridInBase(int depths) {
  std::vector<Eigen::Vector3d> out;
  const double cellX = 0.200 / 5.0, cellY = 0.300 / 9.0, sqX = 0.030, sqY = 0.025;
  for (int depth = 0; depth < depths; ++depth)
    for (int r = 0; r < 9; ++r)
      for (int c = 0; c < 5; ++c) {
        if ((r * 5 + c) % 2 != 0) continue;  // 23 black squares of a 5 × 9 checker
        const double cx = 0.6 - 0.1 + (c + 0.5) * cellX, cy = -0.15 + (r + 0.5) * cellY;
        for (int k = 0; k < 4; ++k)
          out.emplace_back(cx + ((k & 1) ? 0.5 : -0.5) * sqX, cy + ((k & 2) ? 0.5 : -0.5) * sqY,
                           0.0125 * depth);
      }
  return out;
}

std::vector<geometry::Rigid3> cameraPoses(const SceneOptions& o, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d centre(0.6, 0.0, 0.025);
  std::vector<geometry::Rigid3> out;
  for (int i = 0; i < o.positions; ++i) {
    const double a = static_cast<double>(i) / std::max(1, o.positions - 1);
    if (o.motions == SceneMotions::ParallelAxes) {
      // Camera looking straight down, rotated about the vertical, moved horizontally.
      const Eigen::Vector3d eye = centre + Eigen::Vector3d(0.03 * u(rng), 0.03 * u(rng), 1.0);
      out.push_back(geometry::worldFromCameraLookingAt(eye, eye - Eigen::Vector3d(0, 0, 1),
                                                       (-40.0 + 80.0 * a) * kDeg));
      continue;
    }
    // Tilt 8–25° from the vertical in a direction that turns with i, roll ±35°.
    const double tilt = (8.0 + 17.0 * std::abs(u(rng))) * kDeg,
                 azimuth = (360.0 * a + 20.0 * u(rng)) * kDeg;
    const double distance =
        o.motions == SceneMotions::Spherical ? 1.0 : 0.9 + 0.2 * a + 0.03 * u(rng);
    const Eigen::Vector3d dir(std::sin(tilt) * std::cos(azimuth),
                              std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
    const double roll = (o.motions == SceneMotions::Spherical ? 25.0 : 35.0) * u(rng) * kDeg;
    out.push_back(geometry::worldFromCameraLookingAt(centre + distance * dir, centre, roll));
  }
  return out;
}

}  // namespace

Intrinsics5 tab31Intrinsics() { return {-2080.0, 1415.0, 0.0, 260.0, 222.0}; }
Intrinsics5 tab31Initialisation() { return {-1700.0, 1000.0, 0.0, 256.0, 256.0}; }

geometry::Rigid3 tab31CameraFromGripper() {
  Eigen::Matrix3d r;
  r << -0.9964, -0.0752, 0.0398, 0.0681, -0.9852, -0.1569, 0.0510, -0.1536, 0.9868;
  return {geometry::projectToRotation(r), Eigen::Vector3d(-0.0132, 0.0642, 0.0392)};
}

SyntheticScene makeScene(const SceneOptions& o) {
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  SyntheticScene s;
  s.intrinsics = tab31Intrinsics();
  s.cameraFromGripper = tab31CameraFromGripper();
  const std::vector<Eigen::Vector3d> grid = gridInBase(o.planar ? 1 : 5);
  const std::vector<geometry::Rigid3> baseFromCamera = cameraPoses(o, rng);
  for (const auto& c : baseFromCamera) s.baseFromGripper.push_back(c * s.cameraFromGripper);
  s.gripperMotions = gripperMotionsFromFirst(s.baseFromGripper);
  s.tracks.imageCount = o.positions;
  const geometry::Rigid3 gripper1FromBase = s.baseFromGripper.front().inverse();
  for (const auto& pBase : grid) {
    Track t;
    const Eigen::Vector3d p1 = gripper1FromBase * pBase;
    for (int i = 0; i < o.positions; ++i) {
      const Eigen::Vector3d h =
          s.intrinsics.matrix() *
          (s.cameraFromGripper * (s.gripperMotions[static_cast<size_t>(i)] * p1));
      if (h.z() <= 0) continue;
      Eigen::Vector2d px = h.head<2>() / h.z();
      if (px.x() < 0 || px.y() < 0 || px.x() > s.width - 1 || px.y() > s.height - 1) continue;
      px += o.noisePx * Eigen::Vector2d(noise(rng), noise(rng));
      t.images.push_back(i);
      t.pixels.push_back(px);
    }
    if (t.images.size() < 2) continue;
    s.tracks.tracks.push_back(t);
    s.pointsInGripper1.push_back(p1);
  }
  return s;
}

ProjectiveReconstruction exactProjective(const SyntheticScene& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix4d h;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) h(r, c) = u(rng) + (r == c ? 2.0 : 0.0);
  ProjectiveReconstruction out;
  Matrix34 m = s.intrinsics.matrix() * s.cameraFromGripper.matrix().topRows<3>();
  for (const auto& b : s.gripperMotions)
    out.cameras.push_back(m * b.matrix() * h);  // N_i = M B_1i H
  const Eigen::Matrix4d hInv = h.inverse();
  for (const auto& p : s.pointsInGripper1)
    out.points.push_back(hInv * p.homogeneous());  // S_j = H⁻¹ P_j
  return out;
}

geometry::Rigid3 perturb(const geometry::Rigid3& x, double angleDeg, double translationM,
                         std::mt19937& rng) {
  std::normal_distribution<double> g;
  const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  return {geometry::rotationFromAxisAngle(axis, angleDeg * kDeg) * x.rotation(),
          x.translation() + translationM * dir};
}

}  // namespace hew::selfcalib
