#pragma once
// Hand-eye calibration AX = XB from absolute poses (thesis chapter 2): builds the motions,
// orients near-π axes, checks degeneracy, runs the requested solvers and reports residuals,
// screw-invariant diagnostics and uncertainty. Eye-to-hand is handled here: the caller
// always passes baseFromGripper and cameraFromTarget.

#include "base/Progress.h"
#include "base/Status.h"
#include "handeye/HandEyeTypes.h"
#include "handeye/MaximumLikelihood.h"

#include <vector>

namespace hew::handeye {

struct HandEyeOptions {
  Setup setup = Setup::EyeInHand;
  MotionSet motions = MotionSet::Auto;
  std::vector<Method> methods = defaultMethods();
  // Motions rotating less than this do not constrain the rotation (their axis is noise).
  double minAxisAngleDeg = 0.5;
  // Refuse to solve unless at least two motions rotate by more than this.
  double minMotionAngleDeg = 2.0;
  // Refuse when every rotation axis lies within this angle of a common direction.
  double minAxisSpreadDeg = 2.0;
  // Refuse when the motions determine X's rotation about some direction worse than this
  // (predicted 1σ, handeye/detail/Determinacy.h: the axes weighted by 2 sin(θ/2) against the
  // rotation noise estimated from the motions) and the motions are the cause: axes nearly
  // parallel (that direction known 3× worse than the best one) or angles of about 10° or
  // less. Well spread large motions with noisy poses are solved with a warning. 0.2° keeps
  // the error below 1° with 5σ to spare; measured (tests/core/handeye/DegeneracyStudyTest.cpp,
  // 10,000 one-axis, nearly-parallel and small-angle sets at 0.05° / 0.5 mm): none accepted more
  // than 1° off.
  double maxRotationSigmaDeg = 0.2;
  // The rotation noise is never taken below this (1σ per axis of a motion): exact synthetic
  // data would otherwise make any two distinct axes look sufficient.
  double minRotationNoiseDeg = 0.002;
  // The weighted spread off the common axis, over what this noise alone gives, below which
  // the rotations are called "all about one axis" (SCARA, turntable) in the message.
  double singleAxisSpreadOverNoise = 3.0;
  // Motions within this angle of π have axis signs fixed by the screw convention / a first
  // estimate (orientNearPiAxes).
  double nearPiDeg = 10.0;
  // Screw-invariant tolerances (eq. 2.22–2.23) for flagging inconsistent motions/samples.
  double invariantAngleToleranceDeg = 1.0;
  double invariantPitchToleranceM = 0.01;
  bool computeUncertainty = true;
  // Maximum likelihood: the pose noise model (the session gives each image's PnP covariance
  // when it has corners, with NoiseEstimation::RobotOnly) and which levels to estimate.
  PoseNoiseModel noise;
  NoiseEstimation noiseEstimation = NoiseEstimation::Tied;
  // Validation by prediction (MethodResult::predictions): every sample predicted from the
  // others, leave-one-out up to maxLeaveOneOutSamples, 10-fold beyond; skipped when one fold
  // would solve more than maxValidationMotions motions. The recommended result is the one
  // that predicts best.
  bool validate = true;
  size_t maxLeaveOneOutSamples = 40;
  size_t maxValidationMotions = 20000;

  // The methods solved by default: the weighted closed forms, eq. 2.43 and the maximum
  // likelihood (the thesis' unweighted forms stay available by name).
  static std::vector<Method> defaultMethods();
  bool check(std::string* why) const;
};

struct HandEyeReport {
  Setup setup = Setup::EyeInHand;
  Diagnostics diagnostics;
  std::vector<MethodResult> results;
  int selected = -1;  // index into results of the recommended one, -1 when none passed
  std::vector<std::string> sampleIds;
  NoiseEstimate noise;  // from the maximum-likelihood method, when it ran
};

// Samples must have distinct ids. Degenerate data returns a Degenerate status with an
// actionable message (and no results); a failing method is reported in its result.
// With progress (per method and per iteration of the nonlinear methods) and cancel: a stop
// request is honoured within one motion batch, one Ceres iteration or one jackknife
// replicate, and returns a Cancelled status.
Expected<HandEyeReport> solveHandEye(const std::vector<PoseSample>& samples,
                                     const HandEyeOptions& options);
Expected<HandEyeReport> solveHandEye(const std::vector<PoseSample>& samples,
                                     const HandEyeOptions& options, ProgressSink& progress,
                                     const StopToken& stop);

// The screw invariants (eq. 2.22–2.23) of the motions a solve with `options` would use, with
// the near-π axes oriented by the screw convention, without solving (the views of an
// unsolved session show the same motions the solve will use). Indices into `samples`.
// Stops early (with part of the invariants) when `stop` is requested: the caller checks it.
std::vector<MotionInvariants> motionInvariants(const std::vector<PoseSample>& samples,
                                               const HandEyeOptions& options,
                                               const StopToken& stop = StopToken());

// The ids of the samples most of whose motions break the screw invariants (as the solve's
// Diagnostics::inconsistentSamples), without solving.
std::vector<std::string> inconsistentSamples(const std::vector<PoseSample>& samples,
                                             const HandEyeOptions& options,
                                             const StopToken& stop = StopToken());

// Spread of per-sample copies of a transform that should be constant: each against their
// mean (chordal mean rotation, arithmetic mean translation), which is returned in `mean`.
SpreadResiduals spreadResiduals(const std::vector<Rigid3>& perSample, Rigid3* mean);

// The recommended result: the lowest spread among the results that succeeded, rotation and
// translation spreads each relative to the best of them, added. `spreads[i]` is null for a
// failed result. Returns -1 when none succeeded.
int selectLowestSpread(const std::vector<const SpreadResiduals*>& spreads);

// The recommended result by validation: the lowest mean prediction error (rotation and
// translation each relative to the best, added) among the results that succeeded and were
// validated; by the lowest spread when none was validated.
int selectBestPrediction(const std::vector<MethodResult>& results);

// The motions of a motion set (indices into samples). Auto resolves by sample count.
std::vector<std::pair<size_t, size_t>> motionPairs(size_t sampleCount, MotionSet set);
MotionSet resolveMotionSet(size_t sampleCount, MotionSet set);

// Parses the names used on the command line and in files; false when unknown.
bool parseMethod(const std::string& name, Method* out);
bool parseMotionSet(const std::string& name, MotionSet* out);
bool parseSetup(const std::string& name, Setup* out);

}  // namespace hew::handeye
