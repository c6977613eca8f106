#include "selfcalib/SelfCalibStudy.h"

#include "geometry/Rotation.h"
#include "selfcalib/SelfCalibration.h"
#include "selfcalib/SyntheticScene.h"

#include <cmath>
#include <string>

namespace hew::selfcalib {

namespace {

struct Errors {
  double sum[7] = {0, 0, 0, 0,
                   0, 0, 0};  // α_u %, α_v %, skew px, u_c px, v_c px, rot deg, trans mm
  int count = 0, failures = 0;
  void add(const Intrinsics5& e, const geometry::Rigid3& x, const SyntheticScene& s) {
    const Intrinsics5& t = s.intrinsics;
    const double v[7] = {
        100.0 * (e.alphaU - t.alphaU) / std::abs(t.alphaU),
        100.0 * (e.alphaV - t.alphaV) / t.alphaV,
        e.skew - t.skew,
        e.uc - t.uc,
        e.vc - t.vc,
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

void runCell(const StudyOptions& a, bool exact, int positions, double noise, std::ostream& csv) {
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
    auto r = exact ? runSelfCalibrationFromProjective(o, s.tracks, exactProjective(s, so.seed + 3u),
                                                      s.baseFromGripper, progress, StopToken())
                   : runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
    if (!r) {
      ++eq36.failures;
      ++bundle.failures;
      continue;
    }
    eq36.add(r->upgrade.camera.intrinsics, r->upgrade.camera.cameraFromGripper, s);
    bundle.add(r->intrinsics, r->cameraFromGripper, s);
  }
  const std::string head = std::string(exact ? "exact" : "estimated") + ',' +
                           std::to_string(positions) + ',' + std::to_string(noise).substr(0, 4);
  writeErrors(csv, head + ",eq36", eq36);
  writeErrors(csv, head + ",bundle", bundle);
}

// One run at 7 positions, σ = 0.15 px: the values to put beside Tab. 3.1.
void writeTab31(const StudyOptions& a, std::ostream& out) {
  out << "source,alpha_u_px,alpha_v_px,alpha_u_over_alpha_v,skew_px,u_c_px,v_c_px,x_rotation_err_"
         "deg,x_translation_err_mm\n";
  auto row = [&](const std::string& name, const Intrinsics5& c, double rotDeg, double trMm) {
    out << name << ',' << c.alphaU << ',' << c.alphaV << ',' << c.alphaU / c.alphaV << ',' << c.skew
        << ',' << c.uc << ',' << c.vc << ',' << rotDeg << ',' << trMm << '\n';
  };
  SceneOptions so;
  so.noisePx = 0.15;
  so.seed = a.seed;
  const SyntheticScene s = makeScene(so);
  std::mt19937 rng(a.seed + 7u);
  const SelfCalibOptions o = studyOptions(rng);
  row("truth", s.intrinsics, 0, 0);
  row("initialisation", tab31Initialisation(),
      geometry::angleBetween(o.initialCameraFromGripper->rotation(),
                             s.cameraFromGripper.rotation()) *
          180 / M_PI,
      1000 *
          (o.initialCameraFromGripper->translation() - s.cameraFromGripper.translation()).norm());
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
  err(r->upgrade.camera.cameraFromGripper, r->upgrade.camera.intrinsics,
      "self-calibration eq. 3.6");
  err(r->cameraFromGripper, r->intrinsics, "self-calibration + Euclidean bundle");
}

// The two degenerate motion sets: both must be refused.
int writeDegenerate(std::ostream& out) {
  out << "motions,refused,message\n";
  int accepted = 0;
  for (auto [kind, name] : {std::pair{SceneMotions::ParallelAxes, "parallel-axes"},
                            std::pair{SceneMotions::Spherical, "zero-pitch"}}) {
    SceneOptions so;
    so.motions = kind;
    const SyntheticScene s = makeScene(so);
    SelfCalibOptions o;
    o.initialIntrinsics = tab31Initialisation();
    NullProgress progress;
    auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
    const bool refused = !r && r.status().code() == StatusCode::Degenerate;
    accepted += refused ? 0 : 1;
    out << name << ',' << (refused ? "yes" : "no") << ",\""
        << (r ? std::string("accepted") : r.status().message()) << "\"\n";
  }
  return accepted;
}

}  // namespace

bool StudyOptions::check(std::string* why) const {
  if (trials < 1 || noisePx.empty() || minPositions < 3 || maxPositions < minPositions) {
    if (why)
      *why = "study: trials >= 1, at least one noise level, 3 <= minPositions <= maxPositions";
    return false;
  }
  for (double n : noisePx)
    if (!(n >= 0.0)) {
      if (why) *why = "study: noise levels must be >= 0";
      return false;
    }
  return true;
}

Status runSelfCalibStudy(const StudyOptions& a, const StudyOutputs& out, ProgressSink& progress,
                         const StopToken& stop) {
  if (std::string why; !a.check(&why)) return Status::invalidInput(why);
  if (!out.errors || !out.tab31 || !out.degenerate)
    return Status::invalidInput("study: three output streams needed");
  std::ostream& csv = *out.errors;
  csv << "projective,positions,noise_px,stage,trials,failures,alpha_u_err_pct_rms,alpha_v_err_pct_"
         "rms,skew_err_px_rms,"
         "u_c_err_px_rms,v_c_err_px_rms,x_rotation_err_deg_rms,x_translation_err_mm_rms\n";
  const int cells = 2 * static_cast<int>(a.noisePx.size()) * (a.maxPositions - a.minPositions + 1);
  int done = 0;
  for (bool exact : {true, false})
    for (double noise : a.noisePx)
      for (int n = a.minPositions; n <= a.maxPositions; ++n) {
        if (stop.stopRequested()) return Status::cancelled("study stopped");
        progress.report(static_cast<double>(done++) / cells,
                        std::string(exact ? "exact" : "estimated") + " projective, sigma " +
                            std::to_string(noise).substr(0, 4) + " px, " + std::to_string(n) +
                            " positions");
        runCell(a, exact, n, noise, csv);
      }
  writeTab31(a, *out.tab31);
  const int accepted = writeDegenerate(*out.degenerate);
  progress.report(1.0, "done");
  return accepted == 0 ? Status::ok() : Status::degenerate("a degenerate motion set was accepted");
}

}  // namespace hew::selfcalib
