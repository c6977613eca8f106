#pragma once
// The guided mode's next-pose advisor for the GUI: a thin adapter over the Qt-free
// algorithm in core/acquisition/NextPoseAdvisor.h (which documents the method), taking the
// widgets' snapshot types.

#include "acquisition/NextPoseAdvisor.h"
#include "handeye/HandEyeTypes.h"
#include "widgets/SceneSnapshot.h"

#include <optional>
#include <vector>

namespace hew::gui {

using AdvisorLimits = acquisition::AdvisorLimits;
using PoseSuggestion = acquisition::PoseSuggestion;
using CoverageReport = acquisition::CoverageReport;

struct AdvisorInput {
  std::vector<handeye::PoseSample> samples;  // used samples, in order
  widgets::CameraIntrinsics camera;
  widgets::TargetLayoutView target;
  std::optional<geometry::Rigid3> gripperFromCamera;  // eye-in-hand solution, if any
  double currentRotationSigmaDeg = 0.0;               // 1σ of X's rotation now (0 = unknown)
  AdvisorLimits limits;
};

// The core input of a GUI input (pinhole intrinsics, the target's points or its chessboard).
acquisition::AdvisorInput toCoreAdvisorInput(const AdvisorInput& input);

CoverageReport adviseNextPose(const AdvisorInput& input);

}  // namespace hew::gui
