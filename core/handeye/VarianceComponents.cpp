#include "handeye/detail/VarianceComponents.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace hew::handeye::detail {

namespace {

// The weight of each part in factor f: the variances of its member groups.
void partWeights(const FactorGroups& groups, int f, const double* v, double* w) {
  w[kRotationPart] = w[kTranslationPart] = 0.0;
  for (const int* g = groups.members[f]; *g >= 0; ++g)
    if (v[*g] > 0.0 && *g != kCameraRotation)
      w[*g == kRobotRotation ? kRotationPart : kTranslationPart] += v[*g];
}

// Helmert's variance-component equations (Fisher scoring of the restricted likelihood):
// Σ_g tr(P D_f P D_g) s_g = yᵀ D_f y for the factors' new scales s, P the residuals' weight
// projector. tr(P D_f P D_g) is taken as Σ_i tr(C⁻¹ D_f C⁻¹ D_g) (`fisher`) with the
// estimate's share removed in proportion, × √(r_f r_g / (d_f d_g)) with d_f = Σ tr(D_f C⁻¹)
// (the exact share needs one more 12×12 sum per pair and made the joint iteration with the
// Gauss–Newton step oscillate at n = 12). The complement's row and any fixed (not estimated)
// group's share follow from the redundancies, Σ_g tr(P D_f P D_g) + tr(P D_f P D_fixed) =
// tr(P D_f) = r_f: s = 1 solves the equations exactly when yᵀ D_f y = r_f, so the fixed point
// is Förstner's, reached in fewer iterations than by his ratio update's slow linear tail.
// False when the equations give no positive scales.
bool helmertScales(const Pass& pass, const FactorGroups& groups, const double* num, const double* r,
                   double* s) {
  static_assert(kGroups == 4);
  const int m = groups.count, c = groups.complement;
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity();  // the factors' block, identity beyond
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  for (int f = 0; f < m; ++f)
    for (int g = 0; g < m; ++g)
      a(f, g) = f == c || g == c
                    ? 0.0
                    : pass.fisher[f][g] * std::sqrt(r[f] * r[g] / (pass.den[f] * pass.den[g]));
  for (int f = 0; f < m; ++f) b(f) = num[f] - (c >= 0 ? 0.0 : r[f] - a.row(f).head(m).sum());
  if (c >= 0) {
    for (int f = 0; f < m; ++f)
      if (f != c) a(f, c) = a(c, f) = r[f] - a.row(f).head(m).sum();
    a(c, c) = r[c] - a.row(c).head(m).sum();
  }
  const Eigen::Vector4d x = a.partialPivLu().solve(b);
  for (int f = 0; f < m; ++f) {
    if (!std::isfinite(x(f)) || x(f) <= 0.0) return false;
    s[f] = x(f);
  }
  return true;
}

}  // namespace

FactorGroups factorGroups(NoiseEstimation mode, const double* v) {
  FactorGroups f;
  if (mode == NoiseEstimation::Tied) {
    f.count = 2;
    f.members[0][0] = kRobotRotation, f.members[0][1] = kCameraRotation, f.members[0][2] = -1;
    f.members[1][0] = kRobotTranslation, f.members[1][1] = kCameraTranslation, f.members[1][2] = -1;
  } else if (mode == NoiseEstimation::RobotOnly) {
    f.count = 2;
    f.members[0][0] = kRobotRotation, f.members[0][1] = -1;
    f.members[1][0] = kRobotTranslation, f.members[1][1] = -1;
  }
  bool covered[kGroups] = {};
  for (int k = 0; k < f.count; ++k)
    for (const int* g = f.members[k]; *g >= 0; ++g) covered[*g] = true;
  bool all = f.count > 0;
  for (int g = 0; g < kGroups; ++g) all = all && (covered[g] || v[g] <= 0.0);
  if (all) f.complement = 0;  // both modes list the rotation groups first
  for (int k = 0; k < f.count; ++k) {
    if (k == f.complement) continue;
    double w[kParts];
    partWeights(f, k, v, w);
    for (int a = 0; a < kParts; ++a) f.usesPart[a] = f.usesPart[a] || w[a] > 0.0;
  }
  return f;
}

void completeFactors(const FactorGroups& groups, const double* v, size_t samples, Pass* pass) {
  double w[kGroups][kParts] = {};
  for (int f = 0; f < groups.count; ++f) {
    if (f == groups.complement) continue;
    partWeights(groups, f, v, w[f]);
    pass->k[f].setZero();
    pass->cross[f].setZero();
    for (int a = 0; a < kParts; ++a) {
      pass->cross[f] += w[f][a] * pass->partCross[a];
      pass->num[f] += w[f][a] * pass->partNum[a];
      pass->den[f] += w[f][a] * pass->partDen[a];
      if (w[f][a] > 0.0) pass->k[f].noalias() += w[f][a] * pass->partK[a];
    }
    for (int h = 0; h <= f; ++h) {
      double t = 0.0;
      for (int a = 0; a < kParts; ++a)
        for (int b = 0; b < kParts; ++b)
          t += w[f][a] * w[h][b] * pass->partGram[std::min(a, b)][std::max(a, b)];
      pass->fisher[f][h] = pass->fisher[h][f] = t;
    }
  }
  const int c = groups.complement;
  if (c < 0) return;
  pass->num[c] = pass->chi2;
  pass->den[c] = 6.0 * static_cast<double>(samples);
  pass->k[c] = pass->n;
  pass->cross[c] = pass->g;
  for (int f = 0; f < groups.count; ++f) {
    if (f == c) continue;
    pass->num[c] -= pass->num[f];
    pass->den[c] -= pass->den[f];
    pass->k[c] -= pass->k[f];
    pass->cross[c] -= pass->cross[f];
  }
}

// Rescales each factor group's variances (Helmert's equations; Förstner's ratio of weighted
// residual to redundancy when they fail). Tied: the robot's and the camera's rotation (and
// translation) groups share one factor.
bool updateVariances(const Pass& pass, const Matrix12d& nInverse, const FactorGroups& groups,
                     const Vector12d& d, double* v) {
  // The weighted residuals after the step, to first order (e + J d): the quadratic form
  // yᵀ D y at the point the weights are for (the pass's own residuals overstate it by the
  // part the step removes, and the levels would follow the iterate's lag).
  double num[kGroups] = {}, r[kGroups] = {}, s[kGroups] = {};
  for (int k = 0; k < groups.count; ++k) {
    num[k] = pass.num[k] + 2.0 * d.dot(pass.cross[k]) + d.dot(pass.k[k] * d);
    r[k] = pass.den[k] - nInverse.cwiseProduct(pass.k[k]).sum();  // tr(N⁻¹ K), both symmetric
  }
  if (!helmertScales(pass, groups, num, r, s))
    for (int k = 0; k < groups.count; ++k) s[k] = r[k] > 1e-9 ? num[k] / r[k] : 1.0;
  double f[kGroups] = {1.0, 1.0, 1.0, 1.0};
  for (int k = 0; k < groups.count; ++k)
    for (const int* g = groups.members[k]; *g >= 0; ++g) f[*g] = s[k];
  constexpr double kFloor[kGroups] = {1e-16, 1e-16, 1e-16, 1e-16};  // (1e-8 rad, 1e-8 m)²
  bool changed = false;
  for (int g = 0; g < kGroups; ++g) {
    if (v[g] <= 0.0) continue;
    const double next = std::max(kFloor[g], v[g] * std::clamp(f[g], 1e-4, 1e4));
    changed = changed || std::abs(next - v[g]) > 1e-3 * v[g];  // 0.05 % in σ
    v[g] = next;
  }
  return changed;
}

}  // namespace hew::handeye::detail
