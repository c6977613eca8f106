#pragma once
// The noise of each image's camera_from_target, from its own detection (issue 12): the
// covariance of the PnP pose at 1 px corner noise, (Σ_k J_kᵀ J_k)⁻¹ with J_k the Jacobian of
// corner k's projection in the pose's (rotation left-multiplied, translation; camera frame)
// parameters, and the corner noise estimated from the PnP residuals of every image pooled,
// σ² = Σ |r|² / Σ (2 N_i − 6) per axis. The maximum-likelihood hand-eye estimate weighs each
// camera pose by it (handeye::PoseNoiseModel::cameraAtOnePx).

#include "handeye/MaximumLikelihood.h"
#include "session/Session.h"

#include <optional>
#include <vector>

namespace hew::session {

struct CameraPoseNoise {
  std::vector<handeye::Matrix6d> covarianceAtOnePx;  // one per used sample (poseSamples order)
  double cornerSigmaPx = 0.0;
  size_t points = 0;  // corners behind the estimate
};

// Nothing unless every used sample has an estimated pose with its detection and residuals
// and the session has intrinsics (a session of given poses has no corners to judge them by).
std::optional<CameraPoseNoise> cameraPoseNoise(const Session& s);

}  // namespace hew::session
