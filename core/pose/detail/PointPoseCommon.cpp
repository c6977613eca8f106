#include "pose/detail/PointPoseCommon.h"

#include "pose/Reprojection.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>

namespace hew::pose::detail {

Status checkPointInput(const std::vector<Eigen::Vector3d>& model,
                       const std::vector<Eigen::Vector2d>& pixels,
                       const PinholeIntrinsics& intrinsics, const PoseOptions& options) {
  std::string why;
  if (!intrinsics.check(&why)) return Status::invalidInput(why);
  if (!options.check(&why)) return Status::invalidInput(why);
  if (model.size() != pixels.size())
    return Status::invalidInput(std::to_string(model.size()) + " model points but " +
                                std::to_string(pixels.size()) + " image points");
  if (model.size() < 4)
    return Status::invalidInput("a pose needs at least 4 point correspondences, got " +
                                std::to_string(model.size()));
  for (size_t i = 0; i < model.size(); ++i)
    if (!model[i].allFinite() || !pixels[i].allFinite())
      return Status::invalidInput("correspondence " + std::to_string(i) +
                                  " has a non-finite coordinate");
  // The model's own geometry, for every method (OpenCV's included, which returns a pose for a
  // collinear model, review D15): the spread of the points about their centroid.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : model) centroid += p;
  centroid /= static_cast<double>(model.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : model)
    scatter.noalias() += (p - centroid) * (p - centroid).transpose();
  // The iterative solver: the closed form's small eigenvalues are not accurate enough to tell a
  // line from a thin strip (its error on a rank-one scatter came out above the threshold).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d sv = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  if (!(sv[2] > 0.0) || !scatter.allFinite())
    return Status::degenerate("the model points all coincide");
  if (sv[1] < options.collinearityThreshold * sv[2])
    return Status::degenerate(
        "the model points are collinear: the rotation about their line is undetermined");
  return Status::ok();
}

Expected<PoseResult> pointResult(const PointIterationResult& it,
                                 const std::vector<Eigen::Vector3d>& model,
                                 const std::vector<Eigen::Vector2d>& pixels,
                                 const PinholeIntrinsics& intrinsics, const PoseOptions& options,
                                 const char* method) {
  using State = PointIterationResult::State;
  switch (it.state) {
    case State::Degenerate:
      return Status::degenerate(it.message);
    case State::Diverged:  // reported as not converged, like running out of iterations
    case State::NotConverged:
      return Status::notConverged(it.message);
    case State::Converged:
      break;
  }
  PoseResult result;
  result.method = method;
  result.iterations = it.iterations;
  result.iterationsRun = it.iterationsRun;
  result.converged = true;
  result.coplanar = it.coplanar;
  result.referencePoint = it.reference;
  int kept = 0;
  for (int s = 0; s < it.count; ++s) {
    PoseSolution solution;
    solution.cameraFromObject = geometry::Rigid3(it.rotation[s], it.translation[s]);
    const ReprojectionError e =
        reprojectionError(solution.cameraFromObject, model, pixels, intrinsics);
    if (!e.allInFront || !solution.cameraFromObject.allFinite()) continue;
    solution.reprojectionRmsPx = e.rmsPx;
    solution.reprojectionMaxPx = e.maxPx;
    solution.iterations = it.coplanar ? it.branchIterations[s] : it.iterations;
    if (it.coplanar) result.solutions.push_back(solution);
    if (kept++ == 0) {
      result.cameraFromObject = solution.cameraFromObject;
      result.reprojectionRmsPx = e.rmsPx;
      result.reprojectionMaxPx = e.maxPx;
    }
  }
  if (kept == 0)
    return Status::degenerate(
        "the pose puts model points behind the camera: check that image points and model points "
        "correspond (ids) and that the intrinsics are right");
  if (result.solutions.size() == 2 &&
      result.solutions[1].reprojectionRmsPx < result.solutions[0].reprojectionRmsPx) {
    std::swap(result.solutions[0], result.solutions[1]);
    result.cameraFromObject = result.solutions[0].cameraFromObject;
    result.reprojectionRmsPx = result.solutions[0].reprojectionRmsPx;
    result.reprojectionMaxPx = result.solutions[0].reprojectionMaxPx;
  }
  if (it.coplanar && result.solutions.size() == 2)
    result.ambiguous = result.solutions[0].reprojectionMaxPx < options.ambiguityThresholdPx &&
                       result.solutions[1].reprojectionMaxPx < options.ambiguityThresholdPx;
  return acceptFit(std::move(result), options);
}

Expected<PoseResult> acceptFit(PoseResult result, const PoseOptions& options) {
  if (options.maxReprojectionRmsPx > 0.0 &&
      result.reprojectionRmsPx > options.maxReprojectionRmsPx) {
    char text[320];
    std::snprintf(
        text, sizeof text,
        "%s: the best pose leaves %.1f px RMS reprojection error (limit %.1f px): the image "
        "points do not fit the model; check the point ids, the intrinsics, and that every "
        "point is in front of the camera",
        result.method.c_str(), result.reprojectionRmsPx, options.maxReprojectionRmsPx);
    return Status::degenerate(text);
  }
  return result;
}

Expected<PoseResult> linearPointPose(Projection projection,
                                     const std::vector<Eigen::Vector3d>& model,
                                     const std::vector<Eigen::Vector2d>& pixels,
                                     const PinholeIntrinsics& intrinsics,
                                     const PoseOptions& options, const char* method) {
  if (Status s = checkPointInput(model, pixels, intrinsics, options); !s) return s;
  const std::vector<Eigen::Vector2d> normalised = normalisePixels(intrinsics, pixels);
  const PointIterationResult it = iteratePoints(projection, model.data(), normalised.data(),
                                                static_cast<int>(model.size()), options);
  return pointResult(it, model, pixels, intrinsics, options, method);
}

}  // namespace hew::pose::detail
