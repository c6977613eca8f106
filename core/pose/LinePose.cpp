#include "pose/LinePose.h"

#include "pose/OrthogonalRotation.h"
#include "pose/detail/CoplanarRoots.h"
#include "pose/detail/PointPoseCommon.h"
#include "pose/detail/PoseRecovery.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hew::pose {

void lineReprojectionError(const geometry::Rigid3& pose, const LinePoseInput& input,
                           const PinholeIntrinsics& k, double* rmsPx, double* maxPx) {
  double sum = 0.0, worst = 0.0;
  int count = 0;
  auto add = [&](double d) {
    sum += d * d;
    worst = std::max(worst, d);
    ++count;
  };
  for (const LineCorrespondence& line : input.lines) {
    const Eigen::Vector3d l = line.imageLine / line.imageLine.head<2>().norm();
    for (const Eigen::Vector3d& p :
         {line.pointInObject, Eigen::Vector3d(line.pointInObject + line.directionInObject)}) {
      const Eigen::Vector3d q = pose * p;
      if (!(q.z() > 0.0)) continue;
      const Eigen::Vector2d px = projectToPixel(k, q);
      add(std::abs(l.x() * px.x() + l.y() * px.y() + l.z()));
    }
  }
  const Eigen::Vector3d q = pose * input.referenceInObject;
  if (q.z() > 0.0) add((projectToPixel(k, q) - input.referencePixel).norm());
  *rmsPx = count ? std::sqrt(sum / count) : 0.0;
  *maxPx = worst;
}

namespace detail {

Status normaliseLineInput(const LinePoseInput& input, const PinholeIntrinsics& k,
                          const PoseOptions& options, std::vector<Eigen::Vector3d>* lines,
                          Eigen::Vector2d* reference) {
  std::string why;
  if (!k.check(&why)) return Status::invalidInput(why);
  if (!options.check(&why)) return Status::invalidInput(why);
  if (k.hasDistortion())
    return Status::invalidInput(
        "line correspondences need undistorted image lines: undistort the "
        "image first and pass intrinsics without distortion");
  if (input.lines.size() < 3)
    return Status::invalidInput("a pose from lines needs at least 3 line correspondences, got " +
                                std::to_string(input.lines.size()));
  lines->clear();
  for (size_t i = 0; i < input.lines.size(); ++i) {
    const LineCorrespondence& c = input.lines[i];
    if (!c.pointInObject.allFinite() || !c.directionInObject.allFinite() ||
        !c.imageLine.allFinite())
      return Status::invalidInput("line " + std::to_string(i) + " has a non-finite value");
    if (c.directionInObject.norm() == 0.0)
      return Status::invalidInput("line " + std::to_string(i) + " has a zero direction");
    // a u + b v + c = 0 with u = α_u x + u_c, v = α_v y + v_c.
    Eigen::Vector3d l(c.imageLine.x() * k.fx, c.imageLine.y() * k.fy,
                      c.imageLine.x() * k.cx + c.imageLine.y() * k.cy + c.imageLine.z());
    const double ab = l.head<2>().norm();
    if (!(ab > 0.0))
      return Status::invalidInput("image line " + std::to_string(i) + " has a = b = 0");
    lines->push_back(l / ab);
  }
  if (!input.referenceInObject.allFinite() || !input.referencePixel.allFinite())
    return Status::invalidInput("the reference point or its image is not finite");
  *reference = {(input.referencePixel.x() - k.cx) / k.fx, (input.referencePixel.y() - k.cy) / k.fy};
  return Status::ok();
}

namespace {

struct LineState {
  Eigen::Matrix3d rows;
  double tz = 0.0;
  double change = INFINITY;
  double error = INFINITY;
  bool alive = false, converged = false;
  int iterations = 0;
  Eigen::VectorXd eta, xi;
};

}  // namespace

Expected<PoseResult> lineIteration(LineProjection projection, const LinePoseInput& input,
                                   const PinholeIntrinsics& intrinsics, const PoseOptions& options,
                                   int stopAfter) {
  std::vector<Eigen::Vector3d> lines;
  Eigen::Vector2d p0;
  if (Status s = normaliseLineInput(input, intrinsics, options, &lines, &p0); !s) return s;
  const int n = static_cast<int>(lines.size());
  const double x0 = p0.x(), y0 = p0.y();
  std::vector<Eigen::Vector3d> W(n), V(n);
  for (int i = 0; i < n; ++i) {
    W[i] = input.lines[i].pointInObject - input.referenceInObject;
    V[i] = input.lines[i].directionInObject;
  }
  // Plane test on the directions spanned by the W_i and V_i (scale-free).
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d v = V[i].normalized();
    scatter += v * v.transpose();
    if (W[i].norm() > 0.0) {
      const Eigen::Vector3d w = W[i].normalized();
      scatter += w * w.transpose();
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  const Eigen::Vector3d sv = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  if (sv[1] < options.collinearityThreshold * sv[2])
    return Status::degenerate("the object lines and the reference point are collinear");
  const bool coplanar = sv[0] < options.planarityThreshold * sv[2];
  const Eigen::Vector3d u = eig.eigenvectors().col(0);

  // G of eq. (4.17): rows [a W_iᵀ, b W_iᵀ] then [a V_iᵀ, b V_iᵀ]; coplanar: + [uᵀ 0], [0 uᵀ].
  // The same G serves (4.37)–(4.39): the "v_i" of (4.38) is V_i (thesis erratum E6,
  // docs/thesis-errata.md).
  const int rows = 2 * n + (coplanar ? 2 : 0);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(rows, 6);
  for (int i = 0; i < n; ++i) {
    G.block<1, 3>(i, 0) = lines[i].x() * W[i].transpose();
    G.block<1, 3>(i, 3) = lines[i].y() * W[i].transpose();
    G.block<1, 3>(n + i, 0) = lines[i].x() * V[i].transpose();
    G.block<1, 3>(n + i, 3) = lines[i].y() * V[i].transpose();
  }
  if (coplanar) {
    const Eigen::Index last = Eigen::Index{2} * n;  // the two rows after the 2n line rows
    G.block<1, 3>(last, 0) = u.transpose();
    G.block<1, 3>(last + 1, 3) = u.transpose();
  }
  const Eigen::MatrixXd GtG = G.transpose() * G;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> geig(GtG);
  if (!(geig.eigenvalues()[0] > 1e-12 * geig.eigenvalues()[5]))
    return Status::degenerate(
        "the line correspondences do not determine the pose (G of eq. 4.17 "
        "is rank deficient): use at least 3 lines in general position");
  const Eigen::MatrixXd Gpinv = GtG.ldlt().solve(G.transpose());  // G†, once for all iterations

  const detail::Projection proj = projection == LineProjection::WeakPerspective
                                      ? detail::Projection::WeakPerspective
                                      : detail::Projection::Paraperspective;
  const bool para = projection == LineProjection::Paraperspective;
  const bool orth = options.orthogonalizeEachIteration;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(rows);
  auto solveIJ = [&](const Eigen::VectorXd& eta, const Eigen::VectorXd& xi, Eigen::Vector3d& vi,
                     Eigen::Vector3d& vj) {
    for (int i = 0; i < n; ++i) {
      const double a = lines[i].x(), b = lines[i].y(), c = lines[i].z();
      if (para) {
        const double s = a * x0 + b * y0 + c;
        z[i] = -s * (1.0 + eta[i]);  // (4.39)
        z[n + i] = -s * xi[i];
      } else {
        z[i] = -a * x0 - b * y0 - c * (1.0 + eta[i]);  // (4.17)
        z[n + i] = -c * xi[i];
      }
    }
    const Eigen::Matrix<double, 6, 1> x = Gpinv * z;
    vi = x.head<3>();
    vj = x.tail<3>();
  };
  auto update = [&](LineState& st) {
    const Eigen::Vector3d k = st.rows.row(2).transpose();
    double change = 0.0;
    bool front = true;
    for (int i = 0; i < n; ++i) {
      const double e = k.dot(W[i]) / st.tz, x = k.dot(V[i]) / st.tz;
      if (!(1.0 + e > 0.0)) front = false;
      change = std::max({change, std::abs(e - st.eta[i]), std::abs(x - st.xi[i])});
      st.eta[i] = e;
      st.xi[i] = x;
    }
    st.change = change;
    st.converged = change < options.epsilonTolerance;
    return front && std::isfinite(change);
  };
  auto imageError = [&](const Eigen::Matrix3d& r, double tz) {
    const Eigen::Vector3d t(x0 * tz, y0 * tz, tz);
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
      for (const Eigen::Vector3d& p : {W[i], Eigen::Vector3d(W[i] + V[i])}) {
        const Eigen::Vector3d q = r * p + t;
        if (!(q.z() > 0.0)) return std::numeric_limits<double>::infinity();
        sum += std::abs(lines[i].dot(q / q.z()));
      }
    return sum / (2 * n);
  };
  const int maxIterations = stopAfter > 0 ? stopAfter : options.maxIterations;
  const double cx0 = para ? x0 : 0.0, cy0 = para ? y0 : 0.0;

  std::vector<LineState> branches(coplanar ? 2 : 1);
  for (LineState& st : branches) {
    st.eta = Eigen::VectorXd::Zero(n);
    st.xi = Eigen::VectorXd::Zero(n);
  }
  Eigen::Vector3d vi, vj;
  if (!coplanar) {
    LineState& st = branches[0];
    st.alive = true;
    double previous = INFINITY;
    int growing = 0;
    while (st.iterations < maxIterations) {
      ++st.iterations;
      solveIJ(st.eta, st.xi, vi, vj);
      if (!detail::recoverPose(proj, vi, vj, x0, y0, orth, st.rows, st.tz) || !update(st))
        return Status::notConverged("the line iteration diverged at iteration " +
                                    std::to_string(st.iterations) +
                                    " (lines put behind the camera or no finite pose)");
      if (st.converged) break;
      growing = st.change > previous ? growing + 1 : 0;
      previous = st.change;
      if (growing >= 8 || st.change > 1e3)
        return Status::notConverged("the line iteration diverged (η, ξ changes kept growing)");
    }
    if (!st.converged && stopAfter == 0)
      return Status::notConverged("the line iteration did not converge in " +
                                  std::to_string(maxIterations) + " iterations");
    st.error = imageError(st.rows, st.tz);
  } else {
    // Two branches as in fig. 4.8.
    solveIJ(branches[0].eta, branches[0].xi, vi, vj);
    detail::PlaneRoots roots = detail::coplanarRoots(cx0, cy0, vi, vj);
    for (int b = 0; b < 2; ++b) {
      LineState& st = branches[b];
      st.iterations = 1;
      st.alive = detail::recoverPose(proj, vi + roots.lambda[b] * u, vj + roots.mu[b] * u, x0, y0,
                                     false, st.rows, st.tz) &&
                 update(st);
      if (st.alive) st.error = imageError(st.rows, st.tz);
      st.alive = st.alive && std::isfinite(st.error);
    }
    if (stopAfter != 1)
      for (LineState& st : branches) {
        while (st.alive && !st.converged && st.iterations < maxIterations) {
          ++st.iterations;
          solveIJ(st.eta, st.xi, vi, vj);
          roots = detail::coplanarRoots(cx0, cy0, vi, vj);
          double best = INFINITY;
          Eigen::Matrix3d bestRows = Eigen::Matrix3d::Identity();
          double bestTz = 0.0;
          for (int s = 0; s < 2; ++s) {
            Eigen::Matrix3d r;
            double tz;
            if (!detail::recoverPose(proj, vi + roots.lambda[s] * u, vj + roots.mu[s] * u, x0, y0,
                                     false, r, tz))
              continue;
            const double e = imageError(r, tz);
            if (e < best) {
              best = e;
              bestRows = r;
              bestTz = tz;
            }
          }
          if (!std::isfinite(best)) {
            st.alive = false;
            break;
          }
          st.rows = bestRows;
          st.tz = bestTz;
          st.error = best;
          if (!update(st)) st.alive = false;
        }
      }
  }

  PoseResult result;
  result.method = para ? "paraperspective-lines" : "weak-perspective-lines";
  result.coplanar = coplanar;
  result.converged = stopAfter == 0;
  int total = 0;
  std::vector<const LineState*> order;
  for (const LineState& st : branches) {
    total += st.iterations;
    if (st.alive && (st.converged || stopAfter > 0)) order.push_back(&st);
  }
  result.iterations = result.iterationsRun = coplanar ? total - 1 : total;
  std::sort(order.begin(), order.end(),
            [](const LineState* a, const LineState* b) { return a->error < b->error; });
  for (const LineState* st : order) {
    const Eigen::Matrix3d r = orth ? st->rows : orthogonalRotationFromRows(st->rows);
    PoseSolution s;
    s.cameraFromObject = geometry::Rigid3(
        r, Eigen::Vector3d(x0 * st->tz, y0 * st->tz, st->tz) - r * input.referenceInObject);
    s.iterations = st->iterations;
    lineReprojectionError(s.cameraFromObject, input, intrinsics, &s.reprojectionRmsPx,
                          &s.reprojectionMaxPx);
    if (!result.solutions.empty()) {
      const geometry::Rigid3& first = result.solutions[0].cameraFromObject;
      if ((first.rotation() - r).norm() < 1e-7 &&
          (first.translation() - s.cameraFromObject.translation()).norm() <
              1e-7 * first.translation().norm())
        continue;
    }
    result.solutions.push_back(s);
  }
  if (result.solutions.empty())
    return Status::notConverged(
        "coplanar lines: both branches diverged or put lines behind the camera");
  result.cameraFromObject = result.solutions[0].cameraFromObject;
  result.reprojectionRmsPx = result.solutions[0].reprojectionRmsPx;
  result.reprojectionMaxPx = result.solutions[0].reprojectionMaxPx;
  if (coplanar && result.solutions.size() == 2)
    result.ambiguous = result.solutions[0].reprojectionMaxPx < options.ambiguityThresholdPx &&
                       result.solutions[1].reprojectionMaxPx < options.ambiguityThresholdPx;
  if (!coplanar) result.solutions.clear();
  return detail::acceptFit(std::move(result), options);
}

}  // namespace detail

Expected<PoseResult> estimateLinePose(LineProjection projection, const LinePoseInput& input,
                                      const PinholeIntrinsics& intrinsics,
                                      const PoseOptions& options) {
  return detail::lineIteration(projection, input, intrinsics, options, 0);
}

}  // namespace hew::pose
