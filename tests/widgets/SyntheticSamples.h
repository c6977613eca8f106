#pragma once
// Synthetic eye-in-hand samples with a known gripperFromCamera and baseFromTarget, for the
// widget, render and headless tests and the GUI benchmark. A few samples can be corrupted
// (robot pose off by a rotation and a translation) so that the views have something to flag.

#include "camera/CameraIntrinsics.h"
#include "geometry/Rotation.h"
#include "handeye/HandEyeTypes.h"
#include "session/Session.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace hew::testdata {

using geometry::Rigid3;

inline Rigid3 trueGripperFromCamera() {
  return Rigid3(geometry::rotationFromRollPitchYaw({0.05, -0.08, 1.5}),
                Eigen::Vector3d(0.03, -0.05, 0.09));
}
inline Rigid3 trueBaseFromTarget() {
  return Rigid3(geometry::rotationFromRollPitchYaw({M_PI, 0.0, 0.2}),
                Eigen::Vector3d(0.55, 0.05, 0.0));
}

struct SyntheticOptions {
  int count = 15;
  unsigned seed = 7;
  double rotationNoiseDeg = 0.02;
  double translationNoiseMm = 0.1;
  std::vector<int> corrupted = {4, 11};  // indices whose robot pose is off by 1.5° and 6 mm
};

// Gripper poses on a sphere above the target, the camera looking at it (eye-in-hand).
inline std::vector<handeye::PoseSample> syntheticSamples(const SyntheticOptions& o = {}) {
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Rigid3 x = trueGripperFromCamera();
  const Rigid3 baseFromTarget = trueBaseFromTarget();
  const Eigen::Vector3d targetCentre = baseFromTarget * Eigen::Vector3d(0.1, 0.07, 0.0);
  std::vector<handeye::PoseSample> out;
  for (int i = 0; i < o.count; ++i) {
    // Camera position on a cap of radius 0.45 m around the target centre.
    const double az = 2.0 * M_PI * (i + 0.5 * u(rng)) / std::max(o.count, 1);
    const double el = (55.0 + 20.0 * u(rng)) * M_PI / 180.0;
    const Eigen::Vector3d eye =
        targetCentre + 0.45 * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                              std::cos(el) * std::sin(az), std::sin(el));
    const Eigen::Vector3d zc = (targetCentre - eye).normalized();
    Eigen::Vector3d xc = zc.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d yc = zc.cross(xc);
    Eigen::Matrix3d rc;
    rc << xc, yc, zc;
    // A roll about the optical axis varies the rotation axes of the motions.
    rc = rc * geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.6 * u(rng));
    const Rigid3 baseFromCamera(rc, eye);
    const Rigid3 baseFromGripper = baseFromCamera * x.inverse();
    Rigid3 cameraFromTarget = baseFromCamera.inverse() * baseFromTarget;
    // Noise on the camera's view.
    const Eigen::Vector3d dr =
        n01(rng) * Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    cameraFromTarget.rotation() =
        geometry::rotationFromRotationVector(dr * o.rotationNoiseDeg * M_PI / 180.0) *
        cameraFromTarget.rotation();
    cameraFromTarget.translation() +=
        Eigen::Vector3d(n01(rng), n01(rng), n01(rng)) * o.translationNoiseMm / 1000.0;
    handeye::PoseSample s;
    char id[16];
    std::snprintf(id, sizeof id, "s%02d", i + 1);
    s.id = id;
    s.baseFromGripper = baseFromGripper;
    s.cameraFromTarget = cameraFromTarget;
    for (int c : o.corrupted)
      if (c == i) {
        s.baseFromGripper.rotation() =
            geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 1, 0), 1.5 * M_PI / 180.0) *
            s.baseFromGripper.rotation();
        s.baseFromGripper.translation() += Eigen::Vector3d(0.006, -0.002, 0.003);
      }
    out.push_back(s);
  }
  return out;
}

// The same samples as a core session (given camera poses, no images), with a 640×480
// f = 600 px camera and the default 9×6 / 25 mm chessboard.
inline session::Session syntheticSession(const SyntheticOptions& o = {}) {
  session::Session s;
  s.target = targets::TargetSpec{};
  s.camera = session::CameraInfo{camera::nominalIntrinsics(), "given", 0.0};
  for (const auto& p : syntheticSamples(o)) {
    session::Sample x;
    x.id = p.id;
    x.baseFromGripper = p.baseFromGripper;
    x.state = session::SampleState::Detected;
    session::SamplePose pose;
    pose.cameraFromTarget = p.cameraFromTarget;
    pose.source = "given";
    x.pose = pose;
    s.samples.push_back(std::move(x));
  }
  return s;
}

// The CSV pose files of the solve command: id,tx,ty,tz,qx,qy,qz,qw.
inline bool writePoseCsv(const std::vector<handeye::PoseSample>& samples,
                         const std::string& robotPath, const std::string& cameraPath) {
  std::ofstream r(robotPath), c(cameraPath);
  if (!r || !c) return false;
  r << "id,tx,ty,tz,qx,qy,qz,qw\n";
  c << "id,tx,ty,tz,qx,qy,qz,qw\n";
  r.precision(12);
  c.precision(12);
  for (const auto& s : samples) {
    const Eigen::Vector4d qb = s.baseFromGripper.quaternionXyzw(),
                          qc = s.cameraFromTarget.quaternionXyzw();
    const Eigen::Vector3d tb = s.baseFromGripper.translation(),
                          tc = s.cameraFromTarget.translation();
    r << s.id << ',' << tb.x() << ',' << tb.y() << ',' << tb.z() << ',' << qb(0) << ',' << qb(1)
      << ',' << qb(2) << ',' << qb(3) << '\n';
    c << s.id << ',' << tc.x() << ',' << tc.y() << ',' << tc.z() << ',' << qc(0) << ',' << qc(1)
      << ',' << qc(2) << ',' << qc(3) << '\n';
  }
  return static_cast<bool>(r) && static_cast<bool>(c);
}

}  // namespace hew::testdata
