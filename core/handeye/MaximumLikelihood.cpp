#include "handeye/MaximumLikelihood.h"

#include "geometry/Rotation.h"
#include "geometry/RotationMean.h"
#include "handeye/detail/VarianceComponents.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <utility>

namespace hew::handeye {

namespace {

using detail::completeFactors;
using detail::FactorGroups;
using detail::factorGroups;
using detail::Pass;
using detail::updateVariances;
using detail::Vector12d;
using detail::Vector6d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using geometry::Rigid3;
using geometry::skew;
using enum detail::Group;
using enum detail::Part;
using Matrix6x12 = Eigen::Matrix<double, 6, 12>;
using Matrix6x3 = Eigen::Matrix<double, 6, 3>;

// The measured poses of one sample, with P = base_from_gripper (eye-in-hand) or its inverse.
struct Prepared {
  Matrix3d rP, rA, rB;
  Vector3d tP, tA, tB;
};

struct State {
  Matrix3d rG = Matrix3d::Identity();
  Vector3d tG = Vector3d::Zero();
  Matrix3d rW = Matrix3d::Identity();
  Vector3d tW = Vector3d::Zero();
};

// The residual, its Jacobian and the square-root factors of the noise groups' contributions
// to C_i at unit variance: group g adds v_g F_g F_gᵀ. The translation groups' F F ᵀ are
// [0 0; 0 I] (a rotation times its transpose) and the isotropic camera rotation's [I 0; 0 0],
// so only the robot rotation's factor depends on the sample; the PnP camera block is kept as
// its 6×6 product (it never enters the variance-component sums explicitly, see Pass).
struct Terms {
  Vector6d e;
  Matrix6x12 j;
  Matrix6x3 robotRotation;
  Matrix6d cameraPnp;  // J_A Σ_A,i J_Aᵀ at 1 px (PnP only)
};

// m [t]× by columns (m [t]× e_k = m (t × e_k)): 18 products instead of the 27 of m · skew(t),
// in linearize, which runs once per sample per iteration.
Matrix3d timesSkew(const Matrix3d& m, const Vector3d& t) {
  Matrix3d out;
  out.col(0) = m.col(1) * t.z() - m.col(2) * t.y();
  out.col(1) = m.col(2) * t.x() - m.col(0) * t.z();
  out.col(2) = m.col(0) * t.y() - m.col(1) * t.x();
  return out;
}

// The residual of a sample, its Jacobian in (φ_G, δt_G, φ_W, δt_W) (rotations right-
// multiplied, translations added) and the noise factors (see the header).
void linearize(const Prepared& s, const State& x, bool eyeToHand, const Matrix6d* cameraAtOnePx,
               Terms* out) {
  const Vector3d q = x.rG * s.tA + x.tG;  // target origin in the frame of P
  const Vector3d tT = s.rP * q + s.tP;
  const Matrix3d rWt = x.rW.transpose();
  const Matrix3d rWtP = rWt * s.rP;
  const Matrix3d rWtPG = rWtP * x.rG;
  const Matrix3d rWtT = rWtPG * s.rA;  // R_Wᵀ R_chain
  const Vector3d r = geometry::rotationVectorFromRotation(rWtT);
  const Vector3d res = rWt * (tT - x.tW);
  out->e << r, res;
  const Matrix3d half = 0.5 * skew(r);
  Matrix6x12& j = out->j;  // every block is written: the rotation rows' translation blocks are 0
  j.block<3, 3>(0, 3).setZero();
  j.block<3, 3>(0, 9).setZero();
  j.block<3, 3>(0, 0).noalias() = s.rA.transpose() + half * s.rA.transpose();
  j.block<3, 3>(0, 6) = half - Matrix3d::Identity();
  j.block<3, 3>(3, 0) = -timesSkew(rWtPG, s.tA);
  j.block<3, 3>(3, 3) = rWtP;
  j.block<3, 3>(3, 6) = skew(res);
  j.block<3, 3>(3, 9) = -rWt;
  if (!eyeToHand)
    out->robotRotation << (x.rG * s.rA).transpose(), -timesSkew(rWtP, q);
  else
    out->robotRotation << -(x.rW * rWtT).transpose(), timesSkew(rWt, tT);
  if (cameraAtOnePx) {
    Matrix6d jc = Matrix6d::Zero();
    jc.topLeftCorner<3, 3>() = s.rA.transpose();
    jc.bottomRightCorner<3, 3>() = rWtPG;
    out->cameraPnp.noalias() = jc * *cameraAtOnePx * jc.transpose();
  }
}

void apply(State& x, const Vector12d& d) {
  x.rG = geometry::projectToRotation(x.rG * geometry::rotationFromRotationVector(d.segment<3>(0)));
  x.tG += d.segment<3>(3);
  x.rW = geometry::projectToRotation(x.rW * geometry::rotationFromRotationVector(d.segment<3>(6)));
  x.tW += d.segment<3>(9);
}

// Group variances from the noise model; the camera's rotation group carries the PnP
// covariance (its variance is then cornerSigmaPx²) when one is given.
void variancesFrom(const PoseNoiseModel& n, bool pnp, double* v) {
  v[kRobotRotation] = n.robot.rotationRad * n.robot.rotationRad;
  v[kRobotTranslation] = n.robot.translationM * n.robot.translationM;
  if (pnp) {
    v[kCameraRotation] = n.cornerSigmaPx * n.cornerSigmaPx;
    v[kCameraTranslation] = 0.0;
  } else {
    v[kCameraRotation] = n.camera.rotationRad * n.camera.rotationRad;
    v[kCameraTranslation] = n.camera.translationM * n.camera.translationM;
  }
}

void modelFrom(const double* v, bool pnp, PoseNoiseModel* n) {
  n->robot = {std::sqrt(v[kRobotRotation]), std::sqrt(v[kRobotTranslation])};
  if (pnp)
    n->cornerSigmaPx = std::sqrt(v[kCameraRotation]);
  else
    n->camera = {std::sqrt(v[kCameraRotation]), std::sqrt(v[kCameraTranslation])};
}

// C_i = Σ_g v_g F_g F_gᵀ (see Terms): the robot rotation's product plus diagonal blocks.
Matrix6d covarianceOf(const Terms& t, const double* v, bool pnp) {
  Matrix6d c = Matrix6d::Zero();
  if (v[kRobotRotation] > 0.0)
    c.noalias() = v[kRobotRotation] * t.robotRotation.lazyProduct(t.robotRotation.transpose());
  double translation = std::max(0.0, v[kRobotTranslation]);
  if (pnp) {
    if (v[kCameraRotation] > 0.0) c.noalias() += v[kCameraRotation] * t.cameraPnp;
  } else {
    c.diagonal().head<3>().array() += std::max(0.0, v[kCameraRotation]);
    translation += std::max(0.0, v[kCameraTranslation]);
  }
  c.diagonal().tail<3>().array() += translation;
  return c;
}

struct Problem {
  std::vector<Prepared> samples;
  const std::vector<Matrix6d>* cameraAtOnePx = nullptr;
  bool eyeToHand = false;
  const Matrix6d* cameraCov(size_t i) const {
    return cameraAtOnePx ? &(*cameraAtOnePx)[i] : nullptr;
  }
};

// The whitened columns L⁻¹ [J | e | F_robotRotation | (0; I)] with C = L Lᵀ: then
// N = J̃ᵀ J̃, g = J̃ᵀ ẽ, χ² = |ẽ|², and for a factor with D = Σ v F Fᵀ: yᵀ D y = Σ v |F̃ᵀ ẽ|²,
// tr(D C⁻¹) = Σ v |F̃|² and Wᵀ D W = Σ v (F̃ᵀ J̃)ᵀ (F̃ᵀ J̃). Row-major, so that the forward
// substitution works on contiguous rows.
// The robot rotation's columns last: without images and with that part unused (tied levels),
// they are left out of the whitening.
constexpr int kJ = 0, kE = 12, kFt = 13, kFr = 16, kColumns = 19;
using Whitened = Eigen::Matrix<double, 6, kColumns, Eigen::RowMajor>;

// C = L Lᵀ and X ← L⁻¹ X; false when C is not positive definite.
bool whiten(const Matrix6d& c, Whitened* x) {
  Matrix6d l;
  Vector6d inverseDiagonal;  // one division per column, not per coefficient
  for (int j = 0; j < 6; ++j) {
    double d = c(j, j);
    for (int k = 0; k < j; ++k) d -= l(j, k) * l(j, k);
    if (!(d > 0.0)) return false;
    inverseDiagonal(j) = 1.0 / std::sqrt(d);
    for (int i = j + 1; i < 6; ++i) {
      double s = c(i, j);
      for (int k = 0; k < j; ++k) s -= l(i, k) * l(j, k);
      l(i, j) = s * inverseDiagonal(j);
    }
  }
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < r; ++k) x->row(r) -= l(r, k) * x->row(k);
    x->row(r) *= inverseDiagonal(r);
  }
  return true;
}

// A column range of the whitened matrix, at compile time.
template <int At, int Width>
struct Span {
  static constexpr int first = At, second = Width;
};

// Without per-image covariances C has the structure [a I, B; Bᵀ, D]: the robot rotation's
// factor has an orthogonal upper block F_t (a rotation), so C₁₁ = (v_rr + v_cr) I =: a I,
// B = v_rr F_t F_bᵀ and D = v_rr F_b F_bᵀ + τ I (τ the two translation variances). Then
// L = [√a I, 0; Bᵀ/√a, L₂₂] with L₂₂ L₂₂ᵀ = D − Bᵀ B / a = (v_rr v_cr / a) F_b F_bᵀ + τ I, since
// F_b F_tᵀ F_t F_bᵀ = F_b F_bᵀ: one 3×3 Cholesky factor per sample instead of a 6×6, √a per pass.
struct PoseOnlyLevels {
  double inverseSqrtA = 0.0, robotRotationOverSqrtA = 0.0, alpha = 0.0, tau = 0.0;
  bool ok = false;
};

PoseOnlyLevels poseOnlyLevels(const double* v) {
  PoseOnlyLevels l;
  const double robot = std::max(0.0, v[kRobotRotation]);
  const double camera = std::max(0.0, v[kCameraRotation]);
  const double a = robot + camera;
  if (!(a > 0.0)) return l;
  l.inverseSqrtA = 1.0 / std::sqrt(a);
  l.robotRotationOverSqrtA = robot * l.inverseSqrtA;
  l.alpha = robot * camera / a;
  l.tau = std::max(0.0, v[kRobotTranslation]) + std::max(0.0, v[kCameraTranslation]);
  l.ok = true;
  return l;
}

// X ← L⁻¹ X with L as above (the same factor as whiten's, by its blocks; the robot rotation's
// columns only when withRobotRotation); false when C is not positive definite.
bool whitenPoseOnly(const Terms& t, const PoseOnlyLevels& l, bool withRobotRotation, Whitened* x) {
  if (!l.ok) return false;
  const auto ft = t.robotRotation.topRows<3>();
  const auto fb = t.robotRotation.bottomRows<3>();
  const Matrix3d l21Block = l.robotRotationOverSqrtA * fb.lazyProduct(ft.transpose());
  Matrix3d s = l.alpha * fb.lazyProduct(fb.transpose());
  s.diagonal().array() += l.tau;
  // L₂₂'s pivots from the leading minors, d_j = Δ_(j+1) / Δ_j, so that the three square roots
  // do not wait on each other (the factor's loop chains them: most of this function's time).
  const double minor2 = s(0, 0) * s(1, 1) - s(1, 0) * s(1, 0);
  const double cofactor21 = s(0, 0) * s(2, 1) - s(2, 0) * s(1, 0);
  const double minor3 = s.determinant();
  if (!(s(0, 0) > 0.0 && minor2 > 0.0 && minor3 > 0.0)) return false;
  const double r0 = 1.0 / std::sqrt(s(0, 0));
  const double r1 = 1.0 / std::sqrt(minor2 / s(0, 0));
  const double r2 = 1.0 / std::sqrt(minor3 / minor2);
  const double l10 = s(1, 0) * r0, l20 = s(2, 0) * r0, l21 = cofactor21 / s(0, 0) * r1;
  // The rotation rows are zero in the translation columns of J and in (0; I)'s: their
  // scaling and their elimination from the translation rows use the other columns only.
  auto eliminate = [&](auto&& m, auto columns) {
    constexpr int kAt = decltype(columns)::first, kWidth = decltype(columns)::second;
    for (int k = 0; k < 3; ++k) m.row(k).template segment<kWidth>(kAt) *= l.inverseSqrtA;
    for (int r = 0; r < 3; ++r)
      m.row(3 + r).template segment<kWidth>(kAt) -=
          l21Block(r, 0) * m.row(0).template segment<kWidth>(kAt) +
          l21Block(r, 1) * m.row(1).template segment<kWidth>(kAt) +
          l21Block(r, 2) * m.row(2).template segment<kWidth>(kAt);
  };
  eliminate(*x, Span<kJ, 3>{});
  eliminate(*x, Span<kJ + 6, 3>{});
  eliminate(*x, Span<kE, 1>{});
  if (withRobotRotation) eliminate(*x, Span<kFr, 3>{});
  auto byL22 = [&](auto&& m) {  // the translation rows ← L₂₂⁻¹ (those rows)
    m.row(3) *= r0;
    m.row(4) -= l10 * m.row(3);
    m.row(4) *= r1;
    m.row(5) -= l20 * m.row(3) + l21 * m.row(4);
    m.row(5) *= r2;
  };
  byL22(x->leftCols<kFt>());
  if (withRobotRotation) byL22(x->middleCols<3>(kFr));
  // L⁻¹ (0; I) = (0; L₂₂⁻¹), written directly (fillColumns leaves these columns to it).
  x->block<3, 3>(0, kFt).setZero();
  x->block<3, 3>(3, kFt) << r0, 0.0, 0.0,  //
      -l10 * r0 * r1, r1, 0.0,             //
      (l21 * l10 * r1 - l20) * r0 * r2, -l21 * r1 * r2, r2;
  return true;
}

// The columns to whiten; (0; I) only for the general factor (whitenPoseOnly writes its
// whitened form directly).
void fillColumns(const Terms& t, bool withRobotRotation, bool withTranslationPart, Whitened* x) {
  x->middleCols<12>(kJ) = t.j;
  x->col(kE) = t.e;
  if (withRobotRotation) x->middleCols<3>(kFr) = t.robotRotation;
  if (!withTranslationPart) return;
  x->middleCols<3>(kFt).setZero();
  x->block<3, 3>(3, kFt).setIdentity();
}

// The upper triangle of m += Uᵀ U for the three 12-wide rows of U (row-major, contiguous):
// the sums are symmetric, so about half the products; mirrored once per pass (mirrorUpper).
// Each column is summed down to an even row count (whole SIMD pairs; the one coefficient
// below the diagonal this adds is overwritten by the mirror).
template <int C, typename Square>
void addUpperGramColumn(const double* u0, const double* u1, const double* u2, Square* m) {
  constexpr int kRows = (C | 1) + 1;
  using Head = Eigen::Map<const Eigen::Matrix<double, kRows, 1>>;
  m->col(C).template head<kRows>() += u0[C] * Head(u0) + u1[C] * Head(u1) + u2[C] * Head(u2);
}

template <typename Rows, typename Square, int... C>
void addUpperGram(const Rows& u, Square* m, std::integer_sequence<int, C...>) {
  (addUpperGramColumn<C>(u.row(0).data(), u.row(1).data(), u.row(2).data(), m), ...);
}

template <typename Rows, typename Square>
void addUpperGram(const Rows& u, Square* m) {
  addUpperGram(u, m, std::make_integer_sequence<int, Square::ColsAtCompileTime>{});
}

template <typename Square>
void mirrorUpper(Square* m) {
  m->template triangularView<Eigen::StrictlyLower>() = m->transpose();
}

// N += J̃ᵀ J̃ and g += J̃ᵀ ẽ by rows. The rotation rows of J (and so of J̃, L being lower
// triangular) are zero in the translation columns: their products are summed over the
// rotation columns (φ_G, φ_W) only and scattered into N once per pass.
void addNormal(const Whitened& x, Pass* pass) {
  addUpperGram(x.middleRows<3>(3).middleCols<12>(kJ), &pass->n);
  for (int r = 3; r < 6; ++r) pass->g.noalias() += x(r, kE) * x.row(r).segment<12>(kJ).transpose();
  Eigen::Matrix<double, 3, 6, Eigen::RowMajor> u;  // the rotation rows' (φ_G, φ_W) columns
  u << x.block<3, 3>(0, kJ), x.block<3, 3>(0, kJ + 6);
  addUpperGram(u, &pass->nRotationRows);
  pass->gRotationRows.noalias() += u.transpose() * x.col(kE).head<3>();
}

void scatterRotationRows(Pass* pass) {
  constexpr Eigen::Index kAt[2] = {0, 6};
  for (Eigen::Index a = 0; a < 2; ++a) {
    pass->g.segment<3>(kAt[a]) += pass->gRotationRows.segment<3>(3 * a);
    for (Eigen::Index b = 0; b < 2; ++b)
      pass->n.block<3, 3>(kAt[a], kAt[b]) += pass->nRotationRows.block<3, 3>(3 * a, 3 * b);
  }
}

// The parts' sums from the whitened columns: with Z_a = L⁻¹ (F_i or (0; I)),
// yᵀ D y = |Zᵀ ẽ|², tr(D C⁻¹) = |Z|², Wᵀ D W = (Zᵀ J̃)ᵀ (Zᵀ J̃), tr(C⁻¹ D_a C⁻¹ D_b) = |Z_aᵀ Z_b|².
void addParts(const Whitened& x, const FactorGroups& groups, Pass* pass) {
  constexpr int kColumn[kParts] = {kFr, kFt};
  constexpr int kFirstRow[kParts] = {0, 3};  // L⁻¹ (0; I) is zero in the rotation rows
  for (int a = 0; a < kParts; ++a) {
    if (!groups.usesPart[a]) continue;
    const auto z = x.middleCols<3>(kColumn[a]);
    Eigen::Matrix<double, 3, 12, Eigen::RowMajor> b;  // Zᵀ J̃, by rows of J̃ (contiguous)
    for (int k = 0; k < 3; ++k) {
      b.row(k).setZero();
      double ze = 0.0;
      // L⁻¹ (0; I) is lower triangular too: column k is zero above row 3 + k.
      for (int r = kFirstRow[a] + (a == kTranslationPart ? k : 0); r < 6; ++r) {
        b.row(k).noalias() += z(r, k) * x.row(r).segment<12>(kJ);
        ze += z(r, k) * x(r, kE);
      }
      pass->partNum[a] += ze * ze;
      pass->partCross[a].noalias() += ze * b.row(k).transpose();
    }
    addUpperGram(b, &pass->partK[a]);
    pass->partDen[a] += z.squaredNorm();
    for (int c = 0; c <= a; ++c)
      if (groups.usesPart[c])
        pass->partGram[c][a] +=
            z.transpose().lazyProduct(x.middleCols<3>(kColumn[c])).squaredNorm();
  }
}

// N = Σ Jᵀ C⁻¹ J, g = Σ Jᵀ C⁻¹ e, and the variance-component terms yᵀ D y, tr(D C⁻¹) and
// K = Σ Wᵀ D W (y = C⁻¹ e, W = C⁻¹ J), all from one whitening of each sample's columns.
// Products are coefficient-based (lazyProduct): these fixed sizes are too small for Eigen's
// blocked kernels to pay.
Pass accumulate(const Problem& p, const State& x, const double* v, const FactorGroups& groups,
                std::vector<double>* perSampleChi2 = nullptr) {
  Pass pass;
  const bool pnp = p.cameraAtOnePx != nullptr;
  const PoseOnlyLevels poseOnly = poseOnlyLevels(v);
  // Without images and with the rotation part unused, the robot rotation's columns are
  // neither filled nor whitened (whitenPoseOnly).
  const bool withRobotRotation = pnp || groups.usesPart[kRotationPart];
  Terms t;
  Whitened w = Whitened::Zero();
  for (size_t i = 0; i < p.samples.size(); ++i) {
    linearize(p.samples[i], x, p.eyeToHand, p.cameraCov(i), &t);
    fillColumns(t, withRobotRotation, pnp, &w);
    if (!(pnp ? whiten(covarianceOf(t, v, pnp), &w)
              : whitenPoseOnly(t, poseOnly, withRobotRotation, &w))) {
      pass.ok = false;
      return pass;
    }
    addNormal(w, &pass);
    const double chi2 = w.col(kE).squaredNorm();
    pass.chi2 += chi2;
    if (perSampleChi2) perSampleChi2->push_back(chi2);
    addParts(w, groups, &pass);
  }
  mirrorUpper(&pass.n);
  mirrorUpper(&pass.nRotationRows);
  for (int a = 0; a < kParts; ++a)
    if (groups.usesPart[a]) mirrorUpper(&pass.partK[a]);
  scatterRotationRows(&pass);
  completeFactors(groups, v, p.samples.size(), &pass);
  return pass;
}

// Initial levels from the spread of the chain at the first estimate (the residuals e_i there:
// the chain against its mean w0): both poses share it.
void initialVariances(const std::vector<Rigid3>& chain, const Rigid3& w0, bool pnp,
                      const MaximumLikelihoodOptions& o, double* v) {
  variancesFrom(o.noise, pnp, v);
  if (o.estimate == NoiseEstimation::None) return;
  double sr = 0.0, st = 0.0;
  const Matrix3d rWt = w0.rotation().transpose();
  for (const Rigid3& c : chain) {
    sr += geometry::rotationVectorFromRotation(rWt * c.rotation()).squaredNorm();
    st += (c.translation() - w0.translation()).squaredNorm();
  }
  const double n = static_cast<double>(chain.size());
  const double rot = std::max(1e-16, sr / (6.0 * n)), tr = std::max(1e-16, st / (6.0 * n));
  v[kRobotRotation] = rot;
  v[kRobotTranslation] = tr;
  if (o.estimate == NoiseEstimation::Tied && !pnp) {
    v[kCameraRotation] = rot;
    v[kCameraTranslation] = tr;
  }
}

// The leave-one-out predictions by one Gauss–Newton downdate of the full estimate.
std::vector<LeaveOneOutPrediction> leaveOneOut(const Problem& p, const State& x, const double* v,
                                               const Matrix12d& n, const StopToken* stop) {
  std::vector<LeaveOneOutPrediction> out;
  out.reserve(p.samples.size());
  Terms t, ti;
  for (size_t i = 0; i < p.samples.size(); ++i) {
    if (stop && (i & 0xff) == 0 && stop->stopRequested()) return {};
    linearize(p.samples[i], x, p.eyeToHand, p.cameraCov(i), &t);
    const Matrix6d c = covarianceOf(t, v, p.cameraAtOnePx != nullptr);
    const Eigen::LLT<Matrix6d> llt(c);
    const Matrix12d ni = n - t.j.transpose() * llt.solve(t.j);
    const Eigen::LDLT<Matrix12d> nl(ni);
    const Vector12d delta = nl.solve(t.j.transpose() * llt.solve(t.e));
    State xi = x;
    apply(xi, delta);
    linearize(p.samples[i], xi, p.eyeToHand, p.cameraCov(i), &ti);
    const Matrix6d predicted = c + t.j * nl.solve(t.j.transpose());
    LeaveOneOutPrediction pr;
    pr.handEye = Rigid3(xi.rG, xi.tG);
    pr.world = Rigid3(xi.rW, xi.tW);
    pr.rotationDeg = ti.e.head<3>().norm() * 180.0 / M_PI;
    pr.translationM = ti.e.tail<3>().norm();
    pr.mahalanobis2 = ti.e.dot(predicted.llt().solve(ti.e));
    out.push_back(pr);
  }
  return out;
}

// Gauss–Newton steps with the variance components. Stopped when the step is below 1 % of
// the estimate's own standard deviation (dᵀ N d is its Mahalanobis length², N⁻¹ the
// covariance) and no noise level moved by 0.05 % in σ; the iteration converges linearly by
// about 20× per step there, so the estimate is within ~0.05 % σ of the fixed point. That pass
// then serves as the final one: its N, χ² and per-sample terms are at the estimate before that
// last step (closer than 1 % σ) and at levels within 0.05 % σ of those reported.
struct Iterated {
  Pass final;
  Matrix12d covariance;  // N⁻¹ of `final`
  int iterations = 0;
};

Expected<Iterated> iterate(const Problem& p, const FactorGroups& groups,
                           const MaximumLikelihoodOptions& o, State* x, double* v,
                           std::vector<double>* perSampleChi2) {
  Iterated out;
  bool converged = false;
  for (; out.iterations < o.maxIterations && !converged; ++out.iterations) {
    if (o.stop && o.stop->stopRequested())
      return Status::cancelled("the maximum-likelihood solve was cancelled");
    perSampleChi2->clear();
    out.final = accumulate(p, *x, v, groups, perSampleChi2);
    if (!out.final.ok)
      return Status::degenerate("maximum likelihood: a sample's covariance is not positive");
    const Eigen::LDLT<Matrix12d> ldlt(out.final.n);
    const Vector12d d = ldlt.solve(-out.final.g);
    if (ldlt.info() != Eigen::Success || !d.allFinite())
      return Status::degenerate(
          "maximum likelihood: the poses do not determine the hand-eye transform");
    apply(*x, d);
    out.covariance = ldlt.solve(Matrix12d::Identity());
    const bool changed =
        groups.count > 0 && updateVariances(out.final, out.covariance, groups, d, v);
    converged = d.dot(out.final.n * d) < 1e-4 && !changed;
  }
  if (!converged) {
    perSampleChi2->clear();
    out.final = accumulate(p, *x, v, FactorGroups{}, perSampleChi2);
    out.covariance = Eigen::LDLT<Matrix12d>(out.final.n).solve(Matrix12d::Identity());
  }
  return out;
}

}  // namespace

double predictionMahalanobis2(const PoseSample& s, const MaximumLikelihoodResult& fit, Setup setup,
                              const Matrix6d* cameraAtOnePx) {
  const bool eyeToHand = setup == Setup::EyeToHand;
  const Rigid3 pose = eyeToHand ? s.baseFromGripper.inverse() : s.baseFromGripper;
  const Prepared prepared{
      pose.rotation(),    s.cameraFromTarget.rotation(),    s.baseFromGripper.rotation(),
      pose.translation(), s.cameraFromTarget.translation(), s.baseFromGripper.translation()};
  State x;
  x.rG = fit.handEye.rotation();
  x.tG = fit.handEye.translation();
  x.rW = fit.world.rotation();
  x.tW = fit.world.translation();
  double v[kGroups];
  variancesFrom(fit.noise, cameraAtOnePx != nullptr, v);
  Terms t;
  linearize(prepared, x, eyeToHand, cameraAtOnePx, &t);
  // The fit's covariance back to right-multiplied rotations: φ = Rᵀ ω.
  Matrix12d back = Matrix12d::Identity();
  back.block<3, 3>(0, 0) = x.rG.transpose();
  back.block<3, 3>(6, 6) = x.rW.transpose();
  const Matrix12d sigma = back * fit.covariance * back.transpose();
  const Matrix6d c = covarianceOf(t, v, cameraAtOnePx != nullptr) + t.j * sigma * t.j.transpose();
  const Eigen::LDLT<Matrix6d> ldlt(c);
  const double m2 = t.e.dot(ldlt.solve(t.e));
  return std::isfinite(m2) ? m2 : 1e300;
}

double chiSquare6Quantile(double p) {
  // P(χ²₆ > x) = e^{−x/2} (1 + x/2 + x²/8), decreasing in x: bisection.
  double lo = 0.0, hi = 200.0;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi), h = 0.5 * mid;
    const double tail = std::exp(-h) * (1.0 + h + 0.5 * h * h);
    (tail > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Expected<MaximumLikelihoodResult> solveMaximumLikelihood(const std::vector<PoseSample>& samples,
                                                         const Rigid3& handEye0,
                                                         const MaximumLikelihoodOptions& o) {
  if (samples.size() < 3) return Status::degenerate("maximum likelihood: needs at least 3 samples");
  const bool pnp = !o.noise.cameraAtOnePx.empty();
  if (pnp && o.noise.cameraAtOnePx.size() != samples.size())
    return Status::invalidInput("maximum likelihood: one camera covariance per sample is needed");
  Problem p;
  p.eyeToHand = o.setup == Setup::EyeToHand;
  p.cameraAtOnePx = pnp ? &o.noise.cameraAtOnePx : nullptr;
  p.samples.reserve(samples.size());
  std::vector<Rigid3> chain;
  chain.reserve(samples.size());
  for (const auto& s : samples) {
    const Rigid3 pose = p.eyeToHand ? s.baseFromGripper.inverse() : s.baseFromGripper;
    p.samples.push_back({pose.rotation(), s.cameraFromTarget.rotation(),
                         s.baseFromGripper.rotation(), pose.translation(),
                         s.cameraFromTarget.translation(), s.baseFromGripper.translation()});
    chain.push_back(pose * handEye0 * s.cameraFromTarget);
  }
  State x;
  x.rG = handEye0.rotation();
  x.tG = handEye0.translation();
  const Rigid3 w0 = geometry::meanTransform(chain);
  x.rW = w0.rotation();
  x.tW = w0.translation();

  double v[kGroups];
  initialVariances(chain, w0, pnp, o, v);
  const FactorGroups groups = factorGroups(o.estimate, v);
  MaximumLikelihoodResult r;
  r.mahalanobis2.reserve(samples.size());
  auto solved = iterate(p, groups, o, &x, v, &r.mahalanobis2);
  if (!solved) return solved.status();
  const Pass& final = solved->final;
  const Matrix12d& cov = solved->covariance;
  if (!final.ok || !cov.allFinite())
    return Status::degenerate("maximum likelihood: the estimate's covariance is singular");
  // To the left-multiplied rotation convention of Uncertainty: ω = R φ.
  Matrix12d t = Matrix12d::Identity();
  t.block<3, 3>(0, 0) = x.rG;
  t.block<3, 3>(6, 6) = x.rW;
  r.covariance = t * cov * t.transpose();
  r.handEye = Rigid3(x.rG, x.tG);
  r.world = Rigid3(x.rW, x.tW);
  r.noise = o.noise;
  modelFrom(v, pnp, &r.noise);
  r.chi2 = final.chi2;
  r.redundancy = static_cast<int>(6 * samples.size()) - 12;
  r.iterations = solved->iterations;
  if (o.leaveOneOut) {
    r.leaveOneOut = leaveOneOut(p, x, v, final.n, o.stop);
    if (o.stop && o.stop->stopRequested())
      return Status::cancelled("the maximum-likelihood solve was cancelled");
  }
  if (!r.handEye.allFinite() || !r.world.allFinite())
    return Status::degenerate("maximum likelihood: the estimate is not finite");
  return r;
}

}  // namespace hew::handeye
