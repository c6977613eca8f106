// `handeye-workbench selfcalibrate SESSION [--features orb|sift|akaze|target-corners] [--json
// OUT]`: hand-eye self-calibration without a target (thesis chapter 3): the intrinsics, X =
// camera_from_gripper and the scene points in the gripper frame from image tracks and the
// robot poses alone. The session's intrinsics and target geometry are not used (with
// target-corners only the corners' ids join observations into tracks).
// Exit: 0 ok, 1 degenerate motions or data / not converged, 2 bad input.
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "selfcalib/SelfCalibration.h"
#include "selfcalib/Tracks.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <iostream>

namespace hew::cli {

namespace {

struct SelfCalibArgs {
  std::string session, json, features = "target-corners";
  bool noBundle = false;
  double pixelSigma = 0.3, robotSigmaDeg = 0.2, robotSigmaMm = 2.0;
};

struct Input {
  selfcalib::TrackSet tracks;
  std::vector<geometry::Rigid3> baseFromGripper;
  std::vector<std::string> ids;
  int width = 0, height = 0;
};

nlohmann::json intrinsicsJson(const selfcalib::Intrinsics5& c) {
  return {{"alpha_u_px", c.alphaU},
          {"alpha_v_px", c.alphaV},
          {"skew_px", c.skew},
          {"u_c_px", c.uc},
          {"v_c_px", c.vc}};
}

// Usable samples: not excluded, with an image; target corners need a detection.
int loadInput(const SelfCalibArgs& a, session::Session& s, Input* in) {
  const bool corners = a.features == "target-corners";
  selfcalib::FeatureTrackOptions fo;
  if (!corners && !selfcalib::parseFeatureKind(a.features, &fo.kind)) {
    std::cerr << "error: --features must be orb, sift, akaze or target-corners\n";
    return 2;
  }
  if (corners) {
    bool needDetect = false;
    for (const auto& x : s.samples)
      needDetect = needDetect ||
                   (!x.image.empty() && x.state != session::SampleState::Excluded && !x.detection);
    session::PipelineOptions po;
    session::PipelineReport pr;
    NullProgress progress;
    if (needDetect) {
      if (Status st = session::detectSession(s, a.session, po, pr, progress, StopToken()); !st) {
        std::cerr << "error: " << st.message() << "\n";
        return 2;
      }
    }
  }
  std::vector<std::optional<targets::TargetDetection>> detections;
  std::vector<cv::Mat> images;
  for (const auto& x : s.samples) {
    if (x.state == session::SampleState::Excluded || x.image.empty()) continue;
    if (corners) {
      if (!x.detection || !x.detection->found) continue;
      detections.push_back(x.detection);
      in->width = x.detection->imageWidth;
      in->height = x.detection->imageHeight;
    } else {
      cv::Mat img = cv::imread(session::resolveImage(x.image, a.session), cv::IMREAD_GRAYSCALE);
      if (img.empty()) {
        std::cerr << "error: cannot read image " << x.image << " of sample " << x.id << "\n";
        return 2;
      }
      in->width = img.cols;
      in->height = img.rows;
      images.push_back(img);
    }
    in->baseFromGripper.push_back(x.baseFromGripper);
    in->ids.push_back(x.id);
  }
  if (corners) {
    in->tracks = selfcalib::cornerTracks(detections);
    return 0;
  }
  NullProgress progress;
  auto t = selfcalib::featureTracks(images, fo, progress, StopToken());
  if (!t) {
    std::cerr << "error: " << t.status().message() << "\n";
    return t.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  in->tracks = std::move(*t);
  return 0;
}

nlohmann::json resultJson(const selfcalib::SelfCalibResult& r, const Input& in,
                          const SelfCalibArgs& a) {
  nlohmann::json j = {
      {"problem", "self-calibration"},
      {"method",
       "thesis chapter 3: projective reconstruction, eq. 3.6, RQ (eq. 3.16), Euclidean bundle"},
      {"path", r.path},
      {"session", a.session},
      {"features", a.features},
      {"images", in.tracks.imageCount},
      {"tracks", in.tracks.tracks.size()},
      {"planarity_homography_px_rms", r.planarityRmsPx}};
  j["uniqueness"] = {{"axis_spread_deg", r.uniqueness.axisSpreadDeg},
                     {"largest_pitch_m", r.uniqueness.largestPitchM},
                     {"largest_rotation_deg", r.uniqueness.largestRotationDeg}};
  j["camera"] = intrinsicsJson(r.intrinsics);
  j["camera"]["left_handed_image"] = r.intrinsics.alphaU < 0;
  j["transforms"] = {{"camera_from_gripper", rigidToJson(r.cameraFromGripper)},
                     {"gripper_from_camera", rigidToJson(r.cameraFromGripper.inverse())}};
  j["details"] = {{"gripper_from_camera", rigidDetailsToJson(r.cameraFromGripper.inverse())}};
  j["start"] = {{"camera", intrinsicsJson(r.startIntrinsics)},
                {"camera_from_gripper", rigidToJson(r.startCameraFromGripper)}};
  if (r.path == "projective")
    j["projective"] = {
        {"reprojection_px_rms", r.projective.rmsPx},
        {"eq36_linear_residual", r.collineation.linearResidual},
        {"eq36_final_residual", r.collineation.finalResidual},
        {"eq36_camera", intrinsicsJson(r.upgrade.camera.intrinsics)},
        {"eq36_camera_from_gripper", rigidToJson(r.upgrade.camera.cameraFromGripper)}};
  if (r.bundle) {
    const auto& c = r.bundle->covariance;
    nlohmann::json sd = nlohmann::json::object();
    const char* names[] = {"alpha_u_px", "alpha_v_px", "skew_px", "u_c_px", "v_c_px"};
    for (int k = 0; k < 5; ++k) sd[names[k]] = std::sqrt(std::max(0.0, c(k, k)));
    sd["camera_from_gripper_rotation_deg"] =
        std::sqrt(std::max(0.0, c.block<3, 3>(5, 5).trace())) * 180.0 / M_PI;
    sd["camera_from_gripper_translation_m"] = std::sqrt(std::max(0.0, c.block<3, 3>(8, 8).trace()));
    j["bundle"] = {{"reprojection_px_rms_before", r.bundle->rmsBeforePx},
                   {"reprojection_px_rms_after", r.bundle->rmsAfterPx},
                   {"iterations", r.bundle->iterations},
                   {"pixel_sigma_px", a.pixelSigma},
                   {"robot_sigma_deg", a.robotSigmaDeg},
                   {"robot_sigma_mm", a.robotSigmaMm},
                   {"covariance_ok", r.bundle->covarianceOk},
                   {"standard_deviation", sd}};
    nlohmann::json cov = nlohmann::json::array();
    for (int row = 0; row < 11; ++row)
      for (int col = 0; col < 11; ++col) cov.push_back(c(row, col));
    j["bundle"]["covariance_order"] =
        "alpha_u, alpha_v, skew, u_c, v_c (px); rotation of camera_from_gripper (rad, camera "
        "frame); translation (m)";
    j["bundle"]["covariance"] = cov;
  }
  nlohmann::json per = nlohmann::json::array();
  for (size_t i = 0; i < in.ids.size(); ++i)
    per.push_back({{"id", in.ids[i]}, {"reprojection_px_rms", r.perImageRmsPx[i]}});
  j["samples"] = per;
  j["reprojection_px_rms"] = r.rmsPx;
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : r.pointsInGripper) pts.push_back({p.x(), p.y(), p.z()});
  j["points_in_gripper_m"] = pts;
  return j;
}

int runSelfCalibrate(const SelfCalibArgs& a) {
  auto loaded = session::loadSession(a.session);
  if (!loaded) {
    std::cerr << "error: " << loaded.status().message() << "\n";
    return 2;
  }
  if (loaded->setup != handeye::Setup::EyeInHand) {
    std::cerr
        << "error: self-calibration needs an eye-in-hand session (the camera on the gripper)\n";
    return 2;
  }
  Input in;
  if (int rc = loadInput(a, *loaded, &in); rc != 0) return rc;
  std::cout << in.tracks.imageCount << " images, " << in.tracks.tracks.size() << " tracks ("
            << a.features << ")\n";
  selfcalib::SelfCalibOptions o;
  o.imageWidth = in.width;
  o.imageHeight = in.height;
  o.euclideanBundle = !a.noBundle;
  o.bundle.huberPx = a.features == "target-corners" ? 0.0 : 2.0;
  o.bundle.pixelSigma = a.pixelSigma;
  o.bundle.robotRotationSigmaDeg = a.robotSigmaDeg;
  o.bundle.robotTranslationSigmaM = a.robotSigmaMm / 1000.0;
  o.projective.huberPx = o.bundle.huberPx;
  NullProgress progress;
  auto r = selfcalib::runSelfCalibration(o, in.tracks, in.baseFromGripper, progress, StopToken());
  if (!r) {
    std::cerr << "error: " << r.status().message() << "\n";
    return r.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  const auto& c = r->intrinsics;
  std::cout << "path: " << r->path << "\nintrinsics: alpha_u " << c.alphaU << " alpha_v "
            << c.alphaV << " skew " << c.skew << " u_c " << c.uc << " v_c " << c.vc << " px\n"
            << "gripper_from_camera t = "
            << r->cameraFromGripper.inverse().translation().transpose() << " m\n"
            << "reprojection RMS " << r->rmsPx << " px over " << in.tracks.tracks.size()
            << " tracks\n";
  return writeJsonOutput(a.json, resultJson(*r, in, a)) ? 0 : 2;
}

}  // namespace

void registerSelfCalibrateCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<SelfCalibArgs>();
  CLI::App* cmd = app.add_subcommand(
      "selfcalibrate", "Hand-eye self-calibration without a target (thesis chapter 3)");
  cmd->add_option("session", a->session, "eye-in-hand session file")->required();
  cmd->add_option("--features", a->features,
                  "orb, sift, akaze, or target-corners (the target's corners as anonymous points)")
      ->capture_default_str();
  cmd->add_option("--json", a->json, "write the result JSON here");
  cmd->add_flag("--no-bundle", a->noBundle, "stop after eq. 3.6 (no Euclidean bundle adjustment)");
  cmd->add_option("--pixel-sigma", a->pixelSigma, "image noise assumed by the bundle (px)")
      ->capture_default_str();
  cmd->add_option("--robot-sigma-deg", a->robotSigmaDeg,
                  "robot pose noise per axis in the bundle (deg; 0: exact)")
      ->capture_default_str();
  cmd->add_option("--robot-sigma-mm", a->robotSigmaMm,
                  "robot pose noise per axis in the bundle (mm; 0: exact)")
      ->capture_default_str();
  cmd->callback([a, &context] { context.exitCode = runSelfCalibrate(*a); });
}

}  // namespace hew::cli
