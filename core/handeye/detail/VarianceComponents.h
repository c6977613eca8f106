#pragma once
// Internal to core/handeye: the variance-component estimate of the maximum-likelihood solve
// (MaximumLikelihood.cpp): the noise groups, the sums one pass over the samples accumulates,
// and the update of the groups' variances from them. Split from MaximumLikelihood.cpp.

#include "handeye/MaximumLikelihood.h"

#include <Eigen/Cholesky>

#include <cstddef>

namespace hew::handeye::detail {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector12d = Eigen::Matrix<double, 12, 1>;

// The noise groups whose variances scale the per-sample covariance.
enum Group { kRobotRotation, kRobotTranslation, kCameraRotation, kCameraTranslation, kGroups };

// One pass over the samples: normal equations, and the variance-component statistics
// Σ yᵀ D_f y and Σ tr(D_f C⁻¹) with y = C⁻¹ e and D_f the factor's share of C (Förstner).
// The redundancy of a factor is Σ_i tr(D_f (C_i⁻¹ − C_i⁻¹ J_i N⁻¹ J_iᵀ C_i⁻¹)); its second term
// is tr(N⁻¹ K_f) with K_f = Σ_i (C_i⁻¹ J_i)ᵀ D_f (C_i⁻¹ J_i), accumulated in the same pass.
// A factor's D_f is a weighted sum of two parts with fixed square roots, the robot rotation's
// F_i and the translations' (0; I): the pass sums each part's terms once, and the factors'
// follow with the current variances as weights. `fisher` holds Σ_i tr(C_i⁻¹ D_f C_i⁻¹ D_g),
// the information between factors that the variance update uses (updateVariances).
enum Part { kRotationPart, kTranslationPart, kParts };

// clang-tidy 14 flags the loop index (__i0) of the implicit copy assignment of the array
// members as a reserved identifier: not a name in this code.
// NOLINTNEXTLINE(bugprone-reserved-identifier)
struct Pass {
  Matrix12d n = Matrix12d::Zero();
  Vector12d g = Vector12d::Zero();
  Matrix6d nRotationRows = Matrix6d::Zero();  // see addNormal
  Vector6d gRotationRows = Vector6d::Zero();
  double chi2 = 0.0;
  double partNum[kParts] = {}, partDen[kParts] = {}, partGram[kParts][kParts] = {};
  Matrix12d partK[kParts] = {Matrix12d::Zero(), Matrix12d::Zero()};
  Vector12d partCross[kParts] = {Vector12d::Zero(), Vector12d::Zero()};
  Vector12d cross[kGroups];
  double num[kGroups] = {}, den[kGroups] = {}, fisher[kGroups][kGroups] = {};
  Matrix12d k[kGroups];
  bool ok = true;
};

// The estimated factor groups: for each, the member groups (−1 ends the list). When the
// factors' D_f add up to C_i (every group with a variance is a member), one factor's sums
// follow from the others': Σ_f D_f = C gives Σ_f yᵀ D_f y = χ², Σ_f tr(D_f C⁻¹) = 6 and
// Σ_f K_f = N. That factor (`complement`) is the one holding the camera rotation, whose PnP
// block has no cheap square root; the others hold only the robot rotation and translations.
struct FactorGroups {
  int count = 0;
  int members[kGroups][3] = {};
  int complement = -1;
  bool usesPart[kParts] = {};  // by a factor other than the complement
};

FactorGroups factorGroups(NoiseEstimation mode, const double* v);

// The factors' sums from the parts' at the current variances v; the complement's from the
// totals (see FactorGroups).
void completeFactors(const FactorGroups& groups, const double* v, size_t samples, Pass* pass);

// The variances v after the pass and its Gauss–Newton step d (nInverse: N⁻¹); true when one
// of them changed by more than 0.05 % in σ.
bool updateVariances(const Pass& pass, const Matrix12d& nInverse, const FactorGroups& groups,
                     const Vector12d& d, double* v);

}  // namespace hew::handeye::detail
