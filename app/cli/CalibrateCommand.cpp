// `handeye-workbench calibrate SESSION [--json OUT]`: detect, intrinsics if absent, target
// poses, every hand-eye solver, diagnostics, the image-space refinement, and the result
// written back to the session. OUT has the structure of `solve --json` (README).
#include "camera/IntrinsicsIo.h"
#include "cli/Command.h"
#include "cli/HandEyeJson.h"
#include "handeye/HandEye.h"
#include "session/ReprojectionRefinement.h"
#include "session/SampleTargetPose.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"

#include <iostream>

namespace hew::cli {

namespace {

struct CalibrateArgs {
  std::string session, json, intrinsics, motions = "auto", method = "all", poseMethod = "opencv";
  bool redetect = false, refine = true, refineIntrinsics = false, dryRun = false;
  int threads = 0, subpix = 0;
  double maxRms = 2.0;
};

nlohmann::json refinementToJson(const session::RefinementResult& r, handeye::Setup setup) {
  nlohmann::json j = {{"ok", true},
                      {"method", "reprojection (Ceres, all images jointly)"},
                      {"refined_intrinsics", r.refinedIntrinsics},
                      {"reprojection_px_rms_before", r.rmsBeforePx},
                      {"reprojection_px_rms_after", r.rmsAfterPx},
                      {"iterations", r.iterations},
                      {"samples", r.sampleCount},
                      {"points", r.pointCount}};
  if (setup == handeye::Setup::EyeInHand) {
    j["transforms"] = {{"gripper_from_camera", rigidToJson(r.handEye)}, {"base_from_target", rigidToJson(r.world)}};
    j["details"] = {{"gripper_from_camera", rigidDetailsToJson(r.handEye)}, {"base_from_target", rigidDetailsToJson(r.world)}};
  } else {
    j["transforms"] = {{"base_from_camera", rigidToJson(r.handEye)}, {"gripper_from_target", rigidToJson(r.world)}};
    j["details"] = {{"base_from_camera", rigidDetailsToJson(r.handEye)}, {"gripper_from_target", rigidDetailsToJson(r.world)}};
  }
  j["residuals"] = {{"of", setup == handeye::Setup::EyeInHand ? "base_from_target" : "base_from_camera"},
                    {"rotation_deg_mean", r.spread.rotationDegMean},
                    {"translation_m_mean", r.spread.translationMMean},
                    {"per_sample_rotation_deg", r.spread.rotationDeg},
                    {"per_sample_translation_m", r.spread.translationM}};
  if (r.refinedIntrinsics) j["camera"] = session::intrinsicsToJson(r.intrinsics);
  return j;
}

int runCalibrate(const CalibrateArgs& a) {
  auto loaded = session::loadSession(a.session);
  if (!loaded) {
    std::cerr << "error: " << loaded.status().message() << "\n";
    return 2;
  }
  session::Session s = std::move(*loaded);
  if (!a.intrinsics.empty()) {
    auto c = camera::loadIntrinsics(a.intrinsics);
    if (!c) {
      std::cerr << "error: " << c.status().message() << "\n";
      return 2;
    }
    s.camera = session::CameraInfo{*c, "file:" + session::relativeToSession(a.intrinsics, a.session), 0.0};
    for (auto& x : s.samples)
      if (x.pose && x.pose->source != "given") x.pose.reset();
  }
  handeye::HandEyeOptions options;
  options.setup = s.setup;
  if (!handeye::parseMotionSet(a.motions, &options.motions)) {
    std::cerr << "error: --motions must be auto, first, consecutive or all-pairs\n";
    return 2;
  }
  if (a.method != "all") {
    handeye::Method m;
    if (!handeye::parseMethod(a.method, &m)) {
      std::cerr << "error: --method must be tsai-lenz, quaternion, nonlinear, nonlinear-reduced or all\n";
      return 2;
    }
    options.methods = {m};
  }
  session::PipelineOptions o;
  o.redetect = a.redetect;
  o.threads = a.threads;
  o.detect.subPixHalfWindow = a.subpix;
  o.maxReprojectionRmsPx = a.maxRms;
  o.poseMethod = a.poseMethod;
  if (!session::isTargetPoseMethod(o.poseMethod)) {
    std::cerr << "error: --pose-method must be opencv, paraperspective, paraperspective-refined, nonlinear or "
                 "weak-perspective\n";
    return 2;
  }
  session::PipelineReport pr;
  NullProgress progress;
  bool needDetect = false;
  for (const auto& x : s.samples)
    needDetect = needDetect || (!x.image.empty() && x.state != session::SampleState::Excluded && (!x.detection || a.redetect));
  if (needDetect) {
    if (Status st = session::detectSession(s, a.session, o, pr, progress, StopToken()); !st) {
      std::cerr << "error: " << st.message() << "\n";
      return 2;
    }
  }
  bool needPoses = false;
  for (const auto& x : s.samples) needPoses = needPoses || (x.state == session::SampleState::Detected && !x.pose);
  if (needPoses) {
    if (Status st = session::ensureIntrinsics(s, o, pr); !st) {
      std::cerr << "error: " << st.message() << "\n";
      return st.code() == StatusCode::Degenerate ? 1 : 2;
    }
    if (pr.intrinsicsCalibrated)
      std::cout << "intrinsics calibrated from the session's images: " << s.camera->intrinsics.describe() << ", RMS "
                << pr.intrinsicsRmsPx << " px\n";
  }
  if (Status st = session::estimatePoses(s, o, pr); !st && needPoses) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  for (const auto& m : pr.messages) std::cerr << "warning: " << m << "\n";
  const auto samples = session::poseSamples(s);
  std::cout << samples.size() << " of " << s.samples.size() << " samples usable\n";
  auto report = handeye::solveHandEye(samples, options);
  if (!report) {
    std::cerr << "error: " << report.status().message() << "\n";
    (void)session::saveSession(a.session, s);  // keep the detections
    return report.status().code() == StatusCode::Degenerate ? 1 : 2;
  }
  nlohmann::json j = handEyeReportToJson(*report, options);
  j["problem"] = "hand-eye";
  j["session"] = a.session;
  if (s.target) j["target"] = session::targetToJson(*s.target);
  if (s.camera) {
    j["camera"] = session::intrinsicsToJson(s.camera->intrinsics);
    j["camera"]["source"] = s.camera->source;
  }
  nlohmann::json per = nlohmann::json::array();
  for (const auto& x : s.samples) {
    nlohmann::json e = {{"id", x.id}, {"state", session::sampleStateName(x.state)}};
    if (!x.reason.empty()) e["reason"] = x.reason;
    if (x.pose) {
      e["reprojection_px_rms"] = x.pose->reprojectionRmsPx;
      e["ambiguous"] = x.pose->ambiguous;
      if (!x.pose->method.empty()) e["pose_method"] = x.pose->method;
      if (!x.pose->fallback.empty()) e["pose_fallback"] = x.pose->fallback;
    }
    per.push_back(e);
  }
  j["samples"] = per;
  std::cout << handEyeReportToText(*report);
  if (a.refine && report->selected >= 0 && s.target && s.camera) {
    session::RefinementOptions ro;
    ro.refineIntrinsics = a.refineIntrinsics;
    const auto& best = report->results[static_cast<size_t>(report->selected)];
    auto ref = session::refineReprojection(s, s.setup == handeye::Setup::EyeInHand ? best.gripperFromCamera : best.baseFromCamera,
                                           s.setup == handeye::Setup::EyeInHand ? best.baseFromTarget : best.gripperFromTarget,
                                           ro);
    if (ref) {
      j["refinement"] = refinementToJson(*ref, s.setup);
      std::cout << "reprojection refinement over " << ref->sampleCount << " images: RMS " << ref->rmsBeforePx << " -> "
                << ref->rmsAfterPx << " px\n";
    } else {
      j["refinement"] = {{"ok", false}, {"error", ref.status().message()}};
      std::cerr << "warning: reprojection refinement: " << ref.status().message() << "\n";
    }
  }
  s.result = j;
  if (!a.dryRun) {
    if (Status st = session::saveSession(a.session, s); !st) {
      std::cerr << "error: " << st.message() << "\n";
      return 2;
    }
  }
  if (!writeJsonOutput(a.json, j)) return 2;
  return report->selected >= 0 ? 0 : 1;
}

}  // namespace

void registerCalibrateCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Calibrate a session: detect, intrinsics, poses, every solver, result");
  cmd->add_option("session", a->session, "session file")->required();
  cmd->add_option("--json", a->json, "write the result JSON (the structure of solve --json) here");
  cmd->add_option("--intrinsics", a->intrinsics, "use this intrinsics file instead of the session's");
  cmd->add_option("--motions", a->motions, "auto, first, consecutive, all-pairs")->capture_default_str();
  cmd->add_option("--method", a->method, "tsai-lenz, quaternion, nonlinear, nonlinear-reduced or all")->capture_default_str();
  cmd->add_flag("--redetect", a->redetect, "detect again images that already have a detection");
  cmd->add_flag("!--no-refine", a->refine, "skip the reprojection refinement over all images");
  cmd->add_flag("--refine-intrinsics", a->refineIntrinsics, "let the refinement adjust fx, fy, cx, cy and distortion");
  cmd->add_flag("--dry-run", a->dryRun, "do not write the result back to the session");
  cmd->add_option("--pose-method", a->poseMethod,
                  "camera_from_target method: opencv (solvePnP), paraperspective, paraperspective-refined, nonlinear, "
                  "weak-perspective (thesis chapter 4)")
      ->capture_default_str();
  cmd->add_option("--max-reprojection", a->maxRms, "reject samples whose target pose reprojects worse (px)")->capture_default_str();
  cmd->add_option("--threads", a->threads, "detection threads (0: all cores)");
  cmd->add_option("--subpix-window", a->subpix, "cornerSubPix half window in px (0: automatic)");
  cmd->callback([a, &context] { context.exitCode = runCalibrate(*a); });
}

}  // namespace hew::cli
