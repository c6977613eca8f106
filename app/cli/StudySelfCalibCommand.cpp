// `handeye-workbench study selfcalib`: the synthetic reproduction of thesis Tab. 3.1 (notes
// "Proposed synthetic reproduction"): the Tab. 3.1 camera (α_u = −2080, α_v = 1415, (260,
// 222), 512 × 512), the thesis' offline X, the 460-point multi-depth grid about 1 m away,
// Tab. 3.1's initialisation (−1700, 1000, 0, 256, 256; X̃ off by 5° and 2 cm), image noise σ,
// 3..7 positions; errors of the intrinsics and X against the truth, straight from eq. 3.6 and
// after the Euclidean bundle, with (a) an exact projective reconstruction N_i = M_i H
// (isolating eq. 3.6) and (b) one estimated from the noisy images. Also the two degenerate
// motion sets, which must be refused. CSV out.
#include "cli/Command.h"
#include "geometry/Rotation.h"
#include "selfcalib/SelfCalibration.h"
#include "selfcalib/SyntheticScene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace hew::cli {

namespace {

using namespace selfcalib;

struct StudyArgs {
  std::string out = "study-selfcalib";
  int trials = 5;
  unsigned seed = 1995;
  std::string noise = "0,0.1,0.2,0.5";
};

struct Errors {
  double sum[7] = {0, 0, 0, 0, 0, 0, 0};  // α_u %, α_v %, skew px, u_c px, v_c px, rot deg, trans mm
  int count = 0, failures = 0;
  void add(const Intrinsics5& e, const geometry::Rigid3& x, const SyntheticScene& s) {
    const Intrinsics5& t = s.intrinsics;
    const double v[7] = {100.0 * (e.alphaU - t.alphaU) / std::abs(t.alphaU), 100.0 * (e.alphaV - t.alphaV) / t.alphaV,
                         e.skew - t.skew, e.uc - t.uc, e.vc - t.vc,
                         geometry::angleBetween(x.rotation(), s.cameraFromGripper.rotation()) * 180.0 / M_PI,
                         1000.0 * (x.translation() - s.cameraFromGripper.translation()).norm()};
    for (int k = 0; k < 7; ++k) sum[k] += v[k] * v[k];
    ++count;
  }
};

void writeErrors(std::ostream& out, const std::string& prefix, const Errors& e) {
  out << prefix << ',' << e.count << ',' << e.failures;
  for (double s : e.sum) {
    out << ',';
    if (e.count) out << std::sqrt(s / e.count);
  }
  out << '\n';
}

SelfCalibOptions studyOptions(std::mt19937& rng) {
  SelfCalibOptions o;
  o.initialIntrinsics = tab31Initialisation();
  o.initialCameraFromGripper = perturb(tab31CameraFromGripper(), 5.0, 0.02, rng);
  o.bundle.computeCovariance = false;
  return o;
}

void runCell(const StudyArgs& a, bool exact, int positions, double noise, std::ostream& csv) {
  Errors eq36, bundle;
  for (int trial = 0; trial < a.trials; ++trial) {
    SceneOptions so;
    so.positions = positions;
    so.noisePx = noise;
    so.seed = a.seed + 1000u * static_cast<unsigned>(trial) + static_cast<unsigned>(positions);
    const SyntheticScene s = makeScene(so);
    std::mt19937 rng(so.seed + 7u);
    const SelfCalibOptions o = studyOptions(rng);
    NullProgress progress;
    auto r = exact ? runSelfCalibrationFromProjective(o, s.tracks, exactProjective(s, so.seed + 3u), s.baseFromGripper,
                                                      progress, StopToken())
                   : runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
    if (!r) {
      ++eq36.failures;
      ++bundle.failures;
      continue;
    }
    eq36.add(r->upgrade.camera.intrinsics, r->upgrade.camera.cameraFromGripper, s);
    bundle.add(r->intrinsics, r->cameraFromGripper, s);
  }
  const std::string head = std::string(exact ? "exact" : "estimated") + ',' + std::to_string(positions) + ',' +
                           std::to_string(noise).substr(0, 4);
  writeErrors(csv, head + ",eq36", eq36);
  writeErrors(csv, head + ",bundle", bundle);
}

// One run at 7 positions, σ = 0.15 px: the values to put beside Tab. 3.1.
void writeTab31(const StudyArgs& a, std::ostream& out) {
  out << "source,alpha_u_px,alpha_v_px,alpha_u_over_alpha_v,skew_px,u_c_px,v_c_px,x_rotation_err_deg,x_translation_err_mm\n";
  auto row = [&](const std::string& name, const Intrinsics5& c, double rotDeg, double trMm) {
    out << name << ',' << c.alphaU << ',' << c.alphaV << ',' << c.alphaU / c.alphaV << ',' << c.skew << ',' << c.uc << ','
        << c.vc << ',' << rotDeg << ',' << trMm << '\n';
  };
  SceneOptions so;
  so.noisePx = 0.15;
  so.seed = a.seed;
  const SyntheticScene s = makeScene(so);
  std::mt19937 rng(a.seed + 7u);
  const SelfCalibOptions o = studyOptions(rng);
  row("truth", s.intrinsics, 0, 0);
  row("initialisation", tab31Initialisation(),
      geometry::angleBetween(o.initialCameraFromGripper->rotation(), s.cameraFromGripper.rotation()) * 180 / M_PI,
      1000 * (o.initialCameraFromGripper->translation() - s.cameraFromGripper.translation()).norm());
  NullProgress progress;
  auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
  if (!r) {
    out << "self-calibration failed: " << r.status().message() << '\n';
    return;
  }
  auto err = [&](const geometry::Rigid3& x, const Intrinsics5& c, const std::string& name) {
    row(name, c, geometry::angleBetween(x.rotation(), s.cameraFromGripper.rotation()) * 180 / M_PI,
        1000 * (x.translation() - s.cameraFromGripper.translation()).norm());
  };
  err(r->upgrade.camera.cameraFromGripper, r->upgrade.camera.intrinsics, "self-calibration eq. 3.6");
  err(r->cameraFromGripper, r->intrinsics, "self-calibration + Euclidean bundle");
}

// The two degenerate motion sets: both must be refused.
int writeDegenerate(std::ostream& out) {
  out << "motions,refused,message\n";
  int accepted = 0;
  for (auto [kind, name] : {std::pair{SceneMotions::ParallelAxes, "parallel-axes"}, std::pair{SceneMotions::Spherical, "zero-pitch"}}) {
    SceneOptions so;
    so.motions = kind;
    const SyntheticScene s = makeScene(so);
    SelfCalibOptions o;
    o.initialIntrinsics = tab31Initialisation();
    NullProgress progress;
    auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
    const bool refused = !r && r.status().code() == StatusCode::Degenerate;
    accepted += refused ? 0 : 1;
    out << name << ',' << (refused ? "yes" : "no") << ",\"" << (r ? std::string("accepted") : r.status().message()) << "\"\n";
  }
  return accepted;
}

int runStudy(const StudyArgs& a) {
  std::vector<double> noises;
  std::stringstream ss(a.noise);
  for (std::string item; std::getline(ss, item, ',');) noises.push_back(std::stod(item));
  std::filesystem::create_directories(a.out);
  std::ofstream csv(a.out + "/errors.csv");
  csv << "projective,positions,noise_px,stage,trials,failures,alpha_u_err_pct_rms,alpha_v_err_pct_rms,skew_err_px_rms,"
         "u_c_err_px_rms,v_c_err_px_rms,x_rotation_err_deg_rms,x_translation_err_mm_rms\n";
  for (bool exact : {true, false})
    for (double noise : noises)
      for (int n = 3; n <= 7; ++n) {
        std::cout << (exact ? "exact" : "estimated") << " projective, sigma " << noise << " px, " << n << " positions\n";
        runCell(a, exact, n, noise, csv);
      }
  std::ofstream tab(a.out + "/tab31.csv");
  writeTab31(a, tab);
  std::ofstream deg(a.out + "/degenerate.csv");
  const int accepted = writeDegenerate(deg);
  std::cout << "wrote " << a.out << "/errors.csv, tab31.csv, degenerate.csv\n";
  return accepted == 0 ? 0 : 1;
}

}  // namespace

void registerStudySelfCalibCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<StudyArgs>();
  CLI::App* cmd = studyCommand(app)->add_subcommand("selfcalib", "Self-calibration without a target: thesis Tab. 3.1 (chapter 3)");
  cmd->add_option("--out", a->out, "output folder")->capture_default_str();
  cmd->add_option("--trials", a->trials, "trials per cell")->capture_default_str();
  cmd->add_option("--seed", a->seed, "random seed")->capture_default_str();
  cmd->add_option("--noise", a->noise, "comma-separated pixel noise levels")->capture_default_str();
  cmd->callback([a, &context] { context.exitCode = runStudy(*a); });
}

}  // namespace hew::cli
