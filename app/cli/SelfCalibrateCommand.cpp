// `handeye-workbench selfcalibrate SESSION [--features orb|sift|akaze|target-corners] [--json
// OUT]`: hand-eye self-calibration without a target (thesis chapter 3): the intrinsics, X =
// camera_from_gripper and the scene points in the gripper frame from image tracks and the
// robot poses alone. The session's intrinsics and target geometry are not used (with
// target-corners only the corners' ids join observations into tracks).
// Exit: 0 ok, 1 degenerate motions or data / not converged, 2 bad input.
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "selfcalib/SelfCalibInput.h"
#include "selfcalib/SelfCalibration.h"

#include <cmath>
#include <iostream>

namespace hew::cli {

namespace {

struct SelfCalibArgs {
  std::string session, json, features = "target-corners";
  bool noBundle = false;
  double pixelSigma = 0.3, robotSigmaDeg = 0.2, robotSigmaMm = 2.0;
};

using Input = selfcalib::SelfCalibInput;

nlohmann::json intrinsicsJson(const selfcalib::Intrinsics5& c) {
  return {{"alpha_u_px", c.alphaU},
          {"alpha_v_px", c.alphaV},
          {"skew_px", c.skew},
          {"u_c_px", c.uc},
          {"v_c_px", c.vc}};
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
  NullProgress progress;
  auto in = selfcalib::loadSessionInput(a.session, a.features, progress, StopToken());
  if (!in) {
    std::cerr << "error: " << in.status().message() << "\n";
    return in.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  std::cout << in->tracks.imageCount << " images, " << in->tracks.tracks.size() << " tracks ("
            << a.features << ")\n";
  selfcalib::SelfCalibSettings settings;
  settings.euclideanBundle = !a.noBundle;
  settings.pixelSigmaPx = a.pixelSigma;
  settings.robotSigmaDeg = a.robotSigmaDeg;
  settings.robotSigmaMm = a.robotSigmaMm;
  const selfcalib::SelfCalibOptions o = selfcalib::selfCalibOptionsFor(*in, settings);
  auto r = selfcalib::runSelfCalibration(o, in->tracks, in->baseFromGripper, progress, StopToken());
  if (!r) {
    std::cerr << "error: " << r.status().message() << "\n";
    return r.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  const auto& c = r->intrinsics;
  std::cout << "path: " << r->path << "\nintrinsics: alpha_u " << c.alphaU << " alpha_v "
            << c.alphaV << " skew " << c.skew << " u_c " << c.uc << " v_c " << c.vc << " px\n"
            << "gripper_from_camera t = "
            << r->cameraFromGripper.inverse().translation().transpose() << " m\n"
            << "reprojection RMS " << r->rmsPx << " px over " << in->tracks.tracks.size()
            << " tracks\n";
  return writeJsonOutput(a.json, resultJson(*r, *in, a)) ? 0 : 2;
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
