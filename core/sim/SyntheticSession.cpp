#include "sim/SyntheticSession.h"

#include "geometry/Rotation.h"
#include "session/PoseCsv.h"
#include "session/SessionJson.h"
#include "targets/TargetLayout.h"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>

namespace hew::sim {

namespace {

geometry::Rigid3 lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up, double rollRad) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = up.cross(z);
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX().cross(z);
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d rtc;  // target_from_camera rotation: camera axes in the target frame
  rtc.col(0) = x;
  rtc.col(1) = y;
  rtc.col(2) = z;
  rtc = rtc * geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), rollRad);
  return geometry::Rigid3(rtc, eye).inverse();  // camera_from_target
}

}  // namespace

bool SyntheticSessionOptions::check(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!target.check(why)) return false;
  if (!camera.check(why)) return false;
  if (camera.width <= 0 || camera.height <= 0) return fail("synthetic camera needs an image size");
  if (!render.check(why)) return false;
  if (samples < 3 || samples > 500) return fail("samples must be 3..500");
  if (!(minTiltDeg >= 0 && maxTiltDeg >= minTiltDeg && maxTiltDeg < 80))
    return fail("tilt range must be within [0, 80) deg");
  if (!(robotNoiseDeg >= 0 && robotNoiseM >= 0)) return fail("robot noise must be >= 0");
  if (minDistanceM < 0 || maxDistanceM < minDistanceM) return fail("distance range is invalid");
  if (!handEye.allFinite() || !world.allFinite()) return fail("truth transforms must be finite");
  return true;
}

SyntheticSessionOptions defaultSyntheticOptions(handeye::Setup setup) {
  SyntheticSessionOptions o;
  o.setup = setup;
  o.target.rows = 6;
  o.target.cols = 9;
  o.target.squareSize = 0.025;
  o.camera.width = 640;
  o.camera.height = 480;
  o.camera.fx = 620;
  o.camera.fy = 618;
  o.camera.cx = 322.5;
  o.camera.cy = 241.5;
  o.camera.model = camera::DistortionModel::RadialTangential;
  o.camera.distortion = {-0.12, 0.08, 0.0005, -0.0003, 0.0};
  if (setup == handeye::Setup::EyeInHand) {
    // gripper_from_camera: 90° about the flange z, 6 cm off axis, 4 cm forward.
    o.handEye = geometry::Rigid3(
        geometry::rotationFromAxisAngle(Eigen::Vector3d(0.05, -0.03, 1.0), M_PI / 2),
        Eigen::Vector3d(0.058, -0.034, 0.042));
    // base_from_target: a board on the table, face up, 0.55 m in front of the robot.
    o.world = geometry::Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d(1, -1, 0), M_PI),
                               Eigen::Vector3d(0.55, 0.1, 0.02));
  } else {
    // base_from_camera: a camera 1 m above and in front of the robot, looking down and back.
    o.handEye =
        geometry::Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 0.2, 0), 0.8 * M_PI),
                         Eigen::Vector3d(0.9, 0.05, 0.9));
    // gripper_from_target: a board held 8 cm in front of the flange.
    o.world = geometry::Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d(0, 0, 1), 0.3),
                               Eigen::Vector3d(0.01, -0.02, 0.08));
  }
  return o;
}

Expected<SyntheticSession> generateSyntheticSession(const SyntheticSessionOptions& o,
                                                    ProgressSink& progress, const StopToken& stop) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  auto layout = targets::makeLayout(o.target);
  if (!layout) return layout.status();
  auto renderer = TargetRenderer::create(*layout, o.camera, o.render);
  if (!renderer) return renderer.status();
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const Eigen::Vector2d centre2 = 0.5 * (layout->printMin + layout->printMax);
  const Eigen::Vector3d centre(centre2.x(), centre2.y(), 0.0);
  const double extent = (layout->printMax - layout->printMin).norm();
  const double nominal =
      o.camera.fx * extent / (0.75 * std::hypot(o.camera.width, o.camera.height));
  const double dmin = o.minDistanceM > 0 ? o.minDistanceM : 0.85 * nominal;
  const double dmax = o.maxDistanceM > 0 ? o.maxDistanceM : 1.2 * nominal;
  const Eigen::Vector3d normal = layout->faceNormal;
  const Eigen::Vector3d up = normal.cross(Eigen::Vector3d::UnitX()).norm() > 0.1
                                 ? Eigen::Vector3d::UnitY()
                                 : Eigen::Vector3d::UnitX();

  SyntheticSession out;
  session::Session& s = out.session;
  s.setup = o.setup;
  s.target = o.target;
  if (o.writeIntrinsics) s.camera = session::CameraInfo{o.camera, "ground-truth", 0.0};
  nlohmann::json truthSamples = nlohmann::json::array();
  for (int k = 0; k < o.samples; ++k) {
    if (stop.stopRequested()) return Status::cancelled("generation cancelled");
    geometry::Rigid3 cameraFromTarget;
    bool ok = false;
    for (int attempt = 0; attempt < 200 && !ok; ++attempt) {
      // Tilt direction spread evenly around the normal so that motions turn about varied axes.
      const double tilt = (o.minTiltDeg + (o.maxTiltDeg - o.minTiltDeg) * uni(rng)) * M_PI / 180.0;
      const double azimuth =
          2.0 * M_PI * (k + 0.5 * uni(rng)) / o.samples * 2.39996;  // golden-angle steps
      const Eigen::Vector3d tangent =
          geometry::rotationFromAxisAngle(normal, azimuth) * up.cross(normal).normalized();
      const Eigen::Vector3d dir = geometry::rotationFromAxisAngle(tangent, tilt) * normal;
      const double dist = dmin + (dmax - dmin) * uni(rng);
      const double roll = (2.0 * uni(rng) - 1.0) * o.maxRollDeg * M_PI / 180.0;
      const Eigen::Vector3d aim =
          centre + 0.02 * extent * Eigen::Vector3d(gauss(rng), gauss(rng), 0.0);
      cameraFromTarget = lookAt(centre + dist * dir, aim, up, roll);
      // Every target point inside the image with a margin.
      std::vector<Eigen::Vector3d> pc;
      for (const auto& p : layout->points) pc.push_back(cameraFromTarget * p);
      ok = true;
      for (const auto& p : pc) ok = ok && p.z() > 0.05;
      if (!ok) continue;
      const auto px = o.camera.project(pc);
      const double m = 0.04 * o.camera.width;
      for (const auto& q : px)
        ok = ok && q.x > m && q.y > m && q.x < o.camera.width - m && q.y < o.camera.height - m;
    }
    if (!ok)
      return Status::invalidInput(
          "cannot place the target inside the image: lower the distance or the tilt");
    // Robot pose from the truth (section 2.2: eye-in-hand B = W A⁻¹ X⁻¹ with X⁻¹ =
    // camera_from_gripper).
    geometry::Rigid3 baseFromGripper =
        o.setup == handeye::Setup::EyeInHand
            ? o.world * cameraFromTarget.inverse() * o.handEye.inverse()
            : o.handEye * cameraFromTarget * o.world.inverse();
    geometry::Rigid3 recorded = baseFromGripper;
    if (o.robotNoiseDeg > 0 || o.robotNoiseM > 0) {
      const Eigen::Vector3d dr =
          Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) * o.robotNoiseDeg * M_PI / 180.0;
      const Eigen::Vector3d dt =
          Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) * o.robotNoiseM;
      recorded =
          geometry::Rigid3(baseFromGripper.rotation() * geometry::rotationFromRotationVector(dr),
                           baseFromGripper.translation() + dt);
    }
    session::Sample x;
    char id[16];
    std::snprintf(id, sizeof id, "%03d", k + 1);
    x.id = id;
    x.image = "images/" + x.id + ".png";
    x.baseFromGripper = recorded;
    s.samples.push_back(x);
    out.images.push_back((*renderer)->render(cameraFromTarget, rng));
    truthSamples.push_back({{"id", x.id},
                            {"base_from_gripper_true", session::rigidToJson16(baseFromGripper)},
                            {"camera_from_target", session::rigidToJson16(cameraFromTarget)}});
    progress.report((k + 1.0) / o.samples,
                    "rendering " + std::to_string(k + 1) + "/" + std::to_string(o.samples));
  }
  const bool inHand = o.setup == handeye::Setup::EyeInHand;
  out.groundTruth = {
      {"format", "handeye-workbench-ground-truth"},
      {"setup", handeye::setupName(o.setup)},
      {inHand ? "gripper_from_camera" : "base_from_camera", session::rigidToJson16(o.handEye)},
      {inHand ? "base_from_target" : "gripper_from_target", session::rigidToJson16(o.world)},
      {"camera", session::intrinsicsToJson(o.camera)},
      {"target", session::targetToJson(o.target)},
      {"robot_noise",
       {{"rotation_deg_sigma", o.robotNoiseDeg}, {"translation_m_sigma", o.robotNoiseM}}},
      {"render",
       {{"blur_sigma_px", o.render.blurSigmaPx},
        {"noise_sigma_grey", o.render.noiseSigma},
        {"exposure", o.render.exposure},
        {"supersampling", o.render.supersampling}}},
      {"seed", o.seed},
      {"samples", truthSamples}};
  s.notes = {{"ground_truth", "ground_truth.json"}, {"generator", "handeye-workbench simulate"}};
  return out;
}

Status writeSyntheticSession(const SyntheticSession& s, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "images", ec);
  if (ec) return Status::ioError("cannot create " + dir + "/images: " + ec.message());
  for (size_t k = 0; k < s.images.size(); ++k) {
    const fs::path p = fs::path(dir) / s.session.samples[k].image;
    try {
      if (!cv::imwrite(p.string(), s.images[k], {cv::IMWRITE_PNG_COMPRESSION, 9}))
        return Status::ioError("cannot write " + p.string());
    } catch (const cv::Exception& e) {
      return Status::ioError("cannot write " + p.string() + ": " + e.what());
    }
  }
  if (Status st = session::writeFileAtomically((fs::path(dir) / "ground_truth.json").string(),
                                               s.groundTruth.dump(1) + "\n");
      !st)
    return st;
  return session::saveSession((fs::path(dir) / "session.json").string(), s.session);
}

}  // namespace hew::sim
