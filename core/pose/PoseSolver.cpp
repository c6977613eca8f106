#include "pose/PoseSolver.h"

#include "pose/NonlinearPose.h"
#include "pose/OpenCvPose.h"
#include "pose/ParaperspectivePose.h"
#include "pose/WeakPerspectivePose.h"

namespace hew::pose {

const char* poseMethodName(PoseMethod method) {
  switch (method) {
    case PoseMethod::WeakPerspective:
      return "weak-perspective";
    case PoseMethod::Paraperspective:
      return "paraperspective";
    case PoseMethod::ParaperspectiveOrthogonal:
      return "paraperspective-orthogonal";
    case PoseMethod::ParaperspectiveRefined:
      return "paraperspective-refined";
    case PoseMethod::Nonlinear:
      return "nonlinear";
    case PoseMethod::OpenCvIterative:
      return "opencv-iterative";
    case PoseMethod::OpenCvEpnp:
      return "opencv-epnp";
    case PoseMethod::OpenCvSqpnp:
      return "opencv-sqpnp";
    case PoseMethod::OpenCvIppe:
      return "opencv-ippe";
  }
  return "?";
}

std::optional<PoseMethod> poseMethodFromName(const std::string& name) {
  for (PoseMethod m : {PoseMethod::WeakPerspective, PoseMethod::Paraperspective,
                       PoseMethod::ParaperspectiveOrthogonal, PoseMethod::ParaperspectiveRefined,
                       PoseMethod::Nonlinear, PoseMethod::OpenCvIterative, PoseMethod::OpenCvEpnp,
                       PoseMethod::OpenCvSqpnp, PoseMethod::OpenCvIppe})
    if (name == poseMethodName(m)) return m;
  return std::nullopt;
}

Expected<PoseResult> estimatePose(PoseMethod method, const std::vector<Eigen::Vector3d>& model,
                                  const std::vector<Eigen::Vector2d>& pixels,
                                  const PinholeIntrinsics& k, const PoseOptions& options) {
  switch (method) {
    case PoseMethod::WeakPerspective:
      return estimateWeakPerspectivePose(model, pixels, k, options);
    case PoseMethod::Paraperspective: {
      PoseOptions o = options;
      o.orthogonalizeEachIteration = false;
      return estimateParaperspectivePose(model, pixels, k, o);
    }
    case PoseMethod::ParaperspectiveOrthogonal: {
      PoseOptions o = options;
      o.orthogonalizeEachIteration = true;
      return estimateParaperspectivePose(model, pixels, k, o);
    }
    case PoseMethod::ParaperspectiveRefined: {
      PoseOptions o = options;
      o.orthogonalizeEachIteration = false;
      return estimateRefinedParaperspectivePose(model, pixels, k, o);
    }
    case PoseMethod::Nonlinear:
      return estimateNonlinearPose(model, pixels, k, options);
    case PoseMethod::OpenCvIterative:
      return estimateOpenCvPose(OpenCvPnp::Iterative, model, pixels, k, options);
    case PoseMethod::OpenCvEpnp:
      return estimateOpenCvPose(OpenCvPnp::Epnp, model, pixels, k, options);
    case PoseMethod::OpenCvSqpnp:
      return estimateOpenCvPose(OpenCvPnp::Sqpnp, model, pixels, k, options);
    case PoseMethod::OpenCvIppe:
      return estimateOpenCvPose(OpenCvPnp::Ippe, model, pixels, k, options);
  }
  return Status::internal("unknown pose method");
}

}  // namespace hew::pose
