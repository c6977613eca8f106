#pragma once
// Validation of a hand-eye result by prediction (what a technician can check): every sample's
// constant transform (base_from_target eye-in-hand, gripper_from_target eye-to-hand) is
// predicted by the estimate from the other samples and compared with the one the sample
// observes. Unlike the in-sample spread, a method cannot lower this by fitting the noise of
// the sample it is judged on, so the recommended result is chosen by it.

#include "base/Progress.h"
#include "handeye/HandEye.h"

namespace hew::handeye {

// The error of the constant transform predicted by (handEye, world) against sample s's.
SamplePrediction predictSample(const PoseSample& s, Setup setup, const geometry::Rigid3& handEye,
                               const geometry::Rigid3& world);

// Fills r.predictions (re-solving r.method without each sample, or each of 10 folds beyond
// o.maxLeaveOneOutSamples; kept when the method computed them itself) and r.prediction.
// `resolved` is the motion set of the full solve, so every fold pairs its samples alike.
void validateMethod(const std::vector<PoseSample>& samples, const HandEyeOptions& o,
                    MotionSet resolved, MethodResult& r, const StopToken& stop);

}  // namespace hew::handeye
