// `handeye-workbench intrinsics DIR_OR_SESSION --target ... [--json OUT]`: OpenCV
// calibrateCamera on the images of a folder or of a session, per-image RMS and outliers.
#include "camera/IntrinsicCalibration.h"
#include "camera/IntrinsicsIo.h"
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "cli/TargetArgs.h"
#include "jobs/ImageIntrinsics.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"

#include <filesystem>
#include <iostream>

namespace hew::cli {

namespace {

struct IntrinsicsArgs {
  std::string input, json, saveOpenCv, saveRos, model = "plumb-bob";
  TargetArgs target;
  bool fixAspect = false, zeroTangent = false, fixK3 = false, fixPrincipalPoint = false,
       writeSession = false;
  int subpix = 0, threads = 0;
};

// The images of a folder (sorted), or of a session (its target too); "" or the error.
std::string collectImages(const IntrinsicsArgs& a, std::vector<std::string>& paths,
                          std::optional<targets::TargetSpec>& spec,
                          std::optional<session::Session>& sess) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(a.input, ec)) {
    for (const auto& e : fs::directory_iterator(a.input, ec)) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".pgm" ||
          ext == ".tif")
        paths.push_back(e.path().string());
    }
    std::sort(paths.begin(), paths.end());
    if (paths.empty()) return "no images (png, jpg, bmp, pgm, tif) in " + a.input;
  } else if (fs::is_regular_file(a.input, ec)) {
    auto s = session::loadSession(a.input);
    if (!s) return s.status().message();
    sess = std::move(*s);
    // The command line names the file: its images are opened wherever they are.
    paths = jobs::sessionImages(*sess, a.input, true).paths;
    spec = sess->target;
  } else {
    return a.input + " is neither a folder of images nor a session file";
  }
  if (a.target.given()) {
    auto t = a.target.spec();
    if (!t) return t.status().message();
    spec = *t;
  }
  if (!spec) return "give the target (--target chessboard --cols 9 --rows 6 --square 0.025)";
  return {};
}

// fx, fy, cx, cy, the model and its coefficients by name, rms_px, the target and each image.
nlohmann::json outcomeJson(const jobs::ImageIntrinsicsOutcome& outcome,
                           const targets::TargetSpec& spec) {
  const camera::IntrinsicCalibrationResult& r = outcome.result;
  const auto& c = r.intrinsics;
  nlohmann::json j = session::intrinsicsToJson(c);
  j["rms_px"] = r.rmsPx;
  j["target"] = session::targetToJson(spec);
  const std::vector<std::string> names = camera::distortionCoefficientNames(c.model);
  for (size_t k = 0; k < c.distortion.size() && k < names.size(); ++k)
    j[names[k]] = c.distortion[k];
  nlohmann::json images = nlohmann::json::array();
  for (size_t k = 0; k < r.views.size(); ++k)
    images.push_back({{"image", outcome.paths[r.views[k]]},
                      {"rms_px", r.viewRmsPx[k]},
                      {"outlier", static_cast<bool>(r.viewOutlier[k])}});
  j["images"] = images;
  j["images_used"] = r.views.size();
  j["images_total"] = outcome.paths.size();
  return j;
}

int runIntrinsics(const IntrinsicsArgs& a) {
  std::vector<std::string> paths;
  std::optional<targets::TargetSpec> spec;
  std::optional<session::Session> sess;
  if (std::string why = collectImages(a, paths, spec, sess); !why.empty()) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  jobs::ImageIntrinsicsOptions o;
  auto model = camera::distortionModelFromName(a.model);
  if (!model) {
    std::cerr << "error: --model must be none, plumb-bob, rational or fisheye\n";
    return 2;
  }
  o.calibration.model = *model;
  o.calibration.fixAspectRatio = a.fixAspect;
  o.calibration.zeroTangential = a.zeroTangent;
  o.calibration.fixK3 = a.fixK3;
  o.calibration.fixPrincipalPoint = a.fixPrincipalPoint;
  o.detect.subPixHalfWindow = a.subpix;
  o.threads = a.threads;
  NullProgress progress;
  auto outcome = jobs::calibrateIntrinsicsFromImages(paths, *spec, o, progress, StopToken());
  if (!outcome) {
    std::cerr << "error: " << outcome.status().message() << "\n";
    return outcome.status().code() == StatusCode::Degenerate ? 1 : 2;
  }
  for (const std::string& w : outcome->warnings) std::cerr << "warning: " << w << "\n";
  const camera::IntrinsicCalibrationResult* r = &outcome->result;
  const auto& c = r->intrinsics;
  std::cout << "intrinsics from " << r->views.size() << " of " << paths.size()
            << " images: " << c.describe() << "\nRMS reprojection " << r->rmsPx << " px\n";
  for (size_t k = 0; k < r->views.size(); ++k)
    if (r->viewOutlier[k])
      std::cout << "  outlier: " << paths[r->views[k]] << " at " << r->viewRmsPx[k]
                << " px (remove it or check its corners)\n";
  nlohmann::json j = outcomeJson(*outcome, *spec);
  j["fix_aspect_ratio"] = a.fixAspect;
  if (!writeJsonOutput(a.json, j)) return 2;
  if (!a.saveOpenCv.empty()) {
    if (Status s = camera::saveIntrinsicsOpenCv(a.saveOpenCv, c); !s) {
      std::cerr << "error: " << s.message() << "\n";
      return 2;
    }
  }
  if (!a.saveRos.empty()) {
    if (Status s = camera::saveRosCameraInfo(a.saveRos, c); !s) {
      std::cerr << "error: " << s.message() << "\n";
      return 2;
    }
  }
  if (sess && a.writeSession) {
    // The target poses were estimated with the old intrinsics: estimated again.
    session::PipelineReport report;
    if (Status s = session::applyIntrinsics(*sess, session::CameraInfo{c, "calibrated", r->rmsPx},
                                            session::PipelineOptions{}, report);
        !s) {
      std::cerr << "error: " << s.message() << "\n";
      return 2;
    }
    if (Status s = session::saveSession(a.input, *sess); !s) {
      std::cerr << "error: " << s.message() << "\n";
      return 2;
    }
    std::cout << "intrinsics written to " << a.input << "\n";
  }
  return 0;
}

}  // namespace

void registerIntrinsicsCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<IntrinsicsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "intrinsics", "Calibrate the camera intrinsics from the images of a folder or a session");
  cmd->add_option("input", a->input, "folder of images, or a session file")->required();
  addTargetOptions(cmd, a->target, false);
  cmd->add_option("--model", a->model,
                  "distortion model: none, plumb-bob (k1 k2 p1 p2 k3), rational, fisheye")
      ->capture_default_str();
  cmd->add_flag("--fix-aspect", a->fixAspect, "keep fx / fy = 1");
  cmd->add_flag("--zero-tangent", a->zeroTangent, "p1 = p2 = 0");
  cmd->add_flag("--fix-k3", a->fixK3, "k3 = 0 (plumb-bob with k1 k2 p1 p2)");
  cmd->add_flag("--fix-principal-point", a->fixPrincipalPoint,
                "principal point at the image centre");
  cmd->add_option("--subpix-window", a->subpix,
                  "cornerSubPix half window in px (0: a third of the corner spacing; "
                  "OpenCV's calibration sample uses 11)");
  cmd->add_option("--threads", a->threads, "detection threads (0: all cores)");
  cmd->add_option("--json", a->json, "write fx, fy, cx, cy, the distortion and rms_px here");
  cmd->add_option("--save-opencv", a->saveOpenCv, "also write an OpenCV FileStorage YAML/XML");
  cmd->add_option("--save-ros", a->saveRos, "also write a ROS camera_info YAML");
  cmd->add_flag("--write-session", a->writeSession,
                "store the intrinsics in the session (input is a session)");
  cmd->callback([a, &context] { context.exitCode = runIntrinsics(*a); });
}

}  // namespace hew::cli
