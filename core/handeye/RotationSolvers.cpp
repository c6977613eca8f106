#include "handeye/RotationSolvers.h"

#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace hew::handeye {

using geometry::skew;

void RotationTranslationProblem::reserve(size_t n) {
  v.reserve(n);
  vPrime.reserve(n);
  k.reserve(n);
  p.reserve(n);
  pPrime.reserve(n);
  angle.reserve(n);
  angleK.reserve(n);
  angleV.reserve(n);
  useAxis.reserve(n);
  weight.reserve(n);
}

void RotationTranslationProblem::appendFrom(const RotationTranslationProblem& o, size_t i) {
  v.push_back(o.v[i]);
  vPrime.push_back(o.vPrime[i]);
  k.push_back(o.k[i]);
  p.push_back(o.p[i]);
  pPrime.push_back(o.pPrime[i]);
  angle.push_back(o.angle[i]);
  if (i < o.angleK.size()) angleK.push_back(o.angleK[i]);
  if (i < o.angleV.size()) angleV.push_back(o.angleV[i]);
  useAxis.push_back(o.useAxis[i]);
  if (i < o.weight.size()) weight.push_back(o.weight[i]);
}

namespace {

// Smallest / largest eigenvalue of a symmetric 3×3, for conditioning checks.
double conditionRatio(const Eigen::Matrix3d& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m, Eigen::EigenvaluesOnly);
  const double hi = es.eigenvalues()(2);
  return hi > 0.0 ? es.eigenvalues()(0) / hi : 0.0;
}

// One Tsai–Lenz least-squares pass for the residual rotation R' in v' = R' (R0 v).
double rowWeight(const RotationTranslationProblem& pr, size_t i, bool weighted) {
  return weighted && i < pr.weight.size() ? pr.weight[i] : 1.0;
}

Expected<Eigen::Matrix3d> tsaiPass(const RotationTranslationProblem& pr, const Eigen::Matrix3d& r0,
                                   double minCondition, bool weighted) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  int used = 0;
  for (size_t i = 0; i < pr.size(); ++i) {
    if (!pr.useAxis[i]) continue;
    const Eigen::Vector3d vi = r0 * pr.v[i];
    // (v + v') × m = v − v', from eq. (2.38)–(2.39). Thesis erratum E2 (docs/thesis-errata.md):
    // eq. (2.40) and the 2n × 3 system under it print S(v + v') m = v' − v, which gives R⁻¹.
    const double w2 = std::pow(rowWeight(pr, i, weighted), 2);
    const Eigen::Matrix3d s = skew(vi + pr.vPrime[i]);
    normal.noalias() += w2 * s.transpose() * s;
    rhs.noalias() += w2 * s.transpose() * (vi - pr.vPrime[i]);
    ++used;
  }
  if (used < 2 || conditionRatio(normal) < minCondition)
    return Status::degenerate("Tsai-Lenz: the rotation axes do not determine the rotation");
  const Eigen::Vector3d m = normal.ldlt().solve(rhs);  // m = tan(θ/2) n
  if (!m.allFinite()) return Status::degenerate("Tsai-Lenz: singular system");
  const double norm = m.norm();
  if (norm == 0.0) return Eigen::Matrix3d(Eigen::Matrix3d::Identity());
  return geometry::rotationFromAxisAngle(m / norm, 2.0 * std::atan(norm));
}

}  // namespace

Expected<Eigen::Matrix3d> solveRotationTsaiLenz(const RotationTranslationProblem& problem,
                                                bool weighted) {
  // The normal matrix is singular when the residual rotation is π (every v + v' is then
  // orthogonal to its axis). Start from the first of these pre-rotations that is well
  // conditioned, then re-solve about the estimate while it still rotates by more than 90°.
  const Eigen::Matrix3d starts[] = {
      Eigen::Matrix3d::Identity(),
      geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitX(), 0.5 * M_PI),
      geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitY(), 0.5 * M_PI),
      geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.5 * M_PI)};
  Expected<Eigen::Matrix3d> residual = Status::internal("no pass");
  Eigen::Matrix3d r0 = Eigen::Matrix3d::Identity();
  for (const Eigen::Matrix3d& start : starts) {
    r0 = start;
    residual = tsaiPass(problem, r0, 1e-6, weighted);
    if (residual) break;
  }
  if (!residual) residual = tsaiPass(problem, r0 = starts[0], 1e-14, weighted);
  if (!residual) return residual.status();
  for (int pass = 0; pass < 3; ++pass) {
    const Eigen::Matrix3d estimate = *residual * r0;
    if (geometry::rotationAngle(*residual) <= 0.5 * M_PI && pass > 0) return estimate;
    r0 = estimate;
    residual = tsaiPass(problem, r0, 1e-14, weighted);
    if (!residual) return residual.status();
  }
  return Eigen::Matrix3d(*residual * r0);
}

Expected<Eigen::Matrix3d> solveRotationQuaternion(const RotationTranslationProblem& problem,
                                                  bool weighted) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  int used = 0;
  for (size_t i = 0; i < problem.size(); ++i) {
    if (!problem.useAxis[i]) continue;
    // ‖v' * q − q * v‖² = qᵀ (Q(v') − W(v))ᵀ (Q(v') − W(v)) q, eq. (2.41)
    const Eigen::Matrix4d d =
        geometry::quaternionLeftMatrix(geometry::pureQuaternion(problem.vPrime[i])) -
        geometry::quaternionRightMatrix(geometry::pureQuaternion(problem.v[i]));
    a.noalias() += std::pow(rowWeight(problem, i, weighted), 2) * d.transpose() * d;
    ++used;
  }
  if (used < 2)
    return Status::degenerate("quaternion: fewer than two motions with a usable rotation axis");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(a);
  const Eigen::Vector4d& ev = es.eigenvalues();
  // A unique minimiser needs a gap between the two smallest eigenvalues.
  if (ev(3) <= 0.0 || (ev(1) - ev(0)) < 1e-12 * ev(3))
    return Status::degenerate("quaternion: the rotation axes do not determine the rotation");
  return geometry::rotationFromQuaternion(es.eigenvectors().col(0));
}

Expected<Eigen::Vector3d> solveTranslationLinear(const RotationTranslationProblem& problem,
                                                 const Eigen::Matrix3d& rotation) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < problem.size(); ++i) {
    const Eigen::Matrix3d g = problem.k[i] - Eigen::Matrix3d::Identity();
    normal.noalias() += g.transpose() * g;
    rhs.noalias() += g.transpose() * (rotation * problem.p[i] - problem.pPrime[i]);
  }
  if (conditionRatio(normal) < 1e-12)
    return Status::degenerate(
        "translation: the motions' rotation axes are parallel, so the translation "
        "along them is undetermined");
  const Eigen::Vector3d t = normal.ldlt().solve(rhs);
  if (!t.allFinite()) return Status::degenerate("translation: singular system");
  return t;
}

bool screwConventionDecides(const RotationTranslationProblem& problem, size_t i) {
  const double dB = problem.p[i].dot(problem.v[i]), dA = problem.pPrime[i].dot(problem.vPrime[i]);
  const double scale = std::max(problem.p[i].norm(), problem.pPrime[i].norm());
  const double threshold = std::max(1e-4, 0.05 * scale);
  return std::abs(dA) > threshold && std::abs(dB) > threshold;
}

AxisOrientationReport orientNearPiAxes(RotationTranslationProblem& problem,
                                       const Eigen::Matrix3d* firstEstimate, double nearPiRad,
                                       const StopToken& stop) {
  AxisOrientationReport report;
  for (size_t i = 0; i < problem.size(); ++i) {
    if ((i & 0xfff) == 0 && stop.stopRequested()) break;
    if (problem.angle[i] < M_PI - nearPiRad) continue;
    ++report.nearPiCount;
    Eigen::Vector3d& v = problem.v[i];
    Eigen::Vector3d& vp = problem.vPrime[i];
    if (firstEstimate) {
      if (vp.dot(*firstEstimate * v) < 0.0) {
        vp = -vp;
        ++report.flipped;
      }
      continue;
    }
    // Screw convention: orient both axes along their translation (d_A = d_B, eq. 2.23).
    const double dB = problem.p[i].dot(v), dA = problem.pPrime[i].dot(vp);
    if (screwConventionDecides(problem, i)) {
      if (dB < 0.0) v = -v;
      if (dA < 0.0) vp = -vp;
      if ((dA < 0.0) != (dB < 0.0)) ++report.flipped;
    } else {
      report.resolved = false;
    }
  }
  return report;
}

}  // namespace hew::handeye
