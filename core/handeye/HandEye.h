#pragma once
// Hand-eye calibration AX = XB from absolute poses (thesis chapter 2): builds the motions,
// orients near-π axes, checks degeneracy, runs the requested solvers and reports residuals,
// screw-invariant diagnostics and uncertainty. Eye-to-hand is handled here: the caller
// always passes baseFromGripper and cameraFromTarget.

#include "base/Progress.h"
#include "base/Status.h"
#include "handeye/HandEyeTypes.h"

#include <vector>

namespace hew::handeye {

struct HandEyeOptions {
  Setup setup = Setup::EyeInHand;
  MotionSet motions = MotionSet::Auto;
  std::vector<Method> methods = {Method::TsaiLenz, Method::Quaternion, Method::Nonlinear,
                                 Method::NonlinearReduced};
  // Motions rotating less than this do not constrain the rotation (their axis is noise).
  double minAxisAngleDeg = 0.5;
  // Refuse to solve unless at least two motions rotate by more than this.
  double minMotionAngleDeg = 2.0;
  // Refuse when every rotation axis lies within this angle of a common direction.
  double minAxisSpreadDeg = 2.0;
  // Motions within this angle of π have axis signs fixed by the screw convention / a first
  // estimate (orientNearPiAxes).
  double nearPiDeg = 10.0;
  // Screw-invariant tolerances (eq. 2.22–2.23) for flagging inconsistent motions/samples.
  double invariantAngleToleranceDeg = 1.0;
  double invariantPitchToleranceM = 0.01;
  bool computeUncertainty = true;

  bool check(std::string* why) const;
};

struct HandEyeReport {
  Setup setup = Setup::EyeInHand;
  Diagnostics diagnostics;
  std::vector<MethodResult> results;
  int selected = -1;  // index into results of the recommended one, -1 when none passed
  std::vector<std::string> sampleIds;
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
std::vector<MotionInvariants> motionInvariants(const std::vector<PoseSample>& samples,
                                               const HandEyeOptions& options);

// Spread of per-sample copies of a transform that should be constant: each against their
// mean (chordal mean rotation, arithmetic mean translation), which is returned in `mean`.
SpreadResiduals spreadResiduals(const std::vector<Rigid3>& perSample, Rigid3* mean);

// The recommended result: the lowest spread among the results that succeeded, rotation and
// translation spreads each relative to the best of them, added. `spreads[i]` is null for a
// failed result. Returns -1 when none succeeded.
int selectLowestSpread(const std::vector<const SpreadResiduals*>& spreads);

// The motions of a motion set (indices into samples). Auto resolves by sample count.
std::vector<std::pair<size_t, size_t>> motionPairs(size_t sampleCount, MotionSet set);
MotionSet resolveMotionSet(size_t sampleCount, MotionSet set);

// Parses the names used on the command line and in files; false when unknown.
bool parseMethod(const std::string& name, Method* out);
bool parseMotionSet(const std::string& name, MotionSet* out);
bool parseSetup(const std::string& name, Setup* out);

}  // namespace hew::handeye
