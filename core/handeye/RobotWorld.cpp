#include "handeye/RobotWorld.h"

#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"
#include "geometry/RotationMean.h"
#include "geometry/Units.h"
#include "handeye/NonlinearSolver.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <chrono>
#include <cmath>
#include <sstream>

namespace hew::handeye {

namespace {

using geometry::kDegPerRad;
using Clock = std::chrono::steady_clock;
using geometry::Quat;

double microsecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

// Eq. (2.47): [R_A, −I] (t_X, t_Z) = R_Z t_B − t_A, least squares through the 6×6 normal
// equations.
Expected<std::pair<Eigen::Vector3d, Eigen::Vector3d>> translationsAxzb(const std::vector<Rigid3>& a,
                                                                       const std::vector<Rigid3>& b,
                                                                       const Eigen::Matrix3d& rz) {
  Eigen::Matrix<double, 6, 6> n = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 3, 6> g;
  for (size_t i = 0; i < a.size(); ++i) {
    g.leftCols<3>() = a[i].rotation();
    g.rightCols<3>() = -Eigen::Matrix3d::Identity();
    const Eigen::Vector3d y = rz * b[i].translation() - a[i].translation();
    n.noalias() += g.transpose() * g;
    rhs.noalias() += g.transpose() * y;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(n, Eigen::EigenvaluesOnly);
  if (es.eigenvalues()(0) < 1e-12 * es.eigenvalues()(5))
    return Status::degenerate("AX = ZB translations: the rotations do not determine t_X and t_Z");
  const Eigen::Matrix<double, 6, 1> t = n.ldlt().solve(rhs);
  return std::make_pair(Eigen::Vector3d(t.head<3>()), Eigen::Vector3d(t.tail<3>()));
}

AxzbResiduals axzbResiduals(const std::vector<Rigid3>& a, const std::vector<Rigid3>& b,
                            const Rigid3& x, const Rigid3& z) {
  AxzbResiduals r;
  double translationSq = 0.0, referenceSq = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const Rigid3 ax = a[i] * x, zb = z * b[i];
    r.thesis.rotationSumSq += (ax.rotation() - zb.rotation()).squaredNorm();
    translationSq += (ax.translation() - zb.translation()).squaredNorm();
    referenceSq += ax.translation().squaredNorm();
    const Rigid3 e = (a[i] * x).inverse() * (z * b[i]);
    r.rotationDeg.push_back(geometry::rotationAngle(e.rotation()) * kDegPerRad);
    r.translationM.push_back(((a[i] * x).translation() - (z * b[i]).translation()).norm());
    r.rotationDegMean += r.rotationDeg.back();
    r.translationMMean += r.translationM.back();
    r.rotationDegMax = std::max(r.rotationDegMax, r.rotationDeg.back());
    r.translationMMax = std::max(r.translationMMax, r.translationM.back());
  }
  if (!a.empty()) {
    r.rotationDegMean /= static_cast<double>(a.size());
    r.translationMMean /= static_cast<double>(a.size());
    r.thesis.available = referenceSq > 0.0;
    r.thesis.translationRelative = referenceSq > 0.0 ? std::sqrt(translationSq / referenceSq) : 0.0;
  }
  return r;
}

// Residual of one sample for the nonlinear method: the rotation vector of
// (R_A R_X)ᵀ R_Z R_B (independent of the quaternions' signs) and R_A t_X + t_A − R_Z t_B − t_Z.
struct AxzbCost {
  Eigen::Matrix3d ra, rb;
  Eigen::Vector3d ta, tb;
  double w1, w2;

  template <typename T>
  static Eigen::Matrix<T, 3, 3> rot(const T* q) {
    const T q0 = q[0], x = q[1], y = q[2], z = q[3];
    Eigen::Matrix<T, 3, 3> r;
    r << q0 * q0 + x * x - y * y - z * z, T(2) * (x * y - q0 * z), T(2) * (x * z + q0 * y),  //
        T(2) * (x * y + q0 * z), q0 * q0 - x * x + y * y - z * z, T(2) * (y * z - q0 * x),   //
        T(2) * (x * z - q0 * y), T(2) * (y * z + q0 * x), q0 * q0 - x * x - y * y + z * z;
    return r;
  }

  template <typename T>
  bool operator()(const T* qx, const T* tx, const T* qz, const T* tz, T* r) const {
    const Eigen::Matrix<T, 3, 3> rx = rot(qx), rz = rot(qz);
    const Eigen::Matrix<T, 3, 3> lhs = ra.cast<T>() * rx;
    const Eigen::Matrix<T, 3, 3> m = lhs.transpose() * (rz * rb.cast<T>());  // column-major storage
    T aa[3];
    ceres::RotationMatrixToAngleAxis(m.data(), aa);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> txv(tx), tzv(tz);
    const Eigen::Matrix<T, 3, 1> d = ra.cast<T>() * txv + ta.cast<T>() - rz * tb.cast<T>() - tzv;
    for (int i = 0; i < 3; ++i) {
      r[i] = T(w1) * aa[i];
      r[3 + i] = T(w2) * d(i);
    }
    return true;
  }
};

void weightsFrom(const std::vector<Rigid3>& a, const std::vector<Rigid3>& b, const Rigid3& x,
                 const Rigid3& z, double* w1, double* w2) {
  double r2 = 0.0, t2 = 0.0, scale = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const Rigid3 ax = a[i] * x, zb = z * b[i];
    r2 += std::pow(geometry::angleBetween(ax.rotation(), zb.rotation()), 2);
    t2 += (ax.translation() - zb.translation()).squaredNorm();
    scale += a[i].translation().norm();
  }
  const double n = static_cast<double>(std::max<size_t>(a.size(), 1));
  const double s1 = std::max(std::sqrt(r2 / (3.0 * n)), 1e-10);
  const double s2 = std::max(std::sqrt(t2 / (3.0 * n)), 1e-10 * (1.0 + scale / n));
  *w1 = 1.0 / s1;
  *w2 = 1.0 / s2;
}

double axzbCost(const std::vector<Rigid3>& a, const std::vector<Rigid3>& b, const Rigid3& x,
                const Rigid3& z, double w1, double w2) {
  double c = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const Rigid3 ax = a[i] * x, zb = z * b[i];
    c += std::pow(w1 * geometry::angleBetween(ax.rotation(), zb.rotation()), 2) +
         (w2 * (ax.translation() - zb.translation())).squaredNorm();
  }
  return c;
}

struct NonlinearAxzb {
  Rigid3 x, z;
  int iterations = 0;
  bool covarianceOk = false;
  Eigen::Matrix<double, 12, 12> covariance =
      Eigen::Matrix<double, 12, 12>::Zero();  // (ωX, tX, ωZ, tZ)
  std::string note;
};

Expected<NonlinearAxzb> solveNonlinearAxzb(const std::vector<Rigid3>& a,
                                           const std::vector<Rigid3>& b, const Rigid3& x0,
                                           const Rigid3& z0, bool covarianceWanted) {
  double w1, w2;
  weightsFrom(a, b, x0, z0, &w1, &w2);
  Quat qx = geometry::quaternionFromRotation(x0.rotation()),
       qz = geometry::quaternionFromRotation(z0.rotation());
  Eigen::Vector3d tx = x0.translation(), tz = z0.translation();
  ceres::Problem problem;
  for (size_t i = 0; i < a.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<AxzbCost, 6, 4, 3, 4, 3>(new AxzbCost{
            a[i].rotation(), b[i].rotation(), a[i].translation(), b[i].translation(), w1, w2}),
        nullptr, qx.data(), tx.data(), qz.data(), tz.data());
  problem.SetManifold(qx.data(), new ceres::QuaternionManifold);
  problem.SetManifold(qz.data(), new ceres::QuaternionManifold);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 100;
  so.function_tolerance = 1e-15;
  so.gradient_tolerance = 1e-15;
  so.parameter_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!summary.IsSolutionUsable() || !qx.allFinite() || !qz.allFinite() || !tx.allFinite() ||
      !tz.allFinite())
    return Status::notConverged("AX = ZB nonlinear: the optimisation failed (" + summary.message +
                                ")");
  NonlinearAxzb out;
  out.x = Rigid3(geometry::rotationFromQuaternion(qx), tx);
  out.z = Rigid3(geometry::rotationFromQuaternion(qz), tz);
  out.iterations = static_cast<int>(summary.iterations.size());
  if (!covarianceWanted) return out;
  // Samples are independent here (no motions are formed), so (JᵀJ)⁻¹ scaled by the
  // residual variance of the whitened residuals is the covariance of the estimate.
  const double dof = 6.0 * static_cast<double>(a.size()) - 12.0;
  if (dof <= 0.0) {
    out.note = "too few samples to estimate the residual variance";
    return out;
  }
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  ceres::Covariance cov(co);
  const double* blocks[4] = {qx.data(), tx.data(), qz.data(), tz.data()};
  std::vector<std::pair<const double*, const double*>> pairs;
  for (int i = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j) pairs.emplace_back(blocks[i], blocks[j]);
  if (!cov.Compute(pairs, &problem)) {
    out.note = "the information matrix is singular";
    return out;
  }
  // Tangent of QuaternionManifold: q ← Exp(δ) q is a left rotation by 2δ, so ω = 2δ.
  const double scaleOf[4] = {2.0, 1.0, 2.0, 1.0};
  for (int i = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j) {
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> block;
      cov.GetCovarianceBlockInTangentSpace(blocks[i], blocks[j], block.data());
      const Eigen::Index bi = Eigen::Index{3} * i, bj = Eigen::Index{3} * j;
      out.covariance.block<3, 3>(bi, bj) = scaleOf[i] * scaleOf[j] * block;
      out.covariance.block<3, 3>(bj, bi) = scaleOf[i] * scaleOf[j] * block.transpose();
    }
  const double s2 = 2.0 * summary.final_cost / dof;  // Ceres' cost is ½Σr²
  out.covariance *= s2;
  out.covarianceOk = out.covariance.allFinite();
  out.note = "(JᵀJ)⁻¹ of the whitened per-sample residuals, scaled by their variance";
  return out;
}

void fillUncertainty(const Eigen::Matrix<double, 6, 6>& c, Uncertainty* u) {
  u->available = true;
  u->covariance = c;
  u->rotationDeg = std::sqrt(std::max(0.0, c.topLeftCorner<3, 3>().trace())) * kDegPerRad;
  u->translationM = std::sqrt(std::max(0.0, c.bottomRightCorner<3, 3>().trace()));
  if (!std::isfinite(u->rotationDeg) || !std::isfinite(u->translationM)) {
    *u = Uncertainty{};
    u->note = "covariance not finite";
  }
}

}  // namespace

const char* robotWorldMethodName(RobotWorldMethod m) {
  return m == RobotWorldMethod::Linear ? "zhuang-linear" : "nonlinear";
}

bool parseRobotWorldMethod(const std::string& name, RobotWorldMethod* out) {
  if (name == "zhuang-linear" || name == "linear")
    *out = RobotWorldMethod::Linear;
  else if (name == "nonlinear")
    *out = RobotWorldMethod::Nonlinear;
  else
    return false;
  return true;
}

bool RobotWorldOptions::check(std::string* why) const {
  if (methods.empty()) {
    if (why) *why = "no robot-world method selected";
    return false;
  }
  return handEye.check(why);
}

Expected<detail::ZhuangResult> detail::solveZhuangLinear(const std::vector<Rigid3>& a,
                                                         const std::vector<Rigid3>& b,
                                                         const Rigid3& x0, const Rigid3& z0) {
  if (a.size() != b.size() || a.size() < 3)
    return Status::degenerate("AX = ZB needs at least 3 samples");
  ZhuangResult out;
  // Pre-rotations (not in the thesis): A' = R1 A and B' = R0 B give A'X = Z''B' with
  // Z'' = R1 Z R0ᵀ. R1 keeps every a0 = cos(θ_A'/2) away from 0 (the method divides by a0);
  // R0 = R1 R_Z0 makes Z'' ≈ I, so z0 ≈ 1 and u = (x/z0, z/z0) stays bounded even when Z
  // itself rotates by π (the ViSP set's base_from_target rotates by 179.9°).
  std::vector<Eigen::Matrix3d> candidates = {Eigen::Matrix3d::Identity()};
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
        Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, 1), Eigen::Vector3d(-1, 1, 1),
        Eigen::Vector3d(1, 1, -1)})
    for (double angle : {0.5 * M_PI, 2.0 * M_PI / 3.0})
      candidates.push_back(geometry::rotationFromAxisAngle(axis, angle));
  Eigen::Matrix3d r1 = Eigen::Matrix3d::Identity();
  double bestMinA0 = -1.0;
  for (const auto& c : candidates) {
    double minA0 = 1.0;
    for (const auto& ai : a)
      minA0 = std::min(minA0, std::abs(geometry::quaternionFromRotation(c * ai.rotation())(0)));
    if (minA0 > bestMinA0 + 1e-12) {
      bestMinA0 = minA0;
      r1 = c;
    }
  }
  const Eigen::Matrix3d r0 = r1 * z0.rotation();
  const Quat qx0 = geometry::quaternionFromRotation(x0.rotation());
  const Quat qz0 = geometry::quaternionFromRotation(r1 * z0.rotation() * r0.transpose());
  if (bestMinA0 < 0.05)
    out.notes.push_back("some camera rotations are close to π whatever the pre-rotation: a0 ≥ " +
                        std::to_string(bestMinA0));
  if (!r1.isIdentity(1e-12)) out.notes.push_back("target frame pre-rotated to keep a0 away from 0");

  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<Quat> qa(a.size()), qb(a.size());
  Eigen::MatrixXd stacked(3 * a.size(), 6);
  for (size_t i = 0; i < a.size(); ++i) {
    qa[i] = geometry::quaternionFromRotation(r1 * a[i].rotation());
    qb[i] = geometry::quaternionFromRotation(r0 * b[i].rotation());
    // q_A q_X = ±q_Z q_B: choose each sample's sign against the first estimate (normalising
    // every quaternion to q0 ≥ 0 picks the wrong sign for many real samples).
    if (geometry::quaternionProduct(qa[i], qx0).dot(geometry::quaternionProduct(qz0, qb[i])) < 0.0)
      qb[i] = -qb[i];
    const double a0 = qa[i](0), b0 = qb[i](0);
    const Eigen::Vector3d av = qa[i].tail<3>(), bv = qb[i].tail<3>();
    Eigen::Matrix<double, 3, 6> j;  // J_i of eq. (2.53)
    j.leftCols<3>() =
        a0 * Eigen::Matrix3d::Identity() + av * av.transpose() / a0 + geometry::skew(av);
    j.rightCols<3>() =
        -b0 * Eigen::Matrix3d::Identity() - av * bv.transpose() / a0 + geometry::skew(bv);
    const Eigen::Vector3d y = bv - (b0 / a0) * av;
    normal.noalias() += j.transpose() * j;
    rhs.noalias() += j.transpose() * y;
    stacked.block(static_cast<Eigen::Index>(3 * i), 0, 3, 6) = j;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked);
  out.conditionNumber = svd.singularValues()(0) / std::max(svd.singularValues()(5), 1e-300);
  if (!(out.conditionNumber < 1e10))
    return Status::degenerate("AX = ZB linear: the 3n×6 system is singular (condition number " +
                              std::to_string(out.conditionNumber) + "): vary the rotation axes");
  if (out.conditionNumber > 1e6)
    out.notes.push_back("the linear system is ill-conditioned (condition number " +
                        std::to_string(out.conditionNumber) + ")");
  const Eigen::Matrix<double, 6, 1> u = normal.ldlt().solve(rhs);
  const double zScalar = 1.0 / std::sqrt(1.0 + u.tail<3>().squaredNorm());
  const Eigen::Vector3d zv = zScalar * u.tail<3>(), xv = zScalar * u.head<3>();
  // x0 from eq. (2.49) (a0 x0 = a·x + b0 z0 − b·z) in the least-squares sense: exact where
  // ±sqrt(1 − |x|²) loses half the digits for X near π.
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double a0 = qa[i](0);
    num += a0 * (qa[i].tail<3>().dot(xv) + qb[i](0) * zScalar - qb[i].tail<3>().dot(zv));
    den += a0 * a0;
  }
  const Quat qx(num / den, xv.x(), xv.y(), xv.z());
  const Quat qz(zScalar, zv.x(), zv.y(), zv.z());
  const Eigen::Matrix3d rx = geometry::rotationFromQuaternion(qx.normalized());
  const Eigen::Matrix3d rz =
      r1.transpose() * geometry::rotationFromQuaternion(qz.normalized()) * r0;
  auto t = translationsAxzb(a, b, rz);
  if (!t) return t.status();
  out.x = Rigid3(rx, t->first);
  out.z = Rigid3(rz, t->second);
  if (!out.x.allFinite() || !out.z.allFinite())
    return Status::degenerate("AX = ZB linear: non-finite solution");
  return out;
}

Expected<RobotWorldReport> solveRobotWorld(const std::vector<PoseSample>& samples,
                                           const RobotWorldOptions& o) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  const auto start = Clock::now();
  // AX = XB on the same samples: diagnostics, degeneracy, and the first estimate.
  HandEyeOptions he = o.handEye;
  he.setup = o.setup;
  he.methods = {Method::Quaternion};  // enough to fix signs and pre-rotations
  he.computeUncertainty = false;
  auto handEye = solveHandEye(samples, he);
  if (!handEye) return handEye.status();
  RobotWorldReport report;
  report.setup = o.setup;
  report.diagnostics = handEye->diagnostics;
  report.sampleIds = handEye->sampleIds;
  if (handEye->results.empty() || !handEye->results[0].ok)
    return Status::degenerate(
        "AX = XB first estimate failed: " +
        (handEye->results.empty() ? std::string("no result") : handEye->results[0].error));
  const auto& first = handEye->results[0];
  const bool inHand = o.setup == Setup::EyeInHand;
  std::vector<Rigid3> a, b;
  for (const auto& s : samples) {
    a.push_back(s.cameraFromTarget.inverse());  // A_i = targetFromCamera
    b.push_back(inHand ? s.baseFromGripper : s.baseFromGripper.inverse());  // B_i
  }
  const Rigid3 x0 = first.handEye.inverse();  // camera_from_gripper | camera_from_base
  const Rigid3 z0 = first.world.inverse();    // target_from_base | target_from_gripper
  const double prepareUs = microsecondsSince(start);

  Expected<detail::ZhuangResult> linear = Status::internal("not run");
  for (RobotWorldMethod method : o.methods) {
    const auto t0 = Clock::now();
    RobotWorldResult r;
    r.method = method;
    Rigid3 x, z;
    bool ok = false;
    if (method == RobotWorldMethod::Linear) {
      linear = detail::solveZhuangLinear(a, b, x0, z0);
      if (linear) {
        x = linear->x;
        z = linear->z;
        r.notes = linear->notes;
        ok = true;
      } else {
        r.error = linear.status().message();
      }
    } else {
      // Start from the linear solution or the AX = XB one, whichever fits better (the thesis
      // starts from AX = XB when camera rotations reach π, where the linear method fails).
      Rigid3 xs = x0, zs = z0;
      if (!linear && linear.status().code() == StatusCode::Internal)
        linear = detail::solveZhuangLinear(a, b, x0, z0);
      const auto& lin = linear;
      double w1, w2;
      weightsFrom(a, b, x0, z0, &w1, &w2);
      if (lin && axzbCost(a, b, lin->x, lin->z, w1, w2) < axzbCost(a, b, x0, z0, w1, w2)) {
        xs = lin->x;
        zs = lin->z;
      }
      auto nl = solveNonlinearAxzb(a, b, xs, zs, o.computeUncertainty);
      if (nl) {
        x = nl->x;
        z = nl->z;
        r.iterations = nl->iterations;
        ok = true;
        if (nl->covarianceOk) {
          // (ωX, tX) of X = cameraFrom..., carried to its inverse; likewise Z.
          fillUncertainty(covarianceOfInverse(x, nl->covariance.topLeftCorner<6, 6>()),
                          &r.uncertaintyHandEye);
          fillUncertainty(covarianceOfInverse(z, nl->covariance.bottomRightCorner<6, 6>()),
                          &r.uncertaintyWorld);
        }
        r.uncertaintyHandEye.note = r.uncertaintyWorld.note = nl->note;
      } else {
        r.error = nl.status().message();
      }
    }
    r.timeUs = microsecondsSince(t0) + prepareUs;
    if (!ok) {
      report.results.push_back(r);
      continue;
    }
    r.ok = true;
    r.setup = o.setup;
    r.handEye = x.inverse();  // X of AX = ZB is camera_from_gripper | camera_from_base
    r.world = z.inverse();    // Z is target_from_base | target_from_gripper
    r.axzb = axzbResiduals(a, b, x, z);
    std::vector<Rigid3> perSample;
    Rigid3 mean;
    if (inHand) {
      for (const auto& s : samples)
        perSample.push_back(s.baseFromGripper * r.handEye * s.cameraFromTarget);
    } else {
      for (const auto& s : samples)
        perSample.push_back(s.baseFromGripper * r.world * s.cameraFromTarget.inverse());
    }
    r.spread = spreadResiduals(perSample, &mean);
    report.results.push_back(r);
  }
  std::vector<const SpreadResiduals*> spreads;
  for (const auto& r : report.results) spreads.push_back(r.ok ? &r.spread : nullptr);
  report.selected = selectLowestSpread(spreads);
  return report;
}

}  // namespace hew::handeye
