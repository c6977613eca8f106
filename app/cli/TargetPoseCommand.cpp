// `handeye-workbench target-pose IMAGE --target ... --intrinsics fx,fy,cx,cy[,k1,k2,p1,p2,k3]
// [--json OUT]`: detect the target in one image and print camera_from_target.
#include "camera/IntrinsicsIo.h"
#include "camera/TargetPose.h"
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "cli/TargetArgs.h"
#include "session/SampleTargetPose.h"
#include "targets/TargetDetector.h"

#include <filesystem>
#include <iostream>

namespace hew::cli {

namespace {

struct TargetPoseArgs {
  std::string image, intrinsics, json, poseMethod = "opencv";
  TargetArgs target;
  int subpix = 0;
  double maxImageMpixels = 50;
};

int runTargetPose(const TargetPoseArgs& a) {
  auto spec = a.target.spec();
  if (!spec) {
    std::cerr << "error: " << spec.status().message() << "\n";
    return 2;
  }
  std::error_code ec;
  Expected<camera::CameraIntrinsics> intr = std::filesystem::is_regular_file(a.intrinsics, ec)
                                                ? camera::loadIntrinsics(a.intrinsics)
                                                : camera::intrinsicsFromList(a.intrinsics);
  if (!intr) {
    std::cerr << "error: " << intr.status().message() << "\n";
    return 2;
  }
  targets::DetectOptions d;
  d.subPixHalfWindow = a.subpix;
  d.maxImagePixels = static_cast<int64_t>(a.maxImageMpixels * 1e6);
  auto det = targets::TargetDetector::create(*spec, d);
  if (!det) {
    std::cerr << "error: " << det.status().message() << "\n";
    return 2;
  }
  if (!std::filesystem::is_regular_file(a.image, ec)) {
    std::cerr << "error: image not found: " << a.image << "\n";
    return 2;
  }
  const targets::TargetDetection found = (*det)->detectFile(a.image);
  if (!found.found) {
    std::cerr << "error: " << a.image << ": " << found.reason << "\n";
    return found.reason.find("decode") != std::string::npos ? 2 : 1;
  }
  if (!session::isTargetPoseMethod(a.poseMethod)) {
    std::cerr << "error: --pose-method must be opencv, paraperspective, paraperspective-refined, "
                 "nonlinear or "
                 "weak-perspective\n";
    return 2;
  }
  auto chosen = session::estimateSampleTargetPose(found, *intr, {}, a.poseMethod);
  if (!chosen) {
    std::cerr << "error: " << chosen.status().message() << "\n";
    return 1;
  }
  if (!chosen->fallback.empty()) std::cerr << "warning: " << chosen->fallback << "\n";
  const camera::TargetPoseResult* pose = &chosen->pose;
  nlohmann::json sols = nlohmann::json::array();
  for (const auto& s : pose->solutions)
    sols.push_back({{"camera_from_target", rigidToJson(s.cameraFromTarget)},
                    {"reprojection_px_rms", s.rmsPx}});
  nlohmann::json res = nlohmann::json::array(), ids = nlohmann::json::array();
  for (size_t k = 0; k < pose->residualsPx.size(); ++k) {
    res.push_back({pose->residualsPx[k].x(), pose->residualsPx[k].y()});
    ids.push_back(found.pointIds[k]);
  }
  nlohmann::json j = {{"camera_from_target", rigidToJson(pose->cameraFromTarget)},
                      {"corners", found.size()},
                      {"reprojection_px_rms", pose->rmsPx},
                      {"ambiguous", pose->ambiguous},
                      {"method", chosen->method},
                      {"solutions", sols},
                      {"detector", found.detector},
                      {"point_ids", ids},
                      {"residuals_px", res},
                      {"details", rigidDetailsToJson(pose->cameraFromTarget)}};
  const Eigen::Vector3d t = pose->cameraFromTarget.translation();
  if (!chosen->fallback.empty()) j["fallback"] = chosen->fallback;
  std::cout << found.detector << ": " << found.size() << " points, " << chosen->method
            << " pose, reprojection RMS " << pose->rmsPx << " px"
            << (pose->ambiguous ? " (AMBIGUOUS: two poses fit almost equally)" : "")
            << "\ncamera_from_target t = [" << t.transpose() << "] m\n";
  if (!writeJsonOutput(a.json, j)) return 2;
  return 0;
}

}  // namespace

void registerTargetPoseCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<TargetPoseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "target-pose", "Detect the target in one image and estimate camera_from_target");
  cmd->add_option("image", a->image, "image file")->required();
  addTargetOptions(cmd, a->target, true);
  cmd->add_option("--intrinsics", a->intrinsics,
                  "fx,fy,cx,cy[,k1,k2,p1,p2[,k3]] or an intrinsics file")
      ->required();
  cmd->add_option("--subpix-window", a->subpix, "cornerSubPix half window in px (0: automatic)");
  cmd->add_option("--max-image-mpixels", a->maxImageMpixels,
                  "refuse images whose header declares more megapixels (default 50)")
      ->check(CLI::Range(0.001, 1e4));
  cmd->add_option(
         "--pose-method", a->poseMethod,
         "opencv (solvePnP), paraperspective, paraperspective-refined, nonlinear, weak-perspective")
      ->capture_default_str();
  cmd->add_option("--json", a->json,
                  "write camera_from_target, corners, reprojection_px_rms, ambiguous, solutions");
  cmd->callback([a, &context] { context.exitCode = runTargetPose(*a); });
}

}  // namespace hew::cli
