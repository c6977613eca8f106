#pragma once
// The thesis' simultaneous rotation + translation estimate (section 2.7, eq. 2.43):
//   min_{q,t} λ1 Σ ‖v'_i − q v_i q̄‖² + λ2 Σ ‖q p_i q̄ − (K_i − I) t − p'_i‖²
// solved by Ceres with a quaternion manifold instead of the penalty λ(1 − qᵀq)².
// λ1 = 1/σ̂1² and λ2 = 1/σ̂2² are the inverse residual variances of the closed-form start,
// so that the estimate does not depend on the unit of length (the thesis used λ1 = λ2 = 1).
//
// Reduced form: every residual is affine in z = (vec R, t) ∈ ℝ¹², so the weighted sum of
// squares is exactly zᵀHz + 2gᵀz + c with H, g, c summed once over the motions. Writing
// H = VΛVᵀ, the 12 residuals e = Λ^½Vᵀz + Λ^-½Vᵀg have Σe² equal to the full sum minus a
// constant at every (q, t), so each iteration costs the same whatever the number of
// motions. Unlike the thesis' eq. 2.44, which substitutes R_Xᵀ R_Ai = R_Bi R_Xᵀ (true only at
// the solution), this reduction is exact everywhere.

#include "base/Progress.h"
#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "handeye/RotationTranslationProblem.h"

#include <Eigen/Core>

#include <functional>
#include <utility>
#include <vector>

namespace hew::handeye {

struct NonlinearOptions {
  bool reduced = false;
  // Fixed weights w1 = √λ1 (per unit of axis residual) and w2 = √λ2 (per metre) instead of
  // 1/σ̂1 and 1/σ̂2, when both are > 0. The thesis' λ1 = λ2 = 1 with lengths in mm is
  // rotationWeight = 1, translationWeight = 1000 (the study variant "nonlinear-thesis").
  double rotationWeight = 0.0, translationWeight = 0.0;
  int maxIterations = 100;
  // For the covariance: which absolute samples each motion joins (from, to). Motions that
  // share a sample are correlated; with this the covariance accounts for it (see .cpp).
  const std::vector<std::pair<size_t, size_t>>* motionSamples = nullptr;
  bool computeCovariance = true;
  // Up to this many samples the covariance is a delete-one-sample jackknife (re-solving
  // with the reduced form); beyond, the sandwich estimate from Ceres' covariance.
  size_t maxJackknifeSamples = 60;
  // Cancel: checked at every Ceres iteration and between jackknife replicates (the result
  // is then a Cancelled status). onIteration(k) is called after iteration k (progress).
  const StopToken* stop = nullptr;
  std::function<void(int)> onIteration;
};

struct NonlinearResult {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  int iterations = 0;
  double weightedCost = 0.0;      // Σ of squared whitened residuals at the solution
  double sigmaRotation = 0.0;     // σ̂1 used for whitening (unitless axis residual)
  double sigmaTranslation = 0.0;  // σ̂2 used for whitening (m)
  // Covariance of (ω, δt) where R = Exp(ω) R̂ and t = t̂ + δt, in rad and m.
  bool covarianceOk = false;
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  std::string covarianceNote;
};

// Carries a covariance of (ω, δt) of T (R = Exp(ω) R̂, t = t̂ + δt) to the same
// parametrisation of T⁻¹.
Eigen::Matrix<double, 6, 6> covarianceOfInverse(const geometry::Rigid3& t,
                                                const Eigen::Matrix<double, 6, 6>& c);

// The weighted full cost of eq. (2.43) at (R, t), for tests of the reduced form.
double weightedFullCost(const RotationTranslationProblem& problem, const Eigen::Matrix3d& r,
                        const Eigen::Vector3d& t, double sigmaRotation, double sigmaTranslation);

// The 12-residual reduced form at (R, t) plus its constant: equals weightedFullCost.
double reducedCost(const RotationTranslationProblem& problem, const Eigen::Matrix3d& r,
                   const Eigen::Vector3d& t, double sigmaRotation, double sigmaTranslation);

// Starts from (r0, t0), typically the quaternion method's solution.
Expected<NonlinearResult> solveNonlinear(const RotationTranslationProblem& problem,
                                         const Eigen::Matrix3d& r0, const Eigen::Vector3d& t0,
                                         const NonlinearOptions& options);

}  // namespace hew::handeye
