// `handeye-workbench simulate -o DIR [--setup ...] [--target ...]`: a synthetic session with
// rendered images and its ground truth (DIR/session.json, DIR/ground_truth.json,
// DIR/images/NNN.png).
#include "cli/Command.h"
#include "cli/TargetArgs.h"
#include "handeye/HandEye.h"
#include "sim/SyntheticSession.h"

#include <iostream>

namespace hew::cli {

namespace {

struct SimulateArgs {
  std::string output, setup = "eye-in-hand", intrinsics;
  TargetArgs target;
  int samples = 15, width = 640, height = 480;
  unsigned seed = 1;
  double blur = 0.8, noise = 2.0, exposure = 1.0, robotNoiseMm = 0.0, robotNoiseDeg = 0.0;
  bool noIntrinsics = false;
};

int runSimulate(const SimulateArgs& a) {
  handeye::Setup setup;
  if (!handeye::parseSetup(a.setup, &setup)) {
    std::cerr << "error: --setup must be eye-in-hand or eye-to-hand\n";
    return 2;
  }
  sim::SyntheticSessionOptions o = sim::defaultSyntheticOptions(setup);
  if (a.target.given()) {
    auto t = a.target.spec();
    if (!t) {
      std::cerr << "error: " << t.status().message() << "\n";
      return 2;
    }
    o.target = *t;
  }
  if (!a.intrinsics.empty()) {
    auto c = camera::intrinsicsFromList(a.intrinsics);
    if (!c) {
      std::cerr << "error: " << c.status().message() << "\n";
      return 2;
    }
    o.camera = *c;
  }
  const double sx = static_cast<double>(a.width) / o.camera.width,
               sy = static_cast<double>(a.height) / o.camera.height;
  if (a.intrinsics.empty() && (sx != 1.0 || sy != 1.0)) {
    o.camera.fx *= sx;
    o.camera.fy *= sy;
    o.camera.cx = (o.camera.cx + 0.5) * sx - 0.5;
    o.camera.cy = (o.camera.cy + 0.5) * sy - 0.5;
  }
  o.camera.width = a.width;
  o.camera.height = a.height;
  o.samples = a.samples;
  o.seed = a.seed;
  o.render.blurSigmaPx = a.blur;
  o.render.noiseSigma = a.noise;
  o.render.exposure = a.exposure;
  o.robotNoiseM = a.robotNoiseMm * 1e-3;
  o.robotNoiseDeg = a.robotNoiseDeg;
  o.writeIntrinsics = !a.noIntrinsics;
  NullProgress progress;
  auto s = sim::generateSyntheticSession(o, progress, StopToken());
  if (!s) {
    std::cerr << "error: " << s.status().message() << "\n";
    return 2;
  }
  if (Status st = sim::writeSyntheticSession(*s, a.output); !st) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  std::cout << "wrote " << a.output << "/session.json with " << s->session.samples.size()
            << " images of a " << o.target.describe() << " (" << handeye::setupName(setup)
            << "), truth in " << a.output << "/ground_truth.json\n";
  return 0;
}

}  // namespace

void registerSimulateCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Generate a synthetic session: rendered images, robot poses, ground truth");
  cmd->add_option("-o,--output", a->output, "folder to write")->required();
  cmd->add_option("--setup", a->setup, "eye-in-hand or eye-to-hand")->capture_default_str();
  addTargetOptions(cmd, a->target, false);
  cmd->add_option("--samples", a->samples, "number of robot poses")->capture_default_str();
  cmd->add_option("--seed", a->seed, "random seed")->capture_default_str();
  cmd->add_option("--width", a->width, "image width (px)")->capture_default_str();
  cmd->add_option("--height", a->height, "image height (px)")->capture_default_str();
  cmd->add_option("--camera", a->intrinsics,
                  "fx,fy,cx,cy[,k1,k2,p1,p2,k3] (default: a 640x480 camera with distortion)");
  cmd->add_option("--blur", a->blur, "Gaussian blur sigma (px)")->capture_default_str();
  cmd->add_option("--noise", a->noise, "image noise sigma (grey levels)")->capture_default_str();
  cmd->add_option("--exposure", a->exposure, "exposure gain (1: paper at grey 225)")
      ->capture_default_str();
  cmd->add_option("--robot-noise-mm", a->robotNoiseMm,
                  "robot repeatability, translation sigma per axis (mm)");
  cmd->add_option("--robot-noise-deg", a->robotNoiseDeg,
                  "robot repeatability, rotation sigma per axis (deg)");
  cmd->add_flag("--no-intrinsics", a->noIntrinsics,
                "leave the intrinsics out of the session (calibrate computes them)");
  cmd->callback([a, &context] { context.exitCode = runSimulate(*a); });
}

}  // namespace hew::cli
