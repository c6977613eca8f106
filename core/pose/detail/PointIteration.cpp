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

// Section 4.9 (or the rule asked for): the index of P_0.
int chooseReference(const Eigen::Vector2d* image, int n, ReferencePointRule rule) {
  if (rule == ReferencePointRule::First) return 0;
  // ClosestToImageCentroid: nearest the centroid; ClosestToOpticalAxis: nearest (0, 0), the
  // principal point in normalised coordinates.
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  if (rule == ReferencePointRule::ClosestToImageCentroid) {
    for (int i = 0; i < n; ++i) target += image[i];
    target /= n;
  }
  int r = 0;
  double best = (image[0] - target).squaredNorm();
  for (int i = 1; i < n; ++i) {
    const double d = (image[i] - target).squaredNorm();
    if (d < best) {
      best = d;
      r = i;
    }
  }
  return r;
}

// The rows as returned: orthogonalised once at convergence (the default), as they are when
// orthogonalised at every iteration already, or raw (the plain curve of fig. 4.12a).
Eigen::Matrix3d returnedRotation(const PoseOptions& options, const Eigen::Matrix3d& rows) {
  if (options.orthogonalizeEachIteration || !options.orthogonalizeAtConvergence) return rows;
  return orthogonalRotationFromRows(rows);
}

// P_i, the coplanarity test, the plane's normal u (section 4.5.3) and the (pseudo-)inverse of
// P; false (and the message) when the model is degenerate.
bool prepareModel(const Eigen::Vector3d* model, int n, int r, const PoseOptions& options,
                  Workspace& w, PointIterationResult& result, Eigen::Vector3d& normal) {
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
    return false;
  }
  if (sv[1] < options.collinearityThreshold * sv[2]) {
    result.message =
        "the model points are collinear: the rotation about their line is undetermined";
    return false;
  }
  result.coplanar = sv[0] < options.planarityThreshold * sv[2];
  normal = eig.eigenvectors().col(0);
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
  return true;
}

// Sections 4.4.2 / 4.5.2 for a non-coplanar model.
void iterateGeneral(const Context& c, const Eigen::Vector3d& modelReference,
                    const PoseOptions& options, int maxIterations, int stopAfter, Workspace& w,
                    PointIterationResult& result) {
  using State = PointIterationResult::State;
  const int n = c.n;
  double* eps = w.eps[0].data();
  double* next = w.eps[1].data();
  std::fill(eps, eps + n, 0.0);
  Eigen::Vector3d vi, vj;
  Eigen::Matrix3d rows;
  double tz = 0.0, change = 0.0, previous = INFINITY;
  int growing = 0;
  auto finish = [&](State state) {
    result.rotation[0] = returnedRotation(options, rows);
    result.translation[0] =
        Eigen::Vector3d(c.x0 * tz, c.y0 * tz, tz) - result.rotation[0] * modelReference;
    result.count = 1;
    result.state = state;
  };
  for (int it = 1; it <= maxIterations; ++it) {
    solveIJ(c, eps, vi, vj);
    result.iterations = result.iterationsRun = it;
    if (!recoverPose(c.projection, vi, vj, c.x0, c.y0, options.orthogonalizeEachIteration, rows,
                     tz)) {
      result.state = State::Diverged;
      result.message = "the iteration diverged at iteration " + std::to_string(it) +
                       " (no finite pose: are the image points all at one place?)";
      return;
    }
    const bool inFront = updateEpsilon(c, rows.row(2).transpose(), tz, eps, next, change);
    std::swap(eps, next);
    if (!inFront) {
      result.state = State::Diverged;
      result.message = "the iteration diverged at iteration " + std::to_string(it) +
                       ": it put model points behind the camera (image points inconsistent " +
                       "with the model, or the object too close to the camera and off axis)";
      return;
    }
    if (stopAfter > 0 && it == stopAfter) return finish(State::NotConverged);
    if (change < options.epsilonTolerance) return finish(State::Converged);
    growing = change > previous ? growing + 1 : 0;
    previous = change;
    if (growing >= 8 || change > 1e3) {
      result.state = State::Diverged;
      result.message = "the iteration diverged: ε changes grew for " + std::to_string(growing) +
                       " iterations (last change " + std::to_string(change) + ")";
      return;
    }
  }
  result.state = State::NotConverged;
  result.message = "no convergence in " + std::to_string(maxIterations) +
                   " iterations (last ε change " + std::to_string(change) + ")";
}

struct Branch {
  bool alive = false, converged = false;
  int iterations = 0;
  Eigen::Matrix3d rows;
  double tz = 0.0, change = INFINITY, error = INFINITY;
};

// One later iteration of a coplanar branch: the better of the two roots by mean image
// distance (fig. 4.8); false when neither gives a pose in front of the camera.
bool stepBranch(const Context& c, const Eigen::Vector3d& u, double cx0, double cy0, double* eps,
                double* next, Branch& br) {
  Eigen::Vector3d i0, j0;
  solveIJ(c, eps, i0, j0);
  const PlaneRoots roots = coplanarRoots(cx0, cy0, i0, j0);
  bool found = false;
  double bestError = INFINITY;
  for (int s = 0; s < 2; ++s) {
    Eigen::Matrix3d rows;
    double tz;
    if (!recoverPose(c.projection, i0 + roots.lambda[s] * u, j0 + roots.mu[s] * u, c.x0, c.y0,
                     false, rows, tz))
      continue;
    bool front = false;
    const double e = meanImageError(c, rows, tz, &front);
    if (front && e < bestError) {
      found = true;
      bestError = br.error = e;
      br.rows = rows;
      br.tz = tz;
    }
  }
  if (!found || !updateEpsilon(c, br.rows.row(2).transpose(), br.tz, eps, next, br.change))
    return false;
  std::copy(next, next + c.n, eps);
  return true;
}

// Follow one branch from its first iteration to convergence, divergence or the cap.
void runBranch(const Context& c, const Eigen::Vector3d& u, double cx0, double cy0,
               const PoseOptions& options, int maxIterations, double* eps, double* next,
               Branch& br) {
  const int stallLimit = options.coplanarStallIterations;
  int growing = 0, stalled = 0;
  double previous = INFINITY;
  while (br.alive && !br.converged && br.iterations < maxIterations) {
    ++br.iterations;
    if (!stepBranch(c, u, cx0, cy0, eps, next, br)) {
      br.alive = false;
      break;
    }
    br.converged = br.change < options.epsilonTolerance;
    if (br.converged) break;
    growing = br.change > previous ? growing + 1 : 0;
    stalled = br.change >= 0.99 * previous ? stalled + 1 : 0;  // shrank by less than 1 %
    previous = br.change;
    // Diverging: growing changes, a huge change, or no contraction (PoseOptions).
    if (growing >= 8 || br.change > 1e3 || (stallLimit > 0 && stalled >= stallLimit))
      br.alive = false;
  }
}

// Section 4.5.3 / fig. 4.8 for a coplanar model.
void iterateCoplanar(const Context& c, const Eigen::Vector3d& u, const Eigen::Vector3d& modelRef,
                     const PoseOptions& options, int maxIterations, int stopAfter, Workspace& w,
                     PointIterationResult& result) {
  using State = PointIterationResult::State;
  const int n = c.n;
  // Two branches (fig. 4.8). The first iteration keeps both solutions; each later iteration
  // of a branch keeps the better of its two, by mean image distance. (λ, μ) solve the
  // constraint pair of thesis erratum E5 (docs/thesis-errata.md); with x0 = y0 = 0 it is the
  // [ODD93] pair of weak perspective.
  const bool para = c.projection == Projection::Paraperspective;
  const double cx0 = para ? c.x0 : 0.0;
  const double cy0 = para ? c.y0 : 0.0;
  Branch branch[2];
  {
    Eigen::Vector3d i0, j0;
    std::fill(w.eps[0].begin(), w.eps[0].begin() + n, 0.0);
    solveIJ(c, w.eps[0].data(), i0, j0);
    const PlaneRoots roots = coplanarRoots(cx0, cy0, i0, j0);
    std::vector<double> zero(n, 0.0);
    for (int b = 0; b < 2; ++b) {
      Branch& br = branch[b];
      br.iterations = 1;
      if (!recoverPose(c.projection, i0 + roots.lambda[b] * u, j0 + roots.mu[b] * u, c.x0, c.y0,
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
  if (stopAfter != 1)
    for (int b = 0; b < 2; ++b)
      runBranch(c, u, cx0, cy0, options, maxIterations, w.eps[b].data(), w.epsCandidate[b].data(),
                branch[b]);
  // The first iteration is shared by both branches: N_a + N_b − 1.
  result.iterationsRun = branch[0].iterations + branch[1].iterations - 1;
  const bool kept[2] = {stopAfter == 1 || branch[0].converged,
                        stopAfter == 1 || branch[1].converged};
  const int keptCount = int(kept[0]) + int(kept[1]);
  result.iterations = keptCount == 2   ? result.iterationsRun
                      : keptCount == 1 ? branch[kept[0] ? 0 : 1].iterations
                                       : result.iterationsRun;
  int order[2] = {0, 1};
  if (branch[1].error < branch[0].error) std::swap(order[0], order[1]);
  for (int o = 0; o < 2; ++o) {
    const Branch& br = branch[order[o]];
    if (!br.alive || !kept[order[o]]) continue;
    const int slot = result.count;
    result.rotation[slot] = returnedRotation(options, br.rows);
    result.translation[slot] =
        Eigen::Vector3d(c.x0 * br.tz, c.y0 * br.tz, br.tz) - result.rotation[slot] * modelRef;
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
    return;
  }
  result.state = stopAfter == 1 ? State::NotConverged : State::Converged;
}

}  // namespace

PointIterationResult iteratePoints(Projection projection, const Eigen::Vector3d* model,
                                   const Eigen::Vector2d* image, int n, const PoseOptions& options,
                                   int stopAfter) {
  PointIterationResult result;
  if (n < 4) {
    result.message = "a pose needs at least 4 point correspondences, got " + std::to_string(n);
    return result;
  }
  Workspace& w = workspace;
  w.resize(n);
  const int r = chooseReference(image, n, options.reference);
  result.reference = r;
  Eigen::Vector3d normal;
  if (!prepareModel(model, n, r, options, w, result, normal)) return result;
  const Context c{projection, image, w.p.data(), w.pinv.data(), n, image[r].x(), image[r].y()};
  const int maxIterations = stopAfter > 0 ? stopAfter : options.maxIterations;
  if (result.coplanar)
    iterateCoplanar(c, normal, model[r], options, maxIterations, stopAfter, w, result);
  else
    iterateGeneral(c, model[r], options, maxIterations, stopAfter, w, result);
  return result;
}

}  // namespace hew::pose::detail
