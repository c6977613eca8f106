#include "pose/detail/CoplanarRoots.h"

#include <cmath>

namespace hew::pose::detail {

PlaneRoots coplanarRoots(double x0, double y0, const Eigen::Vector3d& i0,
                         const Eigen::Vector3d& j0) {
  // Notation of eq. (4.36), without its unused b (thesis erratum E5, docs/thesis-errata.md).
  const double a = x0 * y0 / (1.0 + x0 * x0);
  const double g = (1.0 + y0 * y0) / (1.0 + x0 * x0);
  const double c = i0.dot(j0);
  const double d = i0.squaredNorm();
  const double e = j0.squaredNorm();
  const double qa = a * a - g;  // always < 0
  const double qb = 2.0 * a * a * d - g * d + e - 2.0 * a * c;
  const double qc = (a * d - c) * (a * d - c);  // = a²d² + c² − 2acd ≥ 0
  const double disc = std::sqrt(std::max(0.0, qb * qb - 4.0 * qa * qc));
  // Non-negative root of qa t² + qb t + qc = 0, in the cancellation-free form.
  double t = qb >= 0.0 ? (qb + disc) / (-2.0 * qa) : (2.0 * qc) / (disc - qb);
  if (!(t >= 0.0)) t = 0.0;
  const double lambda = std::sqrt(t);
  // μ² = g(d + λ²) − e and λμ = a(d + λ²) − c; use the better-conditioned of the two.
  const double product = a * (d + t) - c;
  const double mu2 = std::max(0.0, g * (d + t) - e);
  double mu;
  if (t >= mu2 && lambda > 0.0)
    mu = product / lambda;
  else
    mu = std::copysign(std::sqrt(mu2), product);
  PlaneRoots roots;
  roots.lambda[0] = lambda;
  roots.mu[0] = mu;
  roots.lambda[1] = -lambda;
  roots.mu[1] = -mu;
  return roots;
}

}  // namespace hew::pose::detail
