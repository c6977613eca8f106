#include "pose/OrthogonalRotation.h"

#include "geometry/Quaternion.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace hew::pose {
namespace {

inline double det3(double a, double b, double c, double d, double e, double f, double g, double h,
                   double i) {
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

}  // namespace

Eigen::Matrix3d orthogonalRotationFromRows(const Eigen::Matrix3d& m) {
  // S = Σ v_r e_rᵀ: S(x, y) = m(y, x). N is Horn's symmetric matrix of S.
  const double sxx = m(0, 0), sxy = m(1, 0), sxz = m(2, 0);
  const double syx = m(0, 1), syy = m(1, 1), syz = m(2, 1);
  const double szx = m(0, 2), szy = m(1, 2), szz = m(2, 2);
  Eigen::Matrix4d n;
  n << sxx + syy + szz, syz - szy, szx - sxz, sxy - syx,  //
      syz - szy, sxx - syy - szz, sxy + syx, szx + sxz,   //
      szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy,  //
      sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz;

  // Characteristic polynomial of the traceless N: λ⁴ + c2 λ² + c1 λ + c0.
  const Eigen::Matrix4d n2 = n * n;
  const double c2 = -0.5 * n2.trace();
  const double c1 = -(n2.cwiseProduct(n)).sum() / 3.0;  // tr(N³) = Σ (N²)_ij N_ji, N symmetric
  const double c0 = n.determinant();
  // Σ e·R v ≤ Σ |v| ≤ (Σ|v|² + 3)/2 bounds λ_max from above: Newton descends monotonically.
  double lambda = 0.5 * (m.squaredNorm() + 3.0);
  for (int it = 0; it < 60; ++it) {
    const double l2 = lambda * lambda;
    const double p = (l2 + c2) * l2 + c1 * lambda + c0;
    const double dp = 4.0 * l2 * lambda + 2.0 * c2 * lambda + c1;
    if (dp == 0.0) break;
    const double step = p / dp;
    lambda -= step;
    if (std::abs(step) <= 1e-15 * std::abs(lambda)) break;
  }

  // Null vector of A = N − λI: generalised cross product of three rows of A; keep the largest.
  Eigen::Matrix4d a = n;
  a.diagonal().array() -= lambda;
  Eigen::Vector4d best = Eigen::Vector4d::Zero();
  double bestNorm = 0.0;
  for (int skip = 0; skip < 4; ++skip) {
    int r[3], k = 0;
    for (int row = 0; row < 4; ++row)
      if (row != skip) r[k++] = row;
    Eigen::Vector4d v;
    for (int col = 0; col < 4; ++col) {
      int c[3], q = 0;
      for (int cc = 0; cc < 4; ++cc)
        if (cc != col) c[q++] = cc;
      const double d =
          det3(a(r[0], c[0]), a(r[0], c[1]), a(r[0], c[2]), a(r[1], c[0]), a(r[1], c[1]),
               a(r[1], c[2]), a(r[2], c[0]), a(r[2], c[1]), a(r[2], c[2]));
      v[col] = (col % 2 == 0) ? d : -d;
    }
    const double norm = v.squaredNorm();
    if (norm > bestNorm) {
      bestNorm = norm;
      best = v;
    }
  }
  const double scale = std::max(1.0, lambda * lambda);
  geometry::Quat q;
  if (std::isfinite(bestNorm) && bestNorm > 1e-18 * scale * scale * scale) {
    q = best / std::sqrt(bestNorm);
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(n);
    q = solver.eigenvectors().col(3);
  }
  return geometry::rotationFromQuaternion(q);
}

}  // namespace hew::pose
