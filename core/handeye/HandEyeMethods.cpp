#include "handeye/detail/HandEyeMethods.h"

#include "base/NumberFormat.h"
#include "geometry/Rotation.h"
#include "geometry/RotationMean.h"
#include "geometry/Units.h"
#include "handeye/MaximumLikelihood.h"
#include "handeye/NonlinearSolver.h"
#include "handeye/RotationSolvers.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace hew::handeye::detail {

namespace {

using geometry::kDegPerRad;
using geometry::Rigid3;

NoiseEstimate noiseEstimateOf(const PoseNoiseModel& n, const HandEyeOptions& o) {
  NoiseEstimate e;
  e.available = o.noiseEstimation != NoiseEstimation::None;
  e.tied = o.noiseEstimation == NoiseEstimation::Tied;
  e.robotRotationDeg = n.robot.rotationRad * kDegPerRad;
  e.robotTranslationM = n.robot.translationM;
  const bool corners = !n.cameraAtOnePx.empty();
  if (corners) {
    e.cornerSigmaPx = n.cornerSigmaPx;
  } else {
    e.cameraRotationDeg = n.camera.rotationRad * kDegPerRad;
    e.cameraTranslationM = n.camera.translationM;
  }
  const std::string robot = formatFixed(e.robotTranslationM * 1000.0, 2) + " mm / " +
                            formatFixed(e.robotRotationDeg, 3) + "°";
  if (e.tied)
    e.text = "robot and camera poses ≈ " + robot +
             " each (1σ per axis; without images the two cannot be told apart)";
  else if (corners)
    e.text = "robot ≈ " + robot + ", corners ≈ " + formatFixed(e.cornerSigmaPx, 2) + " px";
  else
    e.text = "robot ≈ " + robot + ", camera ≈ " + formatFixed(e.cameraTranslationM * 1000.0, 2) +
             " mm / " + formatFixed(e.cameraRotationDeg, 3) + "°";
  if (!e.available) e.text = "noise levels given, not estimated: " + e.text;
  return e;
}

// The quaternion method's X (eq. 2.41 and 2.6.2), the start of the iterative methods; false
// with r.error set when it fails.
bool quaternionStart(const RotationTranslationProblem& pr, bool weighted, MethodResult& r,
                     Rigid3* x) {
  auto r0 = solveRotationQuaternion(pr, weighted);
  if (!r0) {
    r.error = r0.status().message();
    return false;
  }
  auto t0 = solveTranslationLinear(pr, *r0);
  if (!t0) {
    r.error = t0.status().message();
    return false;
  }
  *x = Rigid3(*r0, *t0);
  return true;
}

// The maximum-likelihood method, started from the weighted quaternion method.
void solveMaximumLikelihoodMethod(const SolveContext& c, MethodResult& r, NoiseEstimate* noise,
                                  Rigid3* x) {
  Rigid3 start;
  if (!quaternionStart(c.pr, true, r, &start)) return;
  MaximumLikelihoodOptions mo;
  mo.setup = c.o.setup;
  mo.noise = c.o.noise;
  mo.estimate = c.o.noiseEstimation;
  mo.stop = &c.stop;
  mo.leaveOneOut = c.o.validate;
  auto ml = solveMaximumLikelihood(c.samplesIn, start.inverse(), mo);
  if (!ml) {
    r.error = ml.status().message();
    return;
  }
  *x = ml->handEye.inverse();
  r.world = ml->world;
  r.iterations = ml->iterations;
  r.uncertainty.covariance = ml->covariance.topLeftCorner<6, 6>();
  r.uncertainty.available = true;
  r.uncertainty.note = "maximum likelihood: inverse information at the estimated noise levels";
  *noise = noiseEstimateOf(ml->noise, c.o);
  for (const auto& p : ml->leaveOneOut)
    r.predictions.push_back({p.rotationDeg, p.translationM, p.mahalanobis2, p.handEye, p.world});
  if (!r.predictions.empty()) r.prediction.scheme = "leave-one-out (one Gauss-Newton downdate)";
  r.ok = true;
}

// Eq. 2.43 from the quaternion method's start (its cost is part of this method's time).
void solveNonlinearMethod(const SolveContext& c, Method method, double base, double share,
                          MethodResult& r, Rigid3* x) {
  Rigid3 start;
  if (!quaternionStart(c.pr, false, r, &start)) return;
  NonlinearOptions no;
  no.reduced = method == Method::NonlinearReduced;
  no.motionSamples = &c.pairs;
  no.computeCovariance = c.o.computeUncertainty;
  no.stop = &c.stop;
  no.onIteration = [&](int iteration) {
    c.progress.report(base + share * std::min(0.8, iteration / 20.0),
                      std::string(methodName(method)) + ": iteration " + std::to_string(iteration));
  };
  auto nl = solveNonlinear(c.pr, start.rotation(), start.translation(), no);
  if (!nl) {
    r.error = nl.status().message();
    return;
  }
  *x = Rigid3(nl->rotation, nl->translation);
  r.iterations = nl->iterations;
  r.uncertainty.note = nl->covarianceNote;
  if (nl->covarianceOk) {
    r.uncertainty.covariance = covarianceOfInverse(*x, nl->covariance);
    r.uncertainty.available = true;
  }
  r.ok = true;
}

void solveClosedForm(const SolveContext& c, Method method, MethodResult& r, Rigid3* x) {
  const bool weighted = method == Method::TsaiLenzWeighted || method == Method::QuaternionWeighted;
  const bool tsai = method == Method::TsaiLenz || method == Method::TsaiLenzWeighted;
  auto rotation =
      tsai ? solveRotationTsaiLenz(c.pr, weighted) : solveRotationQuaternion(c.pr, weighted);
  if (!rotation) {
    r.error = rotation.status().message();
    return;
  }
  auto translation = solveTranslationLinear(c.pr, *rotation);
  if (!translation) {
    r.error = translation.status().message();
    return;
  }
  *x = Rigid3(*rotation, *translation);
  r.ok = true;
}

// The spread, world transform, motion residuals and uncertainty summary of a solved X
// (camera_from_gripper; eye-to-hand camera_from_base).
void finishResult(const SolveContext& c, const Rigid3& xIn, bool worldGiven, MethodResult& r) {
  const Rigid3 x(geometry::projectToRotation(xIn.rotation()), xIn.translation());
  if (!x.allFinite()) {
    r.ok = false;
    r.error = "the solver produced a non-finite transform";
    return;
  }
  // Eye-in-hand: handEye = gripper_from_camera = X⁻¹, world = base_from_target, the mean
  // of B_i X⁻¹ A_i. Eye-to-hand (B'_i = gripper_from_base): handEye = base_from_camera =
  // X'⁻¹, world = gripper_from_target, the mean of B'_i X'⁻¹ A_i; the spread a technician
  // reads there is that of base_from_camera as each sample sees it.
  const Rigid3 world = r.world;
  r.handEye = x.inverse();
  std::vector<Rigid3> perSample;
  perSample.reserve(c.samples.size());
  for (const auto& s : c.samples)
    perSample.push_back(s.baseFromGripper * r.handEye * s.cameraFromTarget);
  Rigid3 meanConstant;
  if (c.o.setup == Setup::EyeInHand) {
    r.spread = spreadResiduals(perSample, &meanConstant);
    r.world = meanConstant;
  } else {
    r.world = geometry::meanTransform(perSample);
    std::vector<Rigid3> baseFromCameraPerSample;
    baseFromCameraPerSample.reserve(c.samplesIn.size());
    for (const auto& s : c.samplesIn)
      baseFromCameraPerSample.push_back(s.baseFromGripper * r.world * s.cameraFromTarget.inverse());
    Rigid3 mean;
    r.spread = spreadResiduals(baseFromCameraPerSample, &mean);
  }
  if (worldGiven) r.world = world;  // the maximum likelihood estimates it jointly
  r.motionResiduals = motionResidualsOf(c.motions, x);
  if (r.uncertainty.available) {
    const auto& cov = r.uncertainty.covariance;
    r.uncertainty.rotationDeg =
        std::sqrt(std::max(0.0, cov.topLeftCorner<3, 3>().trace())) * kDegPerRad;
    r.uncertainty.translationM = std::sqrt(std::max(0.0, cov.bottomRightCorner<3, 3>().trace()));
    if (!std::isfinite(r.uncertainty.rotationDeg) || !std::isfinite(r.uncertainty.translationM)) {
      r.uncertainty = Uncertainty{};
      r.uncertainty.note = "covariance not finite";
    }
  } else if (r.uncertainty.note.empty()) {
    r.uncertainty.note = "closed-form method: no covariance (see the nonlinear results)";
  }
}

}  // namespace

MotionResiduals motionResidualsOf(const std::vector<Motion>& motions, const Rigid3& x) {
  MotionResiduals out;
  double translationSq = 0.0, referenceSq = 0.0;
  out.rotationDeg.reserve(motions.size());
  out.translationM.reserve(motions.size());
  for (const Motion& m : motions) {
    // (A X)⁻¹(X B): its angle is that between R_A R_X and R_X R_B, its translation's norm
    // that of the difference of the two translations.
    const Eigen::Matrix3d ax = m.camera2FromCamera1.rotation() * x.rotation();
    const Eigen::Matrix3d xb = x.rotation() * m.gripper2FromGripper1.rotation();
    const Eigen::Vector3d tax =
        m.camera2FromCamera1.rotation() * x.translation() + m.camera2FromCamera1.translation();
    const Eigen::Vector3d txb =
        x.rotation() * m.gripper2FromGripper1.translation() + x.translation();
    out.rotationDeg.push_back(geometry::angleBetween(ax, xb) * kDegPerRad);
    out.translationM.push_back((tax - txb).norm());
    out.rotationDegMean += out.rotationDeg.back();
    out.translationMMean += out.translationM.back();
    // Tab. 2.1: (R_A − I) t_X − R_X t_B + t_A = t_AX − t_XB, against R_X t_B − t_A.
    out.thesis.rotationSumSq += (ax - xb).squaredNorm();
    translationSq += (tax - txb).squaredNorm();
    referenceSq +=
        (x.rotation() * m.gripper2FromGripper1.translation() - m.camera2FromCamera1.translation())
            .squaredNorm();
  }
  if (!motions.empty()) {
    out.rotationDegMean /= static_cast<double>(motions.size());
    out.translationMMean /= static_cast<double>(motions.size());
    out.thesis.available = referenceSq > 0.0;
    out.thesis.translationRelative = referenceSq > 0.0 ? translationSq / referenceSq : 0.0;
  }
  return out;
}

MethodResult solveMethod(const SolveContext& c, Method method, double base, double share,
                         NoiseEstimate* noise) {
  MethodResult r;
  r.method = method;
  r.setup = c.o.setup;
  Rigid3 x;
  bool worldGiven = false;
  switch (method) {
    case Method::TsaiLenz:
    case Method::Quaternion:
    case Method::TsaiLenzWeighted:
    case Method::QuaternionWeighted:
      solveClosedForm(c, method, r, &x);
      break;
    case Method::Nonlinear:
    case Method::NonlinearReduced:
      solveNonlinearMethod(c, method, base, share, r, &x);
      break;
    case Method::MaximumLikelihood:
      solveMaximumLikelihoodMethod(c, r, noise, &x);
      worldGiven = true;  // estimated jointly with the hand-eye transform
      break;
  }
  if (r.ok) finishResult(c, x, worldGiven, r);
  return r;
}

}  // namespace hew::handeye::detail
