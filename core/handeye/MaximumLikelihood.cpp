#include "handeye/MaximumLikelihood.h"

#include "geometry/Rotation.h"
#include "geometry/RotationMean.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace hew::handeye {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using geometry::Rigid3;
using geometry::skew;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector12d = Eigen::Matrix<double, 12, 1>;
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

// The noise groups whose variances scale the per-sample covariance.
enum Group { kRobotRotation, kRobotTranslation, kCameraRotation, kCameraTranslation, kGroups };

struct Terms {
  Vector6d e;
  Matrix6x12 j;
  Matrix6d m[kGroups];  // each group's contribution to C_i at unit variance
};

// The residual of a sample, its Jacobian in (φ_G, δt_G, φ_W, δt_W) (rotations right-
// multiplied, translations added) and the noise Jacobians' products (see the header).
void linearize(const Prepared& s, const State& x, bool eyeToHand, const Matrix6d* cameraAtOnePx,
               Terms* out) {
  const Vector3d q = x.rG * s.tA + x.tG;  // target origin in the frame of P
  const Matrix3d rPG = s.rP * x.rG;
  const Matrix3d rT = rPG * s.rA;
  const Vector3d tT = s.rP * q + s.tP;
  const Matrix3d rWt = x.rW.transpose();
  const Vector3d r = geometry::rotationVectorFromRotation(rWt * rT);
  const Vector3d res = rWt * (tT - x.tW);
  out->e << r, res;
  const Matrix3d half = 0.5 * skew(r);
  const Matrix3d rWtP = rWt * s.rP;
  Matrix6x12& j = out->j;
  j.setZero();
  j.block<3, 3>(0, 0) = (Matrix3d::Identity() + half) * s.rA.transpose();
  j.block<3, 3>(0, 6) = -(Matrix3d::Identity() - half);
  j.block<3, 3>(3, 0) = -rWtP * x.rG * skew(s.tA);
  j.block<3, 3>(3, 3) = rWtP;
  j.block<3, 3>(3, 6) = skew(res);
  j.block<3, 3>(3, 9) = -rWt;

  Matrix6x3 robotRot, robotTr, cameraRot, cameraTr;
  if (!eyeToHand) {
    robotRot << (x.rG * s.rA).transpose(), -rWtP * skew(q);
    robotTr << Matrix3d::Zero(), rWt;
  } else {
    robotRot << -rT.transpose(), rWt * skew(tT);
    robotTr << Matrix3d::Zero(), -rWtP;
  }
  cameraRot << s.rA.transpose(), Matrix3d::Zero();
  cameraTr << Matrix3d::Zero(), rWtP * x.rG;
  out->m[kRobotRotation] = robotRot * robotRot.transpose();
  out->m[kRobotTranslation] = robotTr * robotTr.transpose();
  if (cameraAtOnePx) {
    Matrix6d jc;
    jc << cameraRot, cameraTr;
    out->m[kCameraRotation] = jc * *cameraAtOnePx * jc.transpose();
    out->m[kCameraTranslation].setZero();
  } else {
    out->m[kCameraRotation] = cameraRot * cameraRot.transpose();
    out->m[kCameraTranslation] = cameraTr * cameraTr.transpose();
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

Matrix6d covarianceOf(const Terms& t, const double* v) {
  Matrix6d c = Matrix6d::Zero();
  for (int g = 0; g < kGroups; ++g)
    if (v[g] > 0.0) c.noalias() += v[g] * t.m[g];
  return c;
}

// One pass over the samples: normal equations, and the variance-component statistics
// Σ yᵀ D_g y and Σ tr(D_g C⁻¹) with y = C⁻¹ e and D_g = v_g M_g (Förstner).
// The redundancy of a group is Σ_i tr(D_g (C_i⁻¹ − C_i⁻¹ J_i N⁻¹ J_iᵀ C_i⁻¹)); its second term
// is tr(N⁻¹ K_g) with K_g = Σ_i (C_i⁻¹ J_i)ᵀ D_g (C_i⁻¹ J_i), accumulated in the same pass.
// Groups estimated with one factor (tied) share their D, num, den and K.
struct Pass {
  Matrix12d n = Matrix12d::Zero();
  Vector12d g = Vector12d::Zero();
  double chi2 = 0.0;
  double num[kGroups] = {}, den[kGroups] = {};
  Matrix12d k[kGroups];
  bool ok = true;
};

// The estimated factor groups: for each, the member groups (−1 ends the list).
struct FactorGroups {
  int count = 0;
  int members[kGroups][3] = {};
};

FactorGroups factorGroups(NoiseEstimation mode) {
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
  return f;
}

struct Problem {
  std::vector<Prepared> samples;
  const std::vector<Matrix6d>* cameraAtOnePx = nullptr;
  bool eyeToHand = false;
  const Matrix6d* cameraCov(size_t i) const {
    return cameraAtOnePx ? &(*cameraAtOnePx)[i] : nullptr;
  }
};

// C_i⁻¹ column by column (vector solves stay fixed-size and unblocked in Eigen).
bool inverseOf(const Matrix6d& c, Matrix6d* inv) {
  const Eigen::LLT<Matrix6d> llt(c);
  if (llt.info() != Eigen::Success) return false;
  for (int k = 0; k < 6; ++k) inv->col(k) = llt.solve(Vector6d::Unit(k));
  return true;
}

// N = Σ Jᵀ C⁻¹ J, g = Σ Jᵀ C⁻¹ e; with y = C⁻¹ e and W = C⁻¹ J the variance-component terms
// yᵀ D y, tr(D C⁻¹) and K = Σ Wᵀ D W. Products are coefficient-based (lazyProduct): these
// fixed sizes are too small for Eigen's blocked kernels to pay.
Pass accumulate(const Problem& p, const State& x, const double* v, const FactorGroups& groups,
                std::vector<double>* perSampleChi2 = nullptr) {
  Pass pass;
  const bool wantVce = groups.count > 0;
  for (auto& k : pass.k) k.setZero();
  Terms t;
  Matrix6d cInv;
  for (size_t i = 0; i < p.samples.size(); ++i) {
    linearize(p.samples[i], x, p.eyeToHand, p.cameraCov(i), &t);
    if (!inverseOf(covarianceOf(t, v), &cInv)) {
      pass.ok = false;
      return pass;
    }
    const Matrix6x12 w = cInv.lazyProduct(t.j);
    const Vector6d y = cInv * t.e;
    pass.n.noalias() += t.j.transpose().lazyProduct(w);
    pass.g.noalias() += t.j.transpose() * y;
    const double chi2 = t.e.dot(y);
    pass.chi2 += chi2;
    if (perSampleChi2) perSampleChi2->push_back(chi2);
    if (!wantVce) continue;
    for (int f = 0; f < groups.count; ++f) {
      Matrix6d d = Matrix6d::Zero();
      for (const int* g = groups.members[f]; *g >= 0; ++g)
        if (v[*g] > 0.0) d.noalias() += v[*g] * t.m[*g];
      pass.num[f] += y.dot(d * y);
      pass.den[f] += d.cwiseProduct(cInv).sum();
      const Matrix6x12 dw = d.lazyProduct(w);
      pass.k[f].noalias() += w.transpose().lazyProduct(dw);
    }
  }
  return pass;
}

// Rescales each factor group's variances by its weighted residual over its redundancy
// (Förstner's variance-component estimate). Tied: the robot's and the camera's rotation (and
// translation) groups share one factor.
bool updateVariances(const Pass& pass, const Eigen::LDLT<Matrix12d>& nInv,
                     const FactorGroups& groups, double* v) {
  double f[kGroups] = {1.0, 1.0, 1.0, 1.0};
  for (int k = 0; k < groups.count; ++k) {
    const double redundancy = pass.den[k] - nInv.solve(pass.k[k]).trace();
    const double factor = redundancy > 1e-9 ? pass.num[k] / redundancy : 1.0;
    for (const int* g = groups.members[k]; *g >= 0; ++g) f[*g] = factor;
  }
  constexpr double kFloor[kGroups] = {1e-16, 1e-16, 1e-16, 1e-16};  // (1e-8 rad, 1e-8 m)²
  bool changed = false;
  for (int g = 0; g < kGroups; ++g) {
    if (v[g] <= 0.0) continue;
    const double next = std::max(kFloor[g], v[g] * std::clamp(f[g], 1e-4, 1e4));
    changed = changed || std::abs(next - v[g]) > 3e-2 * v[g];  // 1.5 % in σ
    v[g] = next;
  }
  return changed;
}

// Initial levels from the spread of the chain at the first estimate: both poses share it.
void initialVariances(const Problem& p, const State& x, const MaximumLikelihoodOptions& o,
                      double* v) {
  const bool pnp = p.cameraAtOnePx != nullptr;
  variancesFrom(o.noise, pnp, v);
  if (o.estimate == NoiseEstimation::None) return;
  Terms t;
  double sr = 0.0, st = 0.0;
  for (size_t i = 0; i < p.samples.size(); ++i) {
    linearize(p.samples[i], x, p.eyeToHand, p.cameraCov(i), &t);
    sr += t.e.head<3>().squaredNorm();
    st += t.e.tail<3>().squaredNorm();
  }
  const double n = static_cast<double>(p.samples.size());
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
    const Matrix6d c = covarianceOf(t, v);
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
  const Matrix6d c = covarianceOf(t, v) + t.j * sigma * t.j.transpose();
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
  initialVariances(p, x, o, v);
  const FactorGroups groups = factorGroups(o.estimate);
  const bool estimate = groups.count > 0;
  MaximumLikelihoodResult r;
  int it = 0;
  for (; it < o.maxIterations; ++it) {
    if (o.stop && o.stop->stopRequested())
      return Status::cancelled("the maximum-likelihood solve was cancelled");
    const Pass pass = accumulate(p, x, v, groups);
    if (!pass.ok)
      return Status::degenerate("maximum likelihood: a sample's covariance is not positive");
    const Eigen::LDLT<Matrix12d> ldlt(pass.n);
    const Vector12d d = ldlt.solve(-pass.g);
    if (ldlt.info() != Eigen::Success || !d.allFinite())
      return Status::degenerate(
          "maximum likelihood: the poses do not determine the hand-eye transform");
    apply(x, d);
    const bool changed = estimate && updateVariances(pass, ldlt, groups, v);
    const double step = std::max(d.segment<3>(0).norm() + d.segment<3>(6).norm(),
                                 d.segment<3>(3).norm() + d.segment<3>(9).norm());
    if (step < 1e-9 && !changed) {
      ++it;
      break;
    }
  }
  r.mahalanobis2.reserve(samples.size());
  const Pass final = accumulate(p, x, v, FactorGroups{}, &r.mahalanobis2);
  const Eigen::LDLT<Matrix12d> ldlt(final.n);
  Matrix12d cov = ldlt.solve(Matrix12d::Identity());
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
  r.iterations = it;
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
