#include "handeye/NonlinearSolver.h"

#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>
#include <memory>

namespace hew::handeye {

namespace {

// Ends the Ceres iterations when a stop is requested, and reports each iteration.
class StopCallback final : public ceres::IterationCallback {
 public:
  explicit StopCallback(const NonlinearOptions& o) : options_(o) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (options_.onIteration) options_.onIteration(summary.iteration);
    if (options_.stop != nullptr && options_.stop->stopRequested()) return ceres::SOLVER_ABORT;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const NonlinearOptions& options_;
};

// Above this many motions the per-motion form is solved through its exact reduction.
constexpr size_t kMaxFullMotions = 20000;

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

// Residual of one motion, eq. (2.43) without the penalty term; q is (w, x, y, z) as the
// thesis writes it and as ceres::QuaternionManifold stores it.
struct MotionCost {
  Eigen::Vector3d v, vPrime, p, pPrime;
  Eigen::Matrix3d kMinusI;
  double w1, w2;
  bool useAxis;
  const StopToken* stop = nullptr;  // a stop fails the evaluation: the iteration ends at once

  template <typename T>
  bool operator()(const T* q, const T* t, T* r) const {
    if (stop != nullptr && stop->stopRequested()) return false;
    const T vv[3] = {T(v.x()), T(v.y()), T(v.z())};
    const T pp[3] = {T(p.x()), T(p.y()), T(p.z())};
    T rv[3], rp[3];
    ceres::UnitQuaternionRotatePoint(q, vv, rv);
    ceres::UnitQuaternionRotatePoint(q, pp, rp);
    for (int i = 0; i < 3; ++i) {
      r[i] = useAxis ? T(w1) * (T(vPrime(i)) - rv[i]) : T(0.0);
      T kt = T(0.0);
      for (int j = 0; j < 3; ++j) kt += T(kMinusI(i, j)) * t[j];
      r[3 + i] = T(w2) * (rp[i] - kt - T(pPrime(i)));
    }
    return true;
  }
};

// Residuals e = L z + c of the reduced form.
struct ReducedCost {
  Eigen::Matrix<double, Eigen::Dynamic, 12> l;
  Eigen::VectorXd c;

  template <typename T>
  bool operator()(const T* q, const T* t, T* r) const {
    // Eq. (1.9), R from a unit quaternion, stored column-major into z.
    const T q0 = q[0], x = q[1], y = q[2], z = q[3];
    T zv[12];
    zv[0] = q0 * q0 + x * x - y * y - z * z;  // R11
    zv[1] = T(2) * (x * y + q0 * z);          // R21
    zv[2] = T(2) * (x * z - q0 * y);          // R31
    zv[3] = T(2) * (x * y - q0 * z);          // R12
    zv[4] = q0 * q0 - x * x + y * y - z * z;  // R22
    zv[5] = T(2) * (y * z + q0 * x);          // R32
    zv[6] = T(2) * (x * z + q0 * y);          // R13
    zv[7] = T(2) * (y * z - q0 * x);          // R23
    zv[8] = q0 * q0 - x * x - y * y + z * z;  // R33
    zv[9] = t[0];
    zv[10] = t[1];
    zv[11] = t[2];
    for (Eigen::Index i = 0; i < l.rows(); ++i) {
      T s = T(c(i));
      for (int j = 0; j < 12; ++j) s += T(l(i, j)) * zv[j];
      r[i] = s;
    }
    return true;
  }
};

struct Quadratic {
  Mat12 h = Mat12::Zero();
  Vec12 g = Vec12::Zero();
  double c0 = 0.0;
};

// Σ ‖J_i z + c_i‖² = zᵀHz + 2gᵀz + c0 with z = (vec R column-major, t).
Quadratic buildQuadratic(const RotationTranslationProblem& pr, double w1, double w2) {
  Quadratic qd;
  Eigen::Matrix<double, 6, 12> j;
  Eigen::Matrix<double, 6, 1> c;
  for (size_t i = 0; i < pr.size(); ++i) {
    j.setZero();
    c.setZero();
    if (pr.useAxis[i]) {
      // r1 = w1 (v' − R v): R v = (vᵀ ⊗ I) vec R
      for (Eigen::Index col = 0; col < 3; ++col)
        j.block<3, 3>(0, 3 * col) = -w1 * pr.v[i](col) * Eigen::Matrix3d::Identity();
      c.head<3>() = w1 * pr.vPrime[i];
    }
    // r2 = w2 (R p − (K − I) t − p')
    for (Eigen::Index col = 0; col < 3; ++col)
      j.block<3, 3>(3, 3 * col) = w2 * pr.p[i](col) * Eigen::Matrix3d::Identity();
    j.block<3, 3>(3, 9) = -w2 * (pr.k[i] - Eigen::Matrix3d::Identity());
    c.tail<3>() = -w2 * pr.pPrime[i];
    qd.h.noalias() += j.transpose() * j;
    qd.g.noalias() += j.transpose() * c;
    qd.c0 += c.squaredNorm();
  }
  return qd;
}

Vec12 zOf(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  Vec12 z;
  z.head<9>() = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(r.data());  // column-major
  z.tail<3>() = t;
  return z;
}

struct Reduction {
  Eigen::Matrix<double, Eigen::Dynamic, 12> l;
  Eigen::VectorXd c;
  double constant = 0.0;  // full cost = Σ e² + constant
};

Reduction reduce(const Quadratic& qd) {
  const Eigen::SelfAdjointEigenSolver<Mat12> es(qd.h);
  const double top = std::max(es.eigenvalues().maxCoeff(), 0.0);
  std::vector<int> keep;
  for (int k = 0; k < 12; ++k)
    if (es.eigenvalues()(k) > 1e-13 * top) keep.push_back(k);
  Reduction red;
  red.l.resize(static_cast<Eigen::Index>(keep.size()), 12);
  red.c.resize(static_cast<Eigen::Index>(keep.size()));
  red.constant = qd.c0;
  for (size_t row = 0; row < keep.size(); ++row) {
    const double lambda = es.eigenvalues()(keep[row]);
    const Vec12 vk = es.eigenvectors().col(keep[row]);
    const double s = std::sqrt(lambda);
    const double vg = vk.dot(qd.g);
    red.l.row(static_cast<Eigen::Index>(row)) = s * vk.transpose();
    red.c(static_cast<Eigen::Index>(row)) = vg / s;
    red.constant -= vg * vg / lambda;
  }
  return red;
}

void residualSigmas(const RotationTranslationProblem& pr, const Eigen::Matrix3d& r,
                    const Eigen::Vector3d& t, double* s1, double* s2) {
  double a = 0.0, b = 0.0, scale = 0.0;
  int na = 0;
  for (size_t i = 0; i < pr.size(); ++i) {
    if (pr.useAxis[i]) {
      a += (pr.vPrime[i] - r * pr.v[i]).squaredNorm();
      ++na;
    }
    b += (r * pr.p[i] - (pr.k[i] - Eigen::Matrix3d::Identity()) * t - pr.pPrime[i]).squaredNorm();
    scale += pr.p[i].norm();
  }
  const double n = static_cast<double>(std::max<size_t>(pr.size(), 1));
  scale /= n;
  // Floors keep the weights finite on noise-free data, where both residuals vanish.
  *s1 = std::max(std::sqrt(a / (3.0 * std::max(na, 1))), 1e-10);
  *s2 = std::max(std::sqrt(b / (3.0 * n)), 1e-10 * (1.0 + scale));
}

}  // namespace

Eigen::Matrix<double, 6, 6> covarianceOfInverse(const geometry::Rigid3& x,
                                                const Eigen::Matrix<double, 6, 6>& c) {
  // R⁻¹ = R̂ᵀExp(−ω) = Exp(−R̂ᵀω) R̂ᵀ and t' = −R̂ᵀ(I − [ω]×)(t̂ + δt) ≈ t̂' − R̂ᵀδt − R̂ᵀ[t̂]×ω.
  const Eigen::Matrix3d rt = x.rotation().transpose();
  Eigen::Matrix<double, 6, 6> g = Eigen::Matrix<double, 6, 6>::Zero();
  g.topLeftCorner<3, 3>() = -rt;
  g.bottomLeftCorner<3, 3>() = -rt * geometry::skew(x.translation());
  g.bottomRightCorner<3, 3>() = -rt;
  return g * c * g.transpose();
}

double weightedFullCost(const RotationTranslationProblem& pr, const Eigen::Matrix3d& r,
                        const Eigen::Vector3d& t, double s1, double s2) {
  double cost = 0.0;
  for (size_t i = 0; i < pr.size(); ++i) {
    if (pr.useAxis[i]) cost += (pr.vPrime[i] - r * pr.v[i]).squaredNorm() / (s1 * s1);
    cost +=
        (r * pr.p[i] - (pr.k[i] - Eigen::Matrix3d::Identity()) * t - pr.pPrime[i]).squaredNorm() /
        (s2 * s2);
  }
  return cost;
}

double reducedCost(const RotationTranslationProblem& pr, const Eigen::Matrix3d& r,
                   const Eigen::Vector3d& t, double s1, double s2) {
  const Reduction red = reduce(buildQuadratic(pr, 1.0 / s1, 1.0 / s2));
  return (red.l * zOf(r, t) + red.c).squaredNorm() + red.constant;
}

Expected<NonlinearResult> solveNonlinear(const RotationTranslationProblem& pr,
                                         const Eigen::Matrix3d& r0, const Eigen::Vector3d& t0,
                                         const NonlinearOptions& options) {
  if (pr.size() < 2) return Status::degenerate("nonlinear: fewer than two motions");
  NonlinearResult out;
  residualSigmas(pr, r0, t0, &out.sigmaRotation, &out.sigmaTranslation);
  if (options.rotationWeight > 0.0 && options.translationWeight > 0.0) {
    out.sigmaRotation = 1.0 / options.rotationWeight;
    out.sigmaTranslation = 1.0 / options.translationWeight;
  }
  const double w1 = 1.0 / out.sigmaRotation, w2 = 1.0 / out.sigmaTranslation;

  geometry::Quat q = geometry::quaternionFromRotation(r0);
  Eigen::Vector3d t = t0;
  ceres::Problem::Options problemOptions;
  problemOptions.manifold_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problemOptions);
  // Beyond kMaxFullMotions the per-motion form is minimised through its exact reduction: the
  // two objectives differ by a constant at every (q, t) (README "Methods", tested), so the
  // minimiser, the Gauss–Newton information and hence the covariance are the same, while one
  // Ceres residual block per motion (500 000 for 1000 samples, all pairs) made set-up,
  // iterations and clean-up cost seconds that a cancel could not interrupt.
  const bool viaReduction = options.reduced || pr.size() > kMaxFullMotions;
  if (viaReduction) {
    const Reduction red = reduce(buildQuadratic(pr, w1, w2));
    auto* cost = new ReducedCost{red.l, red.c};
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ReducedCost, ceres::DYNAMIC, 4, 3>(
                                 cost, static_cast<int>(red.l.rows())),
                             nullptr, q.data(), t.data());
  } else {
    for (size_t i = 0; i < pr.size(); ++i) {
      auto* cost = new MotionCost{
          pr.v[i], pr.vPrime[i], pr.p[i],       pr.pPrime[i], pr.k[i] - Eigen::Matrix3d::Identity(),
          w1,      w2,           pr.useAxis[i], options.stop};
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<MotionCost, 6, 4, 3>(cost), nullptr,
                               q.data(), t.data());
    }
  }
  problem.SetManifold(q.data(), new ceres::QuaternionManifold);

  ceres::Solver::Options solverOptions;
  solverOptions.linear_solver_type = ceres::DENSE_QR;
  solverOptions.max_num_iterations = options.maxIterations;
  solverOptions.function_tolerance = 1e-15;
  solverOptions.gradient_tolerance = 1e-15;
  solverOptions.parameter_tolerance = 1e-14;
  solverOptions.logging_type = ceres::SILENT;
  solverOptions.num_threads = 1;
  StopCallback callback(options);
  if (options.stop != nullptr || options.onIteration) solverOptions.callbacks.push_back(&callback);
  ceres::Solver::Summary summary;
  ceres::Solve(solverOptions, &problem, &summary);
  if (options.stop != nullptr && options.stop->stopRequested())
    return Status::cancelled("the solve was cancelled");
  if (!summary.IsSolutionUsable() || !q.allFinite() || !t.allFinite())
    return Status::notConverged("nonlinear: the optimisation failed (" + summary.message + ")");
  out.iterations = static_cast<int>(summary.iterations.size());
  out.rotation = geometry::rotationFromQuaternion(q);
  out.translation = t;
  out.weightedCost =
      weightedFullCost(pr, out.rotation, out.translation, out.sigmaRotation, out.sigmaTranslation);
  if (!options.computeCovariance) return out;
  if (options.stop != nullptr && options.stop->stopRequested())
    return Status::cancelled("the solve was cancelled");

  // Bread: (JᵀJ)⁻¹ from Ceres, in the manifold's tangent space. QuaternionManifold
  // perturbs q ← [cos|δ|, sin|δ| δ/|δ|] * q, a rotation by 2|δ| on the left, so ω = 2δ.
  ceres::Covariance::Options covOptions;
  covOptions.algorithm_type = ceres::DENSE_SVD;
  covOptions.null_space_rank = -1;
  covOptions.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance covariance(covOptions);
  std::vector<std::pair<const double*, const double*>> blocks = {
      {q.data(), q.data()}, {q.data(), t.data()}, {t.data(), t.data()}};
  Eigen::Matrix<double, 6, 6> bread = Eigen::Matrix<double, 6, 6>::Zero();
  if (!covariance.Compute(blocks, &problem)) {
    out.covarianceNote =
        "the information matrix is singular: the data do not determine every parameter";
    return out;
  }
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> cqq, cqt, ctt;
  covariance.GetCovarianceBlockInTangentSpace(q.data(), q.data(), cqq.data());
  covariance.GetCovarianceBlockInTangentSpace(q.data(), t.data(), cqt.data());
  covariance.GetCovarianceBlockInTangentSpace(t.data(), t.data(), ctt.data());
  bread.topLeftCorner<3, 3>() = 4.0 * cqq;
  bread.topRightCorner<3, 3>() = 2.0 * cqt;
  bread.bottomLeftCorner<3, 3>() = 2.0 * cqt.transpose();
  bread.bottomRightCorner<3, 3>() = ctt;

  // Per-motion whitened Jacobians with respect to (ω, δt), R = Exp(ω) R̂.
  std::vector<Eigen::Matrix<double, 6, 6>> jac(pr.size());
  double rss = 0.0;
  for (size_t i = 0; i < pr.size(); ++i) {
    if ((i & 0xfff) == 0 && options.stop != nullptr && options.stop->stopRequested())
      return Status::cancelled("the solve was cancelled");
    Eigen::Matrix<double, 6, 6>& j = jac[i];
    j.setZero();
    if (pr.useAxis[i]) {
      j.topLeftCorner<3, 3>() = w1 * geometry::skew(out.rotation * pr.v[i]);
      rss += (w1 * (pr.vPrime[i] - out.rotation * pr.v[i])).squaredNorm();
    }
    j.bottomLeftCorner<3, 3>() = -w2 * geometry::skew(out.rotation * pr.p[i]);
    j.bottomRightCorner<3, 3>() = -w2 * (pr.k[i] - Eigen::Matrix3d::Identity());
    rss += (w2 * (out.rotation * pr.p[i] -
                  (pr.k[i] - Eigen::Matrix3d::Identity()) * out.translation - pr.pPrime[i]))
               .squaredNorm();
  }
  const double rows = 6.0 * static_cast<double>(pr.size());
  size_t samples = 0;
  if (options.motionSamples)
    for (const auto& [a, b] : *options.motionSamples) samples = std::max({samples, a + 1, b + 1});
  if (options.motionSamples && options.motionSamples->size() == pr.size() && samples >= 4 &&
      samples <= options.maxJackknifeSamples) {
    // Delete-one-sample jackknife: the motions share samples and the noise of an axis or a
    // translation depends on the motion's angle and lever arms, which a residual-variance
    // model gets wrong (the sandwich below covered the truth ~40 % of the time instead of
    // 68 % in the study). Re-solving without each sample in turn resamples at the level
    // where the errors are independent.
    std::vector<Eigen::Matrix<double, 6, 1>> reps;
    for (size_t drop = 0; drop < samples; ++drop) {
      if (options.stop != nullptr && options.stop->stopRequested())
        return Status::cancelled("the solve was cancelled");
      RotationTranslationProblem sub;
      for (size_t m = 0; m < pr.size(); ++m) {
        const auto& [a, b] = (*options.motionSamples)[m];
        if (a == drop || b == drop) continue;
        sub.appendFrom(pr, m);
      }
      if (sub.size() < 2) continue;
      NonlinearOptions subOptions;
      subOptions.reduced = true;
      subOptions.computeCovariance = false;
      subOptions.maxIterations = options.maxIterations;
      subOptions.stop = options.stop;
      auto rep = solveNonlinear(sub, out.rotation, out.translation, subOptions);
      if (!rep) continue;
      Eigen::Matrix<double, 6, 1> d;
      d.head<3>() = geometry::rotationVectorFromRotation(rep->rotation * out.rotation.transpose());
      d.tail<3>() = rep->translation - out.translation;
      reps.push_back(d);
    }
    if (reps.size() >= 4) {
      Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
      for (const auto& d : reps) mean += d;
      mean /= static_cast<double>(reps.size());
      Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
      for (const auto& d : reps) c += (d - mean) * (d - mean).transpose();
      const double k = static_cast<double>(reps.size());
      out.covariance = ((k - 1.0) / k) * c;
      out.covarianceNote =
          "delete-one-sample jackknife over " + std::to_string(reps.size()) + " samples";
      out.covariance = 0.5 * (out.covariance + out.covariance.transpose());
      out.covarianceOk = out.covariance.allFinite();
      return out;
    }
  }
  if (options.stop != nullptr && options.stop->stopRequested())
    return Status::cancelled("the solve was cancelled");
  if (options.motionSamples && options.motionSamples->size() == pr.size()) {
    // Motions are built from absolute samples, so motion (i, j) carries the errors of both.
    // Model: r_m ≈ e_j − e_i with e_s independent, Cov(e_s) = σ² I in whitened units. Then
    // Cov(r) = σ² C with C = DDᵀ (D the motion/sample incidence), the least-squares estimate
    // has Cov = σ² B (JᵀCJ) B with B = (JᵀJ)⁻¹ (a sandwich), JᵀCJ = Σ_s h_sᵀh_s with
    // h_s = Σ_{m ∋ s} ±J_m, and E[RSS] = σ² (tr C − tr(B JᵀCJ)) gives σ².
    size_t sampleCount = 0;
    for (const auto& [a, b] : *options.motionSamples)
      sampleCount = std::max({sampleCount, a + 1, b + 1});
    std::vector<Eigen::Matrix<double, 6, 6>> h(sampleCount, Eigen::Matrix<double, 6, 6>::Zero());
    for (size_t m = 0; m < pr.size(); ++m) {
      h[(*options.motionSamples)[m].second] += jac[m];
      h[(*options.motionSamples)[m].first] -= jac[m];
    }
    Eigen::Matrix<double, 6, 6> meat = Eigen::Matrix<double, 6, 6>::Zero();
    for (const auto& hs : h) meat.noalias() += hs.transpose() * hs;
    const double dof = 2.0 * rows - (bread * meat).trace();
    if (dof <= 0.0) {
      out.covarianceNote = "too few samples to estimate the residual variance";
      return out;
    }
    const double sigma2 = rss / dof;
    out.covariance = sigma2 * bread * meat * bread;
    out.covarianceNote =
        "sandwich covariance for motions sharing samples, scaled by the residual variance";
  } else {
    if (rows - 6.0 <= 0.0) {
      out.covarianceNote = "too few motions to estimate the residual variance";
      return out;
    }
    out.covariance = (rss / (rows - 6.0)) * bread;
    out.covarianceNote = "(JᵀJ)⁻¹ scaled by the residual variance";
  }
  out.covariance = 0.5 * (out.covariance + out.covariance.transpose());
  out.covarianceOk = out.covariance.allFinite();
  return out;
}

}  // namespace hew::handeye
