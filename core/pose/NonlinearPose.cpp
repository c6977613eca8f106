#include "pose/NonlinearPose.h"

#include "pose/Reprojection.h"
#include "pose/detail/PointPoseCommon.h"

#include <ceres/ceres.h>
#include <ceres/manifold.h>
#include <ceres/rotation.h>

#include <algorithm>

namespace hew::pose {
namespace {

// q is Eigen's (x, y, z, w) order, as EigenQuaternionManifold expects.
template <typename T>
Eigen::Matrix<T, 3, 1> transform(const T* q, const T* t, const Eigen::Vector3d& p) {
  const Eigen::Map<const Eigen::Quaternion<T>> quat(q);
  return quat * p.cast<T>() + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(t);
}

struct PointResidual {
  Eigen::Vector3d point;
  Eigen::Vector2d image;  // normalised
  double fx, fy;          // residuals in pixels
  bool algebraic;
  template <typename T>
  bool operator()(const T* q, const T* t, T* r) const {
    const Eigen::Matrix<T, 3, 1> p = transform(q, t, point);
    if (algebraic) {  // eq. (4.40)–(4.41)
      r[0] = fx * (p.x() - image.x() * p.z());
      r[1] = fy * (p.y() - image.y() * p.z());
    } else {
      r[0] = fx * (p.x() / p.z() - image.x());
      r[1] = fy * (p.y() / p.z() - image.y());
    }
    return true;
  }
};

struct LineResidual {            // section 4.6.2
  Eigen::Vector3d w, v, normal;  // normal = (a, b, c) of the normalised image line
  template <typename T>
  bool operator()(const T* q, const T* t, T* r) const {
    const Eigen::Map<const Eigen::Quaternion<T>> quat(q);
    const Eigen::Matrix<T, 3, 1> wc = transform(q, t, w);
    const Eigen::Matrix<T, 3, 1> vc = quat * v.cast<T>();
    r[0] = normal.cast<T>().dot(vc);
    r[1] = normal.cast<T>().dot(wc);
    return true;
  }
};

struct Solved {
  geometry::Rigid3 pose;
  int iterations = 0;
  bool converged = false;
};

Solved solve(ceres::Problem& problem, double* q, double* t, const PoseOptions& options) {
  problem.SetManifold(q, new ceres::EigenQuaternionManifold);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.nonlinearMaxIterations;
  so.function_tolerance = 1e-16;
  so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  Solved s;
  const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
  s.pose =
      geometry::Rigid3(quat.normalized().toRotationMatrix(), Eigen::Vector3d(t[0], t[1], t[2]));
  s.iterations = static_cast<int>(summary.iterations.size()) - 1;
  s.converged = summary.termination_type == ceres::CONVERGENCE;
  return s;
}

void toArrays(const geometry::Rigid3& pose, double* q, double* t) {
  const Eigen::Quaterniond quat(pose.rotation());
  q[0] = quat.x();
  q[1] = quat.y();
  q[2] = quat.z();
  q[3] = quat.w();
  t[0] = pose.translation().x();
  t[1] = pose.translation().y();
  t[2] = pose.translation().z();
}

Solved refinePoints(const std::vector<Eigen::Vector3d>& model,
                    const std::vector<Eigen::Vector2d>& normalised, const PinholeIntrinsics& k,
                    const geometry::Rigid3& start, const PoseOptions& options) {
  double q[4], t[3];
  toArrays(start, q, t);
  ceres::Problem problem;
  for (size_t i = 0; i < model.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PointResidual, 2, 4, 3>(
            new PointResidual{model[i], normalised[i], k.fx, k.fy, options.nonlinearAlgebraicCost}),
        nullptr, q, t);
  return solve(problem, q, t, options);
}

}  // namespace

Expected<PoseResult> refinePose(const std::vector<Eigen::Vector3d>& model,
                                const std::vector<Eigen::Vector2d>& pixels,
                                const PinholeIntrinsics& k, const geometry::Rigid3& initial,
                                const PoseOptions& options) {
  if (Status s = detail::checkPointInput(model, pixels, k, options); !s) return s;
  if (!initial.allFinite()) return Status::invalidInput("the initial pose is not finite");
  const std::vector<Eigen::Vector2d> normalised = normalisePixels(k, pixels);
  const Solved s = refinePoints(model, normalised, k, initial, options);
  const ReprojectionError e = reprojectionError(s.pose, model, pixels, k);
  if (!s.pose.allFinite() || !e.allInFront)
    return Status::degenerate("the refined pose puts model points behind the camera");
  PoseResult r;
  r.method = "nonlinear";
  r.cameraFromObject = s.pose;
  r.iterations = r.iterationsRun = s.iterations;
  r.converged = s.converged;
  r.reprojectionRmsPx = e.rmsPx;
  r.reprojectionMaxPx = e.maxPx;
  return detail::acceptFit(std::move(r), options);
}

Expected<PoseResult> estimateNonlinearPose(const std::vector<Eigen::Vector3d>& model,
                                           const std::vector<Eigen::Vector2d>& pixels,
                                           const PinholeIntrinsics& k, const PoseOptions& options) {
  if (Status s = detail::checkPointInput(model, pixels, k, options); !s) return s;
  const std::vector<Eigen::Vector2d> normalised = normalisePixels(k, pixels);
  // Start: the first paraperspective iteration (thesis, table 4.1), as a rotation.
  PoseOptions startOptions = options;
  startOptions.orthogonalizeAtConvergence = true;
  const detail::PointIterationResult first =
      detail::iteratePoints(detail::Projection::Paraperspective, model.data(), normalised.data(),
                            static_cast<int>(model.size()), startOptions, 1);
  if (first.state == detail::PointIterationResult::State::Degenerate)
    return Status::degenerate(first.message);
  if (first.count == 0)
    return Status::notConverged(
        "no start pose: " +
        (first.message.empty()
             ? std::string("the first "
                           "paraperspective iteration put points behind the camera")
             : first.message));
  PoseResult result;
  result.method = "nonlinear";
  result.coplanar = first.coplanar;
  result.referencePoint = first.reference;
  for (int s = 0; s < first.count; ++s) {
    const Solved solved = refinePoints(
        model, normalised, k, geometry::Rigid3(first.rotation[s], first.translation[s]), options);
    const ReprojectionError e = reprojectionError(solved.pose, model, pixels, k);
    if (!solved.pose.allFinite() || !e.allInFront) continue;
    PoseSolution sol;
    sol.cameraFromObject = solved.pose;
    sol.reprojectionRmsPx = e.rmsPx;
    sol.reprojectionMaxPx = e.maxPx;
    sol.iterations = solved.iterations;
    if (!result.solutions.empty() &&
        (result.solutions[0].cameraFromObject.rotation() - solved.pose.rotation()).norm() < 1e-6)
      continue;  // both starts reached the same minimum
    result.solutions.push_back(sol);
    result.iterations += solved.iterations;
    result.converged = result.converged || solved.converged;
  }
  if (result.solutions.empty())
    return Status::notConverged("the nonlinear refinement put model points behind the camera");
  std::sort(result.solutions.begin(), result.solutions.end(),
            [](const PoseSolution& a, const PoseSolution& b) {
              return a.reprojectionRmsPx < b.reprojectionRmsPx;
            });
  result.cameraFromObject = result.solutions[0].cameraFromObject;
  result.reprojectionRmsPx = result.solutions[0].reprojectionRmsPx;
  result.reprojectionMaxPx = result.solutions[0].reprojectionMaxPx;
  if (result.coplanar && result.solutions.size() == 2)
    result.ambiguous = result.solutions[0].reprojectionMaxPx < options.ambiguityThresholdPx &&
                       result.solutions[1].reprojectionMaxPx < options.ambiguityThresholdPx;
  if (!result.coplanar) result.solutions.clear();
  result.iterationsRun = result.iterations;
  return detail::acceptFit(std::move(result), options);
}

Expected<PoseResult> estimateNonlinearLinePose(const LinePoseInput& input,
                                               const PinholeIntrinsics& k,
                                               const PoseOptions& options) {
  std::vector<Eigen::Vector3d> lines;
  Eigen::Vector2d p0;
  if (Status s = detail::normaliseLineInput(input, k, options, &lines, &p0); !s) return s;
  Expected<PoseResult> first =
      detail::lineIteration(LineProjection::Paraperspective, input, k, options, 1);
  if (!first) return first.status();
  PoseResult result;
  result.method = "nonlinear-lines";
  result.coplanar = first->coplanar;
  for (const PoseSolution& start :
       first->solutions.empty()
           ? std::vector<PoseSolution>{PoseSolution{first->cameraFromObject, 0, 0, 0}}
           : first->solutions) {
    double q[4], t[3];
    toArrays(start.cameraFromObject, q, t);
    ceres::Problem problem;
    for (size_t i = 0; i < lines.size(); ++i)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<LineResidual, 2, 4, 3>(
              new LineResidual{input.lines[i].pointInObject, input.lines[i].directionInObject,
                               lines[i].normalized()}),
          nullptr, q, t);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointResidual, 2, 4, 3>(
                                 new PointResidual{input.referenceInObject, p0, 1.0, 1.0, false}),
                             nullptr, q, t);
    const Solved solved = solve(problem, q, t, options);
    if (!solved.pose.allFinite() || !((solved.pose * input.referenceInObject).z() > 0.0)) continue;
    PoseSolution sol;
    sol.cameraFromObject = solved.pose;
    sol.iterations = solved.iterations;
    lineReprojectionError(solved.pose, input, k, &sol.reprojectionRmsPx, &sol.reprojectionMaxPx);
    if (!result.solutions.empty() &&
        (result.solutions[0].cameraFromObject.rotation() - solved.pose.rotation()).norm() < 1e-6)
      continue;
    result.solutions.push_back(sol);
    result.iterations += solved.iterations;
    result.converged = result.converged || solved.converged;
  }
  if (result.solutions.empty()) return Status::notConverged("the nonlinear line refinement failed");
  std::sort(result.solutions.begin(), result.solutions.end(),
            [](const PoseSolution& a, const PoseSolution& b) {
              return a.reprojectionRmsPx < b.reprojectionRmsPx;
            });
  result.cameraFromObject = result.solutions[0].cameraFromObject;
  result.reprojectionRmsPx = result.solutions[0].reprojectionRmsPx;
  result.reprojectionMaxPx = result.solutions[0].reprojectionMaxPx;
  if (result.coplanar && result.solutions.size() == 2)
    result.ambiguous = result.solutions[0].reprojectionMaxPx < options.ambiguityThresholdPx &&
                       result.solutions[1].reprojectionMaxPx < options.ambiguityThresholdPx;
  if (!result.coplanar) result.solutions.clear();
  result.iterationsRun = result.iterations;
  return detail::acceptFit(std::move(result), options);
}

}  // namespace hew::pose
