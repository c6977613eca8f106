#include "handeye/HandEye.h"

#include "base/NumberFormat.h"
#include "geometry/Rotation.h"
#include "geometry/RotationMean.h"
#include "geometry/Units.h"
#include "handeye/RotationSolvers.h"
#include "handeye/Validation.h"
#include "handeye/detail/Determinacy.h"
#include "handeye/detail/HandEyeMethods.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string_view>

namespace hew::handeye {

namespace {

using geometry::kDegPerRad;
using geometry::kRadPerDeg;

using Clock = std::chrono::steady_clock;
double microsecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

// The problem of section 2.5 for AX = XB from motions, axes in canonical orientation.
RotationTranslationProblem buildProblem(const std::vector<Motion>& motions, double minAxisAngleRad,
                                        const StopToken& stop = StopToken()) {
  RotationTranslationProblem pr;
  pr.reserve(motions.size());
  for (const Motion& m : motions) {
    if ((pr.size() & 0xfff) == 0 && stop.stopRequested()) break;  // the caller returns Cancelled
    const auto aa = geometry::axisAngleFromRotation(m.camera2FromCamera1.rotation());
    const auto bb = geometry::axisAngleFromRotation(m.gripper2FromGripper1.rotation());
    pr.v.push_back(bb.axis);       // n_B
    pr.vPrime.push_back(aa.axis);  // n_A
    pr.k.push_back(m.camera2FromCamera1.rotation());
    pr.p.push_back(m.gripper2FromGripper1.translation());
    pr.pPrime.push_back(m.camera2FromCamera1.translation());
    pr.angle.push_back(std::max(aa.angle, bb.angle));
    pr.angleK.push_back(aa.angle);
    pr.angleV.push_back(bb.angle);
    pr.useAxis.push_back(std::min(aa.angle, bb.angle) >= minAxisAngleRad);
    pr.weight.push_back(std::sin(0.25 * (aa.angle + bb.angle)));  // sin(θ/2), θ the mean angle
  }
  return pr;
}

// The motions (A, B) of the pairs (eq. 2.2–2.3); false when a stop was requested.
bool buildMotions(const std::vector<PoseSample>& samples,
                  const std::vector<std::pair<size_t, size_t>>& pairs, const StopToken& stop,
                  std::vector<Motion>* motions) {
  std::vector<Rigid3> targetFromCamera, gripperFromBase;
  targetFromCamera.reserve(samples.size());
  gripperFromBase.reserve(samples.size());
  for (const auto& s : samples) {
    targetFromCamera.push_back(s.cameraFromTarget.inverse());
    gripperFromBase.push_back(s.baseFromGripper.inverse());
  }
  motions->clear();
  motions->reserve(pairs.size());
  for (const auto& [i, j] : pairs) {
    if ((motions->size() & 0xfff) == 0 && stop.stopRequested()) return false;
    Motion m;
    m.from = i;
    m.to = j;
    m.camera2FromCamera1 =
        samples[j].cameraFromTarget * targetFromCamera[i];  // A = A2 A1⁻¹, eq. 2.2
    m.gripper2FromGripper1 =
        gripperFromBase[j] * samples[i].baseFromGripper;  // B = B2⁻¹ B1, eq. 2.3
    motions->push_back(m);
  }
  return true;
}

}  // namespace

SpreadResiduals spreadResiduals(const std::vector<Rigid3>& perSample, Rigid3* mean) {
  SpreadResiduals s;
  *mean = geometry::meanTransform(perSample);
  double sr2 = 0.0, st2 = 0.0;
  for (const auto& x : perSample) {
    const double r = geometry::angleBetween(mean->rotation(), x.rotation()) * kDegPerRad;
    const double t = (x.translation() - mean->translation()).norm();
    s.rotationDeg.push_back(r);
    s.translationM.push_back(t);
    s.rotationDegMean += r;
    s.translationMMean += t;
    s.rotationDegMax = std::max(s.rotationDegMax, r);
    s.translationMMax = std::max(s.translationMMax, t);
    sr2 += r * r;
    st2 += t * t;
  }
  const double n = static_cast<double>(std::max<size_t>(perSample.size(), 1));
  s.rotationDegMean /= n;
  s.translationMMean /= n;
  s.rotationDegRms = std::sqrt(sr2 / n);
  s.translationMRms = std::sqrt(st2 / n);
  return s;
}

namespace {

std::vector<MotionInvariants> invariantsOf(const std::vector<Motion>& motions,
                                           const RotationTranslationProblem& pr,
                                           const HandEyeOptions& o,
                                           const StopToken& stop = StopToken()) {
  std::vector<MotionInvariants> out;
  out.reserve(pr.size());
  for (size_t i = 0; i < pr.size(); ++i) {
    if ((i & 0xfff) == 0 && stop.stopRequested()) break;  // the caller returns Cancelled
    MotionInvariants inv;
    inv.from = motions[i].from;
    inv.to = motions[i].to;
    inv.angleCameraDeg = pr.angleK[i] * kDegPerRad;
    inv.angleGripperDeg = pr.angleV[i] * kDegPerRad;
    inv.pitchCameraM = pr.pPrime[i].dot(pr.vPrime[i]);
    inv.pitchGripperM = pr.p[i].dot(pr.v[i]);
    inv.angleMismatchDeg = std::abs(inv.angleCameraDeg - inv.angleGripperDeg);
    inv.pitchMismatchM = pr.useAxis[i] ? std::abs(inv.pitchCameraM - inv.pitchGripperM)
                                       : std::abs(pr.pPrime[i].norm() - pr.p[i].norm());
    inv.inconsistent = inv.angleMismatchDeg > o.invariantAngleToleranceDeg ||
                       inv.pitchMismatchM > o.invariantPitchToleranceM;
    out.push_back(inv);
  }
  return out;
}

// A sample is inconsistent when more than half of its motions break the invariants.
std::vector<std::string> samplesBreakingInvariants(
    const std::vector<PoseSample>& samples, const std::vector<MotionInvariants>& invariants) {
  std::vector<int> flaggedPerSample(samples.size(), 0), motionsPerSample(samples.size(), 0);
  for (const auto& inv : invariants)
    for (size_t s : {inv.from, inv.to}) {
      ++motionsPerSample[s];
      if (inv.inconsistent) ++flaggedPerSample[s];
    }
  std::vector<std::string> out;
  for (size_t s = 0; s < samples.size(); ++s)
    if (motionsPerSample[s] > 0 && 2 * flaggedPerSample[s] > motionsPerSample[s])
      out.push_back(samples[s].id);
  return out;
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << "(";
  for (int k = 0; k < 3; ++k)  // rounded first: no "-0.00"
    s << (k ? ", " : "") << std::round(v(k) * 100.0) / 100.0 + 0.0;
  s << ")";
  return s.str();
}

// Why the motions do not determine X's rotation, "" when they do. Refused: rotations all
// about one axis (whatever the noise); and, when the predicted 1σ of X's rotation about its
// least determined direction exceeds maxRotationSigmaDeg, motions whose angles are small
// (RMS of 2 sin(θ/2) below 2 sin 5°) or whose axes limit it (conditioning above 3). Well
// spread, large motions with noisy poses are solved (a warning says how well).
std::string axisDegeneracy(const Diagnostics& d, const detail::RotationDeterminacy& det,
                           const HandEyeOptions& o) {
  const bool sigmaTooLarge = d.leastDeterminedRotationDeg > o.maxRotationSigmaDeg;
  const bool oneAxis = d.largestAxisSpreadDeg < o.minAxisSpreadDeg ||
                       d.weightedAxisSpreadDeg < o.minAxisSpreadDeg ||
                       det.spreadOverNoise < o.singleAxisSpreadOverNoise;
  const bool smallAngles = det.weightedAxisSingularValues(0) < 2.0 * std::sin(5.0 * kRadPerDeg);
  const bool axisLimited = det.axisConditioning > 3.0;
  if (!((smallAngles && (oneAxis || sigmaTooLarge)) || oneAxis || (sigmaTooLarge && axisLimited)))
    return "";  // determined (the common case: no message is built)
  const std::string robotFrame = o.setup == Setup::EyeInHand ? "gripper" : "base";
  const std::string determined =
      " (weighted by their angles, the axes spread by " + formatFixed(d.weightedAxisSpreadDeg, 2) +
      "°; X's rotation about the axis is known to ±" +
      formatFixed(d.leastDeterminedRotationDeg, 2) + "° (1σ) with the rotation noise of " +
      formatFixed(d.rotationNoiseDeg, 3) + "° the motions show)";
  if (smallAngles && (oneAxis || sigmaTooLarge))
    return "rotation angles too small to determine X's rotation" + determined +
           ": rotate the gripper by 20° or more between poses";
  if (oneAxis)
    return "the rotations are all about one axis (SCARA / turntable?): X's rotation about that "
           "axis and its translation along it are not determined" +
           determined + "; determined is only that X maps the " + robotFrame + " axis " +
           vec(d.commonAxisGripper) + " onto the camera axis " + vec(d.commonAxisCamera) +
           " (thesis eq. 2.16, 2.19): rotate the gripper about a different axis by 20° or more";
  if (sigmaTooLarge && axisLimited)
    return "the rotation axes are nearly parallel: X's rotation about the common axis " +
           vec(d.commonAxisGripper) + " (" + robotFrame + " frame) is poorly determined" +
           determined + ": rotate the gripper about a different axis by 20° or more";
  return "";
}

// Degeneracy, in the order a technician can fix it; warnings when the data pass.
void judgeDegeneracy(const std::vector<double>& anglesDeg, size_t sampleCount,
                     const detail::RotationDeterminacy& det, const HandEyeOptions& o,
                     Diagnostics& d) {
  int bigMotions = 0;
  for (double a : anglesDeg)
    if (a >= o.minMotionAngleDeg) ++bigMotions;
  if (sampleCount < 3) {
    d.degenerate = true;
    d.degenerateReason = "only " + std::to_string(sampleCount) +
                         " samples: hand-eye calibration needs at least 3 poses (2 motions) whose "
                         "rotation axes differ; "
                         "take 10 or more";
  } else if (bigMotions < 2) {
    d.degenerate = true;
    d.degenerateReason =
        "rotation angles too small: the largest motion between samples rotates by " +
        formatFixed(d.maxMotionAngleDeg, 2) + "° (need at least two motions above " +
        formatFixed(o.minMotionAngleDeg, 1) + "°): rotate the gripper by 20° or more between poses";
  } else if (std::string why = axisDegeneracy(d, det, o); !why.empty()) {
    d.degenerate = true;
    d.singleAxis = why.rfind("the rotations are all about one axis", 0) == 0;
    d.degenerateReason = why;
  }
  if (d.degenerate) return;
  if (d.leastDeterminedRotationDeg > o.maxRotationSigmaDeg)
    d.warnings.push_back("noisy poses: with the rotation noise of " +
                         formatFixed(d.rotationNoiseDeg, 2) +
                         "° the motions show, X's rotation is determined to ±" +
                         formatFixed(d.leastDeterminedRotationDeg, 2) +
                         "° (1σ) at best: more samples or more accurate poses improve it");
  if (d.weightedAxisSpreadDeg < 15.0)
    d.warnings.push_back(
        "rotation axes span only " + formatFixed(d.weightedAxisSpreadDeg, 1) +
        "° (weighted by their angles): the translation along the common axis is poorly "
        "determined; vary the rotation axes");
  if (d.medianMotionAngleDeg < 10.0)
    d.warnings.push_back(
        "median motion angle is " + formatFixed(d.medianMotionAngleDeg, 1) +
        "°: larger rotations between poses (30° or more) give a more accurate result");
  for (const auto& id : d.inconsistentSamples)
    d.warnings.push_back("sample " + id +
                         " is inconsistent with the others (camera and robot motions disagree in "
                         "rotation angle or "
                         "translation along the axis): check it or exclude it");
}

void fillDiagnostics(const std::vector<PoseSample>& samples, const std::vector<Motion>& motions,
                     const RotationTranslationProblem& pr, const HandEyeOptions& o, Diagnostics& d,
                     const StopToken& stop) {
  d.sampleCount = samples.size();
  d.motionCount = motions.size();
  std::vector<double> angles;
  angles.reserve(pr.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  int axisCount = 0;
  for (size_t i = 0; i < pr.size(); ++i) {
    angles.push_back(pr.angleV[i] * kDegPerRad);
    if (pr.useAxis[i]) {
      scatter += pr.v[i] * pr.v[i].transpose();
      ++axisCount;
    }
  }
  if (!angles.empty()) {
    std::vector<double> sorted = angles;
    std::sort(sorted.begin(), sorted.end());
    d.minMotionAngleDeg = sorted.front();
    d.maxMotionAngleDeg = sorted.back();
    d.medianMotionAngleDeg = sorted[sorted.size() / 2];
  }
  if (axisCount > 0) {
    // Singular values of the stacked axes (n×3) / sqrt(n) = sqrt(eig(Σ n nᵀ / n)).
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(scatter / axisCount);
    for (int k = 0; k < 3; ++k)
      d.axisSingularValues(k) = std::sqrt(std::max(0.0, es.eigenvalues()(2 - k)));
    const Eigen::Vector3d principal = es.eigenvectors().col(2);
    double spread = 0.0;
    for (size_t i = 0; i < pr.size(); ++i)
      if (pr.useAxis[i])
        spread = std::max(spread, std::acos(std::min(1.0, std::abs(pr.v[i].dot(principal)))));
    d.largestAxisSpreadDeg = spread * kDegPerRad;
  }
  const detail::RotationDeterminacy det =
      detail::rotationDeterminacy(pr, samples.size(), o.minRotationNoiseDeg * kRadPerDeg);
  d.weightedAxisSpreadDeg = det.weightedAxisSpreadRad * kDegPerRad;
  d.rotationNoiseDeg = det.rotationNoiseRad * kDegPerRad;
  d.leastDeterminedRotationDeg = det.leastDeterminedSigmaRad * kDegPerRad;
  d.commonAxisGripper = det.commonAxisGripper;
  d.commonAxisCamera = det.commonAxisCamera;

  // Screw invariants (eq. 2.22–2.23) with the oriented axes.
  d.invariants = invariantsOf(motions, pr, o, stop);
  if (stop.stopRequested()) return;
  d.inconsistentSamples = samplesBreakingInvariants(samples, d.invariants);
  judgeDegeneracy(angles, samples.size(), det, o, d);
}

}  // namespace

bool HandEyeOptions::check(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (methods.empty()) return fail("no solver method selected");
  if (!(minAxisAngleDeg >= 0.0 && minAxisAngleDeg < 90.0))
    return fail("min axis angle must be in [0, 90) degrees");
  if (!(minMotionAngleDeg >= 0.0 && minMotionAngleDeg < 180.0))
    return fail("min motion angle must be in [0, 180) degrees");
  if (!(minAxisSpreadDeg >= 0.0 && minAxisSpreadDeg < 90.0))
    return fail("min axis spread must be in [0, 90) degrees");
  if (!(maxRotationSigmaDeg > 0.0))
    return fail("the largest rotation uncertainty (1σ) must be positive degrees");
  if (!(minRotationNoiseDeg > 0.0) || !(singleAxisSpreadOverNoise >= 0.0))
    return fail("the rotation noise floor must be positive degrees");
  if (!(nearPiDeg >= 0.0 && nearPiDeg < 90.0))
    return fail("near-pi band must be in [0, 90) degrees");
  if (!(invariantAngleToleranceDeg > 0.0) || !(invariantPitchToleranceM > 0.0))
    return fail("invariant tolerances must be positive");
  return true;
}

int selectLowestSpread(const std::vector<const SpreadResiduals*>& spreads) {
  double bestR = 1e300, bestT = 1e300;
  for (const auto* s : spreads)
    if (s) {
      bestR = std::min(bestR, s->rotationDegMean);
      bestT = std::min(bestT, s->translationMMean);
    }
  int selected = -1;
  double bestScore = 1e300;
  for (size_t i = 0; i < spreads.size(); ++i) {
    if (!spreads[i]) continue;
    const double score = spreads[i]->rotationDegMean / std::max(bestR, 1e-12) +
                         spreads[i]->translationMMean / std::max(bestT, 1e-15);
    if (score < bestScore - 1e-9) {
      bestScore = score;
      selected = static_cast<int>(i);
    }
  }
  return selected;
}

MotionSet resolveMotionSet(size_t n, MotionSet set) {
  if (set != MotionSet::Auto) return set;
  return n <= 40 ? MotionSet::AllPairs : MotionSet::Consecutive;
}

namespace {

// Motion sets beyond this are refused up front: memory grows with the motions (about 2 KB
// each with their residuals); all-pairs of 3,000 samples is 4.5 million motions and died of
// std::bad_alloc (review D11). 200,000 is all-pairs of 632 samples.
constexpr size_t kMaxMotions = 200000;

size_t motionCount(size_t n, MotionSet set) {
  if (n < 2) return 0;
  const MotionSet r = resolveMotionSet(n, set);
  return r == MotionSet::AllPairs ? n * (n - 1) / 2 : n - 1;
}

Status checkMotionCount(size_t n, MotionSet set, size_t maxMotions = kMaxMotions) {
  const size_t count = motionCount(n, set);
  if (count <= maxMotions) return Status::ok();
  return Status::invalidInput(
      std::to_string(n) + " samples with --motions " + motionSetName(resolveMotionSet(n, set)) +
      " make " + std::to_string(count) + " motions, beyond the limit of " +
      std::to_string(maxMotions) +
      " (memory grows with the motions): use --motions consecutive or auto, or fewer samples");
}

}  // namespace

std::vector<std::pair<size_t, size_t>> motionPairs(size_t n, MotionSet set) {
  std::vector<std::pair<size_t, size_t>> pairs;
  switch (resolveMotionSet(n, set)) {
    case MotionSet::First:
      for (size_t j = 1; j < n; ++j) pairs.emplace_back(0, j);
      break;
    case MotionSet::Consecutive:
      for (size_t j = 1; j < n; ++j) pairs.emplace_back(j - 1, j);
      break;
    case MotionSet::AllPairs:
    case MotionSet::Auto:
      pairs.reserve(n * (n - 1) / 2);
      for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) pairs.emplace_back(i, j);
      break;
  }
  return pairs;
}

std::vector<MotionInvariants> motionInvariants(const std::vector<PoseSample>& samplesIn,
                                               const HandEyeOptions& o, const StopToken& stop) {
  std::vector<PoseSample> samples = samplesIn;
  if (o.setup == Setup::EyeToHand)
    for (auto& s : samples) s.baseFromGripper = s.baseFromGripper.inverse();
  std::vector<Motion> motions;
  if (!checkMotionCount(samples.size(), o.motions)) return {};
  if (!buildMotions(samples, motionPairs(samples.size(), o.motions), stop, &motions)) return {};
  RotationTranslationProblem pr = buildProblem(motions, o.minAxisAngleDeg * kRadPerDeg, stop);
  if (stop.stopRequested()) return {};
  orientNearPiAxes(pr, nullptr, o.nearPiDeg * kRadPerDeg, stop);
  if (stop.stopRequested()) return {};
  return invariantsOf(motions, pr, o, stop);
}

std::vector<std::string> inconsistentSamples(const std::vector<PoseSample>& samples,
                                             const HandEyeOptions& options, const StopToken& stop) {
  return samplesBreakingInvariants(samples, motionInvariants(samples, options, stop));
}

Expected<HandEyeReport> solveHandEye(const std::vector<PoseSample>& samples,
                                     const HandEyeOptions& options) {
  NullProgress progress;
  return solveHandEye(samples, options, progress, StopToken());
}

Expected<HandEyeReport> solveHandEye(const std::vector<PoseSample>& samplesIn,
                                     const HandEyeOptions& o, ProgressSink& progress,
                                     const StopToken& stop) {
  const auto start = Clock::now();
  const Status cancelled = Status::cancelled("the solve was cancelled");
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  {
    // Duplicate ids by sorting views (one allocation, not one hash node per sample).
    std::vector<std::string_view> ids;
    ids.reserve(samplesIn.size());
    for (const auto& s : samplesIn) ids.emplace_back(s.id);
    std::sort(ids.begin(), ids.end());
    if (const auto twice = std::adjacent_find(ids.begin(), ids.end()); twice != ids.end())
      return Status::invalidInput("sample id '" + std::string(*twice) + "' appears twice");
    for (const auto& s : samplesIn) {
      std::string w;
      if (!geometry::isValidRigid(s.baseFromGripper, 1e-6, &w))
        return Status::invalidInput("sample " + s.id + ": robot pose base_from_gripper: " + w);
      if (!geometry::isValidRigid(s.cameraFromTarget, 1e-6, &w))
        return Status::invalidInput("sample " + s.id + ": camera pose camera_from_target: " + w);
    }
  }
  // Eye-to-hand: with B'_i = gripperFromBase_i the equations are those of eye-in-hand, and
  // X' = cameraFromBase, the constant B'_i X'⁻¹ A_i = gripperFromTarget.
  std::vector<PoseSample> samples = samplesIn;
  if (o.setup == Setup::EyeToHand)
    for (auto& s : samples) s.baseFromGripper = s.baseFromGripper.inverse();

  HandEyeReport report;
  report.setup = o.setup;
  for (const auto& s : samples) report.sampleIds.push_back(s.id);
  const MotionSet set = resolveMotionSet(samples.size(), o.motions);
  report.diagnostics.motionSet = motionSetName(set);
  if (Status st = checkMotionCount(samples.size(), set); !st) return st;
  const auto pairs = motionPairs(samples.size(), set);
  progress.report(0.0, "building " + std::to_string(pairs.size()) + " motions");
  std::vector<Motion> motions;
  if (!buildMotions(samples, pairs, stop, &motions)) return cancelled;
  RotationTranslationProblem pr = buildProblem(motions, o.minAxisAngleDeg * kRadPerDeg, stop);
  if (stop.stopRequested()) return cancelled;

  // Near-π axes: the screw convention first, then a first estimate from the motions whose
  // axis sign is certain, then every near-π axis against that estimate.
  const double nearPi = o.nearPiDeg * kRadPerDeg;
  progress.report(0.05, "orienting near-180° axes");
  AxisOrientationReport orient = orientNearPiAxes(pr, nullptr, nearPi, stop);
  if (orient.nearPiCount > 0) {
    report.diagnostics.nearPiMotions = true;
    if (stop.stopRequested()) return cancelled;
    RotationTranslationProblem reliable;
    reliable.reserve(pr.size());
    for (size_t i = 0; i < pr.size(); ++i) {
      if ((i & 0xfff) == 0 && stop.stopRequested()) return cancelled;
      const bool ambiguousAndUnresolved =
          pr.angle[i] >= M_PI - nearPi && !screwConventionDecides(pr, i);
      if (!ambiguousAndUnresolved) reliable.appendFrom(pr, i);
    }
    if (stop.stopRequested()) return cancelled;
    auto first = solveRotationQuaternion(reliable);
    if (first) {
      orient = orientNearPiAxes(pr, &*first, nearPi, stop);
    } else if (!orient.resolved) {
      report.diagnostics.warnings.push_back(
          "motions near 180° whose axis direction could not be decided: the result may be wrong; "
          "add poses with "
          "smaller rotations between them");
    }
  }
  if (stop.stopRequested()) return cancelled;
  progress.report(0.08, "screw-invariant diagnostics");
  fillDiagnostics(samples, motions, pr, o, report.diagnostics, stop);
  if (stop.stopRequested()) return cancelled;
  if (report.diagnostics.degenerate) return Status::degenerate(report.diagnostics.degenerateReason);
  const double prepareUs = microsecondsSince(start);

  detail::SolveContext ctx{samplesIn, samples, motions, pr, pairs, o, progress, stop};
  for (size_t k = 0; k < o.methods.size(); ++k) {
    if (stop.stopRequested()) return cancelled;
    const double base = 0.1 + 0.9 * static_cast<double>(k) / static_cast<double>(o.methods.size());
    const double share = 0.9 / static_cast<double>(o.methods.size());
    progress.report(base, std::string("solving: ") + methodName(o.methods[k]));
    const auto t0 = Clock::now();
    MethodResult r = detail::solveMethod(ctx, o.methods[k], base, share, &report.noise);
    if (stop.stopRequested()) return cancelled;
    r.timeUs = microsecondsSince(t0) + prepareUs;
    if (r.ok && o.validate) {
      progress.report(base + 0.9 * share, std::string("validating: ") + methodName(r.method));
      validateMethod(samplesIn, o, set, r, stop);
      if (stop.stopRequested()) return cancelled;
    }
    report.results.push_back(r);
  }
  report.selected = selectBestPrediction(report.results);
  progress.report(1.0, "solved");
  return report;
}
}  // namespace hew::handeye
