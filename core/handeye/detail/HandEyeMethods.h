#pragma once
// Internal to core/handeye: the solve of one method of solveHandEye (HandEye.cpp) over the
// prepared motions, and what the methods share. Split from HandEye.cpp: the preparation,
// diagnostics and selection there; each method's solve and its result's residuals here.

#include "base/Progress.h"
#include "handeye/HandEye.h"
#include "handeye/RotationTranslationProblem.h"

#include <utility>
#include <vector>

namespace hew::handeye::detail {

// What every method of one solve shares.
struct SolveContext {
  const std::vector<PoseSample>& samplesIn;  // as given
  const std::vector<PoseSample>& samples;    // eye-to-hand: robot poses inverted
  const std::vector<Motion>& motions;
  const RotationTranslationProblem& pr;
  const std::vector<std::pair<size_t, size_t>>& pairs;
  const HandEyeOptions& o;
  ProgressSink& progress;
  const StopToken& stop;
};

// One method's result: solved, named by the frames of the setup, its spread, motion residuals
// and uncertainty summary; `noise` receives the maximum likelihood's noise estimate. `base`
// and `share` place its progress within the whole solve.
MethodResult solveMethod(const SolveContext& c, Method method, double base, double share,
                         NoiseEstimate* noise);

// Residuals of AX = XB over `motions` for X = camera_from_gripper (camera_from_base
// eye-to-hand): per motion, and the thesis' Tab. 2.1 metrics.
MotionResiduals motionResidualsOf(const std::vector<Motion>& motions, const Rigid3& x);

}  // namespace hew::handeye::detail
