// `handeye-workbench calibrate SESSION [--json OUT]`: the calibration job (core/jobs:
// detect, intrinsics if absent, target poses, every hand-eye solver, the image-space
// refinement, the assessment and verdict) and the result written back to the session. OUT
// has the structure of `solve --json` (README) plus samples, refinement and verdict.
// Exit codes: 0 passed, 1 flagged samples, degenerate data or no result, 2 bad input.
#include "camera/IntrinsicsIo.h"
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "handeye/HandEye.h"
#include "jobs/Calibration.h"
#include "session/AtomicFile.h"
#include "session/EasyHandEye.h"
#include "session/ReprojectionRefinement.h"
#include "session/ResultJson.h"
#include "session/SampleTargetPose.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"

#include <iostream>
#include <optional>

namespace hew::cli {

namespace {

struct CalibrateArgs {
  std::string session, json, intrinsics, poseMethod = "opencv";
  std::optional<std::string> motions, method;
  std::optional<double> maxRotationDeg, maxTranslationMm;
  bool redetect = false, noRefine = false, refineIntrinsics = false, dryRun = false;
  int threads = 0, subpix = 0;
  bool allowOutsideImages = false;
  double maxImageMpixels = 50;
  double maxRms = 2.0;
};

int runCalibrate(const CalibrateArgs& a) {
  // Held from the load to the save: a second process working on this session gets "in use"
  // instead of one of the two results being silently lost.
  auto lock = session::FileLock::acquire(a.session);
  if (!lock) {
    std::cerr << "error: " << lock.status().message() << "\n";
    return 2;
  }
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
    s.camera =
        session::CameraInfo{*c, "file:" + session::relativeToSession(a.intrinsics, a.session), 0.0};
    for (auto& x : s.samples)
      if (x.pose && x.pose->source != "given") x.pose.reset();
  }
  // Flags given on the command line override the session's settings for this run (and are
  // saved with the result, so the GUI and the report judge the session the same way).
  session::CalibrationSettings settings = s.settings;
  if (a.motions) {
    if (!handeye::parseMotionSet(*a.motions, &settings.motions)) {
      std::cerr << "error: --motions must be auto, first, consecutive or all-pairs\n";
      return 2;
    }
  }
  if (a.method && *a.method != "all") {
    handeye::Method m;
    if (!handeye::parseMethod(*a.method, &m)) {
      std::cerr
          << "error: --method must be tsai-lenz, quaternion, nonlinear, nonlinear-reduced or all\n";
      return 2;
    }
    settings.methods = {m};
  } else if (a.method) {
    settings.methods = session::CalibrationSettings{}.methods;
  }
  if (a.noRefine) settings.refine = false;
  if (a.refineIntrinsics) settings.refineIntrinsics = true;
  if (a.maxRotationDeg) settings.maxRotationResidualDeg = *a.maxRotationDeg;
  if (a.maxTranslationMm) settings.maxTranslationResidualMm = *a.maxTranslationMm;
  jobs::CalibrationOptions o;
  o.pipeline.redetect = a.redetect;
  o.pipeline.threads = a.threads;
  o.pipeline.detect.subPixHalfWindow = a.subpix;
  o.pipeline.detect.maxImagePixels = static_cast<int64_t>(a.maxImageMpixels * 1e6);
  o.pipeline.allowOutsideImages = a.allowOutsideImages;
  o.pipeline.maxReprojectionRmsPx = a.maxRms;
  o.pipeline.poseMethod = a.poseMethod;
  o.settings = settings;
  if (!session::isTargetPoseMethod(o.pipeline.poseMethod)) {
    std::cerr << "error: --pose-method must be opencv, paraperspective, paraperspective-refined, "
                 "nonlinear or "
                 "weak-perspective\n";
    return 2;
  }
  std::string why;
  if (!o.check(&why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  NullProgress progress;
  auto outcome = jobs::runCalibration(s, a.session, o, progress, StopToken());
  if (!outcome) {
    std::cerr << "error: " << outcome.status().message() << "\n";
    return outcome.status().code() == StatusCode::Degenerate ? 1 : 2;
  }
  if (outcome->pipeline.intrinsicsCalibrated)
    std::cout << "intrinsics calibrated from the session's images: "
              << s.camera->intrinsics.describe() << ", RMS " << outcome->pipeline.intrinsicsRmsPx
              << " px\n";
  for (const auto& m : outcome->pipeline.messages) std::cerr << "warning: " << m << "\n";
  const session::CalibrationResult& r = outcome->result;
  std::cout << outcome->usedSamples << " of " << s.samples.size() << " samples usable\n";
  if (r.report) std::cout << handEyeReportToText(*r.report);
  if (const std::string c = session::compareWithAttached(s, r); !c.empty()) std::cout << c << "\n";
  if (r.refinement)
    std::cout << "reprojection refinement over " << r.refinement->sampleCount << " images: RMS "
              << r.refinement->rmsBeforePx << " -> " << r.refinement->rmsAfterPx << " px\n";
  else if (!r.refinementError.empty())
    std::cerr << "warning: reprojection refinement: " << r.refinementError << "\n";
  for (const auto& f : r.assessment.verdict.flagged) std::cout << "  flagged " << f << "\n";
  for (const auto& o : r.assessment.verdict.outliers)
    std::cout << "  excluded automatically " << o << "\n";
  if (!r.conventions.message.empty())
    std::cerr << "warning: convention check: " << r.conventions.message << "\n";
  const int code = r.assessment.verdict.exitCode;
  (code == 0 ? std::cout : std::cerr)
      << (code == 0 ? "PASS: " : "FAIL: ") << r.assessment.verdict.text << "\n";
  nlohmann::json j = session::calibrationResultToJson(r, s);
  j["session"] = a.session;
  // A run that does not pass (degenerate data, no result, flagged samples) leaves the session
  // file byte-identical; the result is still written to --json OUT.
  if (!a.dryRun && code != 0)
    std::cerr << "the session file is left as it was (this run did not pass); --json OUT still has "
                 "the result\n";
  if (!a.dryRun && code == 0) {
    s.settings = settings;
    s.result = r;
    if (Status st = session::saveSession(a.session, s); !st) {
      std::cerr << "error: " << st.message() << "\n";
      return 2;
    }
  }
  if (!writeJsonOutput(a.json, j)) return 2;
  return code;
}

}  // namespace

void registerCalibrateCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Calibrate a session: detect, intrinsics, poses, every solver, result");
  cmd->add_option("session", a->session, "session file")->required();
  cmd->add_option("--json", a->json, "write the result JSON (the structure of solve --json) here");
  cmd->add_option("--intrinsics", a->intrinsics,
                  "use this intrinsics file instead of the session's");
  cmd->add_option("--motions", a->motions,
                  "auto, first, consecutive, all-pairs (default: the session's settings)");
  cmd->add_option(
      "--method", a->method,
      "tsai-lenz, quaternion, nonlinear, nonlinear-reduced or all (default: the session's)");
  cmd->add_option("--max-rotation-residual-deg", a->maxRotationDeg,
                  "flag samples beyond this rotation residual (default: the session's, 0.5)")
      ->check(positiveNumber("degrees"));
  cmd->add_option("--max-translation-residual-mm", a->maxTranslationMm,
                  "flag samples beyond this translation residual (default: the session's, 2)")
      ->check(positiveNumber("mm"));
  cmd->add_flag("--redetect", a->redetect, "detect again images that already have a detection");
  cmd->add_flag("--no-refine", a->noRefine, "skip the reprojection refinement over all images");
  cmd->add_flag("--refine-intrinsics", a->refineIntrinsics,
                "let the refinement adjust fx, fy, cx, cy and distortion");
  cmd->add_flag("--dry-run", a->dryRun, "do not write the result back to the session");
  cmd->add_option("--pose-method", a->poseMethod,
                  "camera_from_target method: opencv (solvePnP), paraperspective, "
                  "paraperspective-refined, nonlinear, "
                  "weak-perspective (thesis chapter 4)")
      ->capture_default_str();
  cmd->add_option("--max-reprojection", a->maxRms,
                  "reject samples whose target pose reprojects worse (px)")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "detection threads (0: all cores)");
  cmd->add_option("--subpix-window", a->subpix, "cornerSubPix half window in px (0: automatic)");
  cmd->add_flag("--allow-outside-images", a->allowOutsideImages,
                "open images outside the session folder (only for a session you trust)");
  cmd->add_option("--max-image-mpixels", a->maxImageMpixels,
                  "refuse images whose header declares more megapixels (default 50)")
      ->check(CLI::Range(0.001, 1e4));
  cmd->callback([a, &context] { context.exitCode = runCalibrate(*a); });
}

}  // namespace hew::cli
