#include "pose/detail/PointIteration.h"

#include "pose/OrthogonalRotation.h"
#include "pose/detail/CoplanarRoots.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hew::pose::detail {
namespace {

// Per-thread buffers, grown once: no allocation in the iteration loop nor, at steady state,
// per call.
struct Workspace {
  std::vector<Eigen::Vector3d> p;     // P_i = P_0P_i (section 4.3)
  std::vector<Eigen::Vector3d> pinv;  // columns of the pseudo-inverse of P (computed once)
  std::vector<double> eps[2];
  std::vector<double> epsCandidate[2];
  void resize(int n) {
    if (static_cast<int>(p.size()) < n) {
      p.resize(n);
      pinv.resize(n);
      for (auto& e : eps) e.resize(n);
      for (auto& e : epsCandidate) e.resize(n);
    }
  }
};

thread_local Workspace workspace;

struct Context {
  Projection projection;
  const Eigen::Vector2d* image;
  const Eigen::Vector3d* p;
  const Eigen::Vector3d* pinv;
  int n;
  double x0, y0;
};

// Right-hand sides of (4.11)–(4.12) or (4.26)–(4.27), solved with the pseudo-inverse.
inline void solveIJ(const Context& c, const double* eps, Eigen::Vector3d& vi, Eigen::Vector3d& vj) {
  vi.setZero();
  vj.setZero();
  for (int i = 0; i < c.n; ++i) {
    const double s = 1.0 + eps[i];
    double xp, yp;
    if (c.projection == Projection::WeakPerspective) {
      xp = c.image[i].x() * s - c.x0;
      yp = c.image[i].y() * s - c.y0;
    } else {
      xp = (c.image[i].x() - c.x0) * s;
      yp = (c.image[i].y() - c.y0) * s;
    }
    vi += xp * c.pinv[i];
    vj += yp * c.pinv[i];
  }
}

// ε_i = k·P_i / t_z; false when a point lands behind the camera (1 + ε_i ≤ 0).
inline bool updateEpsilon(const Context& c, const Eigen::Vector3d& k, double tz, const double* eps,
                          double* out, double& maxChange) {
  maxChange = 0.0;
  bool inFront = true;
  for (int i = 0; i < c.n; ++i) {
    const double e = k.dot(c.p[i]) / tz;
    if (!(1.0 + e > 0.0)) inFront = false;
    maxChange = std::max(maxChange, std::abs(e - eps[i]));
    out[i] = e;
  }
  return inFront && std::isfinite(maxChange);
}

// Mean image distance of the model projected at (rows, t_ref) to the image points.
inline double meanImageError(const Context& c, const Eigen::Matrix3d& rows, double tz,
                             bool* inFront) {
  const Eigen::Vector3d t(c.x0 * tz, c.y0 * tz, tz);
  double sum = 0.0;
  *inFront = true;
  for (int i = 0; i < c.n; ++i) {
    const Eigen::Vector3d q = rows * c.p[i] + t;
    if (!(q.z() > 0.0)) *inFront = false;
    sum += (q.head<2>() / q.z() - c.image[i]).norm();
  }
  return sum / c.n;
}

}  // namespace

PointIterationResult iteratePoints(Projection projection, const Eigen::Vector3d* model,
                                   const Eigen::Vector2d* image, int n, const PoseOptions& options,
                                   int stopAfter) {
  PointIterationResult result;
  using State = PointIterationResult::State;
  if (n < 4) {
    result.message = "a pose needs at least 4 point correspondences, got " + std::to_string(n);
    return result;
  }
  Workspace& w = workspace;
  w.resize(n);

  // Reference point P_0 (section 4.9): the image point nearest the centroid of the image points.
  int r = 0;
  if (options.reference == ReferencePointRule::ClosestToImageCentroid) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (int i = 0; i < n; ++i) centroid += image[i];
    centroid /= n;
    double best = (image[0] - centroid).squaredNorm();
    for (int i = 1; i < n; ++i) {
      const double d = (image[i] - centroid).squaredNorm();
      if (d < best) {
        best = d;
        r = i;
      }
    }
  }
  result.reference = r;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();  // PᵀP
  for (int i = 0; i < n; ++i) {
    w.p[i] = model[i] - model[r];
    scatter.noalias() += w.p[i] * w.p[i].transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(scatter);
  const Eigen::Vector3d sv = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  if (!(sv[2] > 0.0) || !scatter.allFinite()) {
    result.message = "the model points all coincide";
    return result;
  }
  if (sv[1] < options.collinearityThreshold * sv[2]) {
    result.message =
        "the model points are collinear: the rotation about their line is undetermined";
    return result;
  }
  result.coplanar = sv[0] < options.planarityThreshold * sv[2];
  const Eigen::Vector3d u = eig.eigenvectors().col(0);  // normal of the plane (section 4.5.3)
  Eigen::Matrix3d inverse;
  if (result.coplanar) {
    // I₀, J₀ in the plane: the pseudo-inverse of P' = [P; uᵀ] applied to [x_p; 0].
    inverse =
        eig.eigenvectors().col(1) * eig.eigenvectors().col(1).transpose() / eig.eigenvalues()[1] +
        eig.eigenvectors().col(2) * eig.eigenvectors().col(2).transpose() / eig.eigenvalues()[2];
  } else {
    inverse = scatter.inverse();  // (PᵀP)⁻¹, once for all iterations
  }
  for (int i = 0; i < n; ++i) w.pinv[i] = inverse * w.p[i];

  const Context c{projection, image, w.p.data(), w.pinv.data(), n, image[r].x(), image[r].y()};
  const int maxIterations = stopAfter > 0 ? stopAfter : options.maxIterations;
  const bool orth = options.orthogonalizeEachIteration;
  auto finish = [&](int slot, const Eigen::Matrix3d& rows, double tz) {
    const Eigen::Matrix3d rotation = orth ? rows : orthogonalRotationFromRows(rows);
    result.rotation[slot] = rotation;
    result.translation[slot] = Eigen::Vector3d(c.x0 * tz, c.y0 * tz, tz) - rotation * model[r];
  };

  if (!result.coplanar) {
    double* eps = w.eps[0].data();
    double* next = w.eps[1].data();
    std::fill(eps, eps + n, 0.0);
    Eigen::Vector3d vi, vj;
    Eigen::Matrix3d rows;
    double tz = 0.0, change = 0.0, previous = INFINITY;
    int growing = 0;
    for (int it = 1; it <= maxIterations; ++it) {
      solveIJ(c, eps, vi, vj);
      if (!recoverPose(projection, vi, vj, c.x0, c.y0, orth, rows, tz)) {
        result.state = State::Diverged;
        result.message = "the iteration diverged at iteration " + std::to_string(it) +
                         " (no finite pose: are the image points all at one place?)";
        return result;
      }
      const bool inFront = updateEpsilon(c, rows.row(2).transpose(), tz, eps, next, change);
      std::swap(eps, next);
      result.iterations = it;
      if (!inFront) {
        result.state = State::Diverged;
        result.message = "the iteration diverged at iteration " + std::to_string(it) +
                         ": it put model points behind the camera (image points inconsistent " +
                         "with the model, or the object too close to the camera and off axis)";
        return result;
      }
      if (stopAfter > 0 && it == stopAfter) {
        finish(0, rows, tz);
        result.count = 1;
        result.state = State::NotConverged;
        return result;
      }
      if (change < options.epsilonTolerance) {
        finish(0, rows, tz);
        result.count = 1;
        result.state = State::Converged;
        return result;
      }
      growing = change > previous ? growing + 1 : 0;
      previous = change;
      if (growing >= 8 || change > 1e3) {
        result.state = State::Diverged;
        result.message = "the iteration diverged: ε changes grew for " + std::to_string(growing) +
                         " iterations (last change " + std::to_string(change) + ")";
        return result;
      }
    }
    result.state = State::NotConverged;
    result.message = "no convergence in " + std::to_string(maxIterations) +
                     " iterations (last ε change " + std::to_string(change) + ")";
    return result;
  }

  // Coplanar: two branches (fig. 4.8). The first iteration keeps both solutions; each later
  // iteration of a branch keeps the better of its two, by mean image distance.
  const Projection constraints = projection;
  const double cx0 = constraints == Projection::Paraperspective ? c.x0 : 0.0;
  const double cy0 = constraints == Projection::Paraperspective ? c.y0 : 0.0;
  struct Branch {
    bool alive = false, converged = false;
    int iterations = 0;
    Eigen::Matrix3d rows;
    double tz = 0.0, change = INFINITY, error = INFINITY;
  } branch[2];
  Eigen::Vector3d i0, j0;
  {
    std::fill(w.eps[0].begin(), w.eps[0].begin() + n, 0.0);
    solveIJ(c, w.eps[0].data(), i0, j0);
    const PlaneRoots roots = coplanarRoots(cx0, cy0, i0, j0);
    std::vector<double> zero(n, 0.0);
    for (int b = 0; b < 2; ++b) {
      Branch& br = branch[b];
      br.iterations = 1;
      if (!recoverPose(projection, i0 + roots.lambda[b] * u, j0 + roots.mu[b] * u, c.x0, c.y0,
                       false, br.rows, br.tz))
        continue;
      bool front = false;
      br.error = meanImageError(c, br.rows, br.tz, &front);
      const bool ok = updateEpsilon(c, br.rows.row(2).transpose(), br.tz, zero.data(),
                                    w.eps[b].data(), br.change);
      br.alive = ok && front;
      br.converged = br.change < options.epsilonTolerance;
    }
  }
  if (stopAfter != 1) {
    for (int b = 0; b < 2; ++b) {
      Branch& br = branch[b];
      int growing = 0;
      double previous = INFINITY;
      while (br.alive && !br.converged && br.iterations < maxIterations) {
        ++br.iterations;
        solveIJ(c, w.eps[b].data(), i0, j0);
        const PlaneRoots roots = coplanarRoots(cx0, cy0, i0, j0);
        int chosen = -1;
        double bestError = INFINITY, bestTz = 0.0;
        Eigen::Matrix3d bestRows = Eigen::Matrix3d::Identity();
        for (int s = 0; s < 2; ++s) {
          Eigen::Matrix3d rows;
          double tz;
          if (!recoverPose(projection, i0 + roots.lambda[s] * u, j0 + roots.mu[s] * u, c.x0, c.y0,
                           false, rows, tz))
            continue;
          bool front = false;
          const double e = meanImageError(c, rows, tz, &front);
          if (front && e < bestError) {
            bestError = e;
            chosen = s;
            bestRows = rows;
            bestTz = tz;
          }
        }
        if (chosen < 0) {
          br.alive = false;
          break;
        }
        br.rows = bestRows;
        br.tz = bestTz;
        br.error = bestError;
        double* eps = w.eps[b].data();
        double* next = w.epsCandidate[b].data();
        if (!updateEpsilon(c, br.rows.row(2).transpose(), br.tz, eps, next, br.change)) {
          br.alive = false;
          break;
        }
        std::copy(next, next + n, eps);
        br.converged = br.change < options.epsilonTolerance;
        growing = br.change > previous ? growing + 1 : 0;
        previous = br.change;
        if (growing >= 8 || br.change > 1e3) br.alive = false;
      }
    }
  }
  result.iterations = branch[0].iterations + branch[1].iterations - 1;
  int order[2] = {0, 1};
  if (branch[1].error < branch[0].error) std::swap(order[0], order[1]);
  for (int o = 0; o < 2; ++o) {
    const Branch& br = branch[order[o]];
    if (!br.alive || (stopAfter != 1 && !br.converged)) continue;
    const int slot = result.count;
    finish(slot, br.rows, br.tz);
    result.branchIterations[slot] = br.iterations;
    result.meanImageError[slot] = br.error;
    // A branch that found the other's pose is not a second solution.
    if (slot == 1 && (result.rotation[1] - result.rotation[0]).norm() < 1e-7 &&
        (result.translation[1] - result.translation[0]).norm() <
            1e-7 * result.translation[0].norm())
      continue;
    ++result.count;
  }
  if (result.count == 0) {
    const bool anyAlive = branch[0].alive || branch[1].alive;
    result.state = anyAlive ? State::NotConverged : State::Diverged;
    result.message =
        anyAlive ? "coplanar points: no branch converged in " + std::to_string(maxIterations) +
                       " iterations"
                 : "coplanar points: both branches diverged or put points behind the camera";
    return result;
  }
  result.state = stopAfter == 1 ? State::NotConverged : State::Converged;
  return result;
}

}  // namespace hew::pose::detail
